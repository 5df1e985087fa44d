#include "proxnav/proxemics/social_cost.hpp"

#include <algorithm>
#include <cmath>

#include "proxnav/costmap/line_of_sight.hpp"
#include "proxnav/geometry/sector.hpp"
#include "proxnav/proxemics/asymmetric_gaussian.hpp"

namespace proxnav::proxemics {

namespace {
std::uint8_t person_cost(double x, double y, const costmap::TrackedPerson& p,
                         const ProfileCatalog& catalog, const SocialLayer::Params& params) {
  const ActivityProfile& prof = catalog.get(p.activity);
  const bool circular = !(p.heading_known && prof.heading_known);
  const double yaw = circular ? 0.0 : p.pose.yaw;
  double sf = prof.sigma_front, ss = prof.sigma_side, sr = prof.sigma_rear;
  if (circular) {
    sf = ss = sr = std::max({prof.sigma_front, prof.sigma_side, prof.sigma_rear});
  } else if (params.speed_adaptive) {
    sf = std::max(sf, params.speed_gain_s * p.velocity.norm());
  }
  const double dx = x - p.pose.x, dy = y - p.pose.y;
  const double r2 = dx * dx + dy * dy;
  const double ri = std::max(0.0, params.intimate_radius);
  if (r2 <= ri * ri) {
    return static_cast<std::uint8_t>(std::clamp(params.intimate_cost, 0, int{costmap::kLethalObstacle}));
  }
  const bool ring = params.intimate_cost >= costmap::kLethalObstacle && params.robot_radius > 0.0;
  const double ring_r = ri + std::max(0.0, params.robot_radius);
  if (ring && r2 <= ring_r * ring_r) return costmap::kInscribedInflatedObstacle;
  if (prof.max_radius && r2 > *prof.max_radius * *prof.max_radius) return 0;
  if (!circular && r2 < params.personal_radius * params.personal_radius) {
    for (const auto& z : prof.cooperation_zones) {
      const double dir = yaw + z.direction;
      if (geometry::vector_in_sector(dx, dy, std::cos(dir), std::sin(dir),
                                     std::cos(std::min(0.5 * z.width, geometry::kPi)))) {
        return 0;
      }
    }
  }
  const double amp = params.amplitude;
  const double e_cut = params.cutoff > 0.0 && params.cutoff < amp ? std::log(amp / params.cutoff)
                                                                   : std::log(amp / 0.5);
  const bool front = std::cos(yaw) * dx + std::sin(yaw) * dy > 0.0;
  const double e = gaussian_form(yaw, front ? sf : sr, ss).exponent(dx, dy);
  if (e >= e_cut) return 0;
  return static_cast<std::uint8_t>(std::min(amp * std::exp(-e), double{costmap::kMaxNonObstacle}));
}
}  // namespace

std::uint8_t social_cost_at(double x, double y, const std::vector<costmap::TrackedPerson>& people,
                            const ProfileCatalog& catalog, const SocialLayer::Params& params,
                            const costmap::Costmap2D* occluders) {
  const bool occlude = params.line_of_sight && occluders != nullptr;
  std::uint8_t best = 0;
  for (const auto& p : people) {
    const std::uint8_t c = person_cost(x, y, p, catalog, params);
    if (c <= best) continue;
    if (occlude && !costmap::line_of_sight(*occluders, p.pose.position(), geometry::Vec2(x, y))) continue;
    best = c;
  }
  return best;
}

}  // namespace proxnav::proxemics
