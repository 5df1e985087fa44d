#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>

#include "proxnav_test/helpers.hpp"

using proxnav::testing::run_command;
using proxnav::testing::source_dir;

TEST(CliProfiles, JsonBuiltins) {
  const auto r = run_command(std::string(PROXNAV_EXE) + " profiles --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["profiles"].size(), 9u);
  EXPECT_EQ(j["profiles"][0]["name"], "cooking");
  EXPECT_DOUBLE_EQ(j["profiles"][0]["sigma_side"].get<double>(), 1.5);
  EXPECT_TRUE(j["profiles"][0]["max_radius"].is_null());
  EXPECT_DOUBLE_EQ(j["intimate_radius"].get<double>(), 0.45);
  EXPECT_DOUBLE_EQ(j["personal_radius"].get<double>(), 1.2);
}

TEST(CliProfiles, JsonFromNav2Params) {
  const auto r = run_command(std::string(PROXNAV_EXE) + " profiles --json --params " +
                             (source_dir() / "scenarios/params/nav2_social_params.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["profiles"][0]["name"], "approaching");
  EXPECT_DOUBLE_EQ(j["profiles"][0]["sigma_front"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["profiles"][0]["max_radius"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(j["profiles"][0]["cooperation_zones"][0]["width"].get<double>(), 0.7853);
}

TEST(CliProfiles, BadParamsExitTwoWithLocation) {
  const auto r = run_command(std::string(PROXNAV_EXE) + " profiles --params " +
                             (source_dir() / "test/data/params/nav2_bad_var.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nav2_bad_var.yaml:7:"), std::string::npos) << r.err;
}

// A profile file on top: the header names both sources, a new profile starts from "default", and
// the JSON says which profiles have no known heading (bathroom: circular).
TEST(CliProfiles, ProfileFileOnTopIsNamedAndHeadingKnownIsListed) {
  proxnav::testing::TempDir dir;
  proxnav::testing::write_text(dir / "p.yaml", "profiles:\n  reading: {sigma_front: 0.9}\n");
  const auto r = run_command(std::string(PROXNAV_EXE) + " profiles --profiles " + (dir / "p.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("profiles from built-in, with " + (dir / "p.yaml").string() + " on top;", 0), 0u) << r.out;
  const auto j = nlohmann::json::parse(
      run_command(std::string(PROXNAV_EXE) + " profiles --json --profiles " + (dir / "p.yaml").string()).out);
  ASSERT_EQ(j["profiles"].size(), 10u);
  std::map<std::string, nlohmann::json> by_name;
  for (const auto& p : j["profiles"]) by_name[p["name"].get<std::string>()] = p;
  ASSERT_EQ(by_name.count("reading"), 1u);
  EXPECT_DOUBLE_EQ(by_name["reading"]["sigma_front"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(by_name["reading"]["sigma_rear"].get<double>(), 0.6);  // from "default"
  EXPECT_EQ(by_name["bathroom"]["heading_known"], false);
  EXPECT_EQ(by_name["cooking"]["heading_known"], true);
}

// --key naming a mapping of the file that is not the social layer block (it said "action_names:
// expected a list of action names", with no line), or no mapping at all: exit 2 and why.
TEST(CliProfiles, KeyThatIsNotTheBlockSaysWhereTheBlockIs) {
  const std::string params = (source_dir() / "scenarios/params/nav2_social_params.yaml").string();
  auto r = run_command(std::string(PROXNAV_EXE) + " profiles --params " + params + " --key local_costmap");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + params + ":23:3: local_costmap: not a social layer block (no 'action_names'); "
                   "the file has one at global_costmap.global_costmap.ros__parameters.social_layer\n");
  r = run_command(std::string(PROXNAV_EXE) + " profiles --params " + params + " --key local_costmap.nosuch");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + params + ": local_costmap.nosuch: key path not found (local_costmap has no key 'nosuch')\n");
}
