// Runs a timed plan with PlanSys2 semantics: at-start wait with timeout, at-start effects,
// over-all monitoring, at-end check and effects, overlap of parallel steps, bounded replanning.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/execution/action_executor.hpp"
#include "proxnav/execution/executor_event.hpp"
#include "proxnav/execution/executor_registry.hpp"
#include "proxnav/execution/knowledge_base.hpp"
#include "proxnav/execution/plan_step.hpp"

namespace proxnav::execution {

/// Plans from the current knowledge base (its facts and goal). Returns nullopt and sets
/// `why_not` when there is no plan. An empty plan means the goal already holds.
using Replanner =
    std::function<std::optional<TimedPlan>(const KnowledgeBase& kb, std::string* why_not)>;

struct ExecutorParams {
  double at_start_timeout_s = 5.0;  ///< [s] a ready step waits this long for its at-start condition
  int max_replans = 3;              ///< replans after failures before the mission fails
  double epsilon_s = 0.001;         ///< [s] scheduling tolerance (popf's ε)
  /// [s] wait after a failure before replanning, so the world can change (a blocker walks away).
  /// 0 = replan in the same tick, as PlanSys2 does.
  double replan_delay_s = 0.0;
  /// A step that started but did not succeed (it failed, or was cancelled) has its at-start
  /// effects undone, so the replanner sees the state before the step: a `move` that got stuck
  /// half-way leaves `(robot_at r from)` in place and the next plan can start from it (the
  /// robot's real pose is where navigation starts anyway). false keeps them, as PlanSys2 does;
  /// a domain whose at-start deletes `robot_at` then has no plan after a failed move.
  bool revert_unfinished_steps = true;
};

enum class ExecutionStatus { Idle, Running, Succeeded, Failed, Cancelled };
/// "idle", "running", "succeeded", "failed", "cancelled".
const char* to_string(ExecutionStatus status);

enum class StepPhase { Pending, Waiting, Running, Succeeded, Failed, Cancelled };
/// "pending", "waiting", "running", "succeeded", "failed", "cancelled".
const char* to_string(StepPhase phase);

/// The state of one step of the current plan (for live status lines and per-action metrics).
struct StepState {
  PlanStep step;
  StepPhase phase = StepPhase::Pending;
  double ready_s = 0.0;     ///< [s] when it became ready (Waiting and later)
  double started_s = 0.0;   ///< [s] when its executor started (Running and later)
  double ended_s = 0.0;     ///< [s] when it ended (Succeeded / Failed / Cancelled)
  double progress = 0.0;    ///< last reported, 0..1
  std::string text;         ///< last reported feedback text
  std::string reason;       ///< failure or cancellation reason
};

/// The plan executor. Single-threaded and deterministic: it never sleeps or reads a clock; the
/// caller passes the simulated time to every call. The registry, the knowledge base and the
/// replanner must outlive it. The world may change the knowledge base between ticks; conditions
/// are always evaluated against its current contents.
///
/// Per tick: (1) every running step (plan order): over-all checked (violation → executor
/// cancelled, step fails), executor ticked; on success at-end checked, at-end effects applied.
/// (2) If a step failed: the other waiting/running steps are cancelled and the replanner is
/// called (at most `max_replans` times); the new plan's steps start on the next tick.
/// (3) Otherwise every pending step whose predecessors have all succeeded becomes ready (a
/// predecessor is an earlier step scheduled to end at or before its start, within ε) and gets
/// an executor from the registry (no executor → the step fails at once). Once its at-start holds
/// its at-start effects are applied and the executor is started (a start failure reverts those
/// effects, and so does a later failure or cancellation unless `revert_unfinished_steps` is
/// false); until then it waits, and fails after `at_start_timeout_s`. (4) When every step succeeded, the knowledge base's goal is checked;
/// if it does not hold, that is a failure like a step failure (replanning).
class PlanExecutor {
 public:
  PlanExecutor(ExecutorRegistry& registry, KnowledgeBase& kb, Replanner replanner,
               ExecutorParams params = {});
  ~PlanExecutor();
  PlanExecutor(const PlanExecutor&) = delete;
  PlanExecutor& operator=(const PlanExecutor&) = delete;

  /// Begins executing `plan` (sorted by start time here). Any execution in progress is cancelled
  /// first. Resets the replan count and the reason chain. Emits plan_started.
  void start(TimedPlan plan, double now_s);
  /// Advances the execution to `now_s` [s] (non-decreasing). Returns the overall status.
  ExecutionStatus tick(double now_s);
  /// Cancels every waiting and running step (each ends with action_cancelled, text `why`), then
  /// the status is Cancelled and a `cancelled` event is emitted. No effect unless Running.
  void cancel(double now_s, const std::string& why = "cancelled");
  /// Stops the current plan and replans from the current knowledge base without counting as a
  /// failure (e.g. a new goal arrived). Running steps are cancelled. Also allowed after
  /// Succeeded (execution resumes with the new plan); no effect when Idle, Failed or Cancelled.
  void replan(double now_s, const std::string& why);

  /// Returns and clears the events emitted since the last call, in order.
  std::vector<ExecutorEvent> events();
  ExecutionStatus status() const { return status_; }
  /// The reason chain when Failed, e.g. "approach r1 p1: no free candidate; replan 1: ...".
  const std::string& failure_reason() const { return failure_reason_; }
  /// Replans done after failures (0..max_replans).
  int replans() const { return replans_; }
  /// 0 for the initial plan, incremented by every replan (failure or requested).
  int plan_index() const { return plan_index_; }
  /// The current plan's steps and their states, in plan order.
  const std::vector<StepState>& steps() const { return steps_; }

 private:
  void begin_plan(TimedPlan plan, double now_s);
  void tick_running(double now_s);
  void start_ready(double now_s);
  void fail_step(std::size_t i, double now_s, const std::string& reason);
  /// Undoes step i's at-start effects (when `revert_unfinished_steps`) and forgets them.
  void undo_start_effects(std::size_t i);
  void cancel_active(double now_s, const std::string& why);
  void handle_failure(double now_s);
  void do_replan(double now_s, const std::string& why);
  void finish_failed(double now_s);
  void emit(double now_s, EventKind kind, std::string text = {});
  void emit_step(double now_s, EventKind kind, std::size_t i, std::string text = {});

  ExecutorRegistry& registry_;
  KnowledgeBase& kb_;
  Replanner replanner_;
  ExecutorParams params_;

  ExecutionStatus status_ = ExecutionStatus::Idle;
  std::vector<StepState> steps_;
  std::vector<std::vector<std::size_t>> predecessors_;  ///< indices into steps_
  std::vector<std::unique_ptr<ActionExecutor>> executors_;
  std::vector<Effects> start_changes_;  ///< net at-start change per step (for revert)
  std::vector<std::string> reasons_;    ///< one per failed attempt
  std::string pending_failure_;         ///< first failure of the current tick ("label: reason")
  std::string failure_reason_;
  std::optional<double> replan_at_;  ///< [s] a delayed replan after a failure is due then
  std::string replan_why_;
  int replans_ = 0;
  int plan_index_ = 0;
  std::vector<ExecutorEvent> events_;
};

}  // namespace proxnav::execution
