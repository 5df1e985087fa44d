#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "proxnav/geometry/ray_cast.hpp"
#include "proxnav/simulation/laser.hpp"

using namespace proxnav;
using namespace proxnav::simulation;
using geometry::Segment;
using geometry::Vec2;

TEST(RayCast, Primitives) {
  const Segment wall{{2.0, -1.0}, {2.0, 1.0}};
  EXPECT_DOUBLE_EQ(*geometry::ray_segment({0, 0}, {1, 0}, wall), 2.0);
  EXPECT_FALSE(geometry::ray_segment({0, 0}, {-1, 0}, wall));
  EXPECT_FALSE(geometry::ray_segment({0, 0}, {0, 1}, wall));
  EXPECT_DOUBLE_EQ(*geometry::ray_circle({0, 0}, {1, 0}, {3, 0}, 0.5), 2.5);
  EXPECT_FALSE(geometry::ray_circle({0, 0}, {1, 0}, {3, 1}, 0.5));
  EXPECT_DOUBLE_EQ(*geometry::ray_circle({3, 0}, {1, 0}, {3, 0}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(geometry::point_segment_distance({0, 0}, wall), 2.0);
  EXPECT_DOUBLE_EQ(geometry::point_segment_distance({2, 3}, wall), 2.0);
  EXPECT_TRUE(geometry::segments_intersect({{0, 0}, {3, 0}}, wall));
  EXPECT_FALSE(geometry::segments_intersect({{0, 0}, {1.9, 0}}, wall));
}

TEST(Laser, SeesWallsPeopleAndNothing) {
  LaserSpec spec;  // 360 beams from -pi, 6 m
  Laser laser(spec);
  const std::vector<Segment> walls{{{2.0, -10.0}, {2.0, 10.0}}};  // x = 2
  const std::vector<Disc> people{{{0.0, 3.0}, 0.25}};            // 2.75 m away on +y
  const auto scan = laser.scan({0.0, 0.0, 0.0}, walls, people);
  ASSERT_EQ(scan.ranges.size(), 360u);
  EXPECT_DOUBLE_EQ(scan.angle_min, -geometry::kPi);
  EXPECT_NEAR(scan.angle_increment, geometry::kPi / 180.0, 1e-15);
  // Beam 180 points along the robot's yaw (+x): the wall at 2 m.
  EXPECT_NEAR(scan.ranges[180], 2.0, 1e-12);
  // 60 degrees off the wall normal: 2 / cos 60° = 4 m.
  EXPECT_NEAR(scan.ranges[240], 4.0, 1e-9);
  // Beam 270 (+y): the person's disc at 3 - 0.25.
  EXPECT_NEAR(scan.ranges[270], 2.75, 1e-12);
  // Beam 0 (-x): nothing within 6 m.
  EXPECT_DOUBLE_EQ(scan.ranges[0], 6.0);
  // 75 degrees off the normal the wall is 7.7 m away: out of range.
  EXPECT_DOUBLE_EQ(scan.ranges[180 + 75], 6.0);
}

TEST(Laser, BeamsTurnWithTheSensor) {
  Laser laser(LaserSpec{});
  const std::vector<Segment> walls{{{-5.0, 1.5}, {5.0, 1.5}}};  // y = 1.5
  const auto scan = laser.scan({0.0, 0.0, geometry::kPi / 2}, walls, {});
  EXPECT_NEAR(scan.ranges[180], 1.5, 1e-12);  // straight ahead is +y now
  EXPECT_DOUBLE_EQ(scan.ranges[0], 6.0);
}

// The laser tests each wall only against the beams inside the angle it subtends; a brute-force
// scan (every beam against every wall) must give the same ranges to the bit: random walls and
// poses, full and partial fields of view, a sensor on a wall's line and at a wall's end.
TEST(Laser, WallCullingMatchesEveryBeamAgainstEveryWall) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-6.0, 6.0), ua(-4.0, 4.0);
  auto brute = [](const LaserSpec& spec, const geometry::Pose2D& s, const std::vector<Segment>& walls) {
    std::vector<double> r(static_cast<std::size_t>(spec.beams), spec.range_max_m);
    for (int i = 0; i < spec.beams; ++i) {
      // The beam's direction relative to the sensor, turned by the yaw (as the laser does).
      const double a = spec.angle_min_rad + i * (spec.fov_rad / spec.beams);
      const Vec2 dir(std::cos(s.yaw) * std::cos(a) - std::sin(s.yaw) * std::sin(a),
                     std::sin(s.yaw) * std::cos(a) + std::cos(s.yaw) * std::sin(a));
      for (const auto& w : walls) {
        const auto t = geometry::ray_segment(s.position(), dir, w);
        if (t && *t >= spec.range_min_m && *t < r[i]) r[i] = *t;
      }
    }
    return r;
  };
  std::vector<LaserSpec> specs(3);
  specs[1].beams = 97;
  specs[1].angle_min_rad = -2.0;
  specs[1].fov_rad = 4.0;
  specs[2].beams = 720;
  specs[2].angle_min_rad = 0.3;
  long hits = 0;
  for (const auto& spec : specs) {
    Laser laser(spec);
    for (int trial = 0; trial < 60; ++trial) {
      std::vector<Segment> walls;
      for (int k = 0; k < 12; ++k) walls.push_back({{u(rng), u(rng)}, {u(rng), u(rng)}});
      geometry::Pose2D s{u(rng) * 0.5, u(rng) * 0.5, ua(rng)};
      if (trial == 0) s = {0.0, 0.0, 0.0}, walls.push_back({{-3.0, 0.0}, {3.0, 0.0}});  // on its line
      if (trial == 1) s = {walls[0].a.x(), walls[0].a.y(), 1.0};                          // at its end
      const auto scan = laser.scan(s, walls, {});
      const auto ref = brute(spec, s, walls);
      ASSERT_EQ(scan.ranges.size(), ref.size());
      for (std::size_t i = 0; i < ref.size(); ++i) {
        ASSERT_EQ(scan.ranges[i], ref[i]) << "beams " << spec.beams << " trial " << trial << " beam " << i;
        hits += ref[i] < spec.range_max_m;
      }
    }
  }
  EXPECT_GT(hits, 10000);  // most beams hit a wall: the comparison is not between empty scans
}
