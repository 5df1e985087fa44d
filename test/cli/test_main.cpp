// The front end's own behaviour: a missing or misspelt command is an input error that lists the
// commands (CLI11 alone said "A subcommand is required" for both).
#include <gtest/gtest.h>

#include "proxnav_test/helpers.hpp"

namespace pt = proxnav::testing;

namespace {
pt::CommandResult run_proxnav(const std::string& args) { return pt::run_command(std::string(PROXNAV_EXE) + args); }

const std::string kCommands =
    "experiment, map-from-walls, map-info, plan, validate, profiles, render, run, scenario-info, simulate, version";
}  // namespace

TEST(Main, AMisspeltCommandIsNamedWithTheCommandList) {
  for (const std::string args : {" simluate x.yaml", " --log-level info simluate"}) {
    const auto r = run_proxnav(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, "error: unknown command 'simluate'; the commands are " + kCommands +
                         "\nRun with --help for more information.\n")
        << args;
    EXPECT_EQ(r.out, "") << args;
  }
}

TEST(Main, NoCommandListsTheCommands) {
  const auto r = run_proxnav("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: expected a command: " + kCommands + "\nRun with --help for more information.\n");
}

TEST(Main, ACommandsOwnMissingArgumentIsStillCLI11sMessage) {
  const auto r = run_proxnav(" plan");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("domain is required"), std::string::npos) << r.err;
  EXPECT_EQ(run_proxnav(" --version").exit_code, 0);
}
