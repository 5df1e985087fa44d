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
  double intimate_radius = 0.45;      ///< intimate_z_radius [m]
  double personal_radius = 1.2;       ///< personal_z_radius [m]
  bool orientation_info = true;       ///< false: every zone circular
  std::string key_path;               ///< where the block was found, e.g. "a.b.social_layer"
};

/// Reads the block at `key_path` (dot-separated), or, when key_path is empty, the first mapping
/// (depth first, document order) that has an `action_names` key, wherever it sits in a full Nav2
/// file (e.g. global_costmap.global_costmap.ros__parameters.social_layer).
/// Keys: intimate_z_radius (0.45), personal_z_radius (1.2), orientation_info (true),
/// action_names [list], and per action a mapping with var_h, var_s, var_r (reference defaults
/// 0.9 / 0.9 / 1.2, or 1.2 all when orientation_info is false), n_activity_zones (0..2),
/// activity_zone_alpha, activity_zone_phi [rad]. Cooperation zones:
///   n = 1: one sector {phi, alpha};
///   n = 2 with alpha > 0: {+phi, alpha} and {-phi, alpha} (mirrored about the heading);
///   n = 2 without alpha (the reference's escort: phi is the width of the two lobes it drew
///   front and back): the side gaps {+pi/2, pi - phi} and {-pi/2, pi - phi}.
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
