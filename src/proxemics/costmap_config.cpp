#include "proxnav/proxemics/costmap_config.hpp"

#include <memory>

namespace proxnav::proxemics {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

std::string LayerConfig::type() const {
  return std::visit(Overloaded{[](const StaticLayerConfig&) { return std::string("static"); },
                               [](const costmap::ObstacleLayer::Params&) { return std::string("obstacle"); },
                               [](const PeopleFilterLayer::Params&) { return std::string("people_filter"); },
                               [](const costmap::InflationLayer::Params&) { return std::string("inflation"); },
                               [](const SocialLayer::Params&) { return std::string("social"); }},
                    params);
}

LayerConfig default_layer(const std::string& name, const std::string& type, double robot_radius) {
  if (type == "static") return {name, true, StaticLayerConfig{}};
  if (type == "obstacle") {
    costmap::ObstacleLayer::Params p;
    p.robot_radius = robot_radius;
    return {name, true, p};
  }
  if (type == "people_filter") return {name, true, PeopleFilterLayer::Params{}};
  if (type == "inflation") {
    costmap::InflationLayer::Params p;
    p.inscribed_radius = robot_radius;
    return {name, true, p};
  }
  SocialLayer::Params p;
  p.robot_radius = robot_radius;
  return {name, true, p};
}

CostmapConfig CostmapConfig::defaults(double robot_radius) {
  CostmapConfig c;
  c.layers.push_back(default_layer("static_layer", "static", robot_radius));
  c.layers.push_back(default_layer("obstacle_layer", "obstacle", robot_radius));
  c.layers.push_back(default_layer("people_filter", "people_filter", robot_radius));
  c.layers.push_back(default_layer("inflation_layer", "inflation", robot_radius));
  c.layers.push_back(default_layer("social_layer", "social", robot_radius));
  return c;
}

LayerConfig* CostmapConfig::find(const std::string& name) {
  for (auto& l : layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

const LayerConfig* CostmapConfig::find(const std::string& name) const {
  for (const auto& l : layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

std::vector<SocialLayer::Params*> CostmapConfig::social_params() {
  std::vector<SocialLayer::Params*> out;
  for (auto& l : layers) {
    if (auto* p = std::get_if<SocialLayer::Params>(&l.params)) out.push_back(p);
  }
  return out;
}

std::unique_ptr<costmap::LayeredCostmap> build_costmap(const CostmapConfig& config,
                                                       const costmap::Costmap2D& static_map,
                                                       const ProfileCatalog& catalog) {
  auto lc = std::make_unique<costmap::LayeredCostmap>(
      costmap::Costmap2D(static_map.size_x(), static_map.size_y(), static_map.resolution(),
                         static_map.origin_x(), static_map.origin_y(), costmap::kFreeSpace));
  // What the social layers' line_of_sight option treats as walls (shared, read only).
  const auto occluders = std::make_shared<const costmap::Costmap2D>(static_map);
  for (const auto& lcfg : config.layers) {
    std::unique_ptr<costmap::Layer> layer = std::visit(
        Overloaded{
            [&](const StaticLayerConfig& p) -> std::unique_ptr<costmap::Layer> {
              return std::make_unique<costmap::StaticLayer>(lcfg.name, static_map, p.params);
            },
            [&](const costmap::ObstacleLayer::Params& p) -> std::unique_ptr<costmap::Layer> {
              return std::make_unique<costmap::ObstacleLayer>(lcfg.name, p);
            },
            [&](const PeopleFilterLayer::Params& p) -> std::unique_ptr<costmap::Layer> {
              return std::make_unique<PeopleFilterLayer>(lcfg.name, p);
            },
            [&](const costmap::InflationLayer::Params& p) -> std::unique_ptr<costmap::Layer> {
              return std::make_unique<costmap::InflationLayer>(lcfg.name, p);
            },
            [&](const SocialLayer::Params& p) -> std::unique_ptr<costmap::Layer> {
              auto social = std::make_unique<SocialLayer>(lcfg.name, p, catalog);
              social->set_occluders(occluders);
              return social;
            }},
        lcfg.params);
    layer->set_enabled(lcfg.enabled);
    lc->add_layer(std::move(layer));
  }
  return lc;
}

}  // namespace proxnav::proxemics
