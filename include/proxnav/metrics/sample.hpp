// Sample: what the metrics recorder sees of the world at one simulation tick (plain data).
// The mission runner fills one per tick; the recorder turns a run of them into RunMetrics.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::metrics {

/// One person at one tick.
struct PersonSample {
  std::string id;
  geometry::Pose2D pose;  ///< yaw = heading [rad]
  double radius = 0.25;   ///< body radius [m]
};

/// The world at one tick, as far as the metrics need it.
struct Sample {
  double time_s = 0.0;             ///< simulated time [s]
  geometry::Pose2D robot;          ///< robot pose [m, m, rad]
  double robot_radius = 0.22;      ///< robot body radius [m]
  geometry::Twist2D velocity;      ///< robot's measured twist [m/s, rad/s] (trajectory CSV only)
  std::vector<PersonSample> people;
  /// Cost of the robot-centre cell on the "ruler" social map (the proposed-profile social layer,
  /// computed in every condition, never used for navigation). SPEC §7, reference Ψ.
  std::uint8_t ruler_cost = 0;
  /// Cost of the robot-centre cell on the navigation master costmap (trajectory CSV only).
  std::uint8_t master_cost = 0;
  /// True while the robot touches a wall or a person at this tick.
  bool collision = false;
  /// What the robot touches: a person's id (matching an entry of `people`) for a person;
  /// anything else ("wall", "") counts as a wall / static obstacle.
  std::string collision_with;
};

}  // namespace proxnav::metrics
