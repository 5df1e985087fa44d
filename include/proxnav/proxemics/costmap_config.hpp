// CostmapConfig: typed description of a whole layered costmap (layer names, order, parameters).
// build_costmap() turns it into a LayeredCostmap; io/costmap_config_yaml.hpp reads it from YAML.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/proxemics/people_filter_layer.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"
#include "proxnav/proxemics/social_layer.hpp"

namespace proxnav::proxemics {

/// The static layer takes the map given to build_costmap (the scenario's map).
struct StaticLayerConfig {
  costmap::StaticLayer::Params params;
};

struct LayerConfig {
  std::string name;
  bool enabled = true;
  std::variant<StaticLayerConfig, costmap::ObstacleLayer::Params, PeopleFilterLayer::Params,
               costmap::InflationLayer::Params, SocialLayer::Params>
      params;
  /// "static", "obstacle", "people_filter", "inflation" or "social".
  std::string type() const;
};

/// A layer of `type` ("static", "obstacle", "people_filter", "inflation", otherwise "social")
/// with its default parameters, its robot-size parameters (obstacle robot_radius, inflation
/// inscribed_radius, social robot_radius) set to `robot_radius`, as Nav2 takes them from the
/// footprint.
LayerConfig default_layer(const std::string& name, const std::string& type, double robot_radius = 0.22);

struct CostmapConfig {
  std::vector<LayerConfig> layers;
  /// static_layer -> obstacle_layer -> people_filter -> inflation_layer -> social_layer,
  /// every layer with its default parameters (SPEC §2, the paper's order), sized for a robot of
  /// `robot_radius` (default_layer).
  static CostmapConfig defaults(double robot_radius = 0.22);
  /// First layer with this name, or nullptr.
  LayerConfig* find(const std::string& name);
  const LayerConfig* find(const std::string& name) const;
  /// The parameters of every social layer, in order (to change a setting on all of them).
  std::vector<SocialLayer::Params*> social_params();
};

/// Builds the layered costmap: the master takes static_map's geometry (size, resolution, origin;
/// default value free); the static layer copies static_map; social layers get a copy of `catalog`.
/// Disabled layers are added but disabled.
std::unique_ptr<costmap::LayeredCostmap> build_costmap(const CostmapConfig& config,
                                                       const costmap::Costmap2D& static_map,
                                                       const ProfileCatalog& catalog);

}  // namespace proxnav::proxemics
