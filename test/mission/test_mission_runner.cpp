#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "proxnav/mission/mission_runner.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav_test/helpers.hpp"
#include "room_fixture.hpp"

using namespace proxnav;
using namespace proxnav::mission;
using geometry::kPi;
using geometry::Pose2D;
using geometry::Segment;
using geometry::Vec2;

using proxnav::testing::room_mission;

namespace {
double min_distance(const MissionResult& r) {
  double d = 1e9;
  for (const auto& s : r.samples)
    for (const auto& p : s.people) d = std::min(d, std::hypot(s.robot.x - p.pose.x, s.robot.y - p.pose.y));
  return d;
}

/// Runs `spec` with the problem `problem_text` (in its domain) in place of its own.
MissionResult run_with_problem(MissionSpec spec, const std::string& problem_text) {
  spec.problem = std::make_shared<pddl::Problem>(pddl::parse_problem(*spec.domain, problem_text));
  MissionRunner runner(std::move(spec), 7);
  return runner.run();
}

}  // namespace

TEST(MissionRunner, ApproachThenReturnHomeUnderProposed) {
  MissionRunner runner(room_mission(kPi), 7);
  const MissionResult r = runner.run();
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].label, "approach r1 p1 living");
  EXPECT_EQ(r.actions[0].outcome, "succeeded");
  EXPECT_EQ(r.actions[0].person, "p1");
  EXPECT_EQ(r.actions[0].profile, "approaching");
  EXPECT_EQ(r.actions[1].label, "return_home r1 living home");
  // The profile is restored after the approach.
  EXPECT_EQ(runner.effective_profile("p1"), "standing");
  // The person faces the robot: it stops at r_i + r_robot (0.62 m), never inside.
  const double d = min_distance(r);
  EXPECT_GE(d, 0.62 - 0.03);
  EXPECT_LE(d, 0.67);
  EXPECT_NEAR(r.actions[0].robot_end.yaw, 0.0, 0.2);  // facing the person (who faces -x)
  EXPECT_DOUBLE_EQ(r.metrics.psi_intimate_percent, 0.0);
  EXPECT_EQ(r.metrics.collisions(), 0);
  EXPECT_LT(std::hypot(r.actions[1].robot_end.x + 1, r.actions[1].robot_end.y + 3), 0.16);
  ASSERT_EQ(r.metrics.segments.size(), 2u);
  EXPECT_EQ(r.metrics.segments[0].label, "approach r1 p1 living");
  // Each segment spans its action exactly (the tick intervals after the start's sample up to the
  // end's), so the segments add up to the run: time, ticks and path.
  double tau = 0.0, d_t = 0.0;
  std::size_t ticks = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& seg = r.metrics.segments[i];
    EXPECT_DOUBLE_EQ(seg.start_time_s, r.actions[i].start_s) << seg.label;
    EXPECT_DOUBLE_EQ(seg.end_time_s, r.actions[i].end_s) << seg.label;
    EXPECT_EQ(seg.ticks, static_cast<std::size_t>(std::lround((seg.end_time_s - seg.start_time_s) / 0.05)));
    tau += seg.tau_s;
    d_t += seg.path_length_m;
    ticks += seg.ticks;
  }
  EXPECT_DOUBLE_EQ(r.metrics.segments[0].start_time_s, 0.0);
  EXPECT_DOUBLE_EQ(r.metrics.segments[1].start_time_s, r.metrics.segments[0].end_time_s);
  EXPECT_NEAR(tau, r.actions[1].end_s, 1e-9);
  // The run goes on only for the braking ticks after the last action (none: it arrives slowly).
  EXPECT_NEAR(d_t, r.metrics.path_length_m, 1e-9);
  EXPECT_EQ(ticks + 1, r.samples.size());
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(r.plans[0].rfind(";;;; Solution Found\n0.000: (approach r1 p1 living)", 0), 0u);
}

TEST(MissionRunner, PersonFacingAwayIsApproachedFromTheFront) {
  MissionRunner runner(room_mission(0.0), 7);  // p1 faces +x: the robot must walk around
  const MissionResult r = runner.run();
  ASSERT_TRUE(r.success) << r.reason;
  EXPECT_GT(r.actions[0].robot_end.x, 2.5 + 0.5);
  EXPECT_NEAR(std::abs(r.actions[0].robot_end.yaw), kPi, 0.2);
  EXPECT_DOUBLE_EQ(r.metrics.psi_intimate_percent, 0.0);
  EXPECT_EQ(r.metrics.collisions(), 0);
}

TEST(MissionRunner, DefaultConditionTreatsThePersonAsAnObstacle) {
  auto spec = room_mission(kPi);
  spec.condition = Condition::kDefault;
  MissionRunner runner(std::move(spec), 7);
  const MissionResult r = runner.run();
  ASSERT_TRUE(r.success) << r.reason;
  // The inflated laser marks push the first cheap candidate out to r_i + 2 r_robot = 0.84 m.
  EXPECT_GT(min_distance(r), 0.80);
}

// The ruler's instrument per condition (metrics.ruler_profiles). The robot stands 0.8 m in front
// of p1 (who faces it), inside the `approaching` cooperation sector: the ruler reads 0 there. With
// {proposed: default} it draws p1 with the `default` profile (sigma_front 0.45 m, no sector):
// 254 * exp(-0.8^2 / (2 * 0.45^2)) = 254 * exp(-1.580247) = 52.31 -> 52. Other conditions keep
// the effective profile.
TEST(MissionRunner, RulerProfilesReplaceTheDrawnProfileUnderTheirCondition) {
  auto standing_still = [](Condition c, bool override_ruler) {
    auto spec = room_mission(kPi);
    spec.world.people[0].activity = "approaching";
    spec.world.robot.start = {1.7, -3, 0};
    spec.domain = nullptr;
    spec.problem = nullptr;
    spec.goto_goal = spec.world.robot.start;
    spec.condition = c;
    if (override_ruler) spec.ruler_profiles[Condition::kProposed] = "default";
    const MissionResult r = MissionRunner(std::move(spec), 1).run();
    EXPECT_FALSE(r.samples.empty());
    return r.samples.empty() ? -1 : static_cast<int>(r.samples.front().ruler_cost);
  };
  EXPECT_EQ(standing_still(Condition::kProposed, false), 0);
  EXPECT_EQ(standing_still(Condition::kProposed, true), 52);
  EXPECT_EQ(standing_still(Condition::kDefault, true), 0);
  auto bad = room_mission(kPi);
  bad.ruler_profiles[Condition::kDefault] = "juggling";
  EXPECT_EQ(validate(bad), "ruler profile 'juggling' for condition default is not in the catalog");
}

// Under social_layer.line_of_sight the ruler is occluded by the same static map as the
// navigation layer. A wall piece at x in [2.0, 2.1), y in [-5, -2.5] stands between p1
// (standing at (2.5, -3), facing -x) and the robot at (1.5, -3.5): seen through it the ruler
// reads the front Gaussian, 254 exp(-(1/(2*0.64) + 0.25/2)) = 102.6 -> 102; with line of sight, 0.
TEST(MissionRunner, LineOfSightHidesThePersonFromTheRulerBehindAWall) {
  auto ruler_at_start = [](bool los) {
    auto spec = room_mission(kPi);
    for (int y = 0; y < spec.static_map.size_y(); ++y)
      for (int x = 0; x < spec.static_map.size_x(); ++x) {
        const Vec2 q = spec.static_map.map_to_world(x, y);
        if (q.x() >= 2.0 && q.x() < 2.1 && q.y() <= -2.5) spec.static_map.set_cost(x, y, 254);
      }
    for (auto* sp : spec.costmap.social_params()) sp->line_of_sight = los;
    spec.world.robot.start = {1.5, -3.5, 0};
    spec.domain = nullptr;
    spec.problem = nullptr;
    spec.goto_goal = spec.world.robot.start;
    MissionRunner runner(std::move(spec), 1);
    const MissionResult r = runner.run();
    EXPECT_FALSE(r.samples.empty());
    // The navigation layer agrees: the robot's cell is hidden there too.
    const auto* social = runner.costmap().find_as<proxemics::SocialLayer>();
    EXPECT_NE(social, nullptr);
    const int nav = social ? social->own_grid()->cost_at(1.5, -3.5).value_or(-1) : -1;
    return std::make_pair(r.samples.empty() ? -1 : static_cast<int>(r.samples.front().ruler_cost), nav);
  };
  const auto through = ruler_at_start(false), hidden = ruler_at_start(true);
  EXPECT_EQ(through.first, 102);
  EXPECT_GT(through.second, 90);
  EXPECT_EQ(hidden.first, 0);
  EXPECT_EQ(hidden.second, 0);
}

TEST(MissionRunner, SameSeedSameTrajectory) {
  const auto a = MissionRunner(room_mission(1.0), 3).run();
  const auto b = MissionRunner(room_mission(1.0), 3).run();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].robot.x, b.samples[i].robot.x);
    EXPECT_EQ(a.samples[i].robot.y, b.samples[i].robot.y);
    EXPECT_EQ(a.samples[i].robot.yaw, b.samples[i].robot.yaw);
  }
}

TEST(MissionRunner, BlockedApproachFailsWithReasonAfterBoundedReplans) {
  auto spec = room_mission(0.0);
  // A wall just in front of p1 (x = 3.2): r_i is in the intimate zone, 0.62 and 0.84 are within
  // the wall's inscribed radius: every frontal candidate is occupied.
  spec.world.walls.push_back(Segment{{3.2, -4.0}, {3.2, -2.0}});
  for (int y = 0; y < spec.static_map.size_y(); ++y)
    for (int x = 0; x < spec.static_map.size_x(); ++x) {
      const Vec2 q = spec.static_map.map_to_world(x, y);
      if (std::abs(q.x() - 3.2) <= 0.05 && q.y() >= -4.0 && q.y() <= -2.0)
        spec.static_map.set_cost(x, y, 254);
    }
  spec.limits.max_replans = 2;
  MissionRunner runner(std::move(spec), 1);
  const MissionResult r = runner.run();
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("no free candidate"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("replan 2"), std::string::npos) << r.reason;
  EXPECT_EQ(runner.effective_profile("p1"), "standing");  // restored after each failure
  EXPECT_EQ(r.plans.size(), 3u);
  EXPECT_FALSE(r.input_error);  // a mission that failed on its way: exit 1
}

// A binding of the wrong kind (p1 to a waypoint, for the approach that needs a person) fails the
// plan before it runs: the robot does not move, and the reason names every argument's binding.
TEST(MissionRunner, PlanWhoseStepCannotBindItsArgumentsFailsBeforeTheRobotMoves) {
  auto spec = room_mission(kPi);
  spec.bindings["p1"] = {actions::EntityKind::kWaypoint, "home"};
  spec.binding_sources["p1"] = "m.yaml:11:3";  // where the loader found it
  MissionRunner runner(std::move(spec), 7);
  const MissionResult r = runner.run();
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason,
            "no plan: the planner's plan cannot run with the mission's bindings: step 1: no argument of "
            "(approach r1 p1 living) is bound to a person (r1: the robot, p1: waypoint home (m.yaml:11:3), living: "
            "waypoint living)");
  EXPECT_TRUE(r.actions.empty());
  EXPECT_TRUE(r.plans.empty());
  EXPECT_DOUBLE_EQ(r.sim_time_s, 0.0);
  EXPECT_TRUE(r.input_error);  // the mission cannot run as written (the CLI exits 2)
}

// A move's destination is its last argument. Unbound, it failed nothing: the executor took the
// last argument bound to a waypoint, ?from, drove nowhere and reported success.
TEST(MissionRunner, MoveToAnUnboundDestinationFailsBeforeTheRobotMoves) {
  const MissionResult r = run_with_problem(
      room_mission(kPi),
      "(define (problem room) (:domain social_nav) (:objects r1 - robot p1 - person home hall - waypoint)"
      " (:init (robot_at r1 home) (connected home hall)) (:goal (robot_at r1 hall)))");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason,
            "no plan: the planner's plan cannot run with the mission's bindings: step 1: the destination of "
            "(move r1 home hall), its last argument hall, is bound to no waypoint (r1: the robot, home: waypoint "
            "home, hall: unbound)");
  EXPECT_TRUE(r.actions.empty());
  EXPECT_DOUBLE_EQ(r.sim_time_s, 0.0);
  EXPECT_TRUE(r.input_error);
}

// An escort's destination bound to no waypoint (the robot, or here the person herself) ran the
// escort with no destination, or towards ?from, instead of failing.
TEST(MissionRunner, EscortToADestinationThatIsNoWaypointFailsBeforeTheRobotMoves) {
  auto spec = room_mission(kPi);
  spec.bindings["home"] = {actions::EntityKind::kPerson, "p1"};
  const MissionResult r = run_with_problem(
      std::move(spec),
      "(define (problem room) (:domain social_nav) (:objects r1 - robot p1 - person home living - waypoint)"
      " (:init (robot_at r1 living) (person_at p1 living) (approached p1) (destination home))"
      " (:goal (escorted_to p1 home)))");
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason,
            "no plan: the planner's plan cannot run with the mission's bindings: step 1: the destination of "
            "(escort r1 p1 living home), its last argument home, is bound to no waypoint (r1: the robot, p1: "
            "person p1, living: waypoint living, home: person p1)");
  EXPECT_TRUE(r.actions.empty());
}

// rates.controller is the navigator's rate: at 1 Hz its command holds for a second (the robot
// then only settles to it), at 20 Hz (every tick) pure pursuit changes it tick by tick. The rate
// was read and ignored.
TEST(MissionRunner, TheNavigatorRunsAtTheControllerRate) {
  auto twists_in_second_half = [](double controller_hz) {
    auto spec = room_mission(0.0);  // p1 faces away: the robot curves round her
    spec.world.rates.controller_hz = controller_hz;
    MissionRunner runner(std::move(spec), 7);
    const MissionResult r = runner.run();
    EXPECT_TRUE(r.success) << r.reason;
    std::set<std::pair<double, double>> seen;
    for (const auto& s : r.samples) {
      if (s.time_s >= 2.5 && s.time_s < 2.95) seen.insert({s.velocity.v, s.velocity.w});
    }
    return seen.size();
  };
  EXPECT_EQ(twists_in_second_half(1.0), 1u);
  EXPECT_GT(twists_in_second_half(20.0), 1u);
}

// The reference's passable intimate disc (social_layer.intimate_cost 252). The guard keeps only the
// bodies apart then (0.25 + 0.22 = 0.47 m), and the approach never picks a point inside that
// (0.40 m ahead: session 24; before, the robot stalled in front of it until "stuck" failed the
// mission, 37 of 100 runs of the approach experiment). p1 faces 2.674 rad, where the point
// 0.40 m ahead lies in a free cell.
TEST(MissionRunner, ThePassableIntimateZoneOfTheReferenceIsApproachedToRiPlusRobotRadius) {
  auto passable = [](MissionSpec spec) {
    for (auto& l : spec.costmap.layers)
      if (auto* sp = std::get_if<proxemics::SocialLayer::Params>(&l.params)) sp->intimate_cost = 252;
    return spec;
  };
  for (const double yaw : {2.6739663353283865, kPi, 0.0}) {
    MissionRunner runner(passable(room_mission(yaw)), 7);
    const MissionResult r = runner.run();
    ASSERT_TRUE(r.success) << yaw << ": " << r.reason;
    EXPECT_EQ(r.plans.size(), 1u) << yaw;  // no failed approach, no replan
    const double d = min_distance(r);
    EXPECT_GE(d, 0.62 - 0.03) << yaw;
    EXPECT_LE(d, 0.67) << yaw;
    EXPECT_EQ(r.metrics.collisions(), 0);
  }
  // A goal 0.52 m from p1: inside the lethal zone's ring (r_i + r_robot = 0.62), so unreachable
  // there; with 252 the planners may pass and the guard lets the robot's centre come to 0.47 m.
  auto go_near = [](MissionSpec spec) {
    spec.domain = nullptr;
    spec.problem = nullptr;
    spec.goto_goal = Pose2D{2.5 - 0.52, -3, 0};
    spec.actions.move.tolerance.xy_m = 0.03;
    spec.limits.max_time_s = 60;
    return MissionRunner(std::move(spec), 7).run();
  };
  EXPECT_FALSE(go_near(room_mission(kPi)).success);
  const MissionResult near = go_near(passable(room_mission(kPi)));
  ASSERT_TRUE(near.success) << near.reason;
  EXPECT_NEAR(min_distance(near), 0.52, 0.03);
  // A disabled social layer forbids nothing either: until session 24 the guard still kept its
  // r_i + r_robot and the robot stalled 0.62 m short.
  auto disabled = room_mission(kPi);
  for (auto& l : disabled.costmap.layers)
    if (std::holds_alternative<proxemics::SocialLayer::Params>(l.params)) l.enabled = false;
  const MissionResult plain = go_near(std::move(disabled));
  ASSERT_TRUE(plain.success) << plain.reason;
  EXPECT_NEAR(min_distance(plain), 0.52, 0.03);

  // A bystander p2 0.42 m beside the point 0.62 m in front of p1, in p1's free sector: the
  // approach takes the next point. Until session 24 it drove onto p2 until "stuck".
  auto bystander = passable(room_mission(kPi));
  simulation::PersonSpec p2 = bystander.world.people[0];
  p2.id = "p2";
  p2.pose = {2.5 - 0.62, -3.42, -kPi / 2};
  p2.activity = "following";
  bystander.world.people.push_back(p2);
  const MissionResult by = MissionRunner(std::move(bystander), 7).run();
  ASSERT_TRUE(by.success) << by.reason;
  EXPECT_EQ(by.plans.size(), 1u);
  EXPECT_GT(min_distance(by), 0.47 - 1e-3);

  // She steps there at t = 3 s, after the goal 0.62 m in front of p1 was chosen: the approach
  // chooses again (the map shows no body under 252; the guard would have held the robot short
  // until "stuck").
  auto later = passable(room_mission(kPi));
  simulation::PersonSpec p3 = later.world.people[0];
  p3.id = "p2";
  p3.pose = {0.0, -4.5, 0.0};  // out of the way at first
  p3.activity = "following";
  later.world.people.push_back(p3);
  MissionEvent step_in;
  step_in.kind = MissionEvent::Kind::kSetPose;
  step_in.trigger.time_s = 3.0;
  step_in.person = "p2";
  step_in.pose = {2.5 - 0.62, -3.42, -kPi / 2};
  later.events.push_back(step_in);
  const MissionResult moved_in = MissionRunner(std::move(later), 7).run();
  ASSERT_TRUE(moved_in.success) << moved_in.reason;
  EXPECT_EQ(moved_in.plans.size(), 1u);
  bool chose_again = false;
  for (const auto& e : moved_in.events)
    chose_again |= e.text.find("goal front r_i+r_robot 0.62 inside p2's keep-out") != std::string::npos;
  EXPECT_TRUE(chose_again);
}

// Walkers keep the robot's body out of the run's r_i unless the scenario sets keep_robot_out.
TEST(MissionRunner, WalkersKeepTheRobotOutOfTheRunsIntimateRadius) {
  auto spec = room_mission(kPi);
  spec.metrics.intimate_radius = 0.45;
  EXPECT_DOUBLE_EQ(MissionRunner(spec, 7).spec().world.social_force.keep_robot_out_m, 0.45);
  spec.world.social_force.keep_robot_out_m = 0.3;
  spec.world.social_force.keep_robot_out_given = true;
  EXPECT_DOUBLE_EQ(MissionRunner(spec, 7).spec().world.social_force.keep_robot_out_m, 0.3);
}

TEST(MissionRunner, CancelEndsRunningActionsAndKeepsResults) {
  MissionRunner runner(room_mission(kPi), 1);
  ASSERT_TRUE(runner.start());
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(runner.step());
  runner.cancel("test cancel");
  while (runner.step()) {
  }
  const auto r = runner.result();
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, "test cancel");
  ASSERT_FALSE(r.actions.empty());
  EXPECT_EQ(r.actions[0].outcome, "cancelled");
  EXPECT_EQ(runner.effective_profile("p1"), "standing");
  EXPECT_EQ(runner.world().robot().velocity.v, 0.0);
}
