#include <gtest/gtest.h>

#include "proxnav/geometry/pose.hpp"

using namespace proxnav::geometry;

TEST(Angles, NormalizeToHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(normalize_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(normalize_angle(-kPi), kPi);
  EXPECT_NEAR(normalize_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(normalize_angle(2 * kPi + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(angle_diff(-3.0, 3.0), 2 * kPi - 6.0, 1e-12);
}

TEST(Pose2D, FrameTransformsRoundTrip) {
  const Pose2D p{1.0, 2.0, kPi / 2};
  const Vec2 w = p.to_world({0.22, -0.62});  // escort point: forward 0.22, right 0.62
  EXPECT_NEAR(w.x(), 1.0 + 0.62, 1e-12);
  EXPECT_NEAR(w.y(), 2.0 + 0.22, 1e-12);
  const Vec2 l = p.to_local(w);
  EXPECT_NEAR(l.x(), 0.22, 1e-12);
  EXPECT_NEAR(l.y(), -0.62, 1e-12);
}
