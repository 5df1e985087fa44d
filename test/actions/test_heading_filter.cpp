// HeadingFilter: pass-through, the first-order step on the unit circle, convergence, the wrap at
// +-pi, a 180-degree flip, and a long gap between updates.
#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/actions/heading_filter.hpp"
#include "proxnav/geometry/angles.hpp"

namespace proxnav::actions {
namespace {

using geometry::kPi;

TEST(HeadingFilter, ZeroTimeConstantPassesEveryHeadingThrough) {
  HeadingFilter f(0.0);
  EXPECT_EQ(f.update(0.0, 2.5), 2.5);
  EXPECT_EQ(f.update(0.05, -3.0), -3.0);
  EXPECT_EQ(f.update(0.10, 0.1), 0.1);
}

TEST(HeadingFilter, OneStepMovesTheUnitVectorDtOverTauTowardTheMeasurement) {
  HeadingFilter f(1.0);
  EXPECT_DOUBLE_EQ(f.update(0.0, 0.0), 0.0);  // the first update takes the measurement
  // 0.95 (1, 0) + 0.05 (0, 1), normalised: atan2(0.05, 0.95).
  EXPECT_NEAR(f.update(0.05, kPi / 2), 0.0525830, 1e-7);
  // Held at pi/2 for 5 s (100 steps of 0.05): within 1 degree of it.
  double h = 0.0;
  for (int k = 2; k <= 101; ++k) h = f.update(0.05 * k, kPi / 2);
  EXPECT_NEAR(h, kPi / 2, kPi / 180.0);
  EXPECT_GT(kPi / 2 - h, 0.0);  // approached from below, never overshot
}

TEST(HeadingFilter, AveragesAcrossTheWrapAtPi) {
  HeadingFilter f(1.0);
  f.update(0.0, kPi - 0.1);
  const double h = f.update(1.0, -kPi + 0.1);  // a = 1: the new heading, not 0
  EXPECT_NEAR(std::abs(h), kPi - 0.1, 1e-12);
  HeadingFilter g(2.0);
  g.update(0.0, kPi - 0.1);
  // Half way between pi - 0.1 and -pi + 0.1 on the circle is pi, not 0.
  EXPECT_NEAR(std::abs(g.update(1.0, -kPi + 0.1)), kPi, 1e-12);
}

TEST(HeadingFilter, AFlipThatCancelsTheVectorTakesTheMeasurement) {
  HeadingFilter f(0.1);
  f.update(0.0, 0.0);
  // a = 0.05 / 0.1 = 0.5: 0.5 (1, 0) + 0.5 (-1, 0) vanishes.
  EXPECT_NEAR(f.update(0.05, kPi), kPi, 1e-12);
}

TEST(HeadingFilter, AGapLongerThanTheTimeConstantTakesTheMeasurement) {
  HeadingFilter f(1.0);
  f.update(0.0, 0.0);
  EXPECT_NEAR(f.update(3.0, 1.2), 1.2, 1e-12);
  EXPECT_NEAR(f.update(3.0, 0.0), 1.2, 1e-12);  // no time passed: no change
}

}  // namespace
}  // namespace proxnav::actions
