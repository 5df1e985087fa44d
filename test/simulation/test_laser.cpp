#include <gtest/gtest.h>

#include <cmath>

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
