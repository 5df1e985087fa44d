// Stopping a run from outside: SIGINT (Ctrl-C) and SIGTERM (kill, timeout(1), a job scheduler)
// both cancel it, and the command still writes every output; the exit code is 128 + the signal.
#pragma once

#include <atomic>
#include <string>

namespace proxnav::cli {

/// While alive, SIGINT and SIGTERM set stop_flag() (the first signal is remembered). When it is
/// destroyed both signals are ignored for the rest of the process: the command then writes its
/// outputs and exits, and a second signal can neither leave the set half written nor change the
/// exit code.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

/// Set by the first SIGINT or SIGTERM under a StopSignals.
const std::atomic<bool>& stop_flag();

/// The signal that stopped the run: SIGINT, SIGTERM, or 0 when none came.
int stop_signal();

/// "cancelled by the user (SIGINT)" or "cancelled by SIGTERM": the mission's cancel reason.
std::string stop_reason();

/// The exit code of a stopped command: 128 + the signal (130 for SIGINT, 143 for SIGTERM).
int stopped_exit_code();

}  // namespace proxnav::cli
