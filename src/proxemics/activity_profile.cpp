#include "proxnav/proxemics/activity_profile.hpp"

#include <cmath>

#include "proxnav/geometry/angles.hpp"

namespace proxnav::proxemics {

std::string validate(const ActivityProfile& p) {
  auto bad_sigma = [](double s) { return !std::isfinite(s) || s <= 0.0 || s > 100.0; };
  if (bad_sigma(p.sigma_front)) return "sigma_front must be in (0, 100] m";
  if (bad_sigma(p.sigma_side)) return "sigma_side must be in (0, 100] m";
  if (bad_sigma(p.sigma_rear)) return "sigma_rear must be in (0, 100] m";
  if (p.cooperation_zones.size() > kMaxCooperationZones) {
    return "at most " + std::to_string(kMaxCooperationZones) + " cooperation zones";
  }
  for (const auto& z : p.cooperation_zones) {
    if (!std::isfinite(z.direction)) return "cooperation zone direction must be finite";
    if (!std::isfinite(z.width) || z.width <= 0.0 || z.width > 2.0 * geometry::kPi + 1e-9) {
      return "cooperation zone width must be in (0, 2*pi] rad";
    }
  }
  if (p.max_radius && (!std::isfinite(*p.max_radius) || *p.max_radius <= 0.0)) {
    return "max_radius must be > 0 m";
  }
  return {};
}

}  // namespace proxnav::proxemics
