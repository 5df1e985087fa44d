// Laser: a simulated planar range finder that ray-casts against wall segments and person discs.
// Produces the geometry::LaserScan the obstacle layer consumes; deterministic (no noise).
#pragma once

#include <span>
#include <vector>

#include "proxnav/geometry/laser_scan.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::simulation {

/// A disc the laser can see (a person) [m].
struct Disc {
  geometry::Vec2 centre;
  double radius_m = 0.25;
};

class Laser {
 public:
  explicit Laser(LaserSpec spec = {});
  const LaserSpec& spec() const { return spec_; }

  /// Scan from the sensor pose: each beam's range is the nearest hit (>= range_min) among walls
  /// and discs, or range_max when nothing is within range (ROS "no return").
  geometry::LaserScan scan(const geometry::Pose2D& sensor, std::span<const geometry::Segment> walls,
                           std::span<const Disc> discs) const;

 private:
  LaserSpec spec_;
  std::vector<double> rel_angle_;  ///< beam angle relative to the sensor yaw [rad]
  std::vector<geometry::Vec2> rel_dir_;  ///< (cos, sin) of rel_angle_
};

}  // namespace proxnav::simulation
