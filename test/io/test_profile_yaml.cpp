#include "proxnav/io/profile_yaml.hpp"

#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;

TEST(ProfileYaml, BundledFileLoads) {
  const auto c = io::load_profiles(proxnav::testing::source_dir() / "scenarios/profiles/paper_profiles.yaml");
  EXPECT_DOUBLE_EQ(c.find("cooking")->sigma_side, 1.5);
  EXPECT_FALSE(c.find("bathroom")->heading_known);
  const auto& r = *c.find("reading");
  EXPECT_DOUBLE_EQ(r.sigma_side, 0.8);
  EXPECT_DOUBLE_EQ(*r.max_radius, 1.2);
  EXPECT_TRUE(r.cooperation_zones.empty());
  EXPECT_EQ(c.profiles().size(), 10u);  // 9 built-ins + reading
}

TEST(ProfileYaml, OverridesKeepOtherValues) {
  const auto c = io::parse_profiles_text("profiles:\n  cooking: {sigma_side: 1.2}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.find("cooking")->sigma_side, 1.2);
  EXPECT_DOUBLE_EQ(c.find("cooking")->sigma_front, 0.5);
  const auto n = io::parse_profiles_text("profiles:\n  new: {sigma_rear: 2}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(n.find("new")->sigma_front, 0.45);  // from "default"
  EXPECT_DOUBLE_EQ(n.find("new")->sigma_rear, 2.0);
}

TEST(ProfileYaml, RoundTrip) {
  auto c = proxemics::ProfileCatalog::builtin();
  ASSERT_TRUE(c.set_parameter("standing", "max_radius", 1.25));
  const auto back = io::parse_profiles_text(io::profiles_to_yaml(c), "rt.yaml", proxemics::ProfileCatalog{});
  EXPECT_EQ(back.profiles(), c.profiles());
}

TEST(ProfileYaml, ErrorsHaveLineAndColumn) {
  auto expect_error = [](const std::string& text, int line, const std::string& msg) {
    try {
      io::parse_profiles_text(text, "p.yaml");
      ADD_FAILURE() << text;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(msg), std::string::npos) << e.what();
    }
  };
  expect_error("profiles:\n  a:\n    sigma_front: big\n", 3, "sigma_front: expected a number, got 'big'");
  expect_error("profiles:\n  a:\n    sigma_frnt: 1\n", 3, "unknown key 'sigma_frnt'");
  expect_error("profiles:\n  a:\n    sigma_side: -1\n", 3, "sigma_side must be in (0, 100] m");
  expect_error("profiles:\n  a:\n    cooperation_zones:\n      - {direction: 0}\n", 4, "missing 'width'");
  expect_error("profiles:\n  a: [1, 2]\n", 2, "expected a mapping of parameters");
  expect_error("profiles:\n  a: {sigma_side: 1\n", 3, "YAML syntax error");
  // An empty file (profiles --profiles /dev/null) loaded as "no change".
  expect_error("", 1, "an empty profile file (expected a mapping 'profiles: {NAME: {sigma_front: ...}}')");
  expect_error("# nothing\n", 1, "an empty profile file");
  EXPECT_THROW(io::load_profiles("/nonexistent/p.yaml"), LoadError);
}

// A key beside `profiles:` was ignored without a word; a value out of range was reported at the
// start of its profile's mapping (2:12 here), not at the value.
TEST(ProfileYaml, UnknownTopLevelKeysAndBadValuesAreLocated) {
  auto what_of = [](const std::string& text) {
    return proxnav::testing::load_error_of([&] { io::parse_profiles_text(text, "p.yaml"); });
  };
  EXPECT_EQ(what_of("profiles:\n  cooking: {sigma_side: 1}\nextra: 3\n"),
            "p.yaml:3:1: unknown key 'extra' (a profile file has one key: profiles)");
  EXPECT_EQ(what_of("profiles:\n  cooking: {sigma_side: -1}\n"),
            "p.yaml:2:25: profile cooking: sigma_side must be in (0, 100] m");
  EXPECT_EQ(what_of("profiles:\n  a: {max_radius: 0}\n"), "p.yaml:2:19: profile a: max_radius must be > 0 m");
  EXPECT_EQ(what_of("profiles:\n  a:\n    cooperation_zones: [{direction: 0, width: 9}]\n"),
            "p.yaml:3:24: profile a: cooperation zone width must be in (0, 2*pi] rad");
}
