// HeadingFilter: pass-through, the first-order step on the unit circle, convergence, the wrap at
// +-pi, a 180-degree flip, and a long gap between updates.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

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

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string invalid_argument_of(HeadingFilter& f, double t, double h) {
  try {
    f.update(t, h);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HeadingFilter, ANonFiniteHeadingIsRefusedAndLeavesTheStateAsItWas) {
  HeadingFilter f(1.0);
  EXPECT_EQ(f.update(0.0, 0.0), 0.0);
  EXPECT_EQ(invalid_argument_of(f, 0.1, kNaN), "HeadingFilter: heading must be a finite number [rad], got nan");
  EXPECT_EQ(invalid_argument_of(f, 0.1, -std::numeric_limits<double>::infinity()),
            "HeadingFilter: heading must be a finite number [rad], got -inf");
  // Until session 23 every later estimate was NaN. Now the next step goes on from (1, 0) at
  // t = 0: a = 0.2, 0.8 (1, 0) + 0.2 (cos 0.5, sin 0.5).
  EXPECT_NEAR(f.update(0.2, 0.5), 0.0979769, 1e-7);
  EXPECT_NEAR(f.update(0.2, 0.5), 0.0979769, 1e-7);  // no time passed
}

TEST(HeadingFilter, ANonFiniteTimeIsRefusedAndLeavesTheStateAsItWas) {
  HeadingFilter g(1.0);
  g.update(0.0, 0.0);
  EXPECT_EQ(invalid_argument_of(g, kNaN, 0.5), "HeadingFilter: time must be a finite number [s], got nan");
  EXPECT_NEAR(g.update(1.0, 0.5), 0.5, 1e-12);  // a = 1 from the last good time, 0
  HeadingFilter fresh(1.0);  // refused before the first update: the next one is the first
  EXPECT_EQ(invalid_argument_of(fresh, kNaN, 0.5), "HeadingFilter: time must be a finite number [s], got nan");
  EXPECT_NEAR(fresh.update(5.0, -1.0), -1.0, 1e-12);
}

TEST(HeadingFilter, ZeroTimeConstantNormalisesLikeTheFilter) {
  // Until session 23: 7.0 came back as 7.0 with tau 0 and as 0.7168 with tau 1.
  HeadingFilter pass(0.0);
  EXPECT_DOUBLE_EQ(pass.update(0.0, 7.0), 7.0 - 2 * kPi);
  EXPECT_NEAR(HeadingFilter(1.0).update(0.0, 7.0), 7.0 - 2 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(HeadingFilter(-1.0).update(0.0, -4.0), 2 * kPi - 4.0);
  EXPECT_EQ(pass.update(0.1, kPi), kPi);    // in range: as given, bit for bit
  EXPECT_EQ(pass.update(0.2, -kPi), kPi);   // (-pi, pi]: -pi is pi
  EXPECT_EQ(HeadingFilter(1.0).update(0.0, -kPi), kPi);
  EXPECT_EQ(invalid_argument_of(pass, 0.3, kNaN), "HeadingFilter: heading must be a finite number [rad], got nan");
}

TEST(HeadingFilter, ANonFiniteTimeConstantIsRefused) {
  try {
    HeadingFilter f(kNaN);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "HeadingFilter: time_constant_s must be a finite number (<= 0: no filtering), got nan");
  }
  EXPECT_THROW(HeadingFilter(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

}  // namespace
}  // namespace proxnav::actions
