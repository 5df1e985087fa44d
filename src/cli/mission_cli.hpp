// Shared by `proxnav run` and `proxnav simulate`: run a mission with a live status on stderr,
// cancellation by Ctrl-C or SIGTERM, and the printed summary of its result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "proxnav/mission/mission_runner.hpp"

namespace CLI {
class App;
}

namespace proxnav::cli {

/// Runs the mission to its end. Prints one status line on stderr each time the running action or
/// its status changes (and, when stderr is a terminal, a carriage-return updated line between);
/// `quiet` prints nothing. SIGINT or SIGTERM cancels the mission (the result is then marked
/// cancelled, the reason names the signal); from then on both are ignored until the process exits
/// (StopSignals), so the outputs written after it are never cut short.
mission::MissionResult run_with_status(mission::MissionRunner& runner, bool quiet);

/// The human summary: outcome, τ, d_t, d_min, Ψ (both definitions, radii, rate), collisions, and
/// a table of the actions with their own metrics.
void print_mission_summary(std::ostream& out, const mission::MissionResult& result,
                           const mission::MissionSpec& spec, std::uint64_t seed,
                           const std::string& out_dir);

/// Threads a single run uses by default: 2 (a helper thread, mission::RunOptions) when the machine
/// has two or more, else 1. Results never depend on it.
int default_run_threads();
inline mission::RunOptions run_options(int threads) { return mission::RunOptions{threads >= 2}; }
/// The `--threads 1|2` option of `run` and `simulate`, into `threads` (default_run_threads()).
void add_threads_option(CLI::App& command, int& threads);

/// Creates the output directory `dir` before any run starts, so an unusable `--out` fails at
/// once and not after the runs. On failure prints "error: DIR: cannot create the output
/// directory: REASON" on stderr and returns false (the command then exits 2, an input error).
/// A directory that exists but takes no files is refused the same way ("cannot write into the
/// output directory: REASON").
/// First refuses a directory where one of the command's output `names` is one of its `inputs`
/// (the run removes or replaces every name it owns): "error: DIR/NAME is the map image s.yaml
/// reads; the run would replace it (give another --out)".
bool prepare_output_dir(const std::filesystem::path& dir, const std::vector<std::string>& names,
                        const std::vector<std::pair<std::filesystem::path, std::string>>& inputs);

/// out/NAME for a mission's or scenario's name, as one plain directory: characters other than
/// letters, digits, '_', '-' and '.' become '_', and a leading '.' gets a '_' before it, so a name
/// like "../../x" or "/tmp/x" stays inside out/.
std::filesystem::path default_output_dir(const std::string& name);

/// 128 + the signal when cancelled (130 SIGINT, 143 SIGTERM), 0 on success, 1 otherwise.
int mission_exit_code(const mission::MissionResult& result);

}  // namespace proxnav::cli
