// End-to-end: every bundled mission succeeds under `proposed`; each social action runs with its
// profile (approaching, escorting, following) and the person's own activity is back afterwards;
// the robot's body never enters anyone's intimate zone and nothing is hit.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/mission/mission_runner.hpp"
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
