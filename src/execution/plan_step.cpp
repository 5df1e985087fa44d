#include "proxnav/execution/plan_step.hpp"

#include <algorithm>
#include <cstdio>

#include "proxnav/pddl/plan.hpp"

namespace proxnav::execution {

std::string PlanStep::label() const {
  std::string s = action;
  for (const auto& a : args) s += " " + a;
  return s;
}

std::string PlanStep::to_string() const { return std::string("(").append(label()).append(")"); }

void TimedPlan::sort() {
  std::stable_sort(steps.begin(), steps.end(), [](const PlanStep& a, const PlanStep& b) {
    if (a.start_s != b.start_s) return a.start_s < b.start_s;
    return a.id < b.id;
  });
}

std::string TimedPlan::to_string() const {
  std::string out;
  for (const auto& s : steps) {
    out += pddl::plan_time_text(s.start_s) + ": " + s.to_string() + "  [" + pddl::plan_time_text(s.duration_s) + "]\n";
  }
  return out;
}

}  // namespace proxnav::execution
