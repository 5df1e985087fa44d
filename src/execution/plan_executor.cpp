#include "proxnav/execution/plan_executor.hpp"

#include <algorithm>
#include <exception>

namespace proxnav::execution {
namespace {

// Tolerance for comparing simulated times [s] (tick times are sums of doubles).
constexpr double kTimeTolerance = 1e-9;

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

}  // namespace

const char* to_string(ExecutionStatus status) {
  switch (status) {
    case ExecutionStatus::Idle: return "idle";
    case ExecutionStatus::Running: return "running";
    case ExecutionStatus::Succeeded: return "succeeded";
    case ExecutionStatus::Failed: return "failed";
    case ExecutionStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

const char* to_string(StepPhase phase) {
  switch (phase) {
    case StepPhase::Pending: return "pending";
    case StepPhase::Waiting: return "waiting";
    case StepPhase::Running: return "running";
    case StepPhase::Succeeded: return "succeeded";
    case StepPhase::Failed: return "failed";
    case StepPhase::Cancelled: return "cancelled";
  }
  return "unknown";
}

PlanExecutor::PlanExecutor(ExecutorRegistry& registry, KnowledgeBase& kb, Replanner replanner,
                           ExecutorParams params)
    : registry_(registry), kb_(kb), replanner_(std::move(replanner)), params_(params) {}

PlanExecutor::~PlanExecutor() = default;

void PlanExecutor::start(TimedPlan plan, double now_s) {
  if (status_ == ExecutionStatus::Running) cancel_active(now_s, "superseded by a new plan");
  replans_ = 0;
  plan_index_ = 0;
  replan_at_.reset();
  reasons_.clear();
  failure_reason_.clear();
  status_ = ExecutionStatus::Running;
  begin_plan(std::move(plan), now_s);
}

void PlanExecutor::begin_plan(TimedPlan plan, double now_s) {
  plan.sort();
  const std::size_t n = plan.steps.size();
  steps_.clear();
  steps_.reserve(n);
  for (auto& s : plan.steps) {
    StepState st;
    st.step = std::move(s);
    steps_.push_back(std::move(st));
  }
  executors_.clear();
  executors_.resize(n);
  start_changes_.assign(n, Effects{});
  predecessors_.assign(n, {});
  // A step waits for every earlier step scheduled to end at or before its start (within ε).
  // Only earlier steps count, so zero-duration steps at the same time cannot wait on each other.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (steps_[j].step.end_s() <= steps_[i].step.start_s + params_.epsilon_s)
        predecessors_[i].push_back(j);
  pending_failure_.clear();
  emit(now_s, EventKind::PlanStarted, std::to_string(n) + (n == 1 ? " step" : " steps"));
}

ExecutionStatus PlanExecutor::tick(double now_s) {
  if (status_ != ExecutionStatus::Running) return status_;
  if (replan_at_) {
    if (now_s + 1e-9 < *replan_at_) return status_;
    replan_at_.reset();
    do_replan(now_s, replan_why_);
    return status_;
  }
  pending_failure_.clear();
  tick_running(now_s);
  if (pending_failure_.empty()) start_ready(now_s);
  if (pending_failure_.empty()) {
    const bool all_done = std::all_of(steps_.begin(), steps_.end(), [](const StepState& s) {
      return s.phase == StepPhase::Succeeded;
    });
    if (!all_done) return status_;
    const std::string why = kb_.goal().first_unmet(kb_);
    if (why.empty()) {
      status_ = ExecutionStatus::Succeeded;
      emit(now_s, EventKind::PlanSucceeded);
      return status_;
    }
    pending_failure_ = "goal not achieved: " + why;
  }
  handle_failure(now_s);
  return status_;
}

void PlanExecutor::tick_running(double now_s) {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    StepState& st = steps_[i];
    if (st.phase != StepPhase::Running) continue;
    ActionExecutor& exec = *executors_[i];

    const std::string violated = st.step.over_all.first_unmet(kb_);
    if (!violated.empty()) {
      const std::string reason = "over all condition violated: " + violated;
      emit_step(now_s, EventKind::OverallViolated, i, reason);
      try {
        exec.cancel(now_s);
      } catch (const std::exception&) {
        // The step fails anyway; a throwing cancel must not stop the executor.
      }
      fail_step(i, now_s, reason);
      return;
    }

    ActionFeedback fb;
    try {
      fb = exec.tick(now_s);
    } catch (const std::exception& e) {
      fb = ActionFeedback::failed(std::string("exception: ") + e.what());
    }
    const double progress = std::clamp(fb.progress, 0.0, 1.0);

    switch (fb.status) {
      case ActionStatus::Running:
        if (progress != st.progress || fb.text != st.text) {
          st.progress = progress;
          st.text = fb.text;
          emit_step(now_s, EventKind::ActionFeedback, i, st.text);
        }
        break;
      case ActionStatus::Succeeded: {
        if (!fb.text.empty()) st.text = fb.text;
        const std::string unmet = st.step.at_end.first_unmet(kb_);
        if (!unmet.empty()) {
          const std::string reason = "at end condition not met: " + unmet;
          emit_step(now_s, EventKind::AtEndFailed, i, reason);
          fail_step(i, now_s, reason);
          return;
        }
        kb_.apply(st.step.end_effects);
        st.progress = 1.0;
        st.phase = StepPhase::Succeeded;
        st.ended_s = now_s;
        executors_[i].reset();
        emit_step(now_s, EventKind::ActionSucceeded, i, fb.text);
        break;
      }
      case ActionStatus::Failed:
        fail_step(i, now_s,
                  fb.failure_reason.empty() ? std::string("failed without a reason")
                                            : fb.failure_reason);
        return;
    }
  }
}

void PlanExecutor::start_ready(double now_s) {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    StepState& st = steps_[i];
    bool newly_ready = false;
    if (st.phase == StepPhase::Pending) {
      const bool ready = std::all_of(
          predecessors_[i].begin(), predecessors_[i].end(),
          [&](std::size_t j) { return steps_[j].phase == StepPhase::Succeeded; });
      if (!ready) continue;
      std::string why_not;
      executors_[i] = registry_.create(st.step.action, st.step.args.size(), &why_not);
      if (!executors_[i]) {
        fail_step(i, now_s, why_not);
        return;
      }
      st.phase = StepPhase::Waiting;
      st.ready_s = now_s;
      newly_ready = true;
    }
    if (st.phase != StepPhase::Waiting) continue;

    // PlanSys2's WaitAtStartReq: the at-start and the over-all requirements must both hold
    // before the at-start effects are applied (the planner plans with the same rule).
    std::string unmet = st.step.at_start.first_unmet(kb_);
    const char* which = "at start condition not met: ";
    if (unmet.empty()) {
      unmet = st.step.over_all.first_unmet(kb_);
      which = "over all condition not met at the start: ";
    }
    if (!unmet.empty()) {
      if (now_s - st.ready_s >= params_.at_start_timeout_s - kTimeTolerance) {
        fail_step(i, now_s, which + unmet);
        return;
      }
      if (newly_ready) emit_step(now_s, EventKind::ActionWaiting, i, unmet);
      continue;
    }

    // At-start effects take place before the executor starts; a failed start reverts them so
    // that a step which never ran leaves the knowledge base as it found it (a step that ran and
    // then failed, see undo_start_effects).
    start_changes_[i] = kb_.apply(st.step.start_effects);
    StartResult res;
    try {
      res = executors_[i]->start(st.step, now_s);
    } catch (const std::exception& e) {
      res = StartResult::failure(std::string("exception: ") + e.what());
    }
    if (!res.ok) {
      kb_.revert(start_changes_[i]);  // a step that never ran: reverted whatever the setting
      start_changes_[i] = {};
      fail_step(i, now_s, res.reason.empty() ? std::string("could not start") : res.reason);
      return;
    }
    st.phase = StepPhase::Running;
    st.started_s = now_s;
    st.progress = 0.0;
    st.text.clear();
    emit_step(now_s, EventKind::ActionStarted, i);
  }
}

void PlanExecutor::undo_start_effects(std::size_t i) {
  if (params_.revert_unfinished_steps) kb_.revert(start_changes_[i]);
  start_changes_[i] = {};
}

void PlanExecutor::fail_step(std::size_t i, double now_s, const std::string& reason) {
  StepState& st = steps_[i];
  undo_start_effects(i);
  st.phase = StepPhase::Failed;
  st.ended_s = now_s;
  st.reason = reason;
  executors_[i].reset();
  emit_step(now_s, EventKind::ActionFailed, i, reason);
  if (pending_failure_.empty()) pending_failure_ = st.step.label() + ": " + reason;
}

void PlanExecutor::cancel_active(double now_s, const std::string& why) {
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    StepState& st = steps_[i];
    if (st.phase != StepPhase::Waiting && st.phase != StepPhase::Running) continue;
    if (st.phase == StepPhase::Running) {
      try {
        executors_[i]->cancel(now_s);
      } catch (const std::exception&) {
        // Cancellation always ends the step with a result.
      }
    }
    undo_start_effects(i);
    st.phase = StepPhase::Cancelled;
    st.ended_s = now_s;
    st.reason = why;
    executors_[i].reset();
    emit_step(now_s, EventKind::ActionCancelled, i, why);
  }
}

void PlanExecutor::handle_failure(double now_s) {
  const std::string failure = pending_failure_;
  pending_failure_.clear();
  cancel_active(now_s, "another step failed");
  reasons_.push_back(plan_index_ == 0 ? failure
                                      : "replan " + std::to_string(plan_index_) + ": " + failure);
  if (replans_ < params_.max_replans) {
    ++replans_;
    if (params_.replan_delay_s > 0.0) {
      replan_at_ = now_s + params_.replan_delay_s;
      replan_why_ = failure;
    } else {
      do_replan(now_s, failure);
    }
  } else {
    finish_failed(now_s);
  }
}

void PlanExecutor::do_replan(double now_s, const std::string& why) {
  emit(now_s, EventKind::Replanning, why);
  std::string why_not;
  std::optional<TimedPlan> plan;
  if (!replanner_) {
    why_not = "no replanner";
  } else {
    try {
      plan = replanner_(kb_, &why_not);
    } catch (const std::exception& e) {
      plan.reset();
      why_not = std::string("exception: ") + e.what();
    }
  }
  ++plan_index_;
  if (!plan) {
    if (why_not.empty()) why_not = "no plan found";
    emit(now_s, EventKind::ReplanFailed, why_not);
    reasons_.push_back("replan " + std::to_string(plan_index_) + ": no plan: " + why_not);
    finish_failed(now_s);
    return;
  }
  begin_plan(std::move(*plan), now_s);
}

void PlanExecutor::finish_failed(double now_s) {
  failure_reason_ = join(reasons_, "; ");
  status_ = ExecutionStatus::Failed;
  emit(now_s, EventKind::MissionFailed, failure_reason_);
}

void PlanExecutor::cancel(double now_s, const std::string& why) {
  if (status_ != ExecutionStatus::Running) return;
  replan_at_.reset();
  cancel_active(now_s, why);
  status_ = ExecutionStatus::Cancelled;
  emit(now_s, EventKind::Cancelled, why);
}

void PlanExecutor::replan(double now_s, const std::string& why) {
  if (status_ == ExecutionStatus::Succeeded) status_ = ExecutionStatus::Running;  // a new goal
  if (status_ != ExecutionStatus::Running) return;
  replan_at_.reset();
  cancel_active(now_s, "replanning: " + why);
  // Named in the chain, so a later "replan N: ..." says why there was a replan N at all
  // ("new goal (at r1 k); replan 1: no plan: ..." instead of a bare "replan 1" after no failure).
  reasons_.push_back("replan " + std::to_string(plan_index_ + 1) + " requested: " + why);
  do_replan(now_s, why);
}

std::vector<ExecutorEvent> PlanExecutor::events() {
  std::vector<ExecutorEvent> out;
  out.swap(events_);
  return out;
}

void PlanExecutor::emit(double now_s, EventKind kind, std::string text) {
  ExecutorEvent e;
  e.time_s = now_s;
  e.kind = kind;
  e.plan_index = plan_index_;
  e.text = std::move(text);
  events_.push_back(std::move(e));
}

void PlanExecutor::emit_step(double now_s, EventKind kind, std::size_t i, std::string text) {
  const StepState& st = steps_[i];
  ExecutorEvent e;
  e.time_s = now_s;
  e.kind = kind;
  e.plan_index = plan_index_;
  e.step_id = st.step.id;
  e.action = st.step.action;
  e.args = st.step.args;
  e.progress = st.progress;
  e.text = std::move(text);
  events_.push_back(std::move(e));
}

}  // namespace proxnav::execution
