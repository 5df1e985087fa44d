#include "proxnav/navigation/regulated_pure_pursuit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "proxnav/costmap/cost_values.hpp"

namespace proxnav::navigation {

using geometry::Twist2D;
using geometry::Vec2;

double RegulatedPurePursuit::lookahead(double speed) const {
  if (!params_.use_velocity_scaled_lookahead_dist) return params_.lookahead_dist;
  return std::clamp(std::abs(speed) * params_.lookahead_time, params_.min_lookahead_dist,
                    params_.max_lookahead_dist);
}

std::size_t RegulatedPurePursuit::closest_index(const Path& path, const geometry::Pose2D& robot) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < path.poses.size(); ++i) {
    const double d = geometry::distance(path.poses[i], robot);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

Vec2 RegulatedPurePursuit::carrot(const Path& path, const geometry::Pose2D& robot, std::size_t from,
                                  double ld) {
  const Vec2 r = robot.position();
  for (std::size_t i = std::max<std::size_t>(from, 1); i < path.poses.size(); ++i) {
    const Vec2 b = path.poses[i].position();
    if ((b - r).norm() < ld) continue;
    // First pose outside the circle: intersect segment (a, b) with the circle (a is inside or on
    // the segment before it), as Nav2 does with circleSegmentIntersection.
    const Vec2 a = path.poses[i - 1].position();
    const Vec2 d = b - a, f = a - r;
    const double A = d.dot(d), B = 2.0 * f.dot(d), C = f.dot(f) - ld * ld;
    const double disc = B * B - 4.0 * A * C;
    if (A < 1e-12 || disc < 0.0) return b;
    const double t = std::clamp((-B + std::sqrt(disc)) / (2.0 * A), 0.0, 1.0);
    return a + t * d;
  }
  return path.poses.back().position();
}

bool RegulatedPurePursuit::arc_blocked(const geometry::Pose2D& robot, const Vec2& target,
                                       const costmap::Costmap2D& costmap) {
  const Vec2 local = robot.to_local(target);
  const double d = local.norm();
  if (d < 1e-9) return false;
  // The arc is tangent to the heading and passes through the target: it turns by twice the
  // angle between the heading and the chord.
  const double theta = 2.0 * std::atan2(local.y(), local.x());
  const double kappa = 2.0 * local.y() / (d * d);
  const double length = std::abs(theta) < 1e-9 ? d : d * theta / (2.0 * std::sin(0.5 * theta));
  const double step = 0.5 * costmap.resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(length) / step)));
  for (int i = 1; i <= n; ++i) {
    const double s = length * i / n;
    Vec2 p;
    if (std::abs(kappa) < 1e-9) {
      p = {s, 0.0};
    } else {
      p = {std::sin(kappa * s) / kappa, (1.0 - std::cos(kappa * s)) / kappa};
    }
    const Vec2 w = robot.to_world(p);
    const auto c = costmap.cost_at(w.x(), w.y());
    if (c && *c >= costmap::kInscribedInflatedObstacle && *c != costmap::kNoInformation) return true;
  }
  return false;
}

Twist2D RegulatedPurePursuit::rotate(double angle_error, const Twist2D& current, double dt) const {
  const double sign = angle_error >= 0.0 ? 1.0 : -1.0;
  // Braking profile: the speed from which max_angular_accel stops exactly at the target.
  double w = sign * std::min({params_.rotate_to_heading_angular_vel, params_.max_angular_vel,
                              std::sqrt(2.0 * params_.max_angular_accel * std::abs(angle_error))});
  if (dt > 0.0) {
    // Never overshoot within one period, and respect the acceleration limit.
    if (std::abs(w) * dt > std::abs(angle_error)) w = angle_error / dt;
    const double dw = params_.max_angular_accel * dt;
    w = std::clamp(w, current.w - dw, current.w + dw);
  }
  return {0.0, w};
}

Twist2D RegulatedPurePursuit::compute(const geometry::Pose2D& robot, const Twist2D& current,
                                      const Path& path, const costmap::Costmap2D* costmap,
                                      double dt) const {
  if (path.poses.empty()) return {};
  const std::size_t near = closest_index(path, robot);
  double ld = lookahead(current.v);
  Vec2 target = carrot(path, robot, near + 1, ld);
  if (params_.use_collision_aware_lookahead && costmap != nullptr) {
    const auto here = costmap->cost_at(robot.x, robot.y);
    // Only while the robot stands on an accepted cell (an inscribed start must still escape).
    if (here && *here < costmap::kInscribedInflatedObstacle) {
      while (ld > params_.min_collision_lookahead_dist && arc_blocked(robot, target, *costmap)) {
        ld = std::max(params_.min_collision_lookahead_dist, 0.5 * ld);
        target = carrot(path, robot, near + 1, ld);
      }
    }
  }
  const Vec2 local = robot.to_local(target);
  const double dist2 = local.squaredNorm();

  // Rotate in place first when the path heads far from the robot's heading.
  const double heading_err = std::atan2(local.y(), local.x());
  if (params_.use_rotate_to_heading && dist2 > 1e-8 &&
      std::abs(heading_err) > params_.rotate_to_heading_min_angle)
    return rotate(heading_err, current, dt);

  const double curvature = dist2 > 1e-9 ? 2.0 * local.y() / dist2 : 0.0;
  const double v_max = params_.desired_linear_vel;
  double v_curv = v_max, v_cost = v_max;
  // Curvature regulation (Nav2): v * radius / min_radius below the minimum radius.
  if (params_.use_regulated_linear_velocity_scaling) {
    const double radius = std::abs(curvature) > 1e-9 ? 1.0 / std::abs(curvature) : 1e9;
    if (radius < params_.regulated_linear_scaling_min_radius)
      v_curv = v_max * radius / params_.regulated_linear_scaling_min_radius;
  }
  // Proximity regulation (Nav2): invert the inflation formula to estimate the obstacle distance
  // from the cost at the robot, then v * gain * d / cost_scaling_dist when d is below the distance.
  if (params_.use_cost_regulated_linear_velocity_scaling && costmap != nullptr) {
    const auto c = costmap->cost_at(robot.x, robot.y);
    if (c && *c > costmap::kFreeSpace && *c != costmap::kNoInformation) {
      const double cc = std::min<double>(*c, costmap::kMaxNonObstacle);
      const double d = std::max(0.0, -std::log(cc / costmap::kMaxNonObstacle) /
                                         params_.inflation_cost_scaling_factor +
                                         params_.inscribed_radius);
      if (d < params_.cost_scaling_dist)
        v_cost = v_max * params_.cost_scaling_gain * d / params_.cost_scaling_dist;
    }
  }
  // Both regulations together, floored at regulated_linear_scaling_min_speed (as in Nav2).
  double v = std::min(v_curv, v_cost);
  if (v < v_max) v = std::min(v_max, std::max(v, params_.regulated_linear_scaling_min_speed));
  // Approach: slow down over the last approach_velocity_scaling_dist of the path.
  double remaining = geometry::distance(path.poses[near], robot);
  for (std::size_t i = near + 1; i < path.poses.size(); ++i)
    remaining += geometry::distance(path.poses[i], path.poses[i - 1]);
  if (remaining < params_.approach_velocity_scaling_dist && params_.approach_velocity_scaling_dist > 0.0)
    v = std::min(v, std::max(params_.min_approach_linear_vel,
                             v * remaining / params_.approach_velocity_scaling_dist));
  // Never drive past the goal in one period.
  if (dt > 0.0) {
    const double to_goal = geometry::distance(path.poses.back(), robot);
    v = std::min(v, to_goal / dt);
  }
  double w = v * curvature;
  if (std::abs(w) > params_.max_angular_vel) {
    // Keep the arc: scale both so the curvature is unchanged.
    const double s = params_.max_angular_vel / std::abs(w);
    v *= s;
    w *= s;
  }
  return {v, w};
}

}  // namespace proxnav::navigation
