#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/simulation/clock.hpp"
#include "proxnav/simulation/diff_drive.hpp"

using namespace proxnav;
using namespace proxnav::simulation;
using geometry::Pose2D;
using geometry::Twist2D;

TEST(DiffDrive, StraightLineWhenNoTurn) {
  const Pose2D p = integrate_arc({1.0, 2.0, geometry::kPi / 2}, {0.3, 0.0}, 2.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.6, 1e-12);
  EXPECT_NEAR(p.yaw, geometry::kPi / 2, 1e-12);
}

TEST(DiffDrive, ArcMatchesClosedForm) {
  // v = 0.5, w = 0.25 for 2 s from the origin facing +x: circle of radius 2 about (0, 2).
  const Pose2D p = integrate_arc({0.0, 0.0, 0.0}, {0.5, 0.25}, 2.0);
  EXPECT_NEAR(p.x, 2.0 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(p.y, 2.0 - 2.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.yaw, 0.5, 1e-12);
  // Many small arcs compose to the same arc exactly (up to rounding).
  Pose2D q{0.0, 0.0, 0.0};
  for (int i = 0; i < 40; ++i) q = integrate_arc(q, {0.5, 0.25}, 0.05);
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.y, p.y, 1e-12);
  EXPECT_NEAR(q.yaw, p.yaw, 1e-12);
  // A full circle comes back to the start.
  const Pose2D c = integrate_arc({0.0, 0.0, 0.0}, {0.3, 1.0}, 2.0 * geometry::kPi);
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_NEAR(c.y, 0.0, 1e-12);
}

TEST(DiffDrive, RotateInPlace) {
  const Pose2D p = integrate_arc({1.0, 1.0, 3.0}, {0.0, 1.0}, 0.5);
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, 1.0);
  EXPECT_NEAR(p.yaw, geometry::normalize_angle(3.5), 1e-12);
}

TEST(DiffDrive, LimitsClampSpeedThenAcceleration) {
  RobotSpec r;  // 0.3 m/s, 1.8 rad/s, 2.5 m/s², 3.2 rad/s²
  Twist2D t = limit_command({1.0, 5.0}, {0.3, 1.8}, r, 0.05);
  EXPECT_DOUBLE_EQ(t.v, 0.3);
  EXPECT_DOUBLE_EQ(t.w, 1.8);
  t = limit_command({1.0, -5.0}, {0.0, 0.0}, r, 0.05);
  EXPECT_DOUBLE_EQ(t.v, 0.125);  // 2.5 * 0.05
  EXPECT_DOUBLE_EQ(t.w, -0.16);  // 3.2 * 0.05
  t = limit_command({-1.0, 0.0}, {0.0, 0.0}, r, 1.0);
  EXPECT_DOUBLE_EQ(t.v, -0.3);
  t = limit_command({NAN, INFINITY}, {0.0, 0.0}, r, 1.0);
  EXPECT_DOUBLE_EQ(t.v, 0.0);
  EXPECT_DOUBLE_EQ(t.w, 0.0);
}

TEST(Clock, SubRatesAreDueOnTheirTicks) {
  Clock c(20.0);
  std::vector<std::uint64_t> costmap, planner, controller;
  for (int i = 0; i < 41; ++i) {
    if (c.due(5.0)) costmap.push_back(c.ticks());
    if (c.due(1.0)) planner.push_back(c.ticks());
    if (c.due(20.0)) controller.push_back(c.ticks());
    c.tick();
  }
  EXPECT_EQ(costmap, (std::vector<std::uint64_t>{0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40}));
  EXPECT_EQ(planner, (std::vector<std::uint64_t>{0, 20, 40}));
  EXPECT_EQ(controller.size(), 41u);
  EXPECT_DOUBLE_EQ(c.time_s(), 41.0 / 20.0);
  Clock d(20.0);  // 3 Hz on a 20 Hz clock: ticks 0, 7, 14, 20 (floor(k*0.15) steps)
  std::vector<std::uint64_t> three;
  for (int i = 0; i < 21; ++i) {
    if (d.due(3.0)) three.push_back(d.ticks());
    d.tick();
  }
  EXPECT_EQ(three, (std::vector<std::uint64_t>{0, 7, 14, 20}));
  EXPECT_FALSE(d.due(0.0));
}
