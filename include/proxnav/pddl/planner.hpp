// Heuristic search on a ground Task: greedy best-first with FF (default) or A* with h_max (optimal).
// Returns the action sequence or why there is none (unsolvable, timeout, limit) as a value.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/pddl/task.hpp"

namespace proxnav::pddl {

enum class SearchMode {
  Greedy,   ///< greedy best-first search, FF heuristic, ties by insertion order
  Optimal,  ///< A* with h_max (admissible): minimal number of actions, or cost with :action-costs
};

struct SearchOptions {
  SearchMode mode = SearchMode::Greedy;
  double timeout_s = 0.0;                 ///< [s] wall clock; <= 0 or > kMaxTimeout_s: no limit
  std::size_t max_states = 20'000'000;    ///< stored states limit (memory guard)
};

/// [s] A time limit beyond this (about 32 years) is no limit: steady_clock's 64-bit nanoseconds
/// end about 292 years after its epoch, and converting 1e10 s overflowed to a deadline in the
/// past, so `--timeout 1e10` timed out at once.
inline constexpr double kMaxTimeout_s = 1e9;

/// The deadline `timeout_s` after `t0`, or none when `timeout_s` is <= 0, above kMaxTimeout_s
/// or not a number.
inline std::optional<std::chrono::steady_clock::time_point> deadline_after(std::chrono::steady_clock::time_point t0,
                                                                           double timeout_s) {
  if (!(timeout_s > 0.0 && timeout_s <= kMaxTimeout_s)) return std::nullopt;
  return t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
}

enum class SearchStatus { Solved, Unsolvable, Timeout, LimitReached };

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::vector<int> plan;        ///< indices into Task::actions(), in execution order
  double cost = 0.0;            ///< sum of action costs
  std::size_t expanded = 0;
  std::size_t generated = 0;
  double time_s = 0.0;          ///< [s]
  std::string reason;           ///< human-readable when not solved
};

/// Plans from `start` to `goal` on `task` (the start state may be any state, e.g. the executor's
/// current one). The plan is simulated on the task (PlanSys2 phase semantics) before returning.
SearchResult search(const Task& task, const State& start, const Goal& goal,
                    const SearchOptions& options = {});

/// Checks `ops` from `start` with per-phase semantics: at-start and over-all before, at-start
/// effects, over-all and at-end, at-end effects; then the goal. Returns "" when valid, else why.
std::string simulate(const Task& task, const State& start, const Goal& goal,
                     const std::vector<int>& ops);

/// Short name of a status: "solved", "unsolvable", "timeout", "limit".
const char* to_string(SearchStatus s);

}  // namespace proxnav::pddl
