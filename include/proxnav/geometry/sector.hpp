// Sector: an angular sector given by its centre direction and full width [rad].
// Used for the cooperation zones of activity profiles (tests "is this bearing inside?").
#pragma once

#include <cmath>

#include "proxnav/geometry/angles.hpp"

namespace proxnav::geometry {

/// Angular sector: bearings b with |angle_diff(b, direction)| <= width / 2.
struct Sector {
  double direction = 0.0;  ///< centre of the sector [rad]
  double width = 0.0;      ///< full opening angle [rad], in [0, 2*pi]
  bool operator==(const Sector&) const = default;
};

/// True when the bearing `angle` [rad] lies inside the sector (boundaries included).
inline bool angle_in_sector(double angle, const Sector& s) {
  if (s.width >= 2.0 * kPi) return true;
  return std::abs(angle_diff(angle, s.direction)) <= 0.5 * s.width;
}

/// Vector test without atan2: is the direction of (x, y) inside a sector whose centre has unit
/// vector (ux, uy) and half width whose cosine is `cos_half` (half width in [0, pi])?
/// The origin itself is reported inside.
inline bool vector_in_sector(double x, double y, double ux, double uy, double cos_half) {
  const double dot = x * ux + y * uy;
  const double r2 = x * x + y * y;
  if (cos_half >= 0.0) return dot >= 0.0 && dot * dot >= cos_half * cos_half * r2;
  // Half width beyond pi/2: inside unless inside the complementary (opposite) sector.
  return dot >= 0.0 || dot * dot <= cos_half * cos_half * r2;
}

}  // namespace proxnav::geometry
