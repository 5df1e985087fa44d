#include "proxnav/execution/knowledge_base.hpp"

#include <algorithm>

namespace proxnav::execution {

bool KnowledgeBase::add(const Fact& f) {
  if (!facts_.insert(f).second) return false;
  ++version_;
  return true;
}

bool KnowledgeBase::remove(const Fact& f) {
  if (facts_.erase(f) == 0) return false;
  ++version_;
  return true;
}

std::vector<Fact> KnowledgeBase::facts_of(const std::string& predicate) const {
  std::vector<Fact> out;
  for (auto it = facts_.lower_bound(Fact{predicate, {}});
       it != facts_.end() && it->predicate == predicate; ++it)
    out.push_back(*it);
  return out;
}

void KnowledgeBase::clear_facts() {
  if (facts_.empty()) return;
  facts_.clear();
  ++version_;
}

Effects KnowledgeBase::apply(const Effects& e) {
  Effects net;
  for (const auto& f : e.del)
    if (remove(f)) net.del.push_back(f);
  for (const auto& f : e.add) {
    if (add(f)) {
      // Deleted then re-added: no net change for this fact.
      auto it = std::find(net.del.begin(), net.del.end(), f);
      if (it != net.del.end())
        net.del.erase(it);
      else
        net.add.push_back(f);
    }
  }
  return net;
}

void KnowledgeBase::revert(const Effects& net_change) {
  for (const auto& f : net_change.add) remove(f);
  for (const auto& f : net_change.del) add(f);
}

void KnowledgeBase::set_object(const std::string& name, const std::string& type) {
  auto [it, inserted] = objects_.emplace(name, type);
  if (!inserted) {
    if (it->second == type) return;
    it->second = type;
  }
  ++version_;
}

std::optional<std::string> KnowledgeBase::object_type(const std::string& name) const {
  auto it = objects_.find(name);
  if (it == objects_.end()) return std::nullopt;
  return it->second;
}

void KnowledgeBase::set_goal(Condition goal) {
  goal_ = std::move(goal);
  ++version_;
}

}  // namespace proxnav::execution
