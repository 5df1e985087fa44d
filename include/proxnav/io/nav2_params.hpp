// Import of a Nav2 params file's social layer block (the reference implementation's parameters).
// Converts var -> sigma = var / 2 and clips every zone at personal_z_radius, reproducing its zones.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "proxnav/proxemics/profile_catalog.hpp"
#include "proxnav/proxemics/social_layer.hpp"

namespace proxnav::io {

/// What the social layer block says.
struct Nav2SocialParams {
  proxemics::ProfileCatalog catalog;  ///< one profile per action name, plus "default"
  double intimate_radius = 0.32;      ///< intimate_z_radius [m] (the reference's default)
  double personal_radius = 0.7;       ///< personal_z_radius [m] (the reference's default)
  bool orientation_info = false;      ///< false: every zone circular (the reference's default)
  std::string key_path;               ///< where the block was found, e.g. "a.b.social_layer"
};

/// Reads the block at `key_path` (dot-separated), or, when key_path is empty, the first mapping
/// (depth first, document order) that has an `action_names` key and that Nav2 would load,
/// wherever it sits in a full Nav2 file (e.g. global_costmap.global_costmap.ros__parameters.
/// social_layer): a block whose `enabled` is false, or that the `plugins` list beside it leaves
/// out, is passed over.
/// Keys, with the reference's declared defaults: intimate_z_radius (0.32), personal_z_radius
/// (0.7), orientation_info (false), action_names [list], and per action a mapping with var_h,
/// var_s, var_r (0.9 / 0.9 / 1.2, or 1.2 all when orientation_info is false; each in (0, 200]),
/// n_activity_zones (0..2), activity_zone_alpha (in [0, 2 pi]), activity_zone_phi [rad]. Numbers
/// and bools must be plain scalars, as ROS 2 reads them (a quoted "0.3" is a string parameter).
/// Cooperation zones:
///   n = 1: one sector {phi, alpha} (alpha > 0);
///   n = 2 (the reference's escort: two cost lobes of fixed width, front and back at phi = pi/2,
///   turned by phi - pi/2; alpha is not read there, and a non-zero one is refused): the free
///   gaps {phi, pi/2} and {phi + pi, pi/2}, at the sides for the bundled phi = 1.5707.
/// sigma = var / 2 for every axis; max_radius = personal_z_radius. Throws LoadError, also when
/// `key_path` leads to no key ("key path not found (a has no key 'b')") or to a mapping without
/// `action_names` (located there, with the path of the file's block if it has one).
Nav2SocialParams parse_nav2_social(const YAML::Node& root, const std::string& file,
                                   const std::string& key_path = "");
Nav2SocialParams load_nav2_social(const std::filesystem::path& path, const std::string& key_path = "");
Nav2SocialParams parse_nav2_social_text(const std::string& text, const std::string& file,
                                        const std::string& key_path = "");

/// `base` with the imported intimate and personal radii.
proxemics::SocialLayer::Params apply_to(const Nav2SocialParams& nav2,
                                        proxemics::SocialLayer::Params base = {});

}  // namespace proxnav::io
