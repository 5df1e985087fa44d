// Diff-drive (unicycle) kinematics with exact-arc integration and velocity/acceleration limits.
// The simulated robot's motion model; pure functions over plain data.
#pragma once

#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::simulation {

/// Pose after driving at constant (v [m/s], w [rad/s]) for dt [s] along the exact arc
/// (a straight line when w = 0).
geometry::Pose2D integrate_arc(const geometry::Pose2D& pose, const geometry::Twist2D& twist,
                               double dt_s);

/// The command the robot can follow: clamped to the speed limits, then to what the
/// acceleration limits allow from the current twist within dt [s].
geometry::Twist2D limit_command(const geometry::Twist2D& command, const geometry::Twist2D& current,
                                const RobotSpec& limits, double dt_s);

}  // namespace proxnav::simulation
