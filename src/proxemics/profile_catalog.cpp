#include "proxnav/proxemics/profile_catalog.hpp"

#include <algorithm>
#include <charconv>

#include "proxnav/geometry/angles.hpp"

namespace proxnav::proxemics {

namespace {
using geometry::kPi;

ActivityProfile make(std::string name, double f, double s, double r,
                     std::vector<CooperationZone> zones = {}, bool heading_known = true) {
  ActivityProfile p;
  p.name = std::move(name);
  p.sigma_front = f;
  p.sigma_side = s;
  p.sigma_rear = r;
  p.cooperation_zones = std::move(zones);
  p.heading_known = heading_known;
  return p;
}
}  // namespace

ActivityProfile ProfileCatalog::builtin_default() {
  // Reference code: var_h 0.9, var_s 0.9, var_r 1.2 -> sigma = var / 2.
  return make("default", 0.45, 0.45, 0.6);
}

ProfileCatalog ProfileCatalog::builtin() {
  ProfileCatalog c;
  // Paper Fig. 2 (sigma in metres).
  c.profiles_.push_back(make("cooking", 0.5, 1.5, 0.5));
  c.profiles_.push_back(make("running", 2.0, 0.7, 0.7));
  c.profiles_.push_back(make("standing", 0.8, 1.0, 1.0));
  c.profiles_.push_back(make("bathroom", 2.5, 2.5, 2.5, {}, /*heading_known=*/false));
  // Reference YAML (var -> sigma = var / 2).
  c.profiles_.push_back(make("approaching", 0.4, 0.5, 0.5, {{0.0, 0.7853}}));
  c.profiles_.push_back(make("following", 0.5, 0.5, 0.35, {{kPi, 0.7853}}));
  // Reference escort: phi 1.5707 drew 90-degree lobes front and back -> side gaps pi/2 wide.
  c.profiles_.push_back(make("escorting", 0.5, 0.5, 0.5, {{kPi / 2, kPi / 2}, {-kPi / 2, kPi / 2}}));
  c.profiles_.push_back(builtin_default());
  // Lu et al. concentric baseline: circular, var 1.0.
  c.profiles_.push_back(make("concentric", 0.5, 0.5, 0.5));
  return c;
}

const ActivityProfile* ProfileCatalog::find(std::string_view name) const {
  for (const auto& p : profiles_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const ActivityProfile& ProfileCatalog::get(std::string_view name) const {
  if (const auto* p = find(name)) return *p;
  if (const auto* d = find("default")) return *d;
  static const ActivityProfile kFallback = builtin_default();
  return kFallback;
}

CatalogResult ProfileCatalog::set(ActivityProfile p) {
  if (p.name.empty()) return {false, "profile name must not be empty"};
  if (auto why = validate(p); !why.empty()) return {false, p.name + ": " + why};
  for (auto& q : profiles_) {
    if (q.name == p.name) {
      q = std::move(p);
      ++version_;
      return {};
    }
  }
  profiles_.push_back(std::move(p));
  ++version_;
  return {};
}

CatalogResult ProfileCatalog::set_parameter(std::string_view profile, std::string_view key,
                                            double value) {
  const ActivityProfile* cur = find(profile);
  if (!cur) return {false, "no profile named '" + std::string(profile) + "'"};
  ActivityProfile p = *cur;
  if (key == "sigma_front") {
    p.sigma_front = value;
  } else if (key == "sigma_side") {
    p.sigma_side = value;
  } else if (key == "sigma_rear") {
    p.sigma_rear = value;
  } else if (key == "max_radius") {
    if (value > 0.0) p.max_radius = value; else p.max_radius.reset();
  } else if (key == "heading_known") {
    p.heading_known = value != 0.0;
  } else if (key.starts_with("zone") && key.find('.') != std::string_view::npos) {
    const auto dot = key.find('.');
    std::size_t i = 0;
    const auto idx = key.substr(4, dot - 4);
    auto [ptr, ec] = std::from_chars(idx.data(), idx.data() + idx.size(), i);
    if (ec != std::errc{} || ptr != idx.data() + idx.size() || i >= p.cooperation_zones.size()) {
      return {false, "no cooperation zone '" + std::string(idx) + "' in profile " + p.name};
    }
    const auto field = key.substr(dot + 1);
    if (field == "direction") p.cooperation_zones[i].direction = geometry::normalize_angle(value);
    else if (field == "width") p.cooperation_zones[i].width = value;
    else return {false, "unknown zone field '" + std::string(field) + "' (direction|width)"};
  } else {
    return {false, "unknown parameter '" + std::string(key) +
                       "' (sigma_front|sigma_side|sigma_rear|max_radius|heading_known|zone<i>.direction|zone<i>.width)"};
  }
  return set(std::move(p));
}

bool ProfileCatalog::erase(std::string_view name) {
  auto it = std::find_if(profiles_.begin(), profiles_.end(),
                         [&](const ActivityProfile& p) { return p.name == name; });
  if (it == profiles_.end()) return false;
  profiles_.erase(it);
  ++version_;
  return true;
}

std::vector<std::string> ProfileCatalog::names() const {
  std::vector<std::string> out;
  out.reserve(profiles_.size());
  for (const auto& p : profiles_) out.push_back(p.name);
  return out;
}

}  // namespace proxnav::proxemics
