#include "proxnav/execution/condition.hpp"

#include "proxnav/execution/knowledge_base.hpp"

namespace proxnav::execution {

Condition Condition::truth() { return {}; }

Condition Condition::falsity() {
  Condition c;
  c.kind_ = Kind::False;
  return c;
}

Condition Condition::fact(Fact f) {
  Condition c;
  c.kind_ = Kind::Fact;
  c.fact_ = std::move(f);
  return c;
}

Condition Condition::fact(std::string predicate, std::vector<std::string> args) {
  return fact(Fact{std::move(predicate), std::move(args)});
}

Condition Condition::negation(Condition child) {
  Condition c;
  c.kind_ = Kind::Not;
  c.children_.push_back(std::move(child));
  return c;
}

Condition Condition::all(std::vector<Condition> children) {
  Condition c;
  c.kind_ = Kind::And;
  c.children_ = std::move(children);
  return c;
}

Condition Condition::any(std::vector<Condition> children) {
  Condition c;
  c.kind_ = Kind::Or;
  c.children_ = std::move(children);
  return c;
}

bool Condition::is_trivially_true() const {
  return kind_ == Kind::True || (kind_ == Kind::And && children_.empty());
}

bool Condition::holds(const KnowledgeBase& kb) const {
  switch (kind_) {
    case Kind::True: return true;
    case Kind::False: return false;
    case Kind::Fact: return kb.contains(fact_);
    case Kind::Not: return !children_.front().holds(kb);
    case Kind::And:
      for (const auto& c : children_)
        if (!c.holds(kb)) return false;
      return true;
    case Kind::Or:
      for (const auto& c : children_)
        if (c.holds(kb)) return true;
      return false;
  }
  return false;
}

std::string Condition::first_unmet(const KnowledgeBase& kb) const {
  switch (kind_) {
    case Kind::True: return {};
    case Kind::False: return "false";
    case Kind::Fact: return kb.contains(fact_) ? std::string{} : fact_.to_string() + " is false";
    case Kind::Not: {
      const Condition& c = children_.front();
      if (!c.holds(kb)) return {};
      return c.to_string() + " is true";
    }
    case Kind::And:
      for (const auto& c : children_) {
        std::string why = c.first_unmet(kb);
        if (!why.empty()) return why;
      }
      return {};
    case Kind::Or:
      return holds(kb) ? std::string{} : to_string() + " is false";
  }
  return {};
}

std::string Condition::to_string() const {
  switch (kind_) {
    case Kind::True: return "(and)";
    case Kind::False: return "(or)";
    case Kind::Fact: return fact_.to_string();
    case Kind::Not: return "(not " + children_.front().to_string() + ")";
    case Kind::And:
    case Kind::Or: {
      std::string s = kind_ == Kind::And ? "(and" : "(or";
      for (const auto& c : children_) s.append(" ").append(c.to_string());
      return s + ")";
    }
  }
  return {};
}

}  // namespace proxnav::execution
