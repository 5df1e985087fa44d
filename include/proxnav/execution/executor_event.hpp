// Events the plan executor emits (plan started, action started/feedback/ended, replanning, ...).
// Plain data: the mission runner writes them as JSON lines and prints the live status from them.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace proxnav::execution {

enum class EventKind {
  PlanStarted,      ///< a plan (initial or replanned) begins; text = number of steps
  ActionWaiting,    ///< a ready step waits for its at-start condition; text = first unmet part
  ActionStarted,    ///< at-start effects applied and the executor started
  ActionFeedback,   ///< progress or text changed
  ActionSucceeded,  ///< executor succeeded, at-end held, at-end effects applied
  ActionFailed,     ///< the step failed; text = reason
  ActionCancelled,  ///< a waiting or running step was stopped; text = why
  OverallViolated,  ///< the over-all condition broke while running (followed by ActionFailed)
  AtEndFailed,      ///< the executor succeeded but at-end did not hold (followed by ActionFailed)
  Replanning,       ///< the replanner is called; text = why
  ReplanFailed,     ///< the replanner found no plan; text = its reason
  PlanSucceeded,    ///< every step succeeded and the goal holds
  MissionFailed,    ///< no more replanning; text = the chain of reasons
  Cancelled,        ///< the whole execution was cancelled
};

/// snake_case name, e.g. "action_started".
const char* to_string(EventKind kind);

struct ExecutorEvent {
  static constexpr std::size_t kNoStep = std::numeric_limits<std::size_t>::max();

  double time_s = 0.0;             ///< [s] simulated time of the tick that produced it
  EventKind kind = EventKind::PlanStarted;
  int plan_index = 0;              ///< 0 = initial plan, k = k-th replan
  std::size_t step_id = kNoStep;   ///< PlanStep::id, or kNoStep for plan-level events
  std::string action;              ///< empty for plan-level events
  std::vector<std::string> args;
  double progress = 0.0;           ///< 0..1 (step events)
  std::string text;

  bool has_step() const { return step_id != kNoStep; }
  /// One line, e.g. "12.350 action_failed #1 (move r1 home kitchen) 40%: navigation failed".
  std::string describe() const;
};

}  // namespace proxnav::execution
