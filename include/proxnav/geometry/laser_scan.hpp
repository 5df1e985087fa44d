// LaserScan: a planar fan of range readings (ROS LaserScan conventions).
// Produced by the simulated laser, consumed by the obstacle layer.
#pragma once

#include <vector>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::geometry {

/// Beam i points at sensor.yaw + angle_min + i * angle_increment; a range >= range_max (or
/// non-finite) means "no return" (the beam still clears free space up to range_max).
struct LaserScan {
  Pose2D sensor;                ///< sensor pose in the world [m, rad]
  double angle_min = 0.0;       ///< [rad], relative to sensor.yaw
  double angle_increment = 0.0; ///< [rad]
  double range_min = 0.0;       ///< [m]
  double range_max = 6.0;       ///< [m]
  std::vector<double> ranges;   ///< [m]
};

}  // namespace proxnav::geometry
