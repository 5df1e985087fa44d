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
  EXPECT_THROW(io::load_profiles("/nonexistent/p.yaml"), LoadError);
}
