// Plan validator on the lifted model (independent of grounding): runs a plan with PlanSys2 phase
// semantics and PDDL 2.1's epsilon between mutex happenings, and reports the first failure.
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
/// and types, and a durative step's given duration must equal the action's to the precision it is
/// written with (`PlanLine::duration_decimals`, at least 1e-6; a plain action's is not checked, as
/// popf prints [0.001] for it); these static checks come first, in plan order. Then the plan runs:
/// a classical plan step by step; a timed plan (every line has a start time; a plan where only
/// some have one is invalid) as happenings in time order, so overlapping steps see each other's
/// effects. At a
/// step's start its at-start and over-all conditions must hold, then its at-start effects apply;
/// at its end over-all and at-end must hold, then its at-end effects apply; after every
/// happening each running step's over-all condition must still hold. Finally the goal must hold.
///
/// In a timed plan, two happenings of different steps that are mutex (PDDL 2.1: one's effects
/// add or delete a ground atom the other's condition reads, or one adds what the other deletes;
/// a step's over-all condition counts as read at its start and at its end) must be at least
/// `epsilon_s` apart [s], compared in whole microseconds: 5.000 and 5.001 are 0.001 apart. The
/// first pair closer than that, in time order, fails the plan. `epsilon_s` <= 0 turns the check
/// off; then, at one instant, ends come before starts, ties in plan order.
ValidationResult validate_plan(const Domain& domain, const Problem& problem, std::vector<PlanLine> steps,
                               double epsilon_s = kPlanEpsilon);

}  // namespace proxnav::pddl
