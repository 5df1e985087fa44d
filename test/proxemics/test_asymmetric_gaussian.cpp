#include "proxnav/proxemics/asymmetric_gaussian.hpp"

#include <gtest/gtest.h>

#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/sector.hpp"

using namespace proxnav::proxemics;
using proxnav::geometry::kPi;
using proxnav::geometry::vector_in_sector;

// 254 * exp(-0.5): one sigma away along any axis.
constexpr double kOneSigma = 154.0587875670089;

TEST(AsymmetricGaussian, CentreIsAmplitude) {
  EXPECT_DOUBLE_EQ(asymmetric_gaussian(0, 0, 0.3, 0.5, 1.5, 0.5), 254.0);
}

TEST(AsymmetricGaussian, CookingFrontRearSideAtOneSigma) {
  // cooking: sigma_front 0.5, sigma_side 1.5, sigma_rear 0.5, heading 0.
  EXPECT_NEAR(asymmetric_gaussian(0.5, 0.0, 0.0, 0.5, 1.5, 0.5), kOneSigma, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(-0.5, 0.0, 0.0, 0.5, 1.5, 0.5), kOneSigma, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(0.0, 1.5, 0.0, 0.5, 1.5, 0.5), kOneSigma, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(0.0, -1.5, 0.0, 0.5, 1.5, 0.5), kOneSigma, 1e-9);
}

TEST(AsymmetricGaussian, RunningFrontLongerThanRear) {
  // running: sigma_front 2.0, sides/rear 0.7. 1 m ahead: 254 exp(-1/8); 1 m behind: 254 exp(-1/0.98).
  EXPECT_NEAR(asymmetric_gaussian(1.0, 0.0, 0.0, 2.0, 0.7, 0.7), 224.15421325648725, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(-1.0, 0.0, 0.0, 2.0, 0.7, 0.7), 91.55373830384653, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(0.0, 1.0, 0.0, 2.0, 0.7, 0.7), 91.55373830384653, 1e-9);
}

TEST(AsymmetricGaussian, HeadingRotatesTheZone) {
  // Heading +pi/2 (facing +y): "front" is now +y.
  EXPECT_NEAR(asymmetric_gaussian(0.0, 1.0, kPi / 2, 2.0, 0.7, 0.7), 224.15421325648725, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(0.0, -1.0, kPi / 2, 2.0, 0.7, 0.7), 91.55373830384653, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(1.0, 0.0, kPi / 2, 2.0, 0.7, 0.7), 91.55373830384653, 1e-9);
  // Heading pi/4: a point 1 m along the diagonal is 1 m in front.
  const double d = std::sqrt(0.5);
  EXPECT_NEAR(asymmetric_gaussian(d, d, kPi / 4, 2.0, 0.7, 0.7), 224.15421325648725, 1e-9);
  EXPECT_NEAR(asymmetric_gaussian(-d, d, kPi / 4, 2.0, 0.7, 0.7), 91.55373830384653, 1e-9);
}

TEST(AsymmetricGaussian, ReferenceVarOverTwoConvention) {
  // Reference "approaching": var_h 0.8 -> sigma 0.4; the cell 0.4 m ahead is one sigma away.
  EXPECT_NEAR(asymmetric_gaussian(0.4, 0.0, 0.0, 0.8 / 2, 1.0 / 2, 1.0 / 2), kOneSigma, 1e-9);
  // 0.5 m to the side (var_s 1.0 -> sigma 0.5).
  EXPECT_NEAR(asymmetric_gaussian(0.0, 0.5, 0.0, 0.4, 0.5, 0.5), kOneSigma, 1e-9);
}

TEST(AsymmetricGaussian, CutoffRadiusSolvesForCutoff) {
  const double r = cutoff_radius(0.5, 20.0);
  EXPECT_NEAR(r, 0.5 * std::sqrt(2.0 * std::log(254.0 / 20.0)), 1e-12);
  EXPECT_NEAR(asymmetric_gaussian(r, 0, 0, 0.5, 0.5, 0.5), 20.0, 1e-9);
  EXPECT_NEAR(r, 1.12730, 1e-4);
}

TEST(Sector, AngleAndVectorTestsAgree) {
  const proxnav::geometry::Sector s{kPi, 0.7853};  // behind, 45 degrees
  EXPECT_TRUE(angle_in_sector(kPi, s));
  EXPECT_TRUE(angle_in_sector(-kPi + 0.39, s));
  EXPECT_FALSE(angle_in_sector(kPi - 0.40, s));
  const double ux = std::cos(s.direction), uy = std::sin(s.direction), ch = std::cos(s.width / 2);
  for (int i = -180; i < 180; ++i) {
    const double a = i * kPi / 180.0;
    EXPECT_EQ(angle_in_sector(a, s), vector_in_sector(std::cos(a), std::sin(a), ux, uy, ch)) << i;
  }
  // Wide sector (270 degrees) uses the complement test.
  const proxnav::geometry::Sector w{0.0, 1.5 * kPi};
  const double cw = std::cos(w.width / 2);
  for (int i = -179; i < 180; ++i) {
    const double a = i * kPi / 180.0;
    if (std::abs(std::abs(a) - 0.75 * kPi) < 1e-6) continue;
    EXPECT_EQ(angle_in_sector(a, w), vector_in_sector(std::cos(a), std::sin(a), 1, 0, cw)) << i;
  }
}
