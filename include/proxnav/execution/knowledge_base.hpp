// The knowledge base: the set of facts that hold now (closed world), the objects and the goal.
// Filled from the PDDL problem, updated by plan-step effects and by the world between ticks.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "proxnav/execution/condition.hpp"
#include "proxnav/execution/effects.hpp"
#include "proxnav/execution/fact.hpp"

namespace proxnav::execution {

class KnowledgeBase {
 public:
  /// Inserts a fact; returns true when it was absent (the version is then incremented).
  bool add(const Fact& f);
  /// Removes a fact; returns true when it was present (the version is then incremented).
  bool remove(const Fact& f);
  bool contains(const Fact& f) const { return facts_.count(f) != 0; }
  /// All facts, sorted (predicate, then arguments): deterministic.
  std::vector<Fact> facts() const { return {facts_.begin(), facts_.end()}; }
  /// Facts of one predicate, sorted.
  std::vector<Fact> facts_of(const std::string& predicate) const;
  std::size_t size() const { return facts_.size(); }
  /// Removes every fact (objects and goal stay).
  void clear_facts();

  /// Applies an effect: deletes `e.del`, then adds `e.add`. Returns the net change so that it
  /// can be undone with `revert`.
  Effects apply(const Effects& e);
  /// Undoes a net change returned by `apply` (removes what it added, re-adds what it deleted).
  void revert(const Effects& net_change);

  /// Incremented on every change of facts, objects or goal; starts at 0.
  std::uint64_t version() const { return version_; }

  /// Declares (or re-types) an object.
  void set_object(const std::string& name, const std::string& type);
  /// Objects by name → type name, sorted by name.
  const std::map<std::string, std::string>& objects() const { return objects_; }
  std::optional<std::string> object_type(const std::string& name) const;

  /// The goal the plan must achieve (True when unset).
  void set_goal(Condition goal);
  const Condition& goal() const { return goal_; }

 private:
  std::set<Fact> facts_;
  std::map<std::string, std::string> objects_;
  Condition goal_;
  std::uint64_t version_ = 0;
};

}  // namespace proxnav::execution
