// What the layers observe each update: the robot pose, laser scans and tracked people.
// Plain data handed to LayeredCostmap::update; layers read what they need from it.
#pragma once

#include <string>
#include <vector>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::costmap {

/// A planar laser scan (ROS LaserScan conventions). Beam i points at sensor.yaw + angle_min +
/// i * angle_increment; a range >= range_max (or non-finite) means "no return".
struct LaserScan {
  geometry::Pose2D sensor;      ///< sensor pose in the world [m, rad]
  double angle_min = 0.0;       ///< [rad], relative to sensor.yaw
  double angle_increment = 0.0; ///< [rad]
  double range_min = 0.0;       ///< [m]
  double range_max = 6.0;       ///< [m]
  std::vector<double> ranges;   ///< [m]
};

/// A person as the costmap sees them: pose, velocity and current activity (profile name).
struct TrackedPerson {
  std::string id;
  geometry::Pose2D pose;          ///< yaw = heading [rad]; ignored when !heading_known
  bool heading_known = true;      ///< false: the zone is circular (e.g. in the bathroom)
  geometry::Vec2 velocity{0, 0};  ///< [m/s], world frame
  double radius = 0.25;           ///< body radius [m]
  std::string activity;           ///< profile name in the social layer's catalog
};

/// Everything one costmap update sees.
struct UpdateInput {
  double time_s = 0.0;
  geometry::Pose2D robot;
  std::vector<LaserScan> scans;
  std::vector<TrackedPerson> people;
};

}  // namespace proxnav::costmap
