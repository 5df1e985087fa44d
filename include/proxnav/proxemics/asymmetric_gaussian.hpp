// The asymmetric Gaussian of Kirby (2010) that shapes a person's proxemic zone (SPEC §3).
// Front/rear chosen by the sign of cos(theta)*dx + sin(theta)*dy; side sigma perpendicular.
#pragma once

#include <cmath>

namespace proxnav::proxemics {

/// Amplitude of the zone at the person's centre (the reference's A).
inline constexpr double kGaussianAmplitude = 254.0;

/// Coefficients of the quadratic form a*dx^2 + 2*b*dx*dy + c*dy^2 for heading theta [rad],
/// along-heading sigma s_h and side sigma s_s [m].
struct GaussianForm {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  double exponent(double dx, double dy) const { return a * dx * dx + 2.0 * b * dx * dy + c * dy * dy; }
};

inline GaussianForm gaussian_form(double theta, double s_h, double s_s) {
  const double ct = std::cos(theta), st = std::sin(theta), s2t = std::sin(2.0 * theta);
  GaussianForm f;
  f.a = ct * ct / (2.0 * s_h * s_h) + st * st / (2.0 * s_s * s_s);
  f.b = s2t / (4.0 * s_h * s_h) - s2t / (4.0 * s_s * s_s);
  f.c = st * st / (2.0 * s_h * s_h) + ct * ct / (2.0 * s_s * s_s);
  return f;
}

/// g(dx, dy) = A * exp(-(a dx^2 + 2 b dx dy + c dy^2)) with sigma = sigma_front when the offset
/// (dx, dy) [m] from the person is in front (cos(theta) dx + sin(theta) dy > 0), else sigma_rear.
inline double asymmetric_gaussian(double dx, double dy, double theta, double sigma_front,
                                  double sigma_side, double sigma_rear,
                                  double amplitude = kGaussianAmplitude) {
  const bool front = std::cos(theta) * dx + std::sin(theta) * dy > 0.0;
  const GaussianForm f = gaussian_form(theta, front ? sigma_front : sigma_rear, sigma_side);
  return amplitude * std::exp(-f.exponent(dx, dy));
}

/// Distance [m] at which a circular Gaussian of width sigma falls to `cutoff`
/// (solves A exp(-r^2 / (2 sigma^2)) = cutoff); 0 when cutoff >= amplitude.
inline double cutoff_radius(double sigma, double cutoff, double amplitude = kGaussianAmplitude) {
  if (cutoff >= amplitude) return 0.0;
  if (cutoff <= 0.0) cutoff = 0.5;  // "g > 0" after truncation to an integer cost means g >= 1
  return sigma * std::sqrt(2.0 * std::log(amplitude / cutoff));
}

}  // namespace proxnav::proxemics
