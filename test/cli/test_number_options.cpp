// Number options as written: `--seed` of every command that takes one (a whole number from 0 to
// 2^64 - 1), the counts (--iterations, --jobs, --threads, --scale: digits only) and the reals
// (--timeout, --goal, --max-time, --doorway: finite).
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

// CLI11 took "0x2" and "+1" for counts, and "nan" passed its range checks (plan --timeout nan
// meant no limit; simulate --goal nan was blamed on the scenario file). All are input errors now,
// named by their option, before anything runs or is written.
TEST(NumberOptions, CountsAreDigitsAndRealsAreFinite) {
  pt::TempDir tmp;
  const std::string out = (tmp / "out").string();
  const std::string approach = " experiment approach --quiet --out " + out + " --mission " +
                               src("scenarios/experiments/approach.yaml");
  const std::string simulate = " simulate " + src("scenarios/house.yaml") + " --quiet --out " + out;
  const struct {
    std::string args, message;
  } cases[] = {
      {approach + " --iterations 0x2", "--iterations: expected a whole number from 1 to 1000000, got '0x2'"},
      {approach + " --iterations 0", "--iterations: expected a whole number from 1 to 1000000, got '0'"},
      {approach + " --jobs +1", "--jobs: expected a whole number from 1 to 1024, got '+1'"},
      {approach + " --conditions ''", "--conditions: expected at least one condition"},
      {approach + " --conditions proposed,", "--conditions: empty name in 'proposed,'"},
      {approach + " --conditions default,,proposed", "--conditions: empty name in 'default,,proposed'"},
      {" experiment escort --quiet --out " + out + " --doorway 4,-inf,5,1", "--doorway: expected a finite number, got '-inf'"},
      {" plan " + src("domains/social_nav.pddl") + " " + src("domains/problems/approach_escort_return.pddl") +
           " --timeout nan",
       "--timeout: expected a finite number, got 'nan'"},
      {simulate + " --goal nan 0", "--goal: expected a finite number, got 'nan'"},
      {simulate + " --goal 1", "--goal: expected X Y or X Y YAW, got 1 value"},
      {simulate + " --goal 1 2 3 4", "--goal: At Most 3 required but received 4"},
      {" experiment approach --quiet --out " + out + " --mission " + out + ".yaml",
       "error: mission file " + out + ".yaml not found (--mission)"},
      {simulate + " --goal 1 -3 --max-time nan", "--max-time: expected a number > 0 and <= 86400, got 'nan'"},
      {simulate + " --goal 1 -3 --max-time 0", "--max-time: expected a number > 0 and <= 86400, got '0'"},
      {simulate + " --goal 1 -3 --max-time 1e300", "--max-time: expected a number > 0 and <= 86400, got '1e300'"},
      {simulate + " --goal 1 -3 --threads +1", "--threads: expected a whole number from 1 to 2, got '+1'"},
      {" render " + src("scenarios/render/activity_shapes.yaml") + " --out " + out + ".png --scale 0x2",
       "--scale: expected a whole number from 1 to 16, got '0x2'"},
  };
  for (const auto& c : cases) {
    const auto r = pt::run_command(exe() + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << c.args;
    EXPECT_FALSE(std::filesystem::exists(tmp / "out.png")) << c.args;
  }
}

// An empty --out: render and map-from-walls said "error: : cannot write: Success" (exit 1), run
// and simulate wrote to their default directory as if no --out had been given.
TEST(PathOptions, AnEmptyOutIsAnInputError) {
  const std::string commands[] = {
      " run " + src("scenarios/missions/approach_and_return.yaml") + " --quiet",
      " simulate " + src("scenarios/house.yaml") + " --goal 1 -3 --quiet",
      " experiment follow --quiet",
      " render " + src("scenarios/render/house_activities.yaml"),
      " map-from-walls " + src("scenarios/maps/house_walls.yaml"),
  };
  for (const auto& command : commands) {
    const auto r = pt::run_command(exe() + command + " --out ''");
    EXPECT_EQ(r.exit_code, 2) << command;
    EXPECT_NE(r.err.find("--out: expected a path, got an empty string"), std::string::npos) << command << "\n" << r.err;
  }
}
