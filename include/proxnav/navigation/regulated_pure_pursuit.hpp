// RegulatedPurePursuit: Nav2's regulated pure pursuit path follower for a diff-drive robot.
// Tracks a lookahead point on the path, slowed by curvature, obstacle proximity and goal approach.
#pragma once

#include <cstddef>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/path.hpp"

namespace proxnav::navigation {

/// Parameters with Nav2 RPP names; defaults are Nav2's except desired_linear_vel (0.3 m/s, the
/// paper's robot) and the rotation speeds (1.8 rad/s, the simulated robot's limit).
struct RppParams {
  double desired_linear_vel = 0.3;          ///< [m/s]
  double max_angular_vel = 1.8;             ///< [rad/s] hard limit on |w|
  double lookahead_dist = 0.6;              ///< [m] fixed lookahead
  double min_lookahead_dist = 0.3;          ///< [m]
  double max_lookahead_dist = 0.9;          ///< [m]
  double lookahead_time = 1.5;              ///< [s] velocity-scaled lookahead = |v| * time
  bool use_velocity_scaled_lookahead_dist = false;
  double min_approach_linear_vel = 0.05;    ///< [m/s] floor of the approach slow-down
  double approach_velocity_scaling_dist = 0.6;  ///< [m] remaining path length where slow-down starts
  bool use_regulated_linear_velocity_scaling = true;
  double regulated_linear_scaling_min_radius = 0.9;  ///< [m] curvature radius below which v drops
  double regulated_linear_scaling_min_speed = 0.25;  ///< [m/s] floor of the regulation
  bool use_cost_regulated_linear_velocity_scaling = true;
  double inflation_cost_scaling_factor = 3.0;  ///< must match the inflation layer's
  double inscribed_radius = 0.22;           ///< [m] must match the inflation layer's
  double cost_scaling_dist = 0.6;           ///< [m] obstacle distance below which v drops
  double cost_scaling_gain = 1.0;
  bool use_rotate_to_heading = true;
  double rotate_to_heading_angular_vel = 1.8;  ///< [rad/s]
  double rotate_to_heading_min_angle = 0.785;  ///< [rad] rotate in place beyond this heading error
  double max_angular_accel = 3.2;           ///< [rad/s^2] used while rotating in place
  /// proxnav extension: when the arc to the carrot crosses an inscribed or lethal cell (a corner
  /// of a wall, a person's intimate ring), halve the lookahead until it does not, down to
  /// min_collision_lookahead_dist. Pure pursuit cuts inside curves; this keeps the robot's
  /// centre on cells the planner accepted.
  bool use_collision_aware_lookahead = true;
  double min_collision_lookahead_dist = 0.05;  ///< [m]
};

class RegulatedPurePursuit {
 public:
  explicit RegulatedPurePursuit(RppParams params = {}) : params_(params) {}
  const RppParams& params() const { return params_; }

  /// Velocity command to follow path from robot. current = the robot's measured twist, dt [s] the
  /// control period (for the angular acceleration limit), costmap optional (cost regulation).
  /// True when the pure-pursuit arc from `robot` to `target` (world) crosses a cell with cost
  /// >= 253 (sampled every half cell; unknown cells do not count).
  static bool arc_blocked(const geometry::Pose2D& robot, const geometry::Vec2& target,
                          const costmap::Costmap2D& costmap);

  geometry::Twist2D compute(const geometry::Pose2D& robot, const geometry::Twist2D& current,
                            const Path& path, const costmap::Costmap2D* costmap, double dt) const;

  /// Rotation in place to reduce angle_error [rad] (target - current yaw): speed
  /// rotate_to_heading_angular_vel, acceleration-limited and braking so it does not overshoot.
  geometry::Twist2D rotate(double angle_error, const geometry::Twist2D& current, double dt) const;

  /// Lookahead distance [m] used at the given forward speed.
  double lookahead(double speed) const;
  /// Index of the path pose closest to the robot.
  static std::size_t closest_index(const Path& path, const geometry::Pose2D& robot);
  /// Lookahead ("carrot") point on the path at distance ld from the robot, searching from index
  /// `from`; the last pose when the path ends inside the circle.
  static geometry::Vec2 carrot(const Path& path, const geometry::Pose2D& robot, std::size_t from,
                               double ld);

 private:
  RppParams params_;
};

}  // namespace proxnav::navigation
