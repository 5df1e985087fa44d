#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/navigation/regulated_pure_pursuit.hpp"

using namespace proxnav;
using namespace proxnav::navigation;
using geometry::Pose2D;

namespace {
// A person's intimate ring (cells with centre distance < 0.62 m are inscribed) on a 4 m map.
costmap::Costmap2D ring_map() {
  costmap::Costmap2D m(80, 80, 0.05, -2.0, -2.0);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x)
      if (m.map_to_world(x, y).norm() < 0.62) m.set_cost(x, y, 253);
  return m;
}

// A path hugging the ring at 0.66 m, half way round (counter-clockwise from (0, -0.66)).
Path arc_path() {
  Path p;
  for (int i = 0; i <= 100; ++i) {
    const double a = -geometry::kPi / 2 + geometry::kPi * i / 100.0;
    p.poses.push_back({0.66 * std::cos(a), 0.66 * std::sin(a), a + geometry::kPi / 2});
  }
  return p;
}

// Drives a unicycle with the follower for 6 s (exact arcs, 20 Hz); returns the closest approach
// to the person's centre.
double closest_approach(bool collision_aware) {
  RppParams params;
  params.use_collision_aware_lookahead = collision_aware;
  params.use_rotate_to_heading = true;
  const RegulatedPurePursuit rpp(params);
  const auto map = ring_map();
  const Path path = arc_path();
  // Start on the path, turned 0.7 rad towards the person (just under the rotate-in-place angle).
  Pose2D pose{0.0, -0.66, 0.7};
  geometry::Twist2D tw;
  double closest = 1e9;
  const double dt = 0.05;
  for (int k = 0; k < 120; ++k) {
    tw = rpp.compute(pose, tw, path, &map, dt);
    if (std::abs(tw.w) < 1e-9) {
      pose.x += tw.v * dt * std::cos(pose.yaw);
      pose.y += tw.v * dt * std::sin(pose.yaw);
    } else {
      const double r = tw.v / tw.w, th = pose.yaw + tw.w * dt;
      pose.x += r * (std::sin(th) - std::sin(pose.yaw));
      pose.y -= r * (std::cos(th) - std::cos(pose.yaw));
      pose.yaw = geometry::normalize_angle(th);
    }
    closest = std::min(closest, std::hypot(pose.x, pose.y));
  }
  return closest;
}
}  // namespace

TEST(RppCollisionAwareLookahead, ArcBlockedDetectsTheRing) {
  const auto map = ring_map();
  EXPECT_TRUE(RegulatedPurePursuit::arc_blocked({0.0, -0.66, 0.7}, {0.5, -0.43}, map));
  EXPECT_FALSE(RegulatedPurePursuit::arc_blocked({0.0, -0.66, 0.0}, {0.1, -0.66}, map));
  EXPECT_FALSE(RegulatedPurePursuit::arc_blocked({0.0, -1.5, 0.0}, {1.0, -1.5}, map));
}

TEST(RppCollisionAwareLookahead, KeepsTheRobotOutOfTheRingWherePlainPursuitCutsIn) {
  const double plain = closest_approach(false);
  const double aware = closest_approach(true);
  EXPECT_LT(plain, 0.62);  // plain pure pursuit cuts the curve into the ring
  EXPECT_GE(aware, 0.62 - 0.025);  // within half a cell of the ring edge at worst
  EXPECT_GT(aware, plain);
}
