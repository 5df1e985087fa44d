// HeadingFilter: a first-order low-pass of a walking person's heading, for the escort's goals.
// A walker's heading is her velocity's direction; it jitters and flips where she hovers or turns.
#pragma once

#include "proxnav/geometry/pose.hpp"

namespace proxnav::actions {

/// Low-passes a heading [rad] on the unit circle with time constant `time_constant_s`: each
/// update moves the estimate's unit vector a fraction dt / time_constant_s (at most 1) toward the
/// measured one and normalises it. The first update takes the measurement; a time constant <= 0
/// passes every measurement through; when the mixed vector nearly vanishes (a flip of almost
/// 180 degrees within one step) the measurement is taken. Deterministic: the same sequence of
/// (time, heading) gives the same estimates, bit for bit. Every estimate is in (-pi, pi], also
/// with a time constant <= 0 (a heading outside [-pi, pi] is normalised; until session 23 it was
/// passed through as given).
class HeadingFilter {
 public:
  /// Throws std::invalid_argument for a NaN or infinite time constant.
  explicit HeadingFilter(double time_constant_s = 0.0);
  /// Feeds the heading measured at time_s [s] (non-decreasing); returns the estimate [rad].
  /// A non-finite heading or time is an input error: std::invalid_argument ("HeadingFilter:
  /// heading must be a finite number [rad], got nan"), and the filter keeps its state, so the
  /// next finite update goes on from the last good estimate (until session 23 one NaN made
  /// every later estimate NaN).
  double update(double time_s, double heading_rad);

 private:
  double tau_s_;
  geometry::Vec2 estimate_{1.0, 0.0};
  double last_s_ = 0.0;
  bool started_ = false;
};

}  // namespace proxnav::actions
