#include "proxnav/navigation/motion_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "proxnav/costmap/cost_values.hpp"

namespace proxnav::navigation {

using geometry::Pose2D;
using geometry::Twist2D;
using geometry::Vec2;

namespace {

// Exact unicycle arc: pose after moving with (v, w) for t seconds.
Pose2D along_arc(const Pose2D& p, double v, double w, double t) {
  if (std::abs(w) < 1e-9) return {p.x + v * t * std::cos(p.yaw), p.y + v * t * std::sin(p.yaw), p.yaw};
  const double yaw = p.yaw + w * t;
  const double r = v / w;
  return {p.x + r * (std::sin(yaw) - std::sin(p.yaw)), p.y - r * (std::cos(yaw) - std::cos(p.yaw)), yaw};
}

std::string fmt_m(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

double MotionGuard::wall_clearance(const costmap::Costmap2D& walls, const Vec2& c, double radius) {
  const double res = walls.resolution();
  const double reach = radius + res;
  const costmap::Cell lo = walls.world_to_map_clamped(c.x() - reach, c.y() - reach);
  const costmap::Cell hi = walls.world_to_map_clamped(c.x() + reach, c.y() + reach);
  double best2 = std::numeric_limits<double>::infinity();  // squared distance to the nearest square
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      if (walls.cost(x, y) != costmap::kLethalObstacle) continue;
      const double x0 = walls.origin_x() + x * res, y0 = walls.origin_y() + y * res;
      const double dx = std::max({x0 - c.x(), 0.0, c.x() - (x0 + res)});
      const double dy = std::max({y0 - c.y(), 0.0, c.y() - (y0 + res)});
      best2 = std::min(best2, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best2) - radius;
}

bool MotionGuard::arc_hits(const Pose2D& pose, const Twist2D& cmd, double horizon_s,
                           const costmap::Costmap2D* walls, std::span<const KeepOut> keep_out,
                           std::string* why) const {
  const double travel = std::abs(cmd.v) * horizon_s;
  const double step = walls ? 0.25 * walls->resolution() : 0.01;
  const int n = std::max(1, static_cast<int>(std::ceil(travel / step)));
  const double here_clear = walls ? wall_clearance(*walls, pose.position(), params_.robot_radius)
                                  : std::numeric_limits<double>::infinity();
  for (int i = 1; i <= n; ++i) {
    const Pose2D p = along_arc(pose, cmd.v, cmd.w, horizon_s * i / n);
    if (walls) {
      const double c = wall_clearance(*walls, p.position(), params_.robot_radius);
      // Touching a wall, and not getting away from one already touched.
      if (c < 0.0 && c < here_clear) {
        if (why) *why = "stopped: the body would touch a wall cell (clearance " + fmt_m(c) + " m)";
        return true;
      }
    }
    for (const KeepOut& k : keep_out) {
      const double d = (p.position() - k.centre).norm();
      const double d_now = (pose.position() - k.centre).norm();
      if (d < k.radius && d < d_now - 1e-9) {
        if (why) *why = "stopped: would enter " + k.id + "'s keep-out (" + fmt_m(d) + " < " + fmt_m(k.radius) + " m)";
        return true;
      }
    }
  }
  return false;
}

std::string MotionGuard::arc_conflict(const Pose2D& pose, const Twist2D& twist, double horizon_s,
                                      const costmap::Costmap2D* walls,
                                      std::span<const KeepOut> keep_out) const {
  std::string why;
  if (params_.enabled && twist.v != 0.0 && !arc_hits(pose, twist, horizon_s, walls, keep_out, &why))
    why.clear();
  return why;
}

GuardResult MotionGuard::filter(const Pose2D& pose, const Twist2D& cmd,
                                const costmap::Costmap2D* walls, std::span<const KeepOut> keep_out) {
  GuardResult out{cmd, GuardAction::kPass, {}};
  if (!params_.enabled) return out;

  // Who is coming closer than keep-out + margin by their own motion (the robot's own approach
  // is the arc check's business)?
  std::vector<std::pair<std::string, Vec2>> now;
  const KeepOut* threat = nullptr;
  double threat_gap = std::numeric_limits<double>::infinity();
  for (const KeepOut& k : keep_out) {
    now.emplace_back(k.id, k.centre);
    const auto prev = std::find_if(last_centre_.begin(), last_centre_.end(),
                                   [&](const auto& e) { return e.first == k.id; });
    if (prev == last_centre_.end()) continue;
    const double d = (pose.position() - k.centre).norm();
    const double closing = (pose.position() - prev->second).norm() - d;  // the person's doing
    const double gap = d - k.radius;
    if (closing > 1e-4 && gap < params_.evade_margin_m && gap < threat_gap) {
      threat = &k;
      threat_gap = gap;
    }
  }
  last_centre_ = std::move(now);

  if (threat) {
    // Back off along the heading axis, away from the person, when the person is ahead or behind
    // (within 60 degrees of the axis, so that moving along it opens the gap) and that way is clear.
    const Vec2 to_person = threat->centre - pose.position();
    const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
    const double along = heading.dot(to_person) / std::max(1e-9, to_person.norm());
    if (std::abs(along) >= 0.5) {
      const Twist2D away{along > 0.0 ? -params_.evade_speed_mps : params_.evade_speed_mps, 0.0};
      if (!arc_hits(pose, away, params_.horizon_s, walls, keep_out, nullptr)) {
        out.twist = away;
        out.action = GuardAction::kEvade;
        out.why = "evading: " + threat->id + " came within " + fmt_m(threat_gap) + " m of its keep-out";
        return out;
      }
    }
  }
  if (cmd.v == 0.0) return out;  // turning in place: the disc stays where it is
  std::string why;
  if (arc_hits(pose, cmd, params_.horizon_s, walls, keep_out, &why)) {
    out.twist = {0.0, cmd.w};
    out.action = GuardAction::kStop;
    out.why = std::move(why);
  }
  return out;
}

}  // namespace proxnav::navigation
