// What the layers observe each update: the robot pose, laser scans and tracked people.
// Plain data handed to LayeredCostmap::update; layers read what they need from it.
#pragma once

#include <string>
#include <vector>

#include "proxnav/geometry/laser_scan.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::costmap {

using geometry::LaserScan;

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
