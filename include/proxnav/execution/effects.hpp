// Ground effects of a plan step: facts to delete and facts to add.
// Applied to the knowledge base delete-then-add, as PDDL prescribes (an add wins over a delete).
#pragma once

#include <vector>

#include "proxnav/execution/fact.hpp"

namespace proxnav::execution {

/// A ground effect. `KnowledgeBase::apply` removes `del`, then inserts `add`.
struct Effects {
  std::vector<Fact> add;
  std::vector<Fact> del;

  bool empty() const { return add.empty() && del.empty(); }
};

}  // namespace proxnav::execution
