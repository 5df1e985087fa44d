// Plan validator on the lifted model (independent of grounding): simulates a plan from the
// problem's initial state with PlanSys2 phase semantics and reports the first failure.
#pragma once

#include <string>
#include <vector>

#include "proxnav/pddl/model.hpp"
#include "proxnav/pddl/plan.hpp"

namespace proxnav::pddl {

struct ValidationResult {
  bool valid = false;
  int step = -1;          ///< 0-based index of the failing step; -1 when valid or the goal failed
  int line = 0;           ///< plan-file line of the failing step (0 if unknown)
  std::string reason;     ///< e.g. "step 2 (move r1 a c): at start: (connected a c) is false"
  double cost = 0.0;      ///< total cost (number of steps without :action-costs)
};

/// Checks `steps` against `problem`. Each step's action must exist with the right arity, objects
/// and types, and a given duration must equal the action's (these static checks come first, in
/// plan order). Then the plan runs: a classical plan step by step; a timed plan (every line has a
/// start time) as happenings in time order, so overlapping steps see each other's effects. At a
/// step's start its at-start and over-all conditions must hold, then its at-start effects apply;
/// at its end over-all and at-end must hold, then its at-end effects apply; after every
/// happening each running step's over-all condition must still hold. At one instant, ends come
/// before starts. Finally the goal must hold.
ValidationResult validate_plan(const Domain& domain, const Problem& problem, std::vector<PlanLine> steps);

}  // namespace proxnav::pddl
