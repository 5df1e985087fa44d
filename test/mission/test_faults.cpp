// Faults during a mission (issue 7): the world misbehaves, each run ends in a defined result with
// nothing lost (result and reason, the log, the robot stopped, finite samples and metrics).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

#include "proxnav/mission/mission_runner.hpp"
#include "room_fixture.hpp"

using namespace proxnav;
using namespace proxnav::mission;
using geometry::kPi;
using geometry::Pose2D;
using geometry::Segment;
using geometry::Vec2;
using proxnav::testing::room_mission;

namespace {

std::string dump(const MissionResult& r) {
  std::ostringstream s;
  s << "success=" << r.success << " reason=" << r.reason << "\n";
  for (const auto& e : r.events) {
    if (e.kind == "action_feedback") continue;
    s << e.time_s << " " << e.source << " " << e.kind << " " << e.action << " " << e.text << "\n";
  }
  for (const auto& a : r.actions)
    s << "action " << a.label << " " << a.outcome << " [" << a.start_s << ", " << a.end_s << "] "
      << a.reason << " end (" << a.robot_end.x << ", " << a.robot_end.y << ", " << a.robot_end.yaw << ")\n";
  return s.str();
}

MissionEvent at_time(double t, MissionEvent e) {
  e.trigger.kind = Trigger::Kind::kTime;
  e.trigger.time_s = t;
  return e;
}



MissionEvent on_start(const std::string& action, double delay, MissionEvent e) {
  e.trigger.kind = Trigger::Kind::kActionStart;
  e.trigger.action = action;
  e.trigger.delay_s = delay;
  return e;
}

/// Adds a wall to the world and to the static map (0.1 m thick), like the fixture's walls.
void add_static_wall(MissionSpec& m, const Segment& s) {
  m.world.walls.push_back(s);
  const Vec2 d = s.b - s.a;
  for (int y = 0; y < m.static_map.size_y(); ++y)
    for (int x = 0; x < m.static_map.size_x(); ++x) {
      const Vec2 q = m.static_map.map_to_world(x, y);
      const double t = std::clamp((q - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      if ((s.a + t * d - q).norm() <= 0.05) m.static_map.set_cost(x, y, 254);
    }
}

/// The invalid_argument a MissionRunner throws for `spec`, or "constructed" when it does not.
std::string construction_error(MissionSpec spec) {
  try {
    MissionRunner runner(std::move(spec), 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "constructed";
}

bool finite_pose(const Pose2D& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

/// Nothing lost, nothing poisoned: the mission ended with a logged result, every action record
/// has an outcome, the robot stands still, samples and metrics hold no NaN, p1's profile is back.
void expect_ended_cleanly(const MissionRunner& runner, const MissionResult& r) {
  EXPECT_TRUE(runner.finished());
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events.back().source, "mission");
  EXPECT_EQ(r.events.back().kind, r.success ? "mission_succeeded"
                                  : r.cancelled ? "mission_cancelled" : "mission_failed");
  EXPECT_EQ(r.events.back().text, r.reason);
  for (const auto& a : r.actions) EXPECT_NE(a.outcome, "running") << a.label;
  EXPECT_EQ(runner.world().robot().velocity.v, 0.0);
  EXPECT_EQ(runner.world().robot().velocity.w, 0.0);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_EQ(r.samples.back().velocity.v, 0.0);
  for (const auto& s : r.samples) {
    ASSERT_TRUE(std::isfinite(s.time_s) && finite_pose(s.robot)) << s.time_s;
    ASSERT_TRUE(std::isfinite(s.velocity.v) && std::isfinite(s.velocity.w)) << s.time_s;
    for (const auto& p : s.people) ASSERT_TRUE(finite_pose(p.pose)) << p.id << " at " << s.time_s;
  }
  const auto& m = r.metrics;
  for (double v : {m.tau_s, m.path_length_m, m.psi_personal_percent, m.psi_intimate_percent,
                   m.psi_personal_geometric_percent, m.psi_intimate_geometric_percent,
                   m.mean_speed_mps, m.heading_change_rad, m.stalled_s, m.d_min_m, m.clearance_min_m})
    EXPECT_FALSE(std::isnan(v));
  EXPECT_EQ(m.collisions(), 0);
  EXPECT_DOUBLE_EQ(m.psi_intimate_percent, 0.0);  // the body never entered an intimate zone
  EXPECT_EQ(runner.effective_profile("p1"), "standing");
}

bool logged(const MissionResult& r, const std::string& kind, const std::string& text_part) {
  for (const auto& e : r.events)
    if (e.kind == kind && e.text.find(text_part) != std::string::npos) return true;
  return false;
}

int count_logged(const MissionResult& r, const std::string& kind, const std::string& text_start) {
  int n = 0;
  for (const auto& e : r.events) n += e.kind == kind && e.text.rfind(text_start, 0) == 0 ? 1 : 0;
  return n;
}

MissionEvent set_active(const std::string& person, bool active) {
  MissionEvent e;
  e.kind = MissionEvent::Kind::kSetActive;
  e.person = person;
  e.active = active;
  return e;
}

MissionEvent add_wall(const Segment& s) {
  MissionEvent e;
  e.kind = MissionEvent::Kind::kAddWall;
  e.wall = s;
  return e;
}

constexpr const char* kNoFrontal =
    "no free candidate: front r_i 0.40: occupied (253); front r_i+r_robot 0.62: occupied (253); "
    "front r_i+2r_robot 0.84: occupied (253)";

/// A wall at x = 1 with a 1 m door between the robot and p1; the door closes 2 s into the
/// approach (add_wall); at most 2 replans.
MissionSpec door_closing_mission() {
  auto spec = room_mission(kPi);
  spec.limits.max_replans = 2;
  add_static_wall(spec, Segment{{1.0, -5.0}, {1.0, -3.5}});
  add_static_wall(spec, Segment{{1.0, -2.5}, {1.0, -1.0}});
  spec.events.push_back(at_time(2.0, add_wall(Segment{{1.0, -3.5}, {1.0, -2.5}})));
  return spec;
}

}  // namespace

// 1a. A second person steps in beside the chosen goal (front r_i + r_robot): on the next costmap
// update the approach sees its goal blocked and chooses again within the same action; the
// farthest frontal point is free. No failure, no replanning.
TEST(Faults, BlockedApproachGoalFallsBackToAFartherCandidate) {
  auto spec = room_mission(kPi);
  simulation::PersonSpec p2;
  p2.id = "p2";
  p2.pose = {2.15, -3.5, kPi / 2};
  p2.active = false;
  spec.world.people.push_back(p2);
  spec.events.push_back(on_start("approach", 2.0, set_active("p2", true)));
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_TRUE(r.success) << dump(r);
  expect_ended_cleanly(runner, r);
  EXPECT_TRUE(logged(r, "event", "set_active p2 true"));
  EXPECT_TRUE(logged(r, "action_feedback",
                     "goal front r_i+r_robot 0.62 blocked (cost 253), new goal front r_i+2r_robot 0.84"))
      << dump(r);
  ASSERT_EQ(r.plans.size(), 1u);
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].outcome, "succeeded");
  EXPECT_EQ(r.actions[0].reason.rfind("reached front r_i+2r_robot 0.84", 0), 0u) << r.actions[0].reason;
  // The robot stands at the farther point, 0.84 m in front of p1 (at x = 2.5 - 0.84), facing her.
  EXPECT_NEAR(r.actions[0].robot_end.x, 1.66, 0.03);
  EXPECT_NEAR(r.actions[0].robot_end.y, -3.0, 0.05);
  EXPECT_EQ(r.actions[1].outcome, "succeeded");
}

// 1b. A box appears on p1's heading ray: every frontal point becomes occupied. The approach
// fails ("goal ... blocked; no free candidate: ..."), the replanned approaches fail the same way
// and the mission fails after limits.max_replans with the whole chain.
TEST(Faults, ApproachSideWalledOffFailsAfterBoundedReplans) {
  auto spec = room_mission(kPi);
  spec.limits.max_replans = 2;
  const double x0 = 1.5, x1 = 2.2, y0 = -3.1, y1 = -2.9;
  for (const Segment& s : {Segment{{x0, y0}, {x1, y0}}, Segment{{x1, y0}, {x1, y1}},
                           Segment{{x1, y1}, {x0, y1}}, Segment{{x0, y1}, {x0, y0}}})
    spec.events.push_back(at_time(1.0, add_wall(s)));
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  EXPECT_FALSE(r.cancelled);
  expect_ended_cleanly(runner, r);
  const std::string blocked = "goal front r_i+r_robot 0.62 blocked (cost 253); ";
  EXPECT_EQ(r.reason, "approach r1 p1 living: " + blocked + kNoFrontal + "; replan 1: approach r1 p1 living: " +
                          blocked + kNoFrontal + "; replan 2: approach r1 p1 living: " + kNoFrontal)
      << dump(r);
  EXPECT_EQ(r.plans.size(), 3u);
  ASSERT_EQ(r.actions.size(), 3u);
  for (const auto& a : r.actions) EXPECT_EQ(a.outcome, "failed");
  EXPECT_EQ(count_logged(r, "replanning", "approach r1 p1 living: "), 2);
}

// 2. p1 turns and walks 1.5 m away when the approach starts: the approach re-targets on her new
// heading as she walks and succeeds in front of her where she stops (a finished route stands).
TEST(Faults, PersonWalkingAwayIsReTargetedAndApproachedWhereSheStops) {
  auto spec = room_mission(kPi);
  spec.world.waypoints.push_back({"window", 4.0, -3.0, 0.2});
  MissionEvent e;
  e.kind = MissionEvent::Kind::kStartRoute;
  e.person = "p1";
  e.route.waypoints = {"window"};
  e.route.cycle = false;
  e.speed_mps = 0.4;
  spec.events.push_back(on_start("approach", 0.0, e));
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_TRUE(r.success) << dump(r);
  expect_ended_cleanly(runner, r);
  ASSERT_EQ(r.plans.size(), 1u);
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].reason.rfind("reached front r_i+r_robot 0.62", 0), 0u) << r.actions[0].reason;
  // Re-targeted: many goals while she walked, not one.
  EXPECT_GT(count_logged(r, "action_feedback", "goal front"), 3);
  // She stopped near the window facing +x; the robot stands in front of her, facing her.
  const auto* p1 = runner.world().person("p1");
  ASSERT_NE(p1, nullptr);
  EXPECT_NEAR(p1->pose.yaw, 0.0, 0.05);
  EXPECT_GT(r.actions[0].robot_end.x, p1->pose.x + 0.55);
  EXPECT_NEAR(std::abs(r.actions[0].robot_end.yaw), kPi, 0.2);
}

// 4. The door between the robot and p1 closes 2 s into the approach (add_wall): the laser marks
// it, the navigator finds no path, the approach fails; the replanned approaches find every
// frontal point unreachable; the mission fails after max_replans with the chain of reasons.
TEST(Faults, DoorClosesNavigationFailsNoPathThenBoundedReplans) {
  MissionRunner runner(door_closing_mission(), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  expect_ended_cleanly(runner, r);
  const std::string unreachable =
      "approach r1 p1 living: no free candidate: front r_i 0.40: occupied (253); front r_i+r_robot 0.62: "
      "unreachable (0); front r_i+2r_robot 0.84: unreachable (0)";
  EXPECT_EQ(r.reason.rfind("approach r1 p1 living: navigation failed: no_path (no_path: no path from start to goal", 0), 0u)
      << r.reason;
  EXPECT_NE(r.reason.find("; replan 1: " + unreachable + "; replan 2: " + unreachable), std::string::npos) << r.reason;
  EXPECT_EQ(r.plans.size(), 3u);
  EXPECT_TRUE(logged(r, "event", "add_wall (1.000, -3.500)-(1.000, -2.500)"));
  // The robot stopped on its side of the door.
  EXPECT_LT(runner.world().robot().pose.x, 1.0 - 0.22);
}

// The same door-closing run with the planner's helper thread (RunOptions): its no-path searches
// race the region flood, and the run is the same sample for sample.
TEST(Faults, AHelperThreadGivesTheSameRun) {
  const auto spec = door_closing_mission();
  const auto alone = MissionRunner(spec, 1).run();
  const auto helped = MissionRunner(spec, 1, RunOptions{true}).run();
  EXPECT_EQ(alone.reason, helped.reason);
  EXPECT_EQ(alone.plans.size(), helped.plans.size());
  ASSERT_EQ(alone.samples.size(), helped.samples.size());
  for (std::size_t i = 0; i < alone.samples.size(); ++i) {
    ASSERT_EQ(alone.samples[i].robot.x, helped.samples[i].robot.x) << "sample " << i;
    ASSERT_EQ(alone.samples[i].robot.y, helped.samples[i].robot.y) << "sample " << i;
    ASSERT_EQ(alone.samples[i].robot.yaw, helped.samples[i].robot.yaw) << "sample " << i;
  }
}

// 5a. p1 leaves the map 2 s into the approach: "person lost: p1" at once; each replanned
// approach fails the same way when it starts; the mission fails after max_replans.
TEST(Faults, PersonLeavesTheMapDuringAnApproach) {
  auto spec = room_mission(kPi);
  spec.limits.max_replans = 2;
  spec.events.push_back(on_start("approach", 2.0, set_active("p1", false)));
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  expect_ended_cleanly(runner, r);
  const std::string lost = "approach r1 p1 living: person lost: p1";
  EXPECT_EQ(r.reason, lost + "; replan 1: " + lost + "; replan 2: " + lost);
  ASSERT_EQ(r.actions.size(), 3u);
  EXPECT_EQ(r.actions[0].outcome, "failed");
  EXPECT_NEAR(r.actions[0].end_s, 2.0, 1e-9);
  // Gone from the samples too (an inactive person is not measured).
  EXPECT_TRUE(r.samples.back().people.empty());
}

// 5c. With a replan delay the mission outlasts a short absence: p1 leaves 2 s into the approach
// and comes back 3 s later; the replans 2 s apart fail "person lost" until she is back, then the
// approach succeeds where she stands.
TEST(Faults, PersonWhoLeavesAndComesBackIsApproachedAfterDelayedReplans) {
  auto spec = room_mission(kPi);
  spec.limits.max_replans = 3;
  spec.limits.replan_delay_s = 2.0;
  spec.events.push_back(at_time(2.0, set_active("p1", false)));
  spec.events.push_back(at_time(5.0, set_active("p1", true)));
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_TRUE(r.success) << dump(r);
  expect_ended_cleanly(runner, r);
  ASSERT_EQ(r.actions.size(), 4u) << dump(r);
  EXPECT_EQ(r.actions[0].reason, "person lost: p1");
  EXPECT_NEAR(r.actions[0].end_s, 2.0, 1e-9);
  EXPECT_EQ(r.actions[1].reason, "person lost: p1");  // replanned at 4 s, she is still away
  EXPECT_EQ(r.actions[2].outcome, "succeeded");        // replanned at 6 s
  EXPECT_NEAR(r.actions[2].start_s, 6.05, 0.06);
  EXPECT_EQ(r.plans.size(), 3u);
}

// 5b. p1 leaves while being followed: the follow fails "person lost: p1"; same chain.
TEST(Faults, PersonLeavesTheMapWhileFollowed) {
  auto spec = room_mission(kPi, "(followed p1)");
  // (followed p1) needs (approached p1) first: the plan is approach, then follow.
  spec.world.waypoints.push_back({"window", 4.0, -3.0, 0.2});
  MissionEvent walk;
  walk.kind = MissionEvent::Kind::kStartRoute;
  walk.person = "p1";
  walk.route.waypoints = {"window"};
  walk.route.cycle = false;
  walk.speed_mps = 0.3;
  spec.events.push_back(on_start("follow", 0.0, walk));
  spec.events.push_back(on_start("follow", 3.0, set_active("p1", false)));
  spec.limits.max_replans = 1;
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  expect_ended_cleanly(runner, r);
  ASSERT_GE(r.actions.size(), 2u) << dump(r);
  EXPECT_EQ(r.actions[0].label, "approach r1 p1 living");
  EXPECT_EQ(r.actions[0].outcome, "succeeded");
  EXPECT_EQ(r.actions[1].label, "follow r1 p1 living");
  EXPECT_EQ(r.actions[1].outcome, "failed");
  EXPECT_EQ(r.actions[1].reason, "person lost: p1");
  EXPECT_EQ(r.reason, "follow r1 p1 living: person lost: p1; replan 1: follow r1 p1 living: person lost: p1");
}

// 7. The approach may take 3 s (it needs ~12): "timeout after 3.0 s"; one replan allowed, the
// second approach times out too; the mission fails with both reasons.
TEST(Faults, ActionTimeLimitFailsWithTimeoutThenReplansAsTheLimitsSay) {
  auto spec = room_mission(kPi);
  spec.actions.approach.timeout_s = 3.0;
  spec.limits.max_replans = 1;
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  expect_ended_cleanly(runner, r);
  EXPECT_EQ(r.reason, "approach r1 p1 living: timeout after 3.0 s; replan 1: approach r1 p1 living: timeout after 3.0 s");
  EXPECT_EQ(r.plans.size(), 2u);
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].reason, "timeout after 3.0 s");
  // It fails at its limit, 3.0 s after it started (it was a tick later, 3.05 s).
  EXPECT_NEAR(r.actions[0].end_s - r.actions[0].start_s, 3.0, 1e-9);
}

// The mission's time limit ends it at the limit: max_time_s 5 stopped at 5.05 s, the robot driving
// on at 0.3 m/s for the extra tick.
TEST(Faults, TheMissionTimeLimitEndsItAtTheLimit) {
  auto spec = room_mission(kPi);
  spec.limits.max_time_s = 5.0;
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  EXPECT_EQ(r.reason, "time limit of 5 s reached");
  const auto end = std::find_if(r.events.begin(), r.events.end(),
                                [](const LogEvent& e) { return e.kind == "mission_failed"; });
  ASSERT_NE(end, r.events.end());
  EXPECT_NEAR(end->time_s, 5.0, 1e-9);  // then the robot brakes to a stop
}

TEST(Faults, ActionTimeLimitWithoutReplansFailsTheMissionAtOnce) {
  auto spec = room_mission(kPi);
  spec.actions.move.timeout_s = 2.0;  // return_home needs ~12 s
  spec.limits.max_replans = 0;
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  expect_ended_cleanly(runner, r);
  EXPECT_EQ(r.reason, "return_home r1 living home: timeout after 2.0 s");
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].outcome, "succeeded");
  EXPECT_EQ(r.actions[1].outcome, "failed");
}

// 6b. NaN through the C++ API. Defined behaviour:
// - a WorldSpec with a non-finite number (person pose, script entry, waypoint, wall, robot start)
//   is refused at construction: World and MissionRunner throw std::invalid_argument naming it;
// - a MissionSpec whose event carries a non-finite number (pose, wall, speed, heading, value,
//   time, delay) or whose limits/timeouts are non-finite is refused by MissionRunner's
//   constructor with std::invalid_argument ("event N (...): ... not finite");
// - at runtime the World's setters refuse non-finite values (return false, nothing changes) and a
//   non-finite drive command counts as zero, so no NaN reaches samples, metrics or outputs.
TEST(Faults, NanPersonPoseInTheSpecIsRefusedAtConstruction) {
  auto spec = room_mission(kPi);
  spec.world.people[0].pose.x = std::numeric_limits<double>::quiet_NaN();
  try {
    MissionRunner runner(std::move(spec), 1);
    FAIL() << "accepted a NaN pose";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("person 'p1' pose is not finite"), std::string::npos) << e.what();
  }
}

TEST(Faults, NanScriptPoseOrRoutePointInTheSpecIsRefusedAtConstruction) {
  auto spec = room_mission(kPi);
  auto& b = spec.world.people[0].behaviour;
  b.kind = simulation::BehaviourKind::kScripted;
  b.script = {{0.0, {2.5, -3.0, kPi}}, {5.0, {std::numeric_limits<double>::quiet_NaN(), -3.0, kPi}}};
  EXPECT_THROW(MissionRunner(spec, 1), std::invalid_argument);
  try {
    simulation::World w(spec.world, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("person 'p1' script entry 1 is not finite"), std::string::npos) << e.what();
  }
  auto spec2 = room_mission(kPi);
  spec2.world.waypoints.push_back({"bad", std::numeric_limits<double>::infinity(), -3.0, 0.3});
  EXPECT_THROW(MissionRunner(spec2, 1), std::invalid_argument);
}

TEST(Faults, NanInAMissionEventOrLimitIsRefusedAtConstruction) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    auto spec = room_mission(kPi);
    MissionEvent e;
    e.kind = MissionEvent::Kind::kSetPose;
    e.person = "p1";
    e.pose = {nan, -3.0, 0.0};
    spec.events.push_back(at_time(1.0, e));
    EXPECT_EQ(construction_error(std::move(spec)), "event 0 (set_pose p1 (nan, -3.000, 0.000)): pose is not finite");
  }
  {
    auto spec = room_mission(kPi);
    spec.events.push_back(at_time(1.0, add_wall(Segment{{1.0, nan}, {1.0, -2.0}})));
    EXPECT_THROW(MissionRunner(spec, 1), std::invalid_argument);
  }
  {
    auto spec = room_mission(kPi);
    MissionEvent e;
    e.kind = MissionEvent::Kind::kStartRoute;
    e.person = "p1";
    e.route.waypoints = {"home"};
    e.speed_mps = nan;
    spec.events.push_back(at_time(nan, e));
    EXPECT_EQ(construction_error(std::move(spec)), "event 0 (start_route p1 home): time must be finite and >= 0");
  }
  {
    auto spec = room_mission(kPi);
    spec.limits.max_time_s = nan;  // would never end
    EXPECT_EQ(construction_error(std::move(spec)), "limits.max_time_s must be > 0 and <= 86400 s");
  }
  {
    auto spec = room_mission(kPi);
    spec.limits.max_time_s = 86400.5;  // above one simulated day
    EXPECT_EQ(construction_error(std::move(spec)), "limits.max_time_s must be > 0 and <= 86400 s");
    auto at_bound = room_mission(kPi);
    at_bound.limits.max_time_s = 86400.0;
    EXPECT_EQ(construction_error(std::move(at_bound)), "constructed");
  }
  {
    auto spec = room_mission(kPi);
    spec.actions.approach.timeout_s = nan;  // would never time out
    EXPECT_THROW(MissionRunner(spec, 1), std::invalid_argument);
  }
}

TEST(Faults, WorldRefusesNonFiniteUpdatesAtRuntime) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  simulation::World w(room_mission(kPi).world, 1);
  const Pose2D before = w.person("p1")->pose;
  EXPECT_FALSE(w.set_person_pose("p1", {nan, -3.0, 0.0}));
  EXPECT_FALSE(w.set_person_pose("p1", {2.0, -3.0, std::numeric_limits<double>::infinity()}));
  EXPECT_EQ(w.person("p1")->pose.x, before.x);
  simulation::Behaviour scripted;
  scripted.kind = simulation::BehaviourKind::kScripted;
  scripted.script = {{0.0, {2.5, -3.0, 0.0}}, {1.0, {2.5, nan, 0.0}}};
  EXPECT_FALSE(w.set_behaviour("p1", scripted));
  scripted.script = {{1.0, {2.5, -3.0, 0.0}}, {0.5, {2.0, -3.0, 0.0}}};  // time goes back
  EXPECT_FALSE(w.set_behaviour("p1", scripted));
  simulation::Behaviour rotating;
  rotating.kind = simulation::BehaviourKind::kRotating;
  rotating.target_yaw = nan;
  EXPECT_FALSE(w.set_behaviour("p1", rotating));
  EXPECT_FALSE(w.start_route("p1", simulation::Route{{"home"}, false}, nan));
  EXPECT_EQ(w.person("p1")->behaviour, simulation::BehaviourKind::kStanding);
  EXPECT_FALSE(w.add_wall(Segment{{0.0, nan}, {1.0, 1.0}}));
  EXPECT_FALSE(w.reset_robot({nan, 0.0, 0.0}));
  // A non-finite drive command is no command.
  for (int i = 0; i < 20; ++i) w.step(0.05, {nan, std::numeric_limits<double>::infinity()});
  EXPECT_TRUE(finite_pose(w.robot().pose));
  EXPECT_EQ(w.robot().pose.x, -1.0);
  EXPECT_TRUE(finite_pose(w.person("p1")->pose));
  EXPECT_EQ(w.person("p1")->pose.x, before.x);
}

// A follow that starts with the person's back to a wall has no place behind her yet. It waits
// (up to the 5 s grace) instead of failing at once; she walks off and it follows her.
TEST(Faults, FollowWaitsForAPlaceWhenThePersonsBackIsToAWall) {
  auto spec = room_mission(kPi, "(followed p1)");
  spec.world.people[0].pose = {4.55, -3.0, kPi};  // 0.45 m from the wall at x = 5, facing -x
  spec.world.waypoints.push_back({"middle", 1.0, -3.0, 0.2});
  MissionEvent walk;
  walk.kind = MissionEvent::Kind::kStartRoute;
  walk.person = "p1";
  walk.route.waypoints = {"middle"};
  walk.route.cycle = false;
  walk.speed_mps = 0.3;
  spec.events.push_back(on_start("follow", 2.0, walk));
  spec.limits.max_replans = 0;
  MissionRunner runner(std::move(spec), 1);
  const auto r = runner.run();
  ASSERT_TRUE(r.success) << dump(r);
  expect_ended_cleanly(runner, r);
  ASSERT_EQ(r.actions.size(), 2u) << dump(r);
  EXPECT_EQ(r.actions[1].label, "follow r1 p1 living");
  EXPECT_EQ(r.actions[1].outcome, "succeeded");
  bool waited = false;
  for (const auto& e : r.events) waited = waited || e.text == "waiting for a free place by p1";
  EXPECT_TRUE(waited) << dump(r);
}
