// The lifted PDDL model: types, objects, predicates, formulas, effects, actions, domain and problem.
// Produced by the reader (reader.hpp), consumed by grounding (task.hpp) and the validator.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

namespace proxnav::pddl {

/// 1-based source position (0 = unknown).
struct SourceLoc {
  int line = 0;
  int column = 0;
};

/// An argument of an atom: a variable slot of the enclosing action/goal, or an object id.
struct Term {
  bool is_variable = false;
  int index = -1;  ///< variable slot or object id (Problem::objects / Domain::constants)
};

/// A typed variable; `types` holds more than one entry for `(either a b)`.
struct TypedVar {
  std::string name;  ///< with the leading '?'
  std::vector<int> types;
};

enum class FormulaKind { True, Atom, Equal, Not, And, Or, Imply, Exists, Forall };

/// A condition (precondition, goal, durative condition part). Quantifiers bind variable slots.
struct Formula {
  FormulaKind kind = FormulaKind::True;
  int predicate = -1;             ///< Atom
  std::vector<Term> terms;        ///< Atom arguments; Equal: the two terms
  std::vector<Formula> children;  ///< Not (1), And/Or (n), Imply (2), Exists/Forall (1)
  std::vector<int> bound;         ///< Exists/Forall: the variable slots they bind
  SourceLoc loc;
};

enum class EffectKind { And, Literal, Forall, IncreaseCost };

/// An effect: literals, conjunctions, universal effects and `(increase (total-cost) N)`.
struct Effect {
  EffectKind kind = EffectKind::And;
  bool positive = true;          ///< Literal
  int predicate = -1;            ///< Literal
  std::vector<Term> terms;       ///< Literal
  std::vector<Effect> children;  ///< And, Forall (1)
  std::vector<int> bound;        ///< Forall
  double amount = 0.0;           ///< IncreaseCost
  SourceLoc loc;
};

/// A plain `:action` or a `:durative-action` with a fixed duration. A plain action is stored as
/// one with duration 0, its precondition in `at_start` and its effect in `end_effect`.
struct Action {
  std::string name;
  std::vector<TypedVar> variables;  ///< parameters first, then quantifier variables
  int num_parameters = 0;
  bool durative = false;
  double duration_s = 0.0;          ///< [s] (PDDL time units)
  Formula at_start, over_all, at_end;
  Effect start_effect, end_effect;
  SourceLoc loc;
};

struct Predicate {
  std::string name;
  std::vector<TypedVar> params;
};

struct Object {
  std::string name;
  std::vector<int> types;  ///< declared type(s)
};

/// A ground atom by ids: predicate and object ids.
struct AtomIds {
  int predicate = -1;
  std::vector<int> args;
  bool operator==(const AtomIds& o) const { return predicate == o.predicate && args == o.args; }
};

struct Domain {
  std::string file;
  std::string name;
  std::vector<std::string> requirements;      ///< as written, e.g. ":typing"
  std::vector<std::string> type_names;        ///< [0] = "object"
  std::vector<int> type_parent;               ///< parent type id, -1 for object
  std::vector<Object> constants;
  std::vector<Predicate> predicates;
  std::vector<std::string> functions;         ///< declared function names (only total-cost is used)
  std::vector<std::vector<TypedVar>> function_params;  ///< the parameters of functions[k]
  std::vector<Action> actions;
  bool uses_action_costs = false;             ///< some effect increases total-cost
  std::unordered_map<std::string, int> type_index, predicate_index, action_index, constant_index;

  /// True when type `t` equals `super` or descends from it.
  bool is_subtype(int t, int super) const {
    for (int k = t; k >= 0; k = type_parent[k])
      if (k == super) return true;
    return false;
  }
  /// True when an object with declared types `obj_types` belongs to one of `types`.
  bool has_type(const std::vector<int>& obj_types, const std::vector<int>& types) const {
    for (int a : obj_types)
      for (int b : types)
        if (is_subtype(a, b)) return true;
    return false;
  }
};

struct Problem {
  std::string file;
  std::string name;
  std::string domain_name;
  std::vector<Object> objects;                ///< domain constants first, then :objects
  std::unordered_map<std::string, int> object_index;
  std::vector<AtomIds> init;                  ///< positive initial atoms (closed world)
  Formula goal;
  std::vector<TypedVar> goal_variables;       ///< slots bound by quantifiers in the goal
  bool minimize_cost = false;                 ///< (:metric minimize (total-cost))
  bool minimize_time = false;                 ///< (:metric minimize (total-time)): makespan
};

}  // namespace proxnav::pddl
