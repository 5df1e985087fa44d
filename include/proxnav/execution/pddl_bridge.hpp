// Bridge from the PDDL module to execution: knowledge base from a problem, executable timed plan
// from a solved plan, and a replanner that plans from the knowledge base with the PDDL planner.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/execution/condition.hpp"
#include "proxnav/execution/effects.hpp"
#include "proxnav/execution/knowledge_base.hpp"
#include "proxnav/execution/plan_executor.hpp"
#include "proxnav/execution/plan_step.hpp"
#include "proxnav/pddl/model.hpp"
#include "proxnav/pddl/plan.hpp"
#include "proxnav/pddl/planner.hpp"
#include "proxnav/pddl/task.hpp"

namespace proxnav::execution {

/// Grounds a lifted formula. `binding` holds an object id (Problem::objects) per variable slot of
/// `vars` (unbound slots: -1; quantifiers bind theirs and expand over the problem's objects of
/// the variable's types). Equality is folded, `imply` becomes `(or (not a) c)`, and constant
/// parts are simplified away (e.g. `(not (= ?a ?b))` with distinct objects disappears).
Condition ground_condition(const pddl::Domain& domain, const pddl::Problem& problem,
                           const pddl::Formula& formula, const std::vector<pddl::TypedVar>& vars,
                           std::vector<int> binding);

/// Grounds a lifted effect (literals, `and`, `forall`; `increase total-cost` is ignored).
Effects ground_effects(const pddl::Domain& domain, const pddl::Problem& problem,
                       const pddl::Effect& effect, const std::vector<pddl::TypedVar>& vars,
                       std::vector<int> binding);

/// The problem's objects (name → first declared type), initial facts (static ones included:
/// the world may change them) and goal.
KnowledgeBase knowledge_from_problem(const pddl::Domain& domain, const pddl::Problem& problem);

/// Converts a solved plan into executable steps (id = plan index). Conditions and effects come
/// from the lifted actions bound to the step's arguments, so static facts such as `connected`
/// stay in the conditions and are checked against the knowledge base. Throws
/// std::invalid_argument when a step names an action or object the model does not have (a plan
/// from another problem).
TimedPlan to_timed_plan(const pddl::Plan& plan, const pddl::Domain& domain,
                        const pddl::Problem& problem);
/// Same, for a plan found on `task` (uses the task's domain and problem).
TimedPlan to_timed_plan(const pddl::Plan& plan, const pddl::Task& task);

/// `problem` with the knowledge base's facts as its initial state and the knowledge base's goal
/// as its goal. Facts whose predicate the domain does not declare are world-only and skipped.
/// Returns nullopt with `why_not` set when a fact or the goal names an unknown object or has the
/// wrong arity, e.g. "fact (robot_at r9 home): unknown object 'r9'".
std::optional<pddl::Problem> problem_from_knowledge(const pddl::Domain& domain,
                                                    const pddl::Problem& problem,
                                                    const KnowledgeBase& kb,
                                                    std::string* why_not = nullptr);

/// A Replanner that plans from the knowledge base's current facts to its goal with
/// pddl::solve (grounding again each time, so facts the initial problem never reached work).
/// On failure `why_not` is "<status>: <reason>", e.g. "unsolvable: goal not reachable". Note:
/// `options.timeout_s` is wall-clock; leave it 0 (use max_states) for fully deterministic runs.
Replanner make_pddl_replanner(std::shared_ptr<const pddl::Domain> domain,
                              std::shared_ptr<const pddl::Problem> problem,
                              pddl::SearchOptions options = {});

}  // namespace proxnav::execution
