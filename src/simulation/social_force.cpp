// PedSim social force model (see social_force.hpp for the formulas).
#include "proxnav/simulation/social_force.hpp"

#include <cmath>
#include <limits>

#include "proxnav/geometry/ray_cast.hpp"

namespace proxnav::simulation {

using geometry::Vec2;

Vec2 desired_force(const ForceAgent& self, const std::optional<Vec2>& goal,
                   double desired_speed_mps, const SocialForceParams& p) {
  Vec2 desired_velocity(0.0, 0.0);
  if (goal) {
    const Vec2 d = *goal - self.position;
    const double n = d.norm();
    if (n > 1e-9) desired_velocity = d / n * desired_speed_mps;
  }
  return (desired_velocity - self.velocity) / p.relaxation_time_s;
}

Vec2 social_force(const ForceAgent& self, std::span<const ForceAgent> others,
                  const SocialForceParams& p) {
  constexpr double kEpsilon = 0.005;
  Vec2 force(0.0, 0.0);
  for (const ForceAgent& o : others) {
    const Vec2 diff = o.position - self.position;
    const double d = diff.norm();
    if (d < 1e-9 || d > p.interaction_range_m) continue;
    const Vec2 e = diff / d;
    const Vec2 interaction = p.lambda * (self.velocity - o.velocity) + e;
    const double len = interaction.norm();
    if (len < 1e-12) continue;
    const Vec2 t = interaction / len;
    const double b = p.gamma * len;
    const double theta = std::atan2(t.x() * e.y() - t.y() * e.x(), t.dot(e)) + kEpsilon * b;
    const double sign = theta > 0.0 ? 1.0 : (theta < 0.0 ? -1.0 : 0.0);
    const double v_amount = -std::exp(-d / b - std::pow(p.n_prime * b * theta, 2));
    const double a_amount = -sign * std::exp(-d / b - std::pow(p.n * b * theta, 2));
    const Vec2 t_left(-t.y(), t.x());
    force += v_amount * t + a_amount * t_left;
  }
  return force;
}

Vec2 obstacle_force(const ForceAgent& self, std::span<const geometry::Segment> walls,
                    const SocialForceParams& p) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 best_diff(0.0, 0.0);
  for (const auto& w : walls) {
    const Vec2 diff = self.position - geometry::closest_point_on_segment(w, self.position);
    const double d2 = diff.squaredNorm();
    if (d2 < best) {
      best = d2;
      best_diff = diff;
    }
  }
  if (!std::isfinite(best)) return {0.0, 0.0};
  const double len = std::sqrt(best);
  if (len < 1e-9) return {0.0, 0.0};
  const double distance = len - self.radius_m;
  return std::exp(-distance / p.obstacle_sigma_m) * best_diff / len;
}

void social_force_step(ForceAgent& self, const std::optional<Vec2>& goal, double desired_speed_mps,
                       std::span<const ForceAgent> others, std::span<const geometry::Segment> walls,
                       const SocialForceParams& p, double h_s) {
  const Vec2 a = p.desired_factor * desired_force(self, goal, desired_speed_mps, p) +
                 p.social_factor * social_force(self, others, p) +
                 p.obstacle_factor * obstacle_force(self, walls, p);
  Vec2 v = self.velocity + h_s * a;
  const double speed = v.norm();
  if (speed > desired_speed_mps && speed > 0.0) v *= desired_speed_mps / speed;
  const Vec2 next = self.position + h_s * v;
  const geometry::Segment move{self.position, next};
  for (const auto& w : walls) {
    if (geometry::segments_intersect(move, w)) {
      self.velocity = Vec2(0.0, 0.0);
      return;
    }
  }
  self.position = next;
  self.velocity = v;
}

}  // namespace proxnav::simulation
