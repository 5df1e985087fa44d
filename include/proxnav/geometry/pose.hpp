// Pose2D: a planar pose (x, y [m], yaw [rad]) with frame transforms.
// Used for the robot, people, goals and candidate points throughout proxnav.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "proxnav/geometry/angles.hpp"

namespace proxnav::geometry {

using Vec2 = Eigen::Vector2d;

struct Pose2D {
  double x = 0.0;    ///< [m]
  double y = 0.0;    ///< [m]
  double yaw = 0.0;  ///< [rad], (-pi, pi]

  Vec2 position() const { return {x, y}; }

  /// Transforms a point given in this pose's frame (x forward, y left) into the parent frame.
  Vec2 to_world(const Vec2& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }
  /// Transforms a parent-frame point into this pose's frame.
  Vec2 to_local(const Vec2& world) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double dx = world.x() - x, dy = world.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  bool operator==(const Pose2D&) const = default;
};

/// Euclidean distance between two poses' positions [m].
inline double distance(const Pose2D& a, const Pose2D& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);  // not std::hypot: no overflow at map scale, 4x faster
}

/// Velocity command / twist of a planar robot: forward speed [m/s] and turn rate [rad/s].
struct Twist2D {
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [rad/s]
};

/// A wall or other straight obstacle segment [m].
struct Segment {
  Vec2 a;
  Vec2 b;
};

}  // namespace proxnav::geometry
