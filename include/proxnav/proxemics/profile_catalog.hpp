// ProfileCatalog: the activity profiles in effect, by name, with the SPEC §3 profiles built in.
// Profiles and their parameters can be changed at run time; version() counts changes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "proxnav/proxemics/activity_profile.hpp"

namespace proxnav::proxemics {

/// Outcome of a catalog change: ok, or the reason it was refused (catalog unchanged).
struct CatalogResult {
  bool ok = true;
  std::string reason;
  explicit operator bool() const { return ok; }
};

class ProfileCatalog {
 public:
  /// Empty catalog (lookups of unknown names then fall back to builtin_default()).
  ProfileCatalog() = default;
  /// cooking, running, standing, bathroom, approaching, following, escorting, default, concentric.
  static ProfileCatalog builtin();
  /// The reference code's fallback: sigma 0.45 / 0.45 / 0.6 m, no zones.
  static ActivityProfile builtin_default();

  /// Profile by exact name, or nullptr.
  const ActivityProfile* find(std::string_view name) const;
  /// Profile by name; unknown names give the "default" profile (or builtin_default()).
  const ActivityProfile& get(std::string_view name) const;
  bool contains(std::string_view name) const { return find(name) != nullptr; }

  /// Inserts or replaces a profile (validated; name must be non-empty).
  CatalogResult set(ActivityProfile p);
  /// Changes one numeric parameter: sigma_front, sigma_side, sigma_rear, max_radius (<= 0 removes
  /// the clip), heading_known (0/1), zone<i>.direction, zone<i>.width.
  CatalogResult set_parameter(std::string_view profile, std::string_view key, double value);
  /// Removes a profile; false when absent.
  bool erase(std::string_view name);

  /// Profiles in insertion order.
  const std::vector<ActivityProfile>& profiles() const { return profiles_; }
  std::vector<std::string> names() const;
  /// Increases on every successful change (layers use it to know they must redraw).
  std::uint64_t version() const { return version_; }

 private:
  std::vector<ActivityProfile> profiles_;
  std::uint64_t version_ = 0;
};

}  // namespace proxnav::proxemics
