// Self-registration of `proxnav` subcommands: each cmd_*.cpp adds itself at static-init time.
// main() builds the CLI11 app from the registry, so adding a command touches one file only.
#pragma once

#include <CLI/CLI.hpp>
#include <vector>

namespace proxnav::cli {

/// Shared state of one invocation: the exit code the chosen subcommand sets.
struct Context {
  int exit_code = 0;
};

using Registrar = void (*)(CLI::App& app, Context& ctx);

std::vector<Registrar>& registrars();

struct RegisterCommand {
  explicit RegisterCommand(Registrar r) { registrars().push_back(r); }
};

/// Exit codes shared by all subcommands (PDDL commands refine 1..4, see README).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInputError = 2;

}  // namespace proxnav::cli
