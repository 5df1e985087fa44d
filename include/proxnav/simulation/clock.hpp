// Clock: the fixed-step simulation clock with sub-rates (costmap, planner, controller).
// A tick advances time by 1/rate; due(r) says whether a subsystem running at r Hz runs this tick.
#pragma once

#include <cmath>
#include <cstdint>

namespace proxnav::simulation {

class Clock {
 public:
  /// rate_hz: ticks per second (> 0).
  explicit Clock(double rate_hz = 20.0) : rate_hz_(rate_hz) {}

  double rate_hz() const { return rate_hz_; }
  double dt_s() const { return 1.0 / rate_hz_; }
  /// Ticks completed so far.
  std::uint64_t ticks() const { return ticks_; }
  /// Time of the current tick [s] = ticks * dt (computed, so it never drifts).
  double time_s() const { return static_cast<double>(ticks_) / rate_hz_; }
  /// Advances one tick.
  void tick() { ++ticks_; }
  void reset() { ticks_ = 0; }

  /// True when a subsystem at sub_rate_hz runs in the current tick: tick 0 always, then every
  /// tick where floor(ticks · sub_rate / rate) increases. A sub-rate at or above the clock rate
  /// is due every tick; 20 Hz clock, 5 Hz costmap → ticks 0, 4, 8, ...
  bool due(double sub_rate_hz) const {
    if (sub_rate_hz <= 0.0) return false;
    if (ticks_ == 0 || sub_rate_hz >= rate_hz_) return true;
    const double r = sub_rate_hz / rate_hz_;
    constexpr double kEps = 1e-9;
    const double now = std::floor(static_cast<double>(ticks_) * r + kEps);
    const double before = std::floor(static_cast<double>(ticks_ - 1) * r + kEps);
    return now > before;
  }

 private:
  double rate_hz_;
  std::uint64_t ticks_ = 0;
};

}  // namespace proxnav::simulation
