// End-to-end: every bundled mission succeeds under `proposed`; each social action runs with its
// profile (approaching, escorting, following) and the person's own activity is back afterwards;
// the robot's body never enters anyone's intimate zone and nothing is hit.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "proxnav/io/image.hpp"
#include "proxnav/io/mission_output.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/mission/mission_runner.hpp"
#include "proxnav/proxemics/social_layer.hpp"
#include "proxnav_test/helpers.hpp"

namespace pt = proxnav::testing;
using namespace proxnav;

namespace {
const std::map<std::string, std::string> kProfileOf{
    {"approach", "approaching"}, {"escort", "escorting"}, {"follow", "following"}};

std::string action_name(const std::string& label) { return label.substr(0, label.find(' ')); }
}  // namespace

class BundledMission : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledMission, SucceedsWithTheRightProfilesAndKeepsOutOfIntimateZones) {
  const auto path = pt::source_dir() / "scenarios/missions" / (GetParam() + ".yaml");
  mission::MissionSpec spec = io::load_mission(path);
  spec.condition = mission::Condition::kProposed;
  mission::MissionRunner runner(spec, 1);
  const auto r = runner.run();
  ASSERT_TRUE(r.success) << r.reason;
  int social_actions = 0;
  for (const auto& a : r.actions) {
    if (a.outcome != "succeeded") continue;
    const auto it = kProfileOf.find(action_name(a.label));
    if (it == kProfileOf.end()) continue;
    ++social_actions;
    EXPECT_EQ(a.profile, it->second) << a.label;
    ASSERT_FALSE(a.person.empty()) << a.label;
  }
  EXPECT_GT(social_actions, 0);
  // After the mission no action overrides anyone's profile: each person shows their own activity.
  for (const auto& p : runner.world().people()) {
    EXPECT_EQ(runner.effective_profile(p.id), p.activity) << p.id;
  }
  // Body never inside an intimate disc: centre distance >= r_i + robot radius - 1 cm.
  const double ri = spec.metrics.intimate_radius;
  for (const auto& s : r.samples) {
    for (const auto& p : s.people) {
      const double d = std::hypot(s.robot.x - p.pose.x, s.robot.y - p.pose.y);
      ASSERT_GE(d, ri + s.robot_radius - 0.01) << GetParam() << " t=" << s.time_s << " " << p.id;
    }
  }
  EXPECT_DOUBLE_EQ(r.metrics.psi_intimate_percent, 0.0);
  EXPECT_EQ(r.metrics.collisions(), 0);
}

INSTANTIATE_TEST_SUITE_P(Missions, BundledMission,
                         ::testing::Values("approach_and_return", "escort_doorway", "follow_walker",
                                           "combined", "replan_blocked", "reference_approach"));

// A 0.35 m robot with no costmap block: the layers are sized for it, so the approach ends at
// r_i + 0.35 in front of p1. With the layers' 0.22 m defaults its goal lay where the guard's
// 0.80 m keep-out stopped it short, three times "stuck", and the mission failed.
TEST(BundledMission, ALargerRobotApproachesWithLayersSizedForIt) {
  const std::string text =
      "scenario:\n  map: ../maps/house.yaml\n  walls: ../maps/house_walls.yaml\n"
      "  robot: {start: [-1, -3, 0], radius: 0.35}\n  waypoints: [{id: home, x: -1, y: -3, r: 0.3}]\n"
      "  people: [{id: p1, pose: [2.5, -3.0, 3.14159265], activity: standing}]\n"
      "domain: ../../domains/social_nav.pddl\nproblem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}\n";
  const mission::MissionSpec spec =
      io::parse_mission_yaml(text, "m.yaml", pt::source_dir() / "scenarios/missions");
  EXPECT_DOUBLE_EQ(std::get<proxemics::SocialLayer::Params>(spec.costmap.find("social_layer")->params).robot_radius,
                   0.35);
  const auto r = mission::MissionRunner(spec, 1).run();
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].reason.rfind("reached front r_i+r_robot 0.80", 0), 0u) << r.actions[0].reason;
  EXPECT_GE(r.metrics.d_min_m, 0.45 + 0.35 - 0.01);
}

// follow_walker: p1 walks to the window and stops there, at her route's end. The follow ends when
// she has stood still stop_time_s (3 s), with the robot behind her; it ended the moment her route
// did (18.9 s, the robot 1.10 m away at best), whatever stop_time_s said.
TEST(BundledMission, FollowEndsWhenTheWalkerHasStoodStillStopTimeAfterHerRoute) {
  mission::MissionSpec spec = io::load_mission(pt::source_dir() / "scenarios/missions/follow_walker.yaml");
  ASSERT_DOUBLE_EQ(spec.actions.follow.stop_time_s, 3.0);
  const auto r = mission::MissionRunner(spec, 1).run();
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_EQ(r.actions.size(), 1u);
  double last_move = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const auto& a = r.samples[i - 1].people.at(0).pose;
    const auto& b = r.samples[i].people.at(0).pose;
    if (a.x != b.x || a.y != b.y) last_move = r.samples[i].time_s;
  }
  EXPECT_NEAR(last_move, 18.9, 1e-9);  // the first sample at her final pose
  // 3 s after the last tick at which she walked (18.85 s, one tick before that sample).
  EXPECT_NEAR(r.actions[0].end_s, 21.85, 1e-9);
  EXPECT_NEAR(r.metrics.d_min_m, 0.751, 0.001);  // the robot closed in behind her
}

// The bundled walkers scenario driven to the kitchen, as the full-stack benchmark runs it: its
// replans behind the walkers include no-path searches (raced by the helper's region flood) and
// every costmap update draws the social layer on the helper. The run is the same, sample for
// sample, as on one thread.
TEST(BundledScenario, HouseWalkersRunIsTheSameWithAHelperThread) {
  const auto scenario = io::load_scenario(pt::source_dir() / "scenarios/house_walkers.yaml");
  mission::MissionSpec spec = io::mission_from_scenario(scenario);
  spec.goto_goal = geometry::Pose2D{9.0, -3.0, 0.0};
  const auto alone = mission::MissionRunner(spec, 1).run();
  const auto helped = mission::MissionRunner(spec, 1, mission::RunOptions{true}).run();
  ASSERT_TRUE(alone.success) << alone.reason;
  EXPECT_EQ(helped.success, alone.success);
  EXPECT_EQ(helped.sim_time_s, alone.sim_time_s);
  EXPECT_EQ(helped.ticks, alone.ticks);
  ASSERT_EQ(helped.samples.size(), alone.samples.size());
  for (std::size_t i = 0; i < alone.samples.size(); ++i) {
    ASSERT_EQ(helped.samples[i].robot.x, alone.samples[i].robot.x) << "sample " << i;
    ASSERT_EQ(helped.samples[i].robot.y, alone.samples[i].robot.y) << "sample " << i;
    ASSERT_EQ(helped.samples[i].ruler_cost, alone.samples[i].ruler_cost) << "sample " << i;
    ASSERT_EQ(helped.samples[i].master_cost, alone.samples[i].master_cost) << "sample " << i;
  }
}

// scenarios/house_cook_behind_wall.yaml: p1 cooks 1 m behind the living room's wall and her side
// lobe reaches through it. Under line_of_sight (the file's setting) the robot drives straight to
// the doorway and the ruler counts nothing; with zones through walls (the reference) it detours
// round the lobe and Ψ counts the samples beside the wall as personal. The helper thread, which
// draws the masked zones beside the other layers, gives the same run.
TEST(BundledScenario, CookBehindAWallIsHiddenUnderLineOfSight) {
  const auto scenario = io::load_scenario(pt::source_dir() / "scenarios/house_cook_behind_wall.yaml");
  mission::MissionSpec spec = io::mission_from_scenario(scenario);
  spec.goto_goal = geometry::Pose2D{4.3, -3.0, 0.0};
  auto with_los = [&](bool los) {
    mission::MissionSpec s = spec;
    for (auto* sp : s.costmap.social_params()) sp->line_of_sight = los;
    return s;
  };
  ASSERT_TRUE(std::get<proxemics::SocialLayer::Params>(spec.costmap.find("social_layer")->params).line_of_sight);
  const auto hidden = mission::MissionRunner(with_los(true), 1).run();
  const auto through = mission::MissionRunner(with_los(false), 1).run();
  ASSERT_TRUE(hidden.success) << hidden.reason;
  ASSERT_TRUE(through.success) << through.reason;
  EXPECT_DOUBLE_EQ(hidden.metrics.psi_personal_percent, 0.0);
  EXPECT_NEAR(through.metrics.psi_personal_percent, 17.33, 0.01);  // 52 of 300 samples
  EXPECT_NEAR(hidden.metrics.path_length_m, 3.518, 0.002);
  EXPECT_NEAR(through.metrics.path_length_m, 3.795, 0.002);
  EXPECT_NEAR(hidden.metrics.tau_s, 13.55, 1e-9);
  EXPECT_NEAR(through.metrics.tau_s, 14.95, 1e-9);
  const auto helped = mission::MissionRunner(with_los(true), 1, mission::RunOptions{true}).run();
  ASSERT_EQ(helped.samples.size(), hidden.samples.size());
  for (std::size_t i = 0; i < hidden.samples.size(); ++i) {
    ASSERT_EQ(helped.samples[i].robot.x, hidden.samples[i].robot.x) << "sample " << i;
    ASSERT_EQ(helped.samples[i].master_cost, hidden.samples[i].master_cost) << "sample " << i;
  }
}

// mission.png shows a wall an add_wall event put up (the closed door was drawn open, so the robot
// seemed to give up in open space), and its legend is as wide as its longest line (a long failure
// reason was cut at the 640 px canvas; the house map is 800 px wide).
TEST(BundledMissions, TheMissionPictureShowsAddedWallsAndWholeReasons) {
  mission::MissionSpec spec = io::load_mission(pt::source_dir() / "scenarios/faults/door_closes.yaml");
  mission::MissionRunner runner(spec, 1);
  const auto r = runner.run();
  ASSERT_FALSE(r.success);
  const auto added = io::walls_added_during_run(runner);
  ASSERT_EQ(added.size(), 1u);
  EXPECT_EQ(added[0].a, geometry::Vec2(5.0, -3.6));
  EXPECT_EQ(added[0].b, geometry::Vec2(5.0, -2.4));
  pt::TempDir dir;
  pt::write_text(dir / "m.png", io::render_mission_png(r, runner));
  const auto size = io::png_size(dir / "m.png");
  EXPECT_GT(size[0], 1000);  // the "no free candidate: ..." reasons are about 1 150 px long
  EXPECT_EQ(size[1], 754);   // map, then 1 + 3 actions + added walls + 2 key lines of legend
}
