// Path: a planned sequence of world poses from start to goal.
// Produced by the global planners and smoother, followed by the path follower.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::navigation {

struct Path {
  /// Poses [m, rad] from start to goal; the last pose carries the goal yaw, the others the
  /// direction of travel.
  std::vector<geometry::Pose2D> poses;

  bool empty() const { return poses.empty(); }
  std::size_t size() const { return poses.size(); }
  /// Polyline length [m].
  double length() const {
    double l = 0.0;
    for (std::size_t i = 1; i < poses.size(); ++i)
      l += geometry::distance(poses[i], poses[i - 1]);
    return l;
  }
};

}  // namespace proxnav::navigation
