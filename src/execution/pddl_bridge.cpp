#include "proxnav/execution/pddl_bridge.hpp"

#include <functional>
#include <stdexcept>

#include "proxnav/pddl/solve.hpp"

namespace proxnav::execution {
namespace {

using pddl::EffectKind;
using pddl::FormulaKind;

/// Resolves names and quantifier ranges of one domain/problem pair.
struct Grounder {
  const pddl::Domain& domain;
  const pddl::Problem& problem;
  const std::vector<pddl::TypedVar>& vars;
  std::vector<int> b;

  int object_of(const pddl::Term& t) const { return t.is_variable ? b[t.index] : t.index; }

  Fact fact_of(int predicate, const std::vector<pddl::Term>& terms) const {
    Fact f;
    f.predicate = domain.predicates[predicate].name;
    for (const auto& t : terms) {
      const int o = object_of(t);
      f.args.push_back(o >= 0 && o < static_cast<int>(problem.objects.size())
                           ? problem.objects[o].name
                           : "?unbound");
    }
    return f;
  }

  /// Calls `f` once per assignment of the problem's objects to `slots` (by type), in object order.
  void quantify(const std::vector<int>& slots, std::size_t k, const std::function<void()>& f) {
    if (k == slots.size()) return f();
    const auto& var = vars[slots[k]];
    for (int o = 0; o < static_cast<int>(problem.objects.size()); ++o) {
      if (!domain.has_type(problem.objects[o].types, var.types)) continue;
      b[slots[k]] = o;
      quantify(slots, k + 1, f);
    }
    b[slots[k]] = -1;
  }

  Condition condition(const pddl::Formula& f) {
    switch (f.kind) {
      case FormulaKind::True: return Condition::truth();
      case FormulaKind::Atom: return Condition::fact(fact_of(f.predicate, f.terms));
      case FormulaKind::Equal:
        return object_of(f.terms[0]) == object_of(f.terms[1]) ? Condition::truth()
                                                              : Condition::falsity();
      case FormulaKind::Not: return negate(condition(f.children[0]));
      case FormulaKind::And:
      case FormulaKind::Or: {
        std::vector<Condition> parts;
        for (const auto& c : f.children) parts.push_back(condition(c));
        return combine(f.kind == FormulaKind::And, std::move(parts));
      }
      case FormulaKind::Imply:
        return combine(false, {negate(condition(f.children[0])), condition(f.children[1])});
      case FormulaKind::Exists:
      case FormulaKind::Forall: {
        std::vector<Condition> parts;
        quantify(f.bound, 0, [&] { parts.push_back(condition(f.children[0])); });
        return combine(f.kind == FormulaKind::Forall, std::move(parts));
      }
    }
    return Condition::falsity();
  }

  static Condition negate(Condition c) {
    if (c.kind() == Condition::Kind::True) return Condition::falsity();
    if (c.kind() == Condition::Kind::False) return Condition::truth();
    if (c.kind() == Condition::Kind::Not) return c.children().front();
    return Condition::negation(std::move(c));
  }

  /// And/Or with constant children folded; a single remaining child stands alone.
  static Condition combine(bool conj, std::vector<Condition> parts) {
    const auto neutral = conj ? Condition::Kind::True : Condition::Kind::False;
    const auto absorbing = conj ? Condition::Kind::False : Condition::Kind::True;
    std::vector<Condition> kept;
    for (auto& p : parts) {
      if (p.kind() == absorbing) return p;
      if (p.kind() == neutral) continue;
      // Flatten nested conjunctions / disjunctions of the same kind.
      if (p.kind() == (conj ? Condition::Kind::And : Condition::Kind::Or)) {
        for (const auto& c : p.children()) kept.push_back(c);
        continue;
      }
      kept.push_back(std::move(p));
    }
    if (kept.empty()) return conj ? Condition::truth() : Condition::falsity();
    if (kept.size() == 1) return std::move(kept.front());
    return conj ? Condition::all(std::move(kept)) : Condition::any(std::move(kept));
  }

  void effects(const pddl::Effect& e, Effects& out) {
    switch (e.kind) {
      case EffectKind::And:
        for (const auto& c : e.children) effects(c, out);
        return;
      case EffectKind::Literal:
        (e.positive ? out.add : out.del).push_back(fact_of(e.predicate, e.terms));
        return;
      case EffectKind::Forall:
        quantify(e.bound, 0, [&] { effects(e.children[0], out); });
        return;
      case EffectKind::IncreaseCost: return;
    }
  }
};

/// Object id of `name`, or -1.
int object_id(const pddl::Problem& problem, const std::string& name) {
  auto it = problem.object_index.find(name);
  return it == problem.object_index.end() ? -1 : it->second;
}

/// Converts a knowledge-base fact to predicate/object ids. Returns false with `why` set for an
/// unknown object or a wrong arity; `skip` is set for a predicate the domain does not declare.
bool atom_of(const pddl::Domain& domain, const pddl::Problem& problem, const Fact& f,
             pddl::AtomIds& out, bool& skip, std::string* why) {
  skip = false;
  auto pit = domain.predicate_index.find(f.predicate);
  if (pit == domain.predicate_index.end()) {
    skip = true;
    return true;
  }
  out.predicate = pit->second;
  const auto& pred = domain.predicates[pit->second];
  if (pred.params.size() != f.args.size()) {
    if (why)
      *why = "fact " + f.to_string() + ": '" + f.predicate + "' takes " +
             std::to_string(pred.params.size()) + " arguments";
    return false;
  }
  out.args.clear();
  for (const auto& a : f.args) {
    const int o = object_id(problem, a);
    if (o < 0) {
      if (why) *why = "fact " + f.to_string() + ": unknown object '" + a + "'";
      return false;
    }
    out.args.push_back(o);
  }
  return true;
}

/// Converts a ground Condition back to a PDDL formula (facts with object terms).
bool formula_of(const pddl::Domain& domain, const pddl::Problem& problem, const Condition& c,
                pddl::Formula& out, std::string* why) {
  out = pddl::Formula{};
  switch (c.kind()) {
    case Condition::Kind::True: out.kind = FormulaKind::True; return true;
    case Condition::Kind::False: out.kind = FormulaKind::Or; return true;
    case Condition::Kind::Fact: {
      pddl::AtomIds atom;
      bool skip = false;
      if (!atom_of(domain, problem, c.atom(), atom, skip, why)) return false;
      if (skip) {
        if (why) *why = "goal " + c.atom().to_string() + ": unknown predicate '" +
                        c.atom().predicate + "'";
        return false;
      }
      out.kind = FormulaKind::Atom;
      out.predicate = atom.predicate;
      for (int o : atom.args) out.terms.push_back(pddl::Term{false, o});
      return true;
    }
    case Condition::Kind::Not:
    case Condition::Kind::And:
    case Condition::Kind::Or:
      out.kind = c.kind() == Condition::Kind::Not   ? FormulaKind::Not
                 : c.kind() == Condition::Kind::And ? FormulaKind::And
                                                    : FormulaKind::Or;
      for (const auto& child : c.children()) {
        out.children.emplace_back();
        if (!formula_of(domain, problem, child, out.children.back(), why)) return false;
      }
      return true;
  }
  return false;
}

}  // namespace

Condition ground_condition(const pddl::Domain& domain, const pddl::Problem& problem,
                           const pddl::Formula& formula, const std::vector<pddl::TypedVar>& vars,
                           std::vector<int> binding) {
  binding.resize(vars.size(), -1);
  Grounder g{domain, problem, vars, std::move(binding)};
  return g.condition(formula);
}

Effects ground_effects(const pddl::Domain& domain, const pddl::Problem& problem,
                       const pddl::Effect& effect, const std::vector<pddl::TypedVar>& vars,
                       std::vector<int> binding) {
  binding.resize(vars.size(), -1);
  Grounder g{domain, problem, vars, std::move(binding)};
  Effects out;
  g.effects(effect, out);
  return out;
}

KnowledgeBase knowledge_from_problem(const pddl::Domain& domain, const pddl::Problem& problem) {
  KnowledgeBase kb;
  for (const auto& o : problem.objects)
    kb.set_object(o.name, o.types.empty() ? "object" : domain.type_names[o.types.front()]);
  for (const auto& a : problem.init) {
    Fact f;
    f.predicate = domain.predicates[a.predicate].name;
    for (int o : a.args) f.args.push_back(problem.objects[o].name);
    kb.add(f);
  }
  kb.set_goal(ground_condition(domain, problem, problem.goal, problem.goal_variables, {}));
  return kb;
}

TimedPlan to_timed_plan(const pddl::Plan& plan, const pddl::Domain& domain,
                        const pddl::Problem& problem) {
  TimedPlan out;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const pddl::PlanStep& ps = plan.steps[i];
    auto ait = domain.action_index.find(ps.action);
    if (ait == domain.action_index.end())
      throw std::invalid_argument("plan step " + std::to_string(i) + ": unknown action '" +
                                  ps.action + "'");
    const pddl::Action& act = domain.actions[ait->second];
    if (ps.args.size() != static_cast<std::size_t>(act.num_parameters))
      throw std::invalid_argument("plan step " + std::to_string(i) + ": '" + ps.action +
                                  "' takes " + std::to_string(act.num_parameters) + " arguments");
    std::vector<int> binding(act.variables.size(), -1);
    for (std::size_t k = 0; k < ps.args.size(); ++k) {
      const int o = object_id(problem, ps.args[k]);
      if (o < 0)
        throw std::invalid_argument("plan step " + std::to_string(i) + ": unknown object '" +
                                    ps.args[k] + "'");
      binding[k] = o;
    }
    PlanStep s;
    s.id = i;
    s.action = ps.action;
    s.args = ps.args;
    s.start_s = ps.start_s;
    s.duration_s = ps.duration_s;
    s.at_start = ground_condition(domain, problem, act.at_start, act.variables, binding);
    s.over_all = ground_condition(domain, problem, act.over_all, act.variables, binding);
    s.at_end = ground_condition(domain, problem, act.at_end, act.variables, binding);
    s.start_effects = ground_effects(domain, problem, act.start_effect, act.variables, binding);
    s.end_effects = ground_effects(domain, problem, act.end_effect, act.variables, binding);
    out.steps.push_back(std::move(s));
  }
  out.sort();
  return out;
}

TimedPlan to_timed_plan(const pddl::Plan& plan, const pddl::Task& task) {
  return to_timed_plan(plan, task.domain(), task.problem());
}

std::optional<pddl::Problem> problem_from_knowledge(const pddl::Domain& domain,
                                                    const pddl::Problem& problem,
                                                    const KnowledgeBase& kb,
                                                    std::string* why_not) {
  pddl::Problem p = problem;
  p.init.clear();
  for (const auto& f : kb.facts()) {
    pddl::AtomIds atom;
    bool skip = false;
    if (!atom_of(domain, problem, f, atom, skip, why_not)) return std::nullopt;
    if (!skip) p.init.push_back(std::move(atom));
  }
  p.goal_variables.clear();
  if (!formula_of(domain, problem, kb.goal(), p.goal, why_not)) return std::nullopt;
  return p;
}

Replanner make_pddl_replanner(std::shared_ptr<const pddl::Domain> domain,
                              std::shared_ptr<const pddl::Problem> problem,
                              pddl::SearchOptions options) {
  return [domain = std::move(domain), problem = std::move(problem), options](
             const KnowledgeBase& kb, std::string* why_not) -> std::optional<TimedPlan> {
    std::optional<pddl::Problem> p = problem_from_knowledge(*domain, *problem, kb, why_not);
    if (!p) return std::nullopt;
    auto current = std::make_shared<const pddl::Problem>(std::move(*p));
    const pddl::SolveResult r = pddl::solve(domain, current, options);
    if (r.status != pddl::SearchStatus::Solved) {
      if (why_not)
        *why_not = std::string(pddl::to_string(r.status)) + (r.reason.empty() ? "" : ": " + r.reason);
      return std::nullopt;
    }
    return to_timed_plan(r.plan, *domain, *current);
  };
}

}  // namespace proxnav::execution
