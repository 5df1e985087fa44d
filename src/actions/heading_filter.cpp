#include "proxnav/actions/heading_filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "proxnav/geometry/angles.hpp"

namespace proxnav::actions {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

HeadingFilter::HeadingFilter(double time_constant_s) : tau_s_(time_constant_s) {
  if (!std::isfinite(time_constant_s))
    throw std::invalid_argument("HeadingFilter: time_constant_s must be a finite number (<= 0: no filtering), got " +
                                num(time_constant_s));
}

double HeadingFilter::update(double time_s, double heading_rad) {
  if (!std::isfinite(heading_rad))
    throw std::invalid_argument("HeadingFilter: heading must be a finite number [rad], got " + num(heading_rad));
  if (!std::isfinite(time_s))
    throw std::invalid_argument("HeadingFilter: time must be a finite number [s], got " + num(time_s));
  if (tau_s_ <= 0.0) {
    // As the filtered estimate: in (-pi, pi] (a heading already in (-pi, pi) is returned as is;
    // -pi is pi).
    return std::abs(heading_rad) < geometry::kPi ? heading_rad : geometry::normalize_angle(heading_rad);
  }
  const geometry::Vec2 measured{std::cos(heading_rad), std::sin(heading_rad)};
  if (!started_) {
    estimate_ = measured;
  } else {
    const double a = std::clamp((time_s - last_s_) / tau_s_, 0.0, 1.0);
    const geometry::Vec2 mixed = (1.0 - a) * estimate_ + a * measured;
    estimate_ = mixed.norm() < 1e-6 ? measured : geometry::Vec2(mixed.normalized());
  }
  started_ = true;
  last_s_ = time_s;
  // atan2 gives -pi for (-1, -0): (-pi, pi] like every heading here (exact for the rest).
  return geometry::normalize_angle(std::atan2(estimate_.y(), estimate_.x()));
}

}  // namespace proxnav::actions
