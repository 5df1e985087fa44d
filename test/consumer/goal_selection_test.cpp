// A user's unit test of goal selection, built against an installed proxnav: the paper's approach
// scene (house map, p1 at (2.5, -3), r_i 0.4 m) through the library's public API only.
#include <gtest/gtest.h>

#include <numbers>

#include "proxnav/actions/goal_selection.hpp"
#include "proxnav/costmap/observations.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/proxemics/costmap_config.hpp"

using namespace proxnav;

namespace {
constexpr double kPi = std::numbers::pi;

// The layered costmap of the house with p1 standing at (2.5, -3), facing `heading`.
std::unique_ptr<costmap::LayeredCostmap> house_with_p1(double heading, const std::string& activity) {
  const auto house = io::load_map_server(PROXNAV_DATA "/scenarios/maps/house.yaml");
  auto config = proxemics::CostmapConfig::defaults(0.22);
  for (auto* social : config.social_params()) social->intimate_radius = 0.4;
  auto costmap = proxemics::build_costmap(config, house, proxemics::ProfileCatalog::builtin());
  costmap::UpdateInput input;
  input.people.push_back({.id = "p1", .pose = {2.5, -3.0, heading}, .activity = activity});
  costmap->update(input);
  return costmap;
}

actions::SelectorParams paper_params() {
  actions::SelectorParams p;
  p.intimate_radius = 0.4;
  return p;
}
}  // namespace

TEST(InstalledProxnav, ApproachStopsAtRiPlusRobotRadiusInTheCooperationZone) {
  const auto costmap = house_with_p1(kPi, "approaching");  // she faces the robot's home
  const auto s = actions::select_approach_goal(costmap->master(), {2.5, -3.0, kPi}, paper_params());
  ASSERT_TRUE(s.ok()) << s.explain();
  EXPECT_EQ(s.candidates[0].verdict, actions::Verdict::kOccupied);  // r_i: inside the ring
  EXPECT_EQ(*s.chosen, 1u);
  EXPECT_NEAR(s.best().pose.x, 2.5 - 0.62, 1e-9);
  EXPECT_NEAR(s.best().pose.y, -3.0, 1e-9);
  EXPECT_NEAR(s.best().pose.yaw, 0.0, 1e-9);  // facing her
  EXPECT_LT(s.best().cost, 20);
  EXPECT_FALSE(s.relaxed);
}

TEST(InstalledProxnav, StandingProfileHasNoFreeFrontSoTheCheapestPointIsTaken) {
  const auto costmap = house_with_p1(kPi, "standing");
  const auto s = actions::select_approach_goal(costmap->master(), {2.5, -3.0, kPi}, paper_params());
  ASSERT_TRUE(s.ok()) << s.explain();
  EXPECT_TRUE(s.relaxed);
  EXPECT_EQ(*s.chosen, 2u);  // r_i + 2 r_robot, the farthest and cheapest
  EXPECT_NEAR(s.best().pose.x, 2.5 - 0.84, 1e-9);
}
