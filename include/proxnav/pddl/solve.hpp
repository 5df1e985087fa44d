// One call from a parsed Domain + Problem to a checked, scheduled plan: ground, search, schedule,
// then validate on the lifted model. What `proxnav plan` and the mission runner call.
#pragma once

#include <memory>
#include <string>

#include "proxnav/pddl/plan.hpp"
#include "proxnav/pddl/planner.hpp"
#include "proxnav/pddl/task.hpp"

namespace proxnav::pddl {

struct SolveResult {
  SearchStatus status = SearchStatus::Unsolvable;
  Plan plan;                           ///< valid when status == Solved
  std::string reason;                  ///< why not solved
  std::shared_ptr<const Task> task;    ///< the ground task (null if grounding failed)
  std::size_t expanded = 0, generated = 0;
  double time_s = 0.0;                 ///< [s] grounding + search
};

/// Grounds and plans from the problem's initial state to its goal. The timeout in `options`
/// covers grounding and search together. A solved plan has passed validate_plan().
SolveResult solve(std::shared_ptr<const Domain> domain, std::shared_ptr<const Problem> problem,
                  const SearchOptions& options = {});

}  // namespace proxnav::pddl
