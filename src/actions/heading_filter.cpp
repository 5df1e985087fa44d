#include "proxnav/actions/heading_filter.hpp"

#include <algorithm>
#include <cmath>

namespace proxnav::actions {

double HeadingFilter::update(double time_s, double heading_rad) {
  if (tau_s_ <= 0.0) return heading_rad;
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
  return std::atan2(estimate_.y(), estimate_.x());
}

}  // namespace proxnav::actions
