#include "proxnav/io/nav2_params.hpp"

#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using proxnav::geometry::kPi;

TEST(Nav2Params, ReferenceFileGivesReferenceSigmas) {
  const auto p = io::load_nav2_social(proxnav::testing::source_dir() / "scenarios/params/nav2_social_params.yaml");
  EXPECT_EQ(p.key_path, "global_costmap.global_costmap.ros__parameters.social_layer");
  EXPECT_DOUBLE_EQ(p.intimate_radius, 0.45);
  EXPECT_DOUBLE_EQ(p.personal_radius, 1.2);
  EXPECT_TRUE(p.orientation_info);
  EXPECT_EQ(p.catalog.names(), (std::vector<std::string>{"approaching", "following", "escorting", "default"}));
  const auto& a = *p.catalog.find("approaching");
  EXPECT_DOUBLE_EQ(a.sigma_front, 0.4);
  EXPECT_DOUBLE_EQ(a.sigma_side, 0.5);
  EXPECT_DOUBLE_EQ(a.sigma_rear, 0.5);
  EXPECT_DOUBLE_EQ(*a.max_radius, 1.2);
  ASSERT_EQ(a.cooperation_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(a.cooperation_zones[0].direction, 0.0);
  EXPECT_DOUBLE_EQ(a.cooperation_zones[0].width, 0.7853);
  const auto& f = *p.catalog.find("following");
  EXPECT_DOUBLE_EQ(f.sigma_rear, 0.35);
  EXPECT_NEAR(std::abs(f.cooperation_zones[0].direction), kPi, 1e-4);
  const auto& e = *p.catalog.find("escorting");
  EXPECT_DOUBLE_EQ(e.sigma_front, 0.5);
  ASSERT_EQ(e.cooperation_zones.size(), 2u);
  // The free gaps between the reference's two lobes: centred on phi and phi + pi, pi/2 wide.
  EXPECT_DOUBLE_EQ(e.cooperation_zones[0].direction, 1.5707);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[1].direction, 1.5707 + kPi - 2 * kPi);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[0].width, kPi / 2);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[1].width, kPi / 2);
  const auto& d = *p.catalog.find("default");
  EXPECT_DOUBLE_EQ(d.sigma_front, 0.45);
  EXPECT_DOUBLE_EQ(d.sigma_rear, 0.6);
  const auto lp = io::apply_to(p);
  EXPECT_DOUBLE_EQ(lp.intimate_radius, 0.45);
  EXPECT_DOUBLE_EQ(lp.personal_radius, 1.2);
}

TEST(Nav2Params, ExplicitKeyPathAndOrientationOff) {
  const auto path = proxnav::testing::source_dir() / "test/data/params/nav2_explicit_key.yaml";
  const auto p = io::load_nav2_social(path, "my_robot.costmap.social");
  EXPECT_DOUBLE_EQ(p.intimate_radius, 0.4);
  EXPECT_DOUBLE_EQ(p.personal_radius, 1.0);
  const auto& t = *p.catalog.find("talking");
  EXPECT_DOUBLE_EQ(t.sigma_front, 0.3);
  EXPECT_DOUBLE_EQ(t.sigma_side, 0.4);
  EXPECT_FALSE(t.heading_known);
  // "default" listed without a block: the reference's orientation-off default, var 1.2 all.
  EXPECT_DOUBLE_EQ(p.catalog.find("default")->sigma_front, 0.6);
  EXPECT_DOUBLE_EQ(p.catalog.find("default")->sigma_side, 0.6);
  // Searching finds the first block in document order.
  EXPECT_EQ(io::load_nav2_social(path).key_path, "my_robot.costmap.social");
  EXPECT_EQ(io::load_nav2_social(path, "other.social_layer").catalog.names(),
            (std::vector<std::string>{"nope", "default"}));
}

TEST(Nav2Params, ErrorsCarryLineOrKey) {
  try {
    io::load_nav2_social(proxnav::testing::source_dir() / "test/data/params/nav2_bad_var.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.message(), "approaching.var_h: expected a number, got 'wide'");
  }
  try {
    io::load_nav2_social(proxnav::testing::source_dir() / "test/data/params/nav2_explicit_key.yaml", "my_robot.nothing");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.key_path(), "my_robot.nothing");
  }
  EXPECT_THROW(io::parse_nav2_social_text("a: {b: 1}\n", "x.yaml"), LoadError);
  try {
    io::parse_nav2_social_text("s:\n  action_names: [a]\n  a:\n    n_activity_zones: 3\n", "x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 4);
  }
  // A personal zone inside the intimate disc has no personal band: refused at the personal radius.
  try {
    io::parse_nav2_social_text(
        "s:\n  intimate_z_radius: 2.0\n  personal_z_radius: 1.2\n  action_names: [a]\n  a: {var_h: 1, var_s: 1, var_r: 1}\n",
        "x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "x.yaml:3:22: personal_z_radius must be greater than intimate_z_radius");
  }
  // The social layer's bound on its radii (proxemics::validate): refused here, located.
  try {
    io::parse_nav2_social_text(
        "s:\n  intimate_z_radius: 0.45\n  personal_z_radius: 60\n  action_names: [a]\n  a: {var_h: 1, var_s: 1, var_r: 1}\n",
        "x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "x.yaml:3:22: personal_z_radius must be at most 50 m");
  }
  try {
    io::parse_nav2_social_text("s:\n  action_names: [a\n", "x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_GT(e.line(), 0);
  }
}

// --key names the block: a path that leads nowhere says so, and a mapping without action_names is
// not taken for the block (it said "action_names: expected a list of action names", no line).
TEST(Nav2Params, KeyPathThatNamesNoBlockSaysWhy) {
  const std::string text =
      "robot:\n  costmap:\n    size: 3\n    social:\n      action_names: [talking]\n";
  auto what_of = [&](const std::string& key) {
    try {
      io::parse_nav2_social_text(text, "p.yaml", key);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(what_of("robot.costmap"),
            "p.yaml:3:5: robot.costmap: not a social layer block (no 'action_names'); the file has one at "
            "robot.costmap.social");
  EXPECT_EQ(what_of("robot.costmap."), "p.yaml: robot.costmap.: expected keys joined by dots, such as "
                                       "a.b.social_layer (an empty key)");
  // Malformed whatever the file holds (there is no key 'rob'; it said "key path not found").
  for (const char* bad : {"rob.", ".rob", "rob..x"}) {
    EXPECT_EQ(what_of(bad), "p.yaml: " + std::string(bad) +
                                ": expected keys joined by dots, such as a.b.social_layer (an empty key)");
  }
  EXPECT_EQ(what_of("robot.cost"), "p.yaml: robot.cost: key path not found (robot has no key 'cost')");
  EXPECT_EQ(what_of("rob.costmap"), "p.yaml: rob.costmap: key path not found (no key 'rob' at the top level)");
  EXPECT_EQ(what_of("robot.costmap.size.x"),
            "p.yaml: robot.costmap.size.x: key path not found (robot.costmap.size is not a mapping)");
  EXPECT_EQ(what_of("robot.costmap.size"), "p.yaml:3:11: robot.costmap.size: expected a mapping (the social layer block)");
  EXPECT_EQ(io::parse_nav2_social_text(text, "p.yaml", "robot.costmap.social").catalog.names(),
            (std::vector<std::string>{"talking", "default"}));
  try {
    io::parse_nav2_social_text("a: {b: 1}\n", "p.yaml", "a");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "p.yaml:1:4: a: not a social layer block (no 'action_names'); no mapping in the file has one");
  }
}

// A typo at the block level and an action block that action_names does not list were ignored:
// personal_z_radious left the personal radius at its default and `cooking` was never imported.
TEST(Nav2Params, UnknownBlockKeysAndUnlistedActionsAreLocated) {
  auto what_of = [](const std::string& text) {
    return proxnav::testing::load_error_of([&] { io::parse_nav2_social_text(text, "p.yaml"); });
  };
  const std::string head = "social_layer:\n  plugin: \"nav2_social_costmap_plugin::SocialLayer\"\n"
                           "  intimate_z_radius: 0.45\n  action_names: [\"reading\"]\n"
                           "  reading: {var_h: 1.2, var_s: 1.6, var_r: 1.2}\n";
  EXPECT_EQ(what_of(head + "  personal_z_radious: 3.0\n"),
            "p.yaml:6:3: personal_z_radious: unknown key (expected one of: intimate_z_radius, personal_z_radius, "
            "orientation_info, action_names, an action block named in action_names, or the reference's plugin, "
            "enabled, debug_only, footprint_clearing_enabled, tf_prefix, use_proxemics, which are ignored)");
  EXPECT_EQ(what_of(head + "  cooking: {var_h: 3.0, var_s: 3.0, var_r: 3.0}\n"),
            "p.yaml:6:3: cooking: an action block that action_names does not list (action_names: [reading]); "
            "add it there or remove the block");
  // The reference's own wiring keys load, and change nothing.
  const auto p = io::parse_nav2_social_text(head + "  enabled: true\n  tf_prefix: agent_\n  debug_only: false\n"
                                                   "  use_proxemics: true\n  footprint_clearing_enabled: false\n",
                                            "p.yaml");
  EXPECT_EQ(p.catalog.names(), (std::vector<std::string>{"reading", "default"}));
  EXPECT_DOUBLE_EQ(p.catalog.find("reading")->sigma_side, 0.8);
}

namespace {
std::string import_error(const std::string& text) {
  return proxnav::testing::load_error_of([&] { io::parse_nav2_social_text(text, "p.yaml"); });
}
}  // namespace

// The reference's escort lobes turn with activity_zone_phi (makeEscortFootprint starts them at
// pi/4 + phi and pi/4 + phi + pi); phi was read as a lobe width, so phi 0 made the whole zone
// free, where the reference puts its lobes at the sides and leaves front and back free.
TEST(Nav2Params, TwoZonesTurnWithPhiAndTakeNoAlpha) {
  const auto p = io::parse_nav2_social_text(
      "s:\n  orientation_info: true\n  action_names: [e]\n  e: {n_activity_zones: 2, activity_zone_phi: 0.0}\n", "p.yaml");
  const auto& e = *p.catalog.find("e");
  ASSERT_EQ(e.cooperation_zones.size(), 2u);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[0].direction, 0.0);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[1].direction, kPi);
  EXPECT_DOUBLE_EQ(e.cooperation_zones[0].width, kPi / 2);
  // alpha is not read by the reference with two zones: a non-zero one is refused where written,
  // 0 (its declared default) is accepted.
  EXPECT_EQ(import_error("s:\n  action_names: [e]\n  e:\n    n_activity_zones: 2\n    activity_zone_alpha: 0.5\n"),
            "p.yaml:5:26: e.activity_zone_alpha: not used with n_activity_zones 2 (the reference's two lobes have a "
            "fixed width, turned by activity_zone_phi); remove it, or give other widths in a proxnav profile file");
  EXPECT_EQ(import_error("s:\n  action_names: [e]\n  e: {n_activity_zones: 2, activity_zone_alpha: 0.0}\n"), "no error");
  // A negative width was taken as "no alpha" with two zones; it is refused for any count.
  EXPECT_EQ(import_error("s:\n  action_names: [e]\n  e: {n_activity_zones: 2, activity_zone_alpha: -0.5}\n"),
            "p.yaml:3:49: e.activity_zone_alpha: expected a sector width in [0, 2 pi] rad, got -0.5");
  EXPECT_EQ(import_error("s:\n  action_names: [e]\n  e: {n_activity_zones: 1, activity_zone_alpha: 7.0}\n"),
            "p.yaml:3:49: e.activity_zone_alpha: expected a sector width in [0, 2 pi] rad, got 7.0");
}

// A block that leaves a key out gets what the reference declares for it: intimate_z_radius
// 0.32, personal_z_radius 0.7, orientation_info false (the import assumed 0.45, 1.2 and true).
TEST(Nav2Params, MissingKeysTakeTheReferencesDeclaredDefaults) {
  const auto p = io::parse_nav2_social_text("s:\n  action_names: [a]\n", "p.yaml");
  EXPECT_DOUBLE_EQ(p.intimate_radius, 0.32);
  EXPECT_DOUBLE_EQ(p.personal_radius, 0.7);
  EXPECT_FALSE(p.orientation_info);
  const auto& a = *p.catalog.find("a");
  EXPECT_DOUBLE_EQ(a.sigma_front, 0.6);  // var 1.2 with the orientation off
  EXPECT_FALSE(a.heading_known);
  EXPECT_DOUBLE_EQ(*a.max_radius, 0.7);
}

// Range errors are located at the value and speak of var, the key written (they were at the
// block, in proxnav's sigma: "approaching: sigma_front must be in (0, 100] m").
TEST(Nav2Params, VarErrorsAreLocatedAtTheValue) {
  EXPECT_EQ(import_error("s:\n  action_names: [a]\n  a:\n    var_h: 0.8\n    var_s: -1.0\n"),
            "p.yaml:5:12: a.var_s: expected a number in (0, 200] (sigma = var / 2, at most 100 m), got -1.0");
  EXPECT_EQ(import_error("s:\n  action_names: [a]\n  a: {var_h: 250}\n"),
            "p.yaml:3:14: a.var_h: expected a number in (0, 200] (sigma = var / 2, at most 100 m), got 250");
  EXPECT_EQ(import_error("s:\n  action_names: [a]\n  a: {var_h: 200}\n"), "no error");
}

// ROS 2 reads a quoted scalar as a string parameter, which the reference's layer refuses for a
// double or a bool; the import took "0.3" for 0.3.
TEST(Nav2Params, QuotedNumbersAndBoolsAreStringsAsInRos2) {
  EXPECT_EQ(import_error("s:\n  intimate_z_radius: \"0.3\"\n  action_names: [a]\n"),
            "p.yaml:2:22: intimate_z_radius: expected a number, found the string \"0.3\" (quoted, ROS 2 reads it "
            "as a string parameter; write it without quotes)");
  EXPECT_EQ(import_error("s:\n  orientation_info: 'True'\n  action_names: [a]\n"),
            "p.yaml:2:21: orientation_info: expected true or false, found the string \"True\" (quoted, ROS 2 reads "
            "it as a string parameter; write it without quotes)");
  EXPECT_EQ(import_error("s:\n  action_names: [a]\n  a: {var_s: \"1.0\"}\n"),
            "p.yaml:3:14: a.var_s: expected a number, found the string \"1.0\" (quoted, ROS 2 reads it as a string "
            "parameter; write it without quotes)");
  EXPECT_EQ(import_error("s:\n  orientation_info: True\n  intimate_z_radius: 0.3\n  action_names: [\"a\"]\n"),
            "no error");  // names may be quoted: they are strings
}

// Nav2 loads the layers its costmap lists in `plugins`, each unless `enabled: false`; the search
// took the first block with action_names, a stale one included.
TEST(Nav2Params, TheSearchTakesOnlyABlockNav2WouldLoad) {
  const std::string text =
      "global_costmap:\n  global_costmap:\n    ros__parameters:\n"
      "      plugins: [\"static_layer\", \"social_layer\"]\n"
      "      old_social_layer:\n        action_names: [a]\n        a: {var_h: 4.0}\n"
      "      social_layer:\n        action_names: [a]\n        a: {var_h: 1.0}\n";
  auto p = io::parse_nav2_social_text(text, "p.yaml");
  EXPECT_EQ(p.key_path, "global_costmap.global_costmap.ros__parameters.social_layer");
  EXPECT_DOUBLE_EQ(p.catalog.find("a")->sigma_front, 0.5);
  // Named with --key, the stale block is read anyway.
  p = io::parse_nav2_social_text(text, "p.yaml", "global_costmap.global_costmap.ros__parameters.old_social_layer");
  EXPECT_DOUBLE_EQ(p.catalog.find("a")->sigma_front, 2.0);
  // enabled: false, with no plugins list.
  p = io::parse_nav2_social_text("c:\n  s1: {enabled: false, action_names: [a]}\n  s2: {enabled: true, action_names: [b]}\n",
                                 "p.yaml");
  EXPECT_EQ(p.key_path, "c.s2");
  EXPECT_EQ(import_error("c:\n  plugins: [x]\n  s1: {action_names: [a]}\n  s2: {enabled: false, action_names: [b]}\n"),
            "p.yaml: no social layer block Nav2 would load: c.s1 is not in the plugins list beside it; c.s2 has "
            "enabled: false (name one with --key to use it anyway)");
}
