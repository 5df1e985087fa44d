#include "proxnav/io/costmap_config_yaml.hpp"

#include <map>
#include <set>
#include <sstream>

#include "proxnav/common/load_error.hpp"
#include "social_yaml_util.hpp"
#include "yaml_text.hpp"

namespace proxnav::io {

using namespace social_yaml;
using proxemics::CostmapConfig;
using proxemics::LayerConfig;

namespace {

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

costmap::CombineMode to_combine(const YAML::Node& n, const std::string& file, const std::string& key) {
  const auto s = to_string(n, file, key);
  if (auto m = costmap::combine_mode_from_string(s)) return *m;
  // Nav2 also writes combination_method as an integer: 0 overwrite, 1 max, 2 max without unknown.
  if (s == "0") return costmap::CombineMode::kOverwrite;
  if (s == "1") return costmap::CombineMode::kMax;
  if (s == "2") return costmap::CombineMode::kMaxWithoutUnknownOverwrite;
  fail(n, file, key + ": expected overwrite|true_overwrite|max|max_without_unknown_overwrite|addition");
}

/// Calls `f(key, value)` for each key except plugin/enabled; unknown keys are rejected by f.
template <class F>
void each_param(const YAML::Node& block, F&& f) {
  if (!block || block.IsNull()) return;
  for (const auto& kv : block) {
    const std::string k = kv.first.Scalar();
    if (k == "plugin" || k == "enabled") continue;
    f(kv.first, k, kv.second);
  }
}

[[noreturn]] void unknown(const YAML::Node& key_node, const std::string& file, const std::string& path,
                          const std::string& key, const char* allowed) {
  fail(key_node, file, path + ": unknown key '" + key + "' (" + allowed + ")");
}

void parse_static(const YAML::Node& b, const std::string& file, const std::string& path,
                  proxemics::StaticLayerConfig& p) {
  each_param(b, [&](const YAML::Node& kn, const std::string& k, const YAML::Node& v) {
    if (k == "use_maximum") p.params.use_maximum = to_bool(v, file, path + "." + k);
    else if (k == "map_subscribe_transient_local" || k == "map_topic") {}  // Nav2 keys, meaningless here
    else unknown(kn, file, path, k, "use_maximum");
  });
}

/// Keys Nav2 defines for an observation source that only wire a ROS topic or filter 3-D points;
/// proxnav's laser is simulated in the plane, so they are accepted and have no effect.
constexpr const char* kSourceWiringKeys[] = {"topic", "data_type", "marking", "clearing", "sensor_frame",
                                             "expected_update_rate", "observation_persistence", "inf_is_valid",
                                             "clear_after_reading", "max_obstacle_height", "min_obstacle_height"};
constexpr const char* kRangeKeys[] = {"obstacle_max_range", "obstacle_min_range", "raytrace_max_range",
                                      "raytrace_min_range"};

bool is_one_of(const std::string& k, const auto& list) {
  for (const char* s : list)
    if (k == s) return true;
  return false;
}

/// The whitespace-separated names of `observation_sources` (Nav2 writes "scan" or "scan bump").
std::set<std::string> source_names(const YAML::Node& b, const std::string& file, const std::string& path) {
  std::set<std::string> out;
  if (!b || !b.IsMap() || !b["observation_sources"]) return out;
  std::istringstream in(to_string(b["observation_sources"], file, path + ".observation_sources"));
  for (std::string name; in >> name;) out.insert(name);
  return out;
}

void parse_obstacle(const YAML::Node& b, const std::string& file, const std::string& path,
                    costmap::ObstacleLayer::Params& p) {
  const std::set<std::string> sources = source_names(b, file, path);
  // Nav2 sets the ranges per observation source; proxnav's simulated laser is one source, so a
  // range may be given once, or several times with one value (at the layer or in any source).
  struct Given {
    double value;
    std::string key;
  };
  std::map<std::string, Given> given;
  auto range = [&](const std::string& k, const YAML::Node& v, const std::string& key) {
    double* out = k == "obstacle_max_range"   ? &p.obstacle_max_range
                  : k == "obstacle_min_range" ? &p.obstacle_min_range
                  : k == "raytrace_max_range" ? &p.raytrace_max_range
                                              : &p.raytrace_min_range;
    const double d = to_double(v, file, key);
    if (d < 0.0) fail(v, file, key + ": must be >= 0 m");
    if (const auto it = given.find(k); it != given.end() && it->second.value != d)
      fail(v, file, key + ": " + (std::ostringstream() << d).str() + " differs from " + it->second.key + " (" +
                        (std::ostringstream() << it->second.value).str() +
                        "); proxnav's simulated laser is one observation source, with one value of each range");
    given.insert({k, {d, key}});
    *out = d;
  };
  each_param(b, [&](const YAML::Node& kn, const std::string& k, const YAML::Node& v) {
    const std::string key = path + "." + k;
    if (is_one_of(k, kRangeKeys)) range(k, v, key);
    else if (k == "robot_radius") {
      p.robot_radius = to_double(v, file, key);
      if (p.robot_radius < 0.0) fail(v, file, key + ": must be >= 0 m");
      if (p.robot_radius > 50.0) fail(v, file, key + ": at most 50 m");
    }
    else if (k == "combination_method") p.combination_method = to_combine(v, file, key);
    else if (k == "footprint_clearing_enabled") p.footprint_clearing_enabled = to_bool(v, file, key);
    else if (k == "track_unknown_space") p.track_unknown_space = to_bool(v, file, key);
    else if (k == "observation_sources" || k == "max_obstacle_height") {}  // Nav2 wiring
    else if (sources.count(k)) {
      // An observation source: its ranges are the layer's, its wiring keys mean nothing here.
      if (v.IsNull()) return;
      if (!v.IsMap()) fail(v, file, key + ": expected a mapping (an observation source's parameters)");
      for (const auto& skv : v) {
        const std::string sk = skv.first.Scalar();
        if (is_one_of(sk, kRangeKeys)) range(sk, skv.second, key + "." + sk);
        else if (!is_one_of(sk, kSourceWiringKeys))
          unknown(skv.first, file, key, sk,
                  "obstacle_max_range|obstacle_min_range|raytrace_max_range|raytrace_min_range, or Nav2's "
                  "topic|data_type|marking|clearing|sensor_frame|expected_update_rate|observation_persistence|"
                  "inf_is_valid|clear_after_reading|max_obstacle_height|min_obstacle_height, which are ignored");
      }
    } else {
      unknown(kn, file, path, k,
              "obstacle_max_range|obstacle_min_range|raytrace_max_range|raytrace_min_range|"
              "combination_method|footprint_clearing_enabled|robot_radius|track_unknown_space|"
              "observation_sources|max_obstacle_height, or a source named in observation_sources");
    }
  });
}

void parse_inflation(const YAML::Node& b, const std::string& file, const std::string& path,
                     costmap::InflationLayer::Params& p) {
  each_param(b, [&](const YAML::Node& kn, const std::string& k, const YAML::Node& v) {
    const std::string key = path + "." + k;
    if (k == "inflation_radius") p.inflation_radius = to_double(v, file, key);
    else if (k == "cost_scaling_factor") p.cost_scaling_factor = to_double(v, file, key);
    else if (k == "inscribed_radius") p.inscribed_radius = to_double(v, file, key);
    else if (k == "inflate_unknown") p.inflate_unknown = to_bool(v, file, key);
    else if (k == "inflate_around_unknown") p.inflate_around_unknown = to_bool(v, file, key);
    else unknown(kn, file, path, k,
                 "inflation_radius|cost_scaling_factor|inscribed_radius|inflate_unknown|inflate_around_unknown");
    if ((k == "inflation_radius" || k == "inscribed_radius") && p.inflation_radius < 0.0) {
      fail(v, file, key + ": must be >= 0 m");
    }
    if (k == "inscribed_radius" && p.inscribed_radius < 0.0) fail(v, file, key + ": must be >= 0 m");
    if (k == "cost_scaling_factor" && p.cost_scaling_factor < 0.0) fail(v, file, key + ": must be >= 0");
  });
  if (p.inflation_radius > 100.0) fail(b, file, path + ".inflation_radius: at most 100 m");
}

/// Fills `cfg.params` from a block; the block's `plugin` (if any) must match the variant's type.
/// `path` is the block's key path in the file (costmap.social_layer), which errors name.
void apply_block(LayerConfig& cfg, const YAML::Node& b, const std::string& file, const std::string& path) {
  if (b && !b.IsNull() && !b.IsMap()) fail(b, file, path + ": expected a mapping of parameters");
  if (b && b.IsMap() && b["enabled"]) cfg.enabled = to_bool(b["enabled"], file, path + ".enabled");
  if (auto* s = std::get_if<proxemics::StaticLayerConfig>(&cfg.params)) parse_static(b, file, path, *s);
  else if (auto* o = std::get_if<costmap::ObstacleLayer::Params>(&cfg.params)) parse_obstacle(b, file, path, *o);
  else if (auto* f = std::get_if<proxemics::PeopleFilterLayer::Params>(&cfg.params)) *f = parse_people_filter_params(b, file, path);
  else if (auto* i = std::get_if<costmap::InflationLayer::Params>(&cfg.params)) parse_inflation(b, file, path, *i);
  else if (auto* p = std::get_if<proxemics::SocialLayer::Params>(&cfg.params)) *p = parse_social_params(b, file, path, *p);
}

/// Maps a `plugin:` value (ours, or a Nav2 class name) to a layer type.
std::string plugin_type(const std::string& plugin) {
  const auto pos = plugin.rfind("::");
  const std::string base = pos == std::string::npos ? plugin : plugin.substr(pos + 2);
  if (base == "static" || base == "StaticLayer") return "static";
  if (base == "obstacle" || base == "ObstacleLayer") return "obstacle";
  if (base == "people_filter" || base == "PeopleFilterLayer") return "people_filter";
  if (base == "inflation" || base == "InflationLayer") return "inflation";
  if (base == "social" || base == "SocialLayer") return "social";
  return {};
}

/// Keys of a Nav2 costmap's own parameters (costmap_2d_ros), beside its plugins: a Nav2 block
/// pasted as a costmap holds them. proxnav's grid follows the map or the area, its robot the
/// scenario's robot, so they are refused with that said rather than taken for layer names.
constexpr const char* kNav2CostmapKeys[] = {
    "robot_radius", "footprint", "footprint_padding", "resolution", "width", "height", "origin_x", "origin_y",
    "update_frequency", "publish_frequency", "global_frame", "robot_base_frame", "rolling_window",
    "track_unknown_space", "always_send_full_costmap", "transform_tolerance", "lethal_cost_threshold",
    "unknown_cost_value", "trinary_costmap", "use_maximum", "map_topic", "filters", "use_sim_time"};

[[noreturn]] void nav2_costmap_key(const YAML::Node& key_node, const std::string& file, const std::string& path) {
  fail(key_node, file, path + ": a Nav2 costmap parameter proxnav does not read here (the grid follows the map "
                              "or the area, and the robot's size is robot.radius in the scenario)");
}

}  // namespace

proxemics::SocialLayer::Params parse_social_params(const YAML::Node& b, const std::string& file,
                                                   const std::string& path, proxemics::SocialLayer::Params p) {
  each_param(b, [&](const YAML::Node& kn, const std::string& k, const YAML::Node& v) {
    const std::string key = join(path, k);
    auto nonneg = [&](double& out) {
      out = to_double(v, file, key);
      if (out < 0.0) fail(v, file, key + ": must be >= 0");
    };
    if (k == "intimate_radius" || k == "intimate_z_radius") nonneg(p.intimate_radius);
    else if (k == "personal_radius" || k == "personal_z_radius") nonneg(p.personal_radius);
    else if (k == "robot_radius") nonneg(p.robot_radius);
    else if (k == "amplitude") nonneg(p.amplitude);
    else if (k == "cutoff") nonneg(p.cutoff);
    else if (k == "speed_gain_s") nonneg(p.speed_gain_s);
    else if (k == "speed_adaptive") p.speed_adaptive = to_bool(v, file, key);
    else if (k == "line_of_sight") p.line_of_sight = to_bool(v, file, key);
    else if (k == "combine" || k == "combination_method") p.combine = to_combine(v, file, key);
    else if (k == "intimate_cost") {
      p.intimate_cost = to_int(v, file, key);
      if (p.intimate_cost < 1 || p.intimate_cost > 254) fail(v, file, key + ": expected 1..254 (252 = reference)");
    } else {
      unknown(kn, file, path, k,
              "intimate_radius|personal_radius|robot_radius|intimate_cost|amplitude|cutoff|"
              "speed_adaptive|speed_gain_s|combine|line_of_sight");
    }
  });
  if (p.amplitude > 254.0) fail(b, file, join(path, "amplitude") + ": at most 254");
  if (p.intimate_radius > 50.0 || p.personal_radius > 50.0 || p.robot_radius > 50.0)
    fail(b, file, path + ": radii at most 50 m");
  // Both drew nothing without a word: a cutoff at or above the amplitude leaves every cell out,
  // and a personal zone inside the intimate disc has no personal band.
  if (p.cutoff >= p.amplitude)
    fail(b, file, join(path, "cutoff") + ": must be below amplitude (" + (std::ostringstream() << p.cutoff).str() +
                      " >= " + (std::ostringstream() << p.amplitude).str() + ": no zone would be drawn)");
  if (p.personal_radius <= p.intimate_radius)
    fail(b, file, path + ": personal_radius must be greater than intimate_radius");
  return p;
}

proxemics::PeopleFilterLayer::Params parse_people_filter_params(const YAML::Node& b, const std::string& file,
                                                                const std::string& path) {
  proxemics::PeopleFilterLayer::Params p;
  each_param(b, [&](const YAML::Node& kn, const std::string& k, const YAML::Node& v) {
    if (k == "filter_radius") {
      p.filter_radius = to_double(v, file, join(path, k));
      if (p.filter_radius < 0.0 || p.filter_radius > 50.0) fail(v, file, join(path, k) + ": expected 0..50 m");
    } else {
      unknown(kn, file, path, k, "filter_radius");
    }
  });
  return p;
}

CostmapConfig parse_costmap_config(const YAML::Node& node, const std::string& file,
                                   const std::string& key_path, double robot_radius) {
  CostmapConfig cfg = CostmapConfig::defaults(robot_radius);
  if (!node || node.IsNull()) return cfg;
  if (!node.IsMap()) fail(node, file, (key_path.empty() ? "" : key_path + ": ") + "expected a mapping");
  const YAML::Node plugins = node["plugins"];
  if (!plugins) {
    // Defaults, with blocks named like the default layers applied on top.
    for (const auto& kv : node) {
      const std::string k = kv.first.Scalar();
      LayerConfig* l = cfg.find(k);
      if (!l && is_one_of(k, kNav2CostmapKeys)) nav2_costmap_key(kv.first, file, join(key_path, k));
      if (!l) {
        fail(kv.first, file, (key_path.empty() ? "" : key_path + ": ") + "unknown key '" + k +
                                 "' (plugins|static_layer|obstacle_layer|people_filter|inflation_layer|social_layer)");
      }
      const std::string path = join(key_path, k);
      if (kv.second.IsMap() && kv.second["plugin"]) {
        const auto t = plugin_type(to_string(kv.second["plugin"], file, path + ".plugin"));
        if (t != l->type()) fail(kv.second["plugin"], file, path + ".plugin: this default layer is of type " + l->type());
      }
      apply_block(*l, kv.second, file, path);
    }
    return cfg;
  }
  const std::string plugins_path = join(key_path, "plugins");
  if (!plugins.IsSequence()) fail(plugins, file, plugins_path + ": expected a list of layer names");
  if (plugins.size() > 64) fail(plugins, file, plugins_path + ": at most 64 layers");
  cfg.layers.clear();
  std::set<std::string> seen;
  for (const auto& pn : plugins) {
    const std::string name = to_string(pn, file, plugins_path + "[]");
    if (name.empty()) fail(pn, file, plugins_path + ": empty layer name");
    if (!seen.insert(name).second) fail(pn, file, plugins_path + ": layer '" + name + "' listed twice");
    const YAML::Node block = node[name];
    const std::string path = join(key_path, name);
    std::string type;
    if (block && block.IsMap() && block["plugin"]) {
      const std::string plugin = to_string(block["plugin"], file, path + ".plugin");
      type = plugin_type(plugin);
      if (type.empty()) {
        fail(block["plugin"], file, path + ".plugin: unknown plugin '" + plugin +
                                        "' (static|obstacle|people_filter|inflation|social)");
      }
    } else {
      // No block or no plugin key: the default layer of that name.
      const CostmapConfig defaults = CostmapConfig::defaults();  // find() points into it: keep it alive
      if (const LayerConfig* d = defaults.find(name)) type = d->type();
      else fail(block ? block : pn, file, path + ": missing 'plugin' (static|obstacle|people_filter|inflation|social)");
    }
    LayerConfig l = proxemics::default_layer(name, type, robot_radius);
    apply_block(l, block, file, path);
    cfg.layers.push_back(std::move(l));
  }
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    if (k == "plugins" || seen.count(k)) continue;
    if (is_one_of(k, kNav2CostmapKeys)) nav2_costmap_key(kv.first, file, join(key_path, k));
    fail(kv.first, file, join(key_path, k) + ": not listed in " + plugins_path);
  }
  return cfg;
}

CostmapConfig parse_costmap_config_text(const std::string& text, const std::string& file) {
  return parse_costmap_config(load_yaml_single_document(text, file, "a costmap configuration"), file, "");
}

}  // namespace proxnav::io
