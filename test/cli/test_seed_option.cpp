// `--seed` of every command that takes one: a whole number from 0 to 2^64 - 1, as written.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "proxnav_test/helpers.hpp"

namespace pt = proxnav::testing;

namespace {

std::string exe() { return std::string(PROXNAV_EXE); }
std::string src(const std::string& relative) { return (pt::source_dir() / relative).string(); }

}  // namespace

// CLI11 alone read "-1" as 18446744073709551615 and 2^64 as 2^64 - 1, and the runs went ahead
// with those seeds. Now every command stops with exit 2 before it creates its output directory.
TEST(SeedOption, NegativeTooLargeOrNotAWholeNumberIsAnInputError) {
  pt::TempDir tmp;
  const std::string out = (tmp / "out").string();
  const std::string commands[] = {
      " run " + src("scenarios/missions/approach_and_return.yaml") + " --quiet --out " + out,
      " simulate " + src("scenarios/house.yaml") + " --goal 1 -3 --out " + out,
      " experiment approach --iterations 1 --quiet --out " + out + " --mission " +
          src("scenarios/experiments/approach.yaml"),
      " scenario-info " + src("scenarios/house.yaml"),
  };
  const char* bad[] = {"-1", "18446744073709551616", "1.5", "0x10", "+3", "''"};
  for (const auto& command : commands) {
    for (const char* seed : bad) {
      const auto r = pt::run_command(exe() + command + " --seed " + seed);
      EXPECT_EQ(r.exit_code, 2) << command << " --seed " << seed;
      const std::string shown = std::string(seed) == "''" ? "" : seed;
      EXPECT_NE(r.err.find("--seed: expected a whole number from 0 to 18446744073709551615, got '" + shown + "'"),
                std::string::npos)
          << command << "\n" << r.err;
      EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << command << " --seed " << seed;
    }
  }
}

TEST(SeedOption, TheLargestSeedIsTakenAsWritten) {
  pt::TempDir tmp;
  const auto r = pt::run_command(exe() + " experiment approach --iterations 1 --conditions proposed --quiet" +
                                 " --seed 18446744073709551615 --out " + (tmp / "x").string() + " --mission " +
                                 src("scenarios/experiments/approach.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(pt::read_text(tmp / "x" / "summary.json"));
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(j["proposed"]["success_rate"]["mean"].get<double>(), 1.0);
}
