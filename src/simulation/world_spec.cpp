// Consistency checks of a WorldSpec (see world_spec.hpp).
#include "proxnav/simulation/world_spec.hpp"

#include <cmath>
#include <set>

namespace proxnav::simulation {
namespace {
bool finite_pose(const geometry::Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}
bool positive(double x) { return std::isfinite(x) && x > 0.0; }
bool non_negative(double x) { return std::isfinite(x) && x >= 0.0; }
}  // namespace

std::string validate(const WorldSpec& spec) {
  for (std::size_t i = 0; i < spec.walls.size(); ++i) {
    const auto& w = spec.walls[i];
    if (!w.a.allFinite() || !w.b.allFinite()) return "wall " + std::to_string(i) + " is not finite";
    if (w.a.cwiseAbs().maxCoeff() > kMaxWallCoordinateM || w.b.cwiseAbs().maxCoeff() > kMaxWallCoordinateM)
      return "wall " + std::to_string(i) + " lies beyond 1e9 m from the origin";
  }
  const RobotSpec& r = spec.robot;
  if (!finite_pose(r.start)) return "robot start pose is not finite";
  if (!positive(r.radius_m)) return "robot radius must be > 0";
  if (!non_negative(r.max_v_mps) || !non_negative(r.max_reverse_mps) ||
      !non_negative(r.max_w_radps) || !positive(r.max_acc_v_mps2) || !positive(r.max_acc_w_radps2))
    return "robot limits must be finite, speeds >= 0 and accelerations > 0";

  std::set<std::string> wp_ids;
  for (const auto& w : spec.waypoints) {
    if (w.id.empty()) return "a waypoint has an empty id";
    if (!wp_ids.insert(w.id).second) return "duplicate waypoint id '" + w.id + "'";
    if (!std::isfinite(w.x) || !std::isfinite(w.y)) return "waypoint '" + w.id + "' is not finite";
    if (!positive(w.radius_m)) return "waypoint '" + w.id + "' radius must be > 0";
  }
  std::set<std::string> person_ids;
  for (const auto& p : spec.people) {
    if (p.id.empty()) return "a person has an empty id";
    if (!person_ids.insert(p.id).second) return "duplicate person id '" + p.id + "'";
    const std::string who = "person '" + p.id + "'";
    if (!finite_pose(p.pose)) return who + " pose is not finite";
    if (!positive(p.radius_m)) return who + " radius must be > 0";
    const Behaviour& b = p.behaviour;
    switch (b.kind) {
      case BehaviourKind::kRotating:
        if (!std::isfinite(b.target_yaw)) return who + " target heading is not finite";
        if (!positive(b.rate_radps)) return who + " turn rate must be > 0";
        break;
      case BehaviourKind::kWalking:
        if (b.route.waypoints.empty()) return who + " walks an empty route";
        for (const auto& id : b.route.waypoints)
          if (!wp_ids.count(id)) return who + " route uses unknown waypoint '" + id + "'";
        if (b.speed_mps && !positive(*b.speed_mps)) return who + " speed must be > 0";
        break;
      case BehaviourKind::kScripted:
        if (b.script.empty()) return who + " has an empty script";
        for (std::size_t i = 0; i < b.script.size(); ++i) {
          if (!std::isfinite(b.script[i].t_s) || !finite_pose(b.script[i].pose))
            return who + " script entry " + std::to_string(i) + " is not finite";
          if (i > 0 && b.script[i].t_s < b.script[i - 1].t_s)
            return who + " script times must not decrease";
        }
        break;
      case BehaviourKind::kStanding: break;
    }
  }
  std::set<std::string> region_ids;
  for (const auto& g : spec.regions) {
    if (!region_ids.insert(g.id).second) return "duplicate region id '" + g.id + "'";
    if (g.polygon.size() < 3) return "region '" + g.id + "' needs at least 3 corners";
    for (const auto& c : g.polygon)
      if (!c.allFinite()) return "region '" + g.id + "' is not finite";
  }
  const LaserSpec& l = spec.laser;
  if (l.beams < 1 || l.beams > 100000) return "laser beams must be in 1..100000";
  if (!non_negative(l.range_min_m) || !positive(l.range_max_m) || l.range_min_m >= l.range_max_m)
    return "laser ranges must satisfy 0 <= range_min < range_max";
  if (!std::isfinite(l.angle_min_rad) || !positive(l.fov_rad) || l.fov_rad > 2.0 * geometry::kPi + 1e-9)
    return "laser field of view must be in (0, 2 pi]";
  const Rates& q = spec.rates;
  if (!(q.sim_hz >= 1.0 && q.sim_hz <= 10000.0) || !positive(q.costmap_hz) || !positive(q.controller_hz))
    return "rates must be > 0 (sim from 1 to 10000 Hz)";
  const SocialForceParams& s = spec.social_force;
  if (!positive(s.relaxation_time_s) || !positive(s.speed_mean_mps) || !non_negative(s.speed_std_mps) ||
      !positive(s.speed_min_mps) || !(s.speed_max_mps >= s.speed_min_mps) || !positive(s.gamma) ||
      !std::isfinite(s.lambda) || !std::isfinite(s.n) || !std::isfinite(s.n_prime) ||
      !non_negative(s.social_factor) || !non_negative(s.obstacle_factor) ||
      !positive(s.obstacle_sigma_m) || !non_negative(s.desired_factor) ||
      !non_negative(s.interaction_range_m) || !positive(s.step_s))
    return "social force parameters must be finite and positive";
  if (!(s.step_s >= kMinSocialForceStepS)) return "social_force.step must be >= 0.001 s";
  return {};
}

}  // namespace proxnav::simulation
