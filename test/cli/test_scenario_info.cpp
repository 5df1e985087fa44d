#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "proxnav_test/helpers.hpp"

namespace pt = proxnav::testing;

namespace {
pt::CommandResult info(const std::string& file) {
  return pt::run_command(std::string(PROXNAV_EXE) + " scenario-info " + file);
}
}  // namespace

TEST(ScenarioInfo, PedsimFile) {
  const auto r = info((pt::source_dir() / "test/data/scenarios/small.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["walls"], 4);
  EXPECT_EQ(j["waypoints"], 2);
  EXPECT_EQ(j["people"], 7);
  EXPECT_EQ(j["people_by_type"]["adult"], 4);
  EXPECT_EQ(j["people_by_type"]["child"], 2);
  EXPECT_EQ(j["people_by_type"]["elder"], 1);
  EXPECT_EQ(j["robot_start"], nlohmann::json::parse("[0.0, -4.0]"));
  EXPECT_EQ(j["unsupported"], nlohmann::json::parse(R"(["queue info_desk", "attraction shop"])"));
}

TEST(ScenarioInfo, BundledHouse) {
  const auto r = info((pt::source_dir() / "scenarios/house.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["walls"], 12 + 4 * 4);  // 12 wall segments + 4 furniture boxes
  EXPECT_EQ(j["people"], 1);
  EXPECT_EQ(j["robot_start"], nlohmann::json::parse("[-1.0, -3.0]"));
  EXPECT_TRUE(j["unsupported"].empty());
}

TEST(ScenarioInfo, NoRobotGivesNull) {
  pt::TempDir tmp;
  pt::write_text(tmp / "s.xml", "<scenario><agent x=\"1\" y=\"2\" n=\"1\" type=\"0\"/></scenario>");
  const auto r = info((tmp / "s.xml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::parse(r.out)["robot_start"].is_null());
}

TEST(ScenarioInfo, BadFileExitsTwoWithLocation) {
  pt::TempDir tmp;
  pt::write_text(tmp / "s.yaml", "robot:\n  radius: 0.2\n  colour: red\n");
  const auto r = info((tmp / "s.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.yaml:3:3: robot.colour: unknown key"), std::string::npos) << r.err;
}
