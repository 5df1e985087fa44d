// Reads a layered costmap description (Nav2-like layout) from YAML into proxemics::CostmapConfig.
// Used by the scenario loader (`costmap:` section) and by render configs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "proxnav/proxemics/costmap_config.hpp"

namespace proxnav::io {

/// `node` is a mapping like
///   plugins: [static_layer, obstacle_layer, people_filter, inflation_layer, social_layer]
///   static_layer:   {plugin: static}
///   obstacle_layer: {plugin: obstacle, raytrace_range: 6.0, ...}
///   people_filter:  {plugin: people_filter, filter_radius: 0.45}
///   inflation_layer: {plugin: inflation, inflation_radius: 0.55, cost_scaling_factor: 3.0}
///   social_layer:   {plugin: social, intimate_radius: 0.45, ...}
/// `plugins` absent: CostmapConfig::defaults(), with any block named like a default layer applied
/// on top. Every block may have `enabled: false`. Null/absent node gives defaults().
/// `file` and `key_path` (e.g. "costmap") locate errors: LoadError with line/column and the key
/// path as written in the file ("costmap.social_layer.amplitude: at most 254").
/// `robot_radius` is where the layers' robot-size parameters start (a scenario passes its
/// robot's radius; a block's own obstacle robot_radius, inflation inscribed_radius or social
/// robot_radius wins).
proxemics::CostmapConfig parse_costmap_config(const YAML::Node& node, const std::string& file,
                                              const std::string& key_path, double robot_radius = 0.22);

/// The same from YAML text whose root mapping is the costmap block (an empty document gives
/// defaults()); syntax errors and excessive nesting are LoadErrors located in `file`.
proxemics::CostmapConfig parse_costmap_config_text(const std::string& text, const std::string& file);

/// Parses the keys of a social layer block (intimate_radius, personal_radius, robot_radius,
/// intimate_cost, amplitude, cutoff, speed_adaptive, speed_gain_s, combine) over `defaults`.
/// `key_path` is where the block is in `file` (costmap.social_layer): errors name its keys by it.
proxemics::SocialLayer::Params parse_social_params(const YAML::Node& node, const std::string& file,
                                                   const std::string& key_path,
                                                   proxemics::SocialLayer::Params defaults = {});

/// Parses `filter_radius` of a people filter block at `key_path` in `file`.
proxemics::PeopleFilterLayer::Params parse_people_filter_params(const YAML::Node& node, const std::string& file,
                                                                const std::string& key_path);

}  // namespace proxnav::io
