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

/// Checks `steps` (ordered by start time if all have one) against `problem`: each step's action
/// must exist with the right arity, objects and types; at-start and over-all conditions must hold,
/// then at-start effects apply, then over-all and at-end must hold, then at-end effects apply;
/// a given duration must equal the action's. Finally the goal must hold.
ValidationResult validate_plan(const Domain& domain, const Problem& problem, std::vector<PlanLine> steps);

}  // namespace proxnav::pddl
