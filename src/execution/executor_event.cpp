#include "proxnav/execution/executor_event.hpp"

#include <cmath>
#include <cstdio>

namespace proxnav::execution {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::PlanStarted: return "plan_started";
    case EventKind::ActionWaiting: return "action_waiting";
    case EventKind::ActionStarted: return "action_started";
    case EventKind::ActionFeedback: return "action_feedback";
    case EventKind::ActionSucceeded: return "action_succeeded";
    case EventKind::ActionFailed: return "action_failed";
    case EventKind::ActionCancelled: return "action_cancelled";
    case EventKind::OverallViolated: return "overall_violated";
    case EventKind::AtEndFailed: return "at_end_failed";
    case EventKind::Replanning: return "replanning";
    case EventKind::ReplanFailed: return "replan_failed";
    case EventKind::PlanSucceeded: return "plan_succeeded";
    case EventKind::MissionFailed: return "mission_failed";
    case EventKind::Cancelled: return "cancelled";
  }
  return "unknown";
}

std::string ExecutorEvent::describe() const {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f ", time_s);
  std::string s = buf;
  s += to_string(kind);
  if (has_step()) {
    s += " #" + std::to_string(step_id) + " (" + action;
    for (const auto& a : args) s += " " + a;
    s += ")";
    std::snprintf(buf, sizeof buf, " %d%%", static_cast<int>(std::lround(progress * 100.0)));
    s += buf;
  }
  if (!text.empty()) s += ": " + text;
  return s;
}

}  // namespace proxnav::execution
