#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/regulated_pure_pursuit.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;
using geometry::Pose2D;

Path straight(double x0, double x1, double y, double step = 0.05) {
  Path p;
  for (double x = x0; x <= x1 + 1e-9; x += step) p.poses.push_back({x, y, 0.0});
  return p;
}

TEST(RegulatedPurePursuit, FullSpeedOnAStraightFreePath) {
  Costmap2D m(100, 40, 0.05, 0.0, 0.0);
  RegulatedPurePursuit rpp;
  const auto u = rpp.compute({0.5, 1.0, 0.0}, {0.3, 0.0}, straight(0.5, 4.5, 1.0), &m, 0.05);
  EXPECT_NEAR(u.v, 0.3, 1e-12);
  EXPECT_NEAR(u.w, 0.0, 1e-12);
}

TEST(RegulatedPurePursuit, CarrotAtLookaheadDistance) {
  const Path p = straight(0.0, 4.0, 1.0);
  const auto c = RegulatedPurePursuit::carrot(p, {0.5, 1.0, 0.0}, 1, 0.6);
  EXPECT_NEAR(c.x(), 1.1, 1e-9);
  EXPECT_NEAR(c.y(), 1.0, 1e-9);
  EXPECT_NEAR(RegulatedPurePursuit::carrot(p, {3.9, 1.0, 0.0}, 70, 0.6).x(), 4.0, 1e-9);  // end
  RppParams vs;
  vs.use_velocity_scaled_lookahead_dist = true;
  RegulatedPurePursuit rpp(vs);
  EXPECT_DOUBLE_EQ(rpp.lookahead(0.0), 0.3);
  EXPECT_DOUBLE_EQ(rpp.lookahead(0.4), 0.6);
  EXPECT_DOUBLE_EQ(rpp.lookahead(1.0), 0.9);
}

TEST(RegulatedPurePursuit, SlowsDownNearObstacles) {
  Costmap2D free_map(100, 40, 0.05, 0.0, 0.0);
  Costmap2D near_map = free_map;
  near_map.set_cost(10, 20, 200);  // the cell under the robot at (0.52, 1.02)
  const Path p = straight(0.5, 4.5, 1.025);
  const Pose2D robot{0.52, 1.025, 0.0};
  RegulatedPurePursuit rpp;
  const double v_free = rpp.compute(robot, {0.3, 0}, p, &free_map, 0.05).v;
  const double v_near = rpp.compute(robot, {0.3, 0}, p, &near_map, 0.05).v;
  EXPECT_NEAR(v_free, 0.3, 1e-12);
  EXPECT_NEAR(v_near, 0.25, 1e-12);  // floored at regulated_linear_scaling_min_speed
  RppParams low;
  low.regulated_linear_scaling_min_speed = 0.05;
  const double d = -std::log(200.0 / 252.0) / 3.0 + 0.22;  // estimated obstacle distance [m]
  EXPECT_NEAR(RegulatedPurePursuit(low).compute(robot, {0.3, 0}, p, &near_map, 0.05).v,
              0.3 * d / 0.6, 1e-12);
}

TEST(RegulatedPurePursuit, SlowsDownForCurvatureAndApproach) {
  RegulatedPurePursuit rpp;
  // Carrot 0.6 m away at 30 degrees left: curvature 2 y / L^2 = 2*0.3/0.36, radius 0.6 < 0.9.
  Path arc;
  arc.poses.push_back({0.0, 0.0, 0.0});
  arc.poses.push_back({0.3 * std::cos(geometry::kPi / 6), 0.3 * std::sin(geometry::kPi / 6), 0.0});
  arc.poses.push_back({3.0 * std::cos(geometry::kPi / 6), 3.0 * std::sin(geometry::kPi / 6), 0.0});
  const auto u = rpp.compute({0.0, 0.0, 0.0}, {0.3, 0}, arc, nullptr, 0.0);
  // radius 0.6 m: 0.3 * 0.6 / 0.9 = 0.2 m/s, floored at 0.25 m/s; w = v * curvature (1/0.6).
  EXPECT_NEAR(u.v, 0.25, 1e-9);
  EXPECT_NEAR(u.w, 0.25 / 0.6, 1e-9);
  // 0.3 m before the end of the path: half of 0.3 m/s.
  const auto a = rpp.compute({4.2, 1.0, 0.0}, {0.3, 0}, straight(0.5, 4.5, 1.0), nullptr, 0.0);
  EXPECT_NEAR(a.v, 0.15, 1e-9);
}

TEST(RegulatedPurePursuit, RotatesFirstWhenThePathIsBehind) {
  RegulatedPurePursuit rpp;
  Path back;
  for (int i = 0; i <= 40; ++i) back.poses.push_back({2.0 - 0.05 * i, 1.0, geometry::kPi});
  const auto u = rpp.compute({2.0, 1.0, 0.0}, {0.0, 0.0}, back, nullptr, 0.05);
  EXPECT_DOUBLE_EQ(u.v, 0.0);
  EXPECT_NEAR(std::abs(u.w), 3.2 * 0.05, 1e-12);  // acceleration-limited from rest
  // Braking near the target heading: never more than the error per period.
  const auto r = rpp.rotate(0.02, {0.0, 0.4}, 0.05);
  EXPECT_NEAR(r.w, std::sqrt(2 * 3.2 * 0.02), 1e-12);
  EXPECT_NEAR(rpp.rotate(0.01, {0.0, 0.3}, 0.05).w, 0.2, 1e-12);  // 0.01 rad in one 0.05 s step
}

TEST(RegulatedPurePursuit, FollowsAnLPathWithAUnicycle) {
  Path l;
  for (int i = 0; i <= 40; ++i) l.poses.push_back({0.05 * i, 0.0, 0.0});
  for (int i = 1; i <= 40; ++i) l.poses.push_back({2.0, 0.05 * i, geometry::kPi / 2});
  RegulatedPurePursuit rpp;
  Pose2D pose{0.0, 0.0, 0.0};
  geometry::Twist2D vel;
  double max_dev = 0.0;
  for (int k = 0; k < 400 && geometry::distance(pose, l.poses.back()) > 0.05; ++k) {
    vel = rpp.compute(pose, vel, l, nullptr, 0.05);
    pose = test::integrate(pose, vel, 0.05);
    // Distance to the L: segment (0,0)-(2,0) and segment (2,0)-(2,2).
    const double d1 = std::hypot(pose.x - std::clamp(pose.x, 0.0, 2.0), pose.y);
    const double d2 = std::hypot(pose.x - 2.0, pose.y - std::clamp(pose.y, 0.0, 2.0));
    const double dev = std::min(d1, d2);
    max_dev = std::max(max_dev, dev);
  }
  EXPECT_LT(geometry::distance(pose, l.poses.back()), 0.05);
  EXPECT_LT(max_dev, 0.25);  // pure pursuit cuts the corner, but not by more than ~lookahead/3
}

}  // namespace
}  // namespace proxnav::navigation
