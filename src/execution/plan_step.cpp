#include "proxnav/execution/plan_step.hpp"

#include <algorithm>
#include <cstdio>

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
  char buf[64];
  for (const auto& s : steps) {
    std::snprintf(buf, sizeof buf, "%.3f: ", s.start_s);
    out += buf;
    out += s.to_string();
    std::snprintf(buf, sizeof buf, "  [%.3f]\n", s.duration_s);
    out += buf;
  }
  return out;
}

}  // namespace proxnav::execution
