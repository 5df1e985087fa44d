// Pedestrian models (see pedestrian_model.hpp).
#include "proxnav/simulation/pedestrian_model.hpp"

#include <algorithm>
#include <cmath>

namespace proxnav::simulation {

using geometry::Vec2;

PedestrianMotion StandingModel::step(const PedestrianMotion& current, const PedestrianContext&,
                                     double) {
  PedestrianMotion out = current;
  out.velocity = Vec2(0.0, 0.0);
  return out;
}

PedestrianMotion RotatingModel::step(const PedestrianMotion& current, const PedestrianContext&,
                                     double dt_s) {
  PedestrianMotion out = current;
  out.velocity = Vec2(0.0, 0.0);
  const double diff = geometry::angle_diff(target_, current.pose.yaw);
  const double max_turn = std::abs(rate_) * dt_s;
  if (std::abs(diff) <= max_turn) {
    out.pose.yaw = geometry::normalize_angle(target_);
  } else {
    out.pose.yaw = geometry::normalize_angle(current.pose.yaw + std::copysign(max_turn, diff));
  }
  return out;
}

PedestrianMotion RouteWalkerModel::step(const PedestrianMotion& current,
                                        const PedestrianContext& ctx, double dt_s) {
  // Advance past every waypoint already within reach (a cycling route skips at most one lap).
  for (std::size_t guard = 0; next_ < route_.size() && guard <= route_.size(); ++guard) {
    const Waypoint& w = route_[next_];
    if (std::hypot(w.x - current.pose.x, w.y - current.pose.y) > w.radius_m) break;
    ++next_;
    if (next_ == route_.size() && cycle_) next_ = 0;
  }
  // Arrived at the end of a non-cycling route: the person stands there, facing the way they
  // walked. (Left to the social force, the robot's and the walls' pushes kept a finished walker
  // drifting, its heading flipping with every small velocity, so an approach never settled.)
  if (finished()) {
    PedestrianMotion out = current;
    out.velocity = Vec2(0.0, 0.0);
    return out;
  }
  std::optional<Vec2> goal;
  if (next_ < route_.size()) goal = Vec2(route_[next_].x, route_[next_].y);

  ForceAgent self{current.pose.position(), current.velocity, current.radius_m};
  social_force_step(self, goal, speed_, ctx.others, ctx.walls, *ctx.params, dt_s);

  PedestrianMotion out = current;
  out.pose.x = self.position.x();
  out.pose.y = self.position.y();
  out.velocity = self.velocity;
  if (self.velocity.norm() > 0.05)
    out.pose.yaw = std::atan2(self.velocity.y(), self.velocity.x());
  return out;
}

geometry::Pose2D ScriptedModel::pose_at(double t_s) const {
  if (script_.empty()) return {};
  if (t_s <= script_.front().t_s) return script_.front().pose;
  if (t_s >= script_.back().t_s) return script_.back().pose;
  auto it = std::upper_bound(script_.begin(), script_.end(), t_s,
                             [](double t, const ScriptedPose& p) { return t < p.t_s; });
  const ScriptedPose& b = *it;
  const ScriptedPose& a = *(it - 1);
  const double span = b.t_s - a.t_s;
  const double f = span > 0.0 ? (t_s - a.t_s) / span : 1.0;
  geometry::Pose2D p;
  p.x = a.pose.x + f * (b.pose.x - a.pose.x);
  p.y = a.pose.y + f * (b.pose.y - a.pose.y);
  p.yaw = geometry::normalize_angle(a.pose.yaw + f * geometry::angle_diff(b.pose.yaw, a.pose.yaw));
  return p;
}

PedestrianMotion ScriptedModel::step(const PedestrianMotion& current, const PedestrianContext& ctx,
                                     double dt_s) {
  PedestrianMotion out = current;
  out.pose = pose_at(ctx.time_s + dt_s);
  if (dt_s > 0.0) {
    const geometry::Pose2D before = pose_at(ctx.time_s);
    out.velocity = Vec2((out.pose.x - before.x) / dt_s, (out.pose.y - before.y) / dt_s);
  }
  return out;
}

}  // namespace proxnav::simulation
