// MotionGuard: the last check on every velocity command, like Nav2's collision monitor.
// Stops motion that would put the robot's disc on a wall cell or deeper into a person's keep-out.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::navigation {

/// A disc the robot's centre must stay out of: a person's intimate radius plus the robot's
/// radius (so the robot's body stays out of the intimate zone), or the person's body plus the
/// robot's radius when people are plain obstacles.
struct KeepOut {
  std::string id;
  geometry::Vec2 centre;
  double radius = 0.0;  ///< [m] minimum centre-to-centre distance
};

struct MotionGuardParams {
  bool enabled = true;
  double robot_radius = 0.22;  ///< [m] the body checked against wall cells
  double horizon_s = 0.1;      ///< [s] the commanded arc is checked this far ahead
  /// A person whose own motion brings them closer than keep-out + margin makes the robot back off
  /// (or drive on, when the person is behind) if they are within 60 degrees of its heading axis
  /// and that way is clear.
  double evade_margin_m = 0.05;
  double evade_speed_mps = 0.3;  ///< [m/s] forward or backward, clamped by the robot's limits
  /// [m] buffer the braking check (the arc the robot can really drive this tick, and its stop
  /// after it) keeps outside the keep-out of a person who came closer since the last tick, so
  /// her slight motion during the stop does not carry the ring over the robot.
  double braking_margin_m = 0.01;
};

/// What the guard did with a command.
enum class GuardAction { kPass, kStop, kEvade };

struct GuardResult {
  geometry::Twist2D twist;
  GuardAction action = GuardAction::kPass;
  std::string why;  ///< empty when passed
};

/// Walls: the robot's disc (centre at each pose sampled along the commanded arc) must not
/// overlap the square of any lethal cell of `walls` (the static map: what the map says is solid,
/// exact to the raster, unlike cell-centre distances). People: no pose along the arc may be
/// inside a keep-out disc and closer to its centre than the robot is now. Turning in place is
/// always allowed (the body is a disc). A stopped command keeps its angular velocity.
class MotionGuard {
 public:
  explicit MotionGuard(MotionGuardParams params = {}) : params_(params) {}
  const MotionGuardParams& params() const { return params_; }

  /// `walls` may be null (no wall check). Stateful only for evasion: it remembers each keep-out's
  /// centre from the previous call to see who moved closer.
  GuardResult filter(const geometry::Pose2D& pose, const geometry::Twist2D& cmd,
                     const costmap::Costmap2D* walls, std::span<const KeepOut> keep_out);
  void reset() { last_centre_.clear(); }

  /// Stateless: why holding `twist` for `horizon_s` would put the body on a wall cell or deeper
  /// into a keep-out (the check `filter` makes on a command over its horizon); empty when it
  /// would not. The caller uses it on the twist the robot can reach within the next tick, whose
  /// arc differs from the command's while it accelerates or brakes.
  std::string arc_conflict(const geometry::Pose2D& pose, const geometry::Twist2D& twist,
                           double horizon_s, const costmap::Costmap2D* walls,
                           std::span<const KeepOut> keep_out) const;

  /// Clearance [m] between a disc and the nearest lethal cell square of `walls` (searched within
  /// radius + one cell; +infinity when none is that near).
  static double wall_clearance(const costmap::Costmap2D& walls, const geometry::Vec2& centre,
                               double radius);

 private:
  bool arc_hits(const geometry::Pose2D& pose, const geometry::Twist2D& cmd, double horizon_s,
                const costmap::Costmap2D* walls, std::span<const KeepOut> keep_out,
                std::string* why) const;

  MotionGuardParams params_;
  std::vector<std::pair<std::string, geometry::Vec2>> last_centre_;
};

}  // namespace proxnav::navigation
