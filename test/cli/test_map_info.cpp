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
  EXPECT_EQ(j["other"], 0);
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

// Graded costs (scale and raw maps) fell in no count, so free + occupied + unknown fell short of
// width x height.
TEST(MapInfo, GradedCostsAreCountedAsOther) {
  pt::TempDir dir;
  // Raw mode: pixel q 0..99 is cost floor(q/100 * 254), 100 lethal, above 100 unknown.
  pt::write_text(dir / "g.pgm", "P2\n6 1\n255\n0 1 50 99 100 255\n");
  pt::write_text(dir / "g.yaml", "image: g.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: raw\n");
  const auto r = map_info((dir / "g.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["free"], 1);
  EXPECT_EQ(j["occupied"], 1);
  EXPECT_EQ(j["unknown"], 1);
  EXPECT_EQ(j["other"], 3);  // costs 2, 127 and 251
  EXPECT_EQ(r.out, "{\"width\":6,\"height\":1,\"resolution\":1.0,\"origin\":[0.0,0.0,0.0],\"free\":1,"
                   "\"occupied\":1,\"unknown\":1,\"other\":3}\n");
}
