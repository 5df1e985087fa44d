// The interface every action implementation (approach, escort, follow, move, test fakes) provides.
// The plan executor starts, ticks and cancels it; time is passed in (simulated seconds), never read.
#pragma once

#include <string>

#include "proxnav/execution/plan_step.hpp"

namespace proxnav::execution {

/// Outcome of `ActionExecutor::start`.
struct StartResult {
  bool ok = true;
  std::string reason;  ///< why it could not start, e.g. "cannot bind 'p9' to a person"

  static StartResult success() { return {}; }
  static StartResult failure(std::string why) { return {false, std::move(why)}; }
};

enum class ActionStatus { Running, Succeeded, Failed };

/// What an action reports on each tick.
struct ActionFeedback {
  ActionStatus status = ActionStatus::Running;
  double progress = 0.0;       ///< 0..1 while Running (clamped by the plan executor)
  std::string text;            ///< short status text, e.g. "driving to kitchen (3.2 m left)"
  std::string failure_reason;  ///< when Failed, e.g. "navigation failed: no path"

  static ActionFeedback running(double progress, std::string text = {}) {
    return {ActionStatus::Running, progress, std::move(text), {}};
  }
  static ActionFeedback succeeded(std::string text = {}) {
    return {ActionStatus::Succeeded, 1.0, std::move(text), {}};
  }
  /// A failure; the step keeps the last progress it reported while running.
  static ActionFeedback failed(std::string reason) {
    return {ActionStatus::Failed, 0.0, {}, std::move(reason)};
  }
};

/// One running instance of an action; a fresh one is created per plan step.
/// Implementations must not sleep or read a clock: `now_s` is the simulated time [s].
class ActionExecutor {
 public:
  virtual ~ActionExecutor() = default;
  /// Begins the step; may fail immediately (e.g. arguments cannot be bound to world entities).
  virtual StartResult start(const PlanStep& step, double now_s) = 0;
  /// Advances the action by one tick and reports its state. Not called again once it reported
  /// Succeeded or Failed.
  virtual ActionFeedback tick(double now_s) = 0;
  /// Stops the action now (stop the robot, restore what it changed). Called at most once, only
  /// on a started action that has not finished; tick is not called afterwards.
  virtual void cancel(double now_s) = 0;
};

}  // namespace proxnav::execution
