#include "proxnav/io/costmap_config_yaml.hpp"

#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using proxemics::CostmapConfig;

namespace {
CostmapConfig parse(const std::string& text) {
  return io::parse_costmap_config(YAML::Load(text), "c.yaml", "costmap");
}
}  // namespace

TEST(CostmapConfigYaml, NullGivesDefaultsInThePapersOrder) {
  const auto c = io::parse_costmap_config(YAML::Node(), "c.yaml", "costmap");
  ASSERT_EQ(c.layers.size(), 5u);
  const std::vector<std::string> types = {"static", "obstacle", "people_filter", "inflation", "social"};
  const std::vector<std::string> names = {"static_layer", "obstacle_layer", "people_filter",
                                          "inflation_layer", "social_layer"};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(c.layers[i].type(), types[i]);
    EXPECT_EQ(c.layers[i].name, names[i]);
  }
}

TEST(CostmapConfigYaml, PluginsListWithParams) {
  const auto c = parse(R"(
plugins: [static_layer, obstacle_layer, people_filter, inflation_layer, social]
static_layer: {plugin: static}
obstacle_layer: {plugin: "nav2_costmap_2d::ObstacleLayer", raytrace_max_range: 4.0}
people_filter: {plugin: people_filter, filter_radius: 0.5}
inflation_layer: {plugin: inflation, inflation_radius: 0.8, cost_scaling_factor: 2.5}
social:
  plugin: social
  intimate_radius: 0.4
  intimate_cost: 252
  speed_adaptive: true
  line_of_sight: true
  combine: max_without_unknown_overwrite
  enabled: false
)");
  ASSERT_EQ(c.layers.size(), 5u);
  EXPECT_DOUBLE_EQ(std::get<costmap::ObstacleLayer::Params>(c.layers[1].params).raytrace_max_range, 4.0);
  EXPECT_DOUBLE_EQ(std::get<proxemics::PeopleFilterLayer::Params>(c.layers[2].params).filter_radius, 0.5);
  const auto& inf = std::get<costmap::InflationLayer::Params>(c.layers[3].params);
  EXPECT_DOUBLE_EQ(inf.inflation_radius, 0.8);
  EXPECT_DOUBLE_EQ(inf.cost_scaling_factor, 2.5);
  const auto& s = std::get<proxemics::SocialLayer::Params>(c.layers[4].params);
  EXPECT_EQ(c.layers[4].name, "social");
  EXPECT_FALSE(c.layers[4].enabled);
  EXPECT_DOUBLE_EQ(s.intimate_radius, 0.4);
  EXPECT_EQ(s.intimate_cost, 252);
  EXPECT_TRUE(s.speed_adaptive);
  EXPECT_TRUE(s.line_of_sight);
  EXPECT_FALSE(proxemics::SocialLayer::Params{}.line_of_sight);  // off unless asked for
  EXPECT_EQ(s.combine, costmap::CombineMode::kMaxWithoutUnknownOverwrite);
}

TEST(CostmapConfigYaml, OrderFollowsPluginsAndDefaultsNeedNoBlock) {
  const auto c = parse("plugins: [social_layer, static_layer]\n");
  ASSERT_EQ(c.layers.size(), 2u);
  EXPECT_EQ(c.layers[0].type(), "social");
  EXPECT_EQ(c.layers[1].type(), "static");
}

TEST(CostmapConfigYaml, WithoutPluginsBlocksOverrideDefaults) {
  const auto c = parse("social_layer: {cutoff: 30}\ninflation_layer: {enabled: false}\n");
  ASSERT_EQ(c.layers.size(), 5u);
  EXPECT_DOUBLE_EQ(std::get<proxemics::SocialLayer::Params>(c.find("social_layer")->params).cutoff, 30.0);
  EXPECT_FALSE(c.find("inflation_layer")->enabled);
}

TEST(CostmapConfigYaml, ErrorsHaveLines) {
  auto line_of = [](const std::string& text) {
    try {
      parse(text);
    } catch (const LoadError& e) {
      return e.line();
    }
    return -1;
  };
  EXPECT_EQ(line_of("plugins: [a]\na: {plugin: teleporter}\n"), 2);
  EXPECT_EQ(line_of("plugins: [a]\n"), 1);  // unknown name without plugin
  EXPECT_EQ(line_of("plugins: [social_layer]\nsocial_layer:\n  plugin: social\n  cutof: 3\n"), 4);
  EXPECT_EQ(line_of("plugins: [social_layer]\nsocial_layer:\n  intimate_radius: near\n"), 3);
  EXPECT_EQ(line_of("plugins: [static_layer, static_layer]\n"), 1);
  EXPECT_EQ(line_of("plugins: [static_layer]\nsocial_layer: {}\n"), 2);  // block not in plugins
  EXPECT_EQ(line_of("socail_layer: {}\n"), 1);
  EXPECT_EQ(line_of("plugins: [social_layer]\nsocial_layer: {intimate_cost: 300}\n"), 2);
}

// The text entry point (used by the fuzz target): the root is the block; YAML errors are
// LoadErrors located in the file like every other loader's.
TEST(CostmapConfigYaml, FromTextWithLocatedErrors) {
  EXPECT_EQ(io::parse_costmap_config_text("", "c.yaml").layers.size(), 5u);  // defaults
  const auto c = io::parse_costmap_config_text("inflation_layer: {inflation_radius: 0.8}\n", "c.yaml");
  ASSERT_NE(c.find("inflation_layer"), nullptr);
  EXPECT_DOUBLE_EQ(std::get<costmap::InflationLayer::Params>(c.find("inflation_layer")->params).inflation_radius, 0.8);
  auto what_of = [](const std::string& text) {
    return proxnav::testing::load_error_of([&] { io::parse_costmap_config_text(text, "c.yaml"); });
  };
  EXPECT_EQ(what_of("plugins: [a\n"), "c.yaml:2:1: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(what_of("inflation_layer: {inflation_radius: 500}\n").rfind("c.yaml:1:", 0), 0u);
  EXPECT_EQ(what_of("social_layer:\n  line_of_sight: walls\n"),
            "c.yaml:2:18: social_layer.line_of_sight: expected true or false, got 'walls'");
}

// Errors name a layer's keys by their path in the file, the layer's own name included: every
// social layer was "social.KEY" and every people filter "people_filter.KEY", whatever its name,
// and the other layers' keys lacked the block's own path (costmap).
TEST(CostmapConfigYaml, KeyPathsAreTheFilesOwn) {
  auto what_of = [](const std::string& text) {
    try {
      parse(text);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(what_of("social_layer: {amplitude: 300}\n"), "c.yaml:1:15: costmap.social_layer.amplitude: at most 254");
  EXPECT_EQ(what_of("plugins: [zones]\nzones: {plugin: social, cutoff: -1}\n"),
            "c.yaml:2:33: costmap.zones.cutoff: must be >= 0");
  EXPECT_EQ(what_of("plugins: [zones]\nzones: {plugin: social, intimate_radius: 2, personal_radius: 1}\n"),
            "c.yaml:2:8: costmap.zones: personal_radius must be greater than intimate_radius");
  EXPECT_EQ(what_of("plugins: [zones]\nzones: {plugin: social, cutof: 3}\n"),
            "c.yaml:2:25: costmap.zones: unknown key 'cutof' (intimate_radius|personal_radius|robot_radius|"
            "intimate_cost|amplitude|cutoff|speed_adaptive|speed_gain_s|combine|line_of_sight)");
  EXPECT_EQ(what_of("plugins: [pf]\npf: {plugin: people_filter, filter_radius: 60}\n"),
            "c.yaml:2:44: costmap.pf.filter_radius: expected 0..50 m");
  EXPECT_EQ(what_of("inflation_layer: {inflation_radius: -1}\n"),
            "c.yaml:1:37: costmap.inflation_layer.inflation_radius: must be >= 0 m");
  EXPECT_EQ(what_of("plugins: [a]\na: {plugin: teleporter}\n"),
            "c.yaml:2:13: costmap.a.plugin: unknown plugin 'teleporter' (static|obstacle|people_filter|inflation|social)");
  EXPECT_EQ(what_of("plugins: [static_layer]\nsocial_layer: {}\n"),
            "c.yaml:2:1: costmap.social_layer: not listed in costmap.plugins");
  EXPECT_EQ(what_of("plugins: 3\n"), "c.yaml:1:10: costmap.plugins: expected a list of layer names");
  EXPECT_EQ(what_of("3\n"), "c.yaml:1:1: costmap: expected a mapping");  // was "costmap.: ..."
}

// Nav2 sets the obstacle layer's ranges per observation source (scan: {obstacle_max_range: ...});
// the source block was dropped without a word, so a Nav2 file's 2.5 m marking range became 5.5 m
// and a typo in it passed.
TEST(CostmapConfigYaml, ObstacleSourceRangesAreTheLayers) {
  const auto c = parse(R"(
plugins: [obstacle_layer]
obstacle_layer:
  plugin: "nav2_costmap_2d::ObstacleLayer"
  observation_sources: scan
  scan:
    topic: /scan
    data_type: "LaserScan"
    marking: True
    clearing: True
    max_obstacle_height: 2.0
    raytrace_max_range: 3.0
    raytrace_min_range: 0.1
    obstacle_max_range: 2.5
    obstacle_min_range: 0.2
)");
  const auto& o = std::get<costmap::ObstacleLayer::Params>(c.layers[0].params);
  EXPECT_DOUBLE_EQ(o.raytrace_max_range, 3.0);
  EXPECT_DOUBLE_EQ(o.raytrace_min_range, 0.1);
  EXPECT_DOUBLE_EQ(o.obstacle_max_range, 2.5);
  EXPECT_DOUBLE_EQ(o.obstacle_min_range, 0.2);
  // Two sources with one value between them are one laser; a range not given keeps the default.
  const auto two = parse("plugins: [o]\no: {plugin: obstacle, observation_sources: 'a b',\n"
                         "    a: {obstacle_max_range: 2.0}, b: {obstacle_max_range: 2.0, topic: /b}}\n");
  const auto& t = std::get<costmap::ObstacleLayer::Params>(two.layers[0].params);
  EXPECT_DOUBLE_EQ(t.obstacle_max_range, 2.0);
  EXPECT_DOUBLE_EQ(t.raytrace_max_range, 6.0);
}

TEST(CostmapConfigYaml, ObstacleSourceTyposAndConflictsAreLocated) {
  auto what_of = [](const std::string& text) {
    return proxnav::testing::load_error_of([&] { parse(text); });
  };
  EXPECT_EQ(what_of("plugins: [o]\no:\n  plugin: obstacle\n  observation_sources: scan\n  scan:\n"
                    "    topic: /scan\n    bogus_typo_key: 12\n"),
            "c.yaml:7:5: costmap.o.scan: unknown key 'bogus_typo_key' (obstacle_max_range|obstacle_min_range|"
            "raytrace_max_range|raytrace_min_range, or Nav2's topic|data_type|marking|clearing|sensor_frame|"
            "expected_update_rate|observation_persistence|inf_is_valid|clear_after_reading|max_obstacle_height|"
            "min_obstacle_height, which are ignored)");
  EXPECT_EQ(what_of("plugins: [o]\no:\n  plugin: obstacle\n  observation_sources: a b\n"
                    "  a: {raytrace_max_range: 3.0}\n  b: {raytrace_max_range: 4.0}\n"),
            "c.yaml:6:27: costmap.o.b.raytrace_max_range: 4 differs from costmap.o.a.raytrace_max_range (3); "
            "proxnav's simulated laser is one observation source, with one value of each range");
  EXPECT_EQ(what_of("plugins: [o]\no: {plugin: obstacle, obstacle_max_range: 5, observation_sources: s,\n"
                    "    s: {obstacle_max_range: 2.5}}\n"),
            "c.yaml:3:29: costmap.o.s.obstacle_max_range: 2.5 differs from costmap.o.obstacle_max_range (5); "
            "proxnav's simulated laser is one observation source, with one value of each range");
  EXPECT_EQ(what_of("plugins: [o]\no: {plugin: obstacle, observation_sources: s, s: {obstacle_min_range: -1}}\n"),
            "c.yaml:2:71: costmap.o.s.obstacle_min_range: must be >= 0 m");
  EXPECT_EQ(what_of("plugins: [o]\no: {plugin: obstacle, observation_sources: s, s: 3}\n"),
            "c.yaml:2:50: costmap.o.s: expected a mapping (an observation source's parameters)");
  // A block that observation_sources does not name is a typo, not a source.
  EXPECT_EQ(what_of("plugins: [o]\no: {plugin: obstacle, observation_sources: scan, sacn: {topic: /scan}}\n"),
            "c.yaml:2:50: costmap.o: unknown key 'sacn' (obstacle_max_range|obstacle_min_range|"
            "raytrace_max_range|raytrace_min_range|combination_method|footprint_clearing_enabled|robot_radius|"
            "track_unknown_space|observation_sources|max_obstacle_height, or a source named in observation_sources)");
}

// A Nav2 costmap block holds the costmap's own parameters beside its plugins; robot_radius was
// taken for a layer name ("not listed in costmap.plugins").
TEST(CostmapConfigYaml, Nav2CostmapLevelKeysAreNamedAsSuch) {
  auto what_of = [](const std::string& text) {
    return proxnav::testing::load_error_of([&] { parse(text); });
  };
  const std::string why =
      ": a Nav2 costmap parameter proxnav does not read here (the grid follows the map or the area, and the "
      "robot's size is robot.radius in the scenario)";
  EXPECT_EQ(what_of("robot_radius: 0.3\nplugins: [static_layer, inflation_layer]\n"),
            "c.yaml:1:1: costmap.robot_radius" + why);
  EXPECT_EQ(what_of("plugins: [static_layer]\nfootprint: '[[0.1, 0.1], [-0.1, 0.1]]'\n"),
            "c.yaml:2:1: costmap.footprint" + why);
  EXPECT_EQ(what_of("resolution: 0.05\nsocial_layer: {cutoff: 30}\n"), "c.yaml:1:1: costmap.resolution" + why);
  // A layer may still be called so when plugins lists it.
  EXPECT_EQ(parse("plugins: [resolution]\nresolution: {plugin: inflation}\n").layers[0].type(), "inflation");
  // Other keys keep their messages.
  EXPECT_EQ(what_of("plugins: [static_layer]\nrobot_radiu: 0.3\n"),
            "c.yaml:2:1: costmap.robot_radiu: not listed in costmap.plugins");
}
