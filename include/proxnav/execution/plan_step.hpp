// A ground, timed plan step with its conditions and effects, and a timed plan (steps by start).
// What the planner bridge produces and the plan executor runs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "proxnav/execution/condition.hpp"
#include "proxnav/execution/effects.hpp"

namespace proxnav::execution {

/// One durative (or instantaneous, duration 0) ground action of a plan.
struct PlanStep {
  std::size_t id = 0;              ///< unique within the plan (the bridge uses the plan index)
  std::string action;              ///< PDDL action name, e.g. "move"
  std::vector<std::string> args;   ///< object names, e.g. {"r1", "home", "kitchen"}
  double start_s = 0.0;            ///< [s] scheduled start, relative to the plan start
  double duration_s = 0.0;         ///< [s] scheduled duration
  Condition at_start, over_all, at_end;
  Effects start_effects, end_effects;

  /// [s] scheduled end.
  double end_s() const { return start_s + duration_s; }
  /// "move r1 home kitchen" (used in failure reasons).
  std::string label() const;
  /// "(move r1 home kitchen)".
  std::string to_string() const;
};

/// A plan: steps sorted by start time (ties by id).
struct TimedPlan {
  std::vector<PlanStep> steps;

  /// Sorts the steps by (start_s, id).
  void sort();
  /// popf style, one line per step: "0.000: (approach r1 p1)  [5.000]".
  std::string to_string() const;
};

}  // namespace proxnav::execution
