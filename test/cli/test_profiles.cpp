#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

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
