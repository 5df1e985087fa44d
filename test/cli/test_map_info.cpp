#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "proxnav_test/helpers.hpp"

namespace pt = proxnav::testing;

namespace {
pt::CommandResult map_info(const std::string& args) {
  return pt::run_command(std::string(PROXNAV_EXE) + " map-info " + args);
}
}  // namespace

TEST(MapInfo, BundledHouse) {
  const auto r = map_info((pt::source_dir() / "scenarios/maps/house.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 400);
  EXPECT_EQ(j["height"], 300);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.05);
  EXPECT_EQ(j["origin"], nlohmann::json::parse("[-6.0, -8.0, 0.0]"));
  EXPECT_EQ(j["free"], 112136);
  EXPECT_EQ(j["occupied"], 7864);
  EXPECT_EQ(j["unknown"], 0);
}

TEST(MapInfo, HandMadeMapCounts) {
  const auto r = map_info((pt::source_dir() / "test/data/maps/small.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["width"], 5);
  EXPECT_EQ(j["height"], 4);
  EXPECT_EQ(j["free"], 13);
  EXPECT_EQ(j["occupied"], 4);
  EXPECT_EQ(j["unknown"], 3);
}

TEST(MapInfo, BadInputIsALocatedErrorWithExitTwo) {
  pt::TempDir dir;
  pt::write_text(dir / "bad.yaml", "image: missing.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  const auto r = map_info((dir / "bad.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2:"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  const auto missing = map_info((dir / "nope.yaml").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
}
