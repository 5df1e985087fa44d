// The ground planning task: facts, ground actions with per-phase conditions/effects, states, goals.
// Built once from a Domain and Problem (ground()); the planner, the executor and the validator use it.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "proxnav/pddl/model.hpp"

namespace proxnav::pddl {

/// Index of a ground fact in [0, Task::num_facts()).
using FactId = int;

/// A conjunction of ground literals: all `pos` facts true and all `neg` facts false.
struct Conjunction {
  std::vector<FactId> pos;
  std::vector<FactId> neg;
  bool empty() const { return pos.empty() && neg.empty(); }
};

/// Facts deleted then added by one happening (PDDL: add wins when a fact is in both).
struct GroundEffect {
  std::vector<FactId> add;
  std::vector<FactId> del;
};

/// A set of ground facts (a bitset over the task's facts). Cheap to copy and hash.
class State {
 public:
  State() = default;
  explicit State(std::size_t num_facts) : n_(num_facts), words_((num_facts + 63) / 64, 0) {}
  bool holds(FactId f) const { return (words_[f >> 6] >> (f & 63)) & 1u; }
  void set(FactId f, bool value) {
    const std::uint64_t bit = std::uint64_t{1} << (f & 63);
    if (value) {
      words_[f >> 6] |= bit;
    } else {
      words_[f >> 6] &= ~bit;
    }
  }
  std::size_t num_facts() const { return n_; }
  const std::vector<std::uint64_t>& words() const { return words_; }
  std::vector<std::uint64_t>& words() { return words_; }
  bool operator==(const State& o) const { return words_ == o.words_; }

 private:
  std::size_t n_ = 0;
  std::vector<std::uint64_t> words_;
};

/// True when every literal of `c` holds in `s`.
bool holds(const Conjunction& c, const State& s);
/// Applies one happening: deletes, then adds.
void apply(const GroundEffect& e, State& s);

/// A goal in disjunctive normal form: reached when any disjunct holds. No disjunct = unreachable.
struct Goal {
  std::vector<Conjunction> disjuncts;
  bool satisfied_by(const State& s) const {
    for (const auto& c : disjuncts)
      if (holds(c, s)) return true;
    return false;
  }
};

/// One ground instance of a domain action (one disjunct of its precondition if it has `or`).
struct GroundAction {
  int action = -1;               ///< index into Domain::actions
  std::vector<int> args;         ///< object ids (Problem::objects), one per parameter
  double duration_s = 0.0;       ///< 0 for plain actions
  double cost = 1.0;             ///< total-cost increase with :action-costs, else 1
  /// What the search adds for this action: `cost`, or under (:metric minimize (total-time)) the
  /// time it adds to a sequential plan, duration + kPlanEpsilon (so --optimal minimises makespan).
  double search_cost = 1.0;
  // PlanSys2 semantics, what the executor checks and applies:
  Conjunction at_start, over_all, at_end;
  GroundEffect start_effect, end_effect;
  // The same action compiled to one classical step (what the planner searches with):
  // `pre` = at_start + over_all + (over_all + at_end regressed through the start effects),
  // `effect` = start effects followed by end effects.
  Conjunction pre;
  GroundEffect effect;
};

/// Limit on the disjuncts of a ground goal (a condition's limit is GroundingOptions::max_dnf_terms).
inline constexpr std::size_t kMaxGoalDisjuncts = 100'000;

/// Options of ground().
struct GroundingOptions {
  /// Drop actions and facts not relaxed-reachable from the initial state. Replanning from a state
  /// that contains facts outside the task then needs a new task (ground an edited Problem).
  bool prune_unreachable = true;
  std::size_t max_actions = 2'000'000;   ///< limit on ground actions
  std::size_t max_dnf_terms = 10'000;    ///< limit on disjuncts per condition
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

class Task;
namespace detail {
class Grounder;
}

/// Outcome of ground(): a task, or why none was built (limit hit, deadline passed).
struct GroundResult {
  std::shared_ptr<const Task> task;  ///< null on failure
  bool timed_out = false;
  std::string error;
};

/// Grounds `problem` of `domain`: type filtering, static-predicate folding, DNF of conditions,
/// relaxed-reachability pruning.
GroundResult ground(std::shared_ptr<const Domain> domain, std::shared_ptr<const Problem> problem,
                    const GroundingOptions& options = {});

/// The ground task. Immutable once built; share it between planner, executor and validator.
class Task {
 public:
  const Domain& domain() const { return *domain_; }
  const Problem& problem() const { return *problem_; }

  std::size_t num_facts() const { return facts_.size(); }
  /// Predicate and object ids of a fact.
  const AtomIds& fact(FactId f) const { return facts_[f]; }
  /// "(robot_at r1 wp1)".
  std::string fact_name(FactId f) const;
  /// The fact with this predicate and these object names, if it is part of the task (facts that
  /// are static or can never become true are not).
  std::optional<FactId> find_fact(const std::string& predicate,
                                  const std::vector<std::string>& args) const;

  const std::vector<GroundAction>& actions() const { return actions_; }
  /// "(approach r1 p1)".
  std::string action_name(int op) const;
  /// Ground actions with this action name and argument names (several if the precondition is a
  /// disjunction); empty when the action is not applicable in any reachable state.
  std::vector<int> find_actions(const std::string& name, const std::vector<std::string>& args) const;

  const State& initial_state() const { return init_; }
  const Goal& goal() const { return goal_; }
  /// Sets a fact by name in `s`. Returns false (and leaves `s`) when the fact is not in the task.
  bool set_fact(State& s, const std::string& predicate, const std::vector<std::string>& args,
                bool value) const;
  /// All facts true in `s`, as names.
  std::vector<std::string> fact_names(const State& s) const;

  /// Grounds a goal formula (e.g. from parse_goal) against this task; static atoms are folded
  /// with the initial state, facts outside the task count as false. Throws std::runtime_error
  /// when the goal's DNF has more than kMaxGoalDisjuncts disjuncts or `deadline` passes.
  Goal ground_goal(const Formula& goal, const std::vector<TypedVar>& variables,
                   std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt) const;
  /// True when some literal in `goal` refers to a static predicate (folded, never changes).
  bool is_static_predicate(int predicate) const { return static_pred_[predicate]; }

 private:
  friend class detail::Grounder;
  friend GroundResult ground(std::shared_ptr<const Domain>, std::shared_ptr<const Problem>,
                             const GroundingOptions&);
  struct KeyHash {
    std::size_t operator()(const std::vector<int>& v) const {
      std::size_t h = 1469598103934665603ull;
      for (int x : v) h = (h ^ static_cast<std::size_t>(x + 1)) * 1099511628211ull;
      return h;
    }
  };
  std::shared_ptr<const Domain> domain_;
  std::shared_ptr<const Problem> problem_;
  std::vector<AtomIds> facts_;
  std::unordered_map<std::vector<int>, FactId, KeyHash> fact_index_;   // {pred, args...}
  std::unordered_map<std::vector<int>, char, KeyHash> static_true_;     // static init atoms
  std::vector<char> static_pred_;
  std::vector<std::vector<int>> objects_of_type_;                       // per type id
  std::vector<GroundAction> actions_;
  State init_;
  Goal goal_;
};

}  // namespace proxnav::pddl
