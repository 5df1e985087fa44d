// Angle helpers: normalisation to (-pi, pi] and signed differences.
// Every angle in proxnav is in radians and normalised with these.
#pragma once

#include <cmath>
#include <numbers>

namespace proxnav::geometry {

inline constexpr double kPi = std::numbers::pi;

/// Normalises an angle [rad] to (-pi, pi].
inline double normalize_angle(double a) {
  if (!std::isfinite(a)) return a;
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

/// Signed smallest difference a - b [rad], in (-pi, pi].
inline double angle_diff(double a, double b) { return normalize_angle(a - b); }

}  // namespace proxnav::geometry
