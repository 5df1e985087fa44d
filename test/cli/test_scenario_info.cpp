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
  EXPECT_TRUE(j["unknown_activities"].empty());
}

// An activity no built-in profile has is listed with its location (simulate refuses it, a
// mission may define it), and the file still loads.
TEST(ScenarioInfo, ListsActivitiesWithNoBuiltInProfile) {
  pt::TempDir tmp;
  pt::write_text(tmp / "s.yaml",
                 "robot: {start: [0, 0]}\n"
                 "people:\n"
                 "  - {id: p1, pose: [1, 0, 0], activity: juggling}\n"
                 "  - {id: p2, pose: [2, 0, 0], activity: cooking}\n");
  const auto r = info((tmp / "s.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["unknown_activities"].size(), 1u) << r.out;
  EXPECT_EQ(j["unknown_activities"][0], (tmp / "s.yaml").string() + ":3:41: people[0].activity: 'juggling'");
  EXPECT_EQ(j["people_detail"][0]["activity"], "juggling");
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

// Each person is listed with the start the run would use: the four adults are spread over
// x -3 ± 1, y 2 ± 0.5 by the seed (the default is 1, as for run and simulate), the children
// stand where they were put, and walkers carry their route.
TEST(ScenarioInfo, ListsEveryPersonWithTheStartTheSeedGives) {
  const std::string file = (pt::source_dir() / "test/data/scenarios/small.xml").string();
  const auto d = info(file);
  const auto one = info(file + " --seed 1");
  const auto two = info(file + " --seed 2");
  ASSERT_EQ(d.exit_code, 0) << d.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(d.out, one.out);
  const auto a = nlohmann::json::parse(one.out)["people_detail"];
  const auto b = nlohmann::json::parse(two.out)["people_detail"];
  ASSERT_EQ(a.size(), 7u);
  ASSERT_EQ(b.size(), 7u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a[i]["type"], "adult");
    EXPECT_EQ(a[i]["behaviour"], "walking");
    EXPECT_EQ(a[i]["route"], nlohmann::json::parse(R"(["east", "west"])"));
    EXPECT_EQ(a[i]["cycle"], true);
    const double x = a[i]["pose"][0].get<double>(), y = a[i]["pose"][1].get<double>();
    EXPECT_GE(x, -4.0);
    EXPECT_LE(x, -2.0);
    EXPECT_GE(y, 1.5);
    EXPECT_LE(y, 2.5);
    EXPECT_NE(a[i]["pose"], b[i]["pose"]) << i;  // another seed spreads them elsewhere
  }
  for (int i = 4; i < 6; ++i) {
    EXPECT_EQ(a[i]["type"], "child");
    EXPECT_EQ(a[i]["behaviour"], "standing");
    EXPECT_FALSE(a[i].contains("route"));
    EXPECT_EQ(a[i]["pose"][0], 1.0);
    EXPECT_EQ(a[i]["pose"][1], -2.0);
    EXPECT_EQ(a[i]["pose"], b[i]["pose"]);
  }
  EXPECT_EQ(a[6]["type"], "elder");
  EXPECT_EQ(a[6]["route"], nlohmann::json::parse(R"(["west"])"));
}
