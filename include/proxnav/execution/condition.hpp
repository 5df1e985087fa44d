// A ground condition tree (true, false, fact, not, and, or) evaluated against the knowledge base.
// Holds the at-start / over-all / at-end conditions of plan steps and the mission goal.
#pragma once

#include <string>
#include <vector>

#include "proxnav/execution/fact.hpp"

namespace proxnav::execution {

class KnowledgeBase;

/// A ground condition. PDDL equality is folded into True/False when grounding; negative
/// preconditions are Not(Fact) under the closed-world assumption. A default-constructed
/// Condition is True.
class Condition {
 public:
  enum class Kind { True, False, Fact, Not, And, Or };

  Condition() = default;
  static Condition truth();
  static Condition falsity();
  static Condition fact(Fact f);
  static Condition fact(std::string predicate, std::vector<std::string> args);
  static Condition negation(Condition c);
  /// Conjunction; an empty one is True.
  static Condition all(std::vector<Condition> children);
  /// Disjunction; an empty one is False.
  static Condition any(std::vector<Condition> children);

  Kind kind() const { return kind_; }
  /// The fact of a Fact node (empty otherwise).
  const Fact& atom() const { return fact_; }
  /// Children of Not (one), And and Or.
  const std::vector<Condition>& children() const { return children_; }
  /// True for the True node and for an And without children.
  bool is_trivially_true() const;

  /// Evaluates against the current facts (closed world: absent = false).
  bool holds(const KnowledgeBase& kb) const;
  /// Empty when the condition holds; otherwise a human-readable reason naming the first unmet
  /// part in document order, e.g. "(robot_at r1 home) is false" or "(door_open d1) is true"
  /// (for a negated fact).
  std::string first_unmet(const KnowledgeBase& kb) const;
  /// PDDL text, e.g. "(and (robot_at r1 home) (not (busy r1)))"; True is "(and)".
  std::string to_string() const;

 private:
  Kind kind_ = Kind::True;
  Fact fact_;
  std::vector<Condition> children_;
};

}  // namespace proxnav::execution
