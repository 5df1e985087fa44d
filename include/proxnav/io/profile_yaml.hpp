// proxnav's own activity-profile file (sigma in metres): reading into and writing a ProfileCatalog.
// The format is documented below and in the README ("Profile files").
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "proxnav/proxemics/profile_catalog.hpp"

namespace proxnav::io {

/// Format (every key optional; a profile named like one in `base` starts from it, a new one from
/// ProfileCatalog::builtin_default()):
///   profiles:
///     reading:
///       sigma_front: 0.6        # [m] Gaussian sigma in front (NOT the reference's var = 2 sigma)
///       sigma_side: 0.8         # [m]
///       sigma_rear: 0.6         # [m]
///       heading_known: true     # false: circular zone with the largest sigma
///       max_radius: 1.2         # [m] clip; null or absent: no clip
///       cooperation_zones:      # 0..4 sectors relative to the heading [rad]
///         - {direction: 0.0, width: 0.7853}
///     cooking: {sigma_side: 1.2}  # override one value of a built-in
/// Unknown keys and bad values throw LoadError with line and column.
proxemics::ProfileCatalog parse_profiles(const YAML::Node& root, const std::string& file,
                                         proxemics::ProfileCatalog base = proxemics::ProfileCatalog::builtin());
/// Parses one profile mapping over `start` (its name is kept).
proxemics::ActivityProfile parse_profile(const YAML::Node& node, const std::string& file,
                                         proxemics::ActivityProfile start);
/// Reads a profile file (the text form of parse_profiles).
proxemics::ProfileCatalog load_profiles(const std::filesystem::path& path,
                                        proxemics::ProfileCatalog base = proxemics::ProfileCatalog::builtin());
proxemics::ProfileCatalog parse_profiles_text(const std::string& text, const std::string& file,
                                              proxemics::ProfileCatalog base = proxemics::ProfileCatalog::builtin());
/// The catalog in the same format (loading it back gives an equal catalog).
std::string profiles_to_yaml(const proxemics::ProfileCatalog& catalog);

}  // namespace proxnav::io
