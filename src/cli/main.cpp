// proxnav: command-line front end. Parses arguments, dispatches to a registered subcommand and
// turns loader errors into one-line messages with a non-zero exit code.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"

namespace proxnav::cli {
std::vector<Registrar>& registrars() {
  static std::vector<Registrar> r;
  return r;
}
}  // namespace proxnav::cli

namespace {

/// Flushes standard output and, when some of it was not written (a full disk, `> /dev/full`),
/// says so and turns a success into exit 1: the command's result is lost, and exit 0 told a
/// script that read it that all was well. A command that already failed keeps its code.
int check_stdout(int rc) {
  // A write that failed during the command (output beyond the stdio buffer) left its reason in
  // errno; C calls that succeed since do not clear it. Kept, then the final flushes' own.
  const int earlier = errno;
  errno = 0;
  std::cout.flush();
  // std::cout goes through C's stdout (synced), where printf output waits too: both are flushed.
  const bool stream_bad = !std::cout;
  const bool flush_failed = std::fflush(stdout) != 0;
  const bool failed = stream_bad || flush_failed || std::ferror(stdout) != 0;
  if (!failed) return rc;
  const int err = errno != 0 ? errno : earlier;
  std::cerr << "error: cannot write to standard output: " << (err != 0 ? std::strerror(err) : "write error") << "\n";
  return rc != 0 ? rc : proxnav::cli::kExitFailure;
}

int run(int argc, char** argv) {
  using namespace proxnav::cli;
  CLI::App app{"proxnav: activity-aware social navigation (costmaps, PDDL missions, experiments)"};
  app.set_version_flag("--version", std::string(PROXNAV_VERSION));
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace|debug|info|warn|error|critical|off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(log_level)); });
  spdlog::set_pattern("[%l] %v");

  Context ctx;
  for (Registrar r : registrars()) r(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 says "A subcommand is required" for a missing and for a misspelt command alike, at
    // the top level and in a command with commands of its own (experiment approach|escort|follow).
    const CLI::App* parent = &app;
    while (!parent->get_subcommands().empty()) parent = parent->get_subcommands().front();
    const auto choices = parent->get_subcommands([](const CLI::App*) { return true; });
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr && !choices.empty()) {
      const std::string names = proxnav::join(choices, ", ", [](const CLI::App* c) { return c->get_name(); });
      // "command" at the top level, else the parent's name: "unknown experiment 'aproach'".
      const std::string what = parent == &app ? "command" : parent->get_name();
      const std::string article = std::string("aeiou").find(what.front()) == std::string::npos ? "a " : "an ";
      std::vector<std::string> rest = parent->remaining();
      if (rest.empty()) rest = app.remaining();
      if (!rest.empty() && !rest.front().empty() && rest.front()[0] != '-')
        std::cerr << "error: unknown " << what << " '" << rest.front() << "'; the " << what << "s are " << names << "\n";
      else
        std::cerr << "error: expected " << article << what << ": " << names << "\n";
      std::cerr << "Run with --help for more information.\n";
      return kExitInputError;
    }
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInputError;
  } catch (const proxnav::LoadError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  }
  return ctx.exit_code;
}

}  // namespace

int main(int argc, char** argv) { return check_stdout(run(argc, argv)); }
