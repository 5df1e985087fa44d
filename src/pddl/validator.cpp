// Lifted plan validation: a set of ground atoms as the state, formulas evaluated directly.
#include "proxnav/pddl/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace proxnav::pddl {
namespace {

using Atom = std::vector<int>;  // {predicate, args...}

class Checker {
 public:
  Checker(const Domain& d, const Problem& p) : d_(d), p_(p) {
    for (const auto& a : p.init) {
      Atom k{a.predicate};
      k.insert(k.end(), a.args.begin(), a.args.end());
      state_.insert(std::move(k));
    }
  }

  std::string atom_name(const Atom& a) const {
    std::string s = "(" + d_.predicates[a[0]].name;
    for (std::size_t k = 1; k < a.size(); ++k) s += " " + p_.objects[a[k]].name;
    return s + ")";
  }

  Atom atom(int pred, const std::vector<Term>& terms, const std::vector<int>& b) const {
    Atom a{pred};
    for (const Term& t : terms) a.push_back(t.is_variable ? b[t.index] : t.index);
    return a;
  }

  template <class F>
  bool all_bindings(const std::vector<int>& slots, std::size_t k, std::vector<int>& b,
                    const std::vector<TypedVar>& vars, bool want, F&& f) const {
    // Returns `want` if f returns `want` for some binding, else !want.
    if (k == slots.size()) return f() == want ? want : !want;
    for (std::size_t o = 0; o < p_.objects.size(); ++o) {
      if (!d_.has_type(p_.objects[o].types, vars[slots[k]].types)) continue;
      b[slots[k]] = static_cast<int>(o);
      if (all_bindings(slots, k + 1, b, vars, want, f) == want) return want;
    }
    return !want;
  }

  bool eval(const Formula& f, std::vector<int>& b, const std::vector<TypedVar>& vars) const {
    switch (f.kind) {
      case FormulaKind::True: return true;
      case FormulaKind::Atom: return state_.count(atom(f.predicate, f.terms, b)) > 0;
      case FormulaKind::Equal: {
        const int x = f.terms[0].is_variable ? b[f.terms[0].index] : f.terms[0].index;
        const int y = f.terms[1].is_variable ? b[f.terms[1].index] : f.terms[1].index;
        return x == y;
      }
      case FormulaKind::Not: return !eval(f.children[0], b, vars);
      case FormulaKind::And:
        for (const auto& c : f.children)
          if (!eval(c, b, vars)) return false;
        return true;
      case FormulaKind::Or:
        for (const auto& c : f.children)
          if (eval(c, b, vars)) return true;
        return false;
      case FormulaKind::Imply: return !eval(f.children[0], b, vars) || eval(f.children[1], b, vars);
      case FormulaKind::Exists:
        return all_bindings(f.bound, 0, b, vars, true, [&] { return eval(f.children[0], b, vars); });
      case FormulaKind::Forall:
        return !all_bindings(f.bound, 0, b, vars, true, [&] { return !eval(f.children[0], b, vars); });
    }
    return false;
  }

  /// Why `f` fails: the first false conjunct, as text.
  std::string explain(const Formula& f, std::vector<int>& b, const std::vector<TypedVar>& vars) const {
    if (f.kind == FormulaKind::And) {
      for (const auto& c : f.children)
        if (!eval(c, b, vars)) return explain(c, b, vars);
    }
    if (f.kind == FormulaKind::Atom) return atom_name(atom(f.predicate, f.terms, b)) + " is false";
    if (f.kind == FormulaKind::Not && f.children[0].kind == FormulaKind::Atom)
      return atom_name(atom(f.children[0].predicate, f.children[0].terms, b)) + " is true, must be false";
    if (f.kind == FormulaKind::Equal || (f.kind == FormulaKind::Not && f.children[0].kind == FormulaKind::Equal))
      return "equality condition at line " + std::to_string(f.loc.line) + ":" + std::to_string(f.loc.column) + " is false";
    return "condition at line " + std::to_string(f.loc.line) + ":" + std::to_string(f.loc.column) + " is not satisfied";
  }

  void collect(const Effect& e, std::vector<int>& b, const std::vector<TypedVar>& vars,
               std::vector<Atom>& add, std::vector<Atom>& del, double& cost) const {
    switch (e.kind) {
      case EffectKind::And:
        for (const auto& c : e.children) collect(c, b, vars, add, del, cost);
        return;
      case EffectKind::Literal:
        (e.positive ? add : del).push_back(atom(e.predicate, e.terms, b));
        return;
      case EffectKind::Forall:
        all_bindings(e.bound, 0, b, vars, true, [&] {
          collect(e.children[0], b, vars, add, del, cost);
          return false;
        });
        return;
      case EffectKind::IncreaseCost:
        cost += e.amount;
        return;
    }
  }

  double apply(const Effect& e, std::vector<int>& b, const std::vector<TypedVar>& vars) {
    std::vector<Atom> add, del;
    double cost = 0.0;
    collect(e, b, vars, add, del, cost);
    for (const auto& a : del) changes_ += state_.erase(a);
    for (const auto& a : add) changes_ += state_.insert(a).second ? 1 : 0;
    return cost;
  }

  const Domain& d_;
  const Problem& p_;
  std::set<Atom> state_;
  std::size_t changes_ = 0;  ///< atoms added or removed so far (unchanged state: nothing to recheck)
};

std::string call_text(const PlanLine& s) {
  std::string out = "(" + s.action;
  for (const auto& a : s.args) out += " " + a;
  return out + ")";
}

}  // namespace

namespace {

/// One plan step, resolved against the domain: its action, its argument binding and its interval.
struct Resolved {
  const Action* action = nullptr;
  std::vector<int> binding;
  double start_s = 0.0;
  double end_s = 0.0;
  bool instant = true;  ///< ends at its start (a classical plan's step, or zero duration)
};

/// A happening: a step starting or ending. `key_s` is the time rounded to a microsecond, so
/// times that differ only by decimal rounding (10.001 + 10 vs 20.001) count as simultaneous.
struct Happening {
  double key_s = 0.0;
  bool is_end = false;
  int step = 0;
};

}  // namespace

ValidationResult validate_plan(const Domain& domain, const Problem& problem, std::vector<PlanLine> steps) {
  ValidationResult r;
  const bool timed = std::all_of(steps.begin(), steps.end(), [](const PlanLine& s) { return s.start_s.has_value(); });
  if (timed) {
    std::stable_sort(steps.begin(), steps.end(), [](const PlanLine& a, const PlanLine& b) { return *a.start_s < *b.start_s; });
  }
  auto failed = [&](std::size_t k, const std::string& why) {
    r.valid = false;
    r.step = static_cast<int>(k);
    r.line = steps[k].line;
    r.reason = "step " + std::to_string(k + 1) + " " + call_text(steps[k]) + ": " + why;
    return r;
  };

  // Static checks first: every step names a known action with objects of the right types.
  std::vector<Resolved> res(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const PlanLine& s = steps[k];
    auto ait = domain.action_index.find(s.action);
    if (ait == domain.action_index.end()) return failed(k, "unknown action '" + s.action + "'");
    const Action& a = domain.actions[ait->second];
    if (s.args.size() != static_cast<std::size_t>(a.num_parameters))
      return failed(k, "action '" + a.name + "' takes " + std::to_string(a.num_parameters) + " arguments, got " +
                           std::to_string(s.args.size()));
    std::vector<int> b(a.variables.size(), -1);
    for (int i = 0; i < a.num_parameters; ++i) {
      auto oit = problem.object_index.find(s.args[i]);
      if (oit == problem.object_index.end()) return failed(k, "unknown object '" + s.args[i] + "'");
      if (!domain.has_type(problem.objects[oit->second].types, a.variables[i].types))
        return failed(k, "object '" + s.args[i] + "' does not have the type of parameter " + a.variables[i].name);
      b[i] = oit->second;
    }
    if (s.duration_s && std::fabs(*s.duration_s - a.duration_s) > 1e-6)
      return failed(k, "duration " + std::to_string(*s.duration_s) + " differs from the domain's " +
                           std::to_string(a.duration_s));
    res[k].action = &a;
    res[k].binding = std::move(b);
    res[k].start_s = timed ? *s.start_s : static_cast<double>(k);
    res[k].end_s = timed ? res[k].start_s + a.duration_s : res[k].start_s;
    res[k].instant = !timed || res[k].end_s - res[k].start_s <= 1e-6;
  }

  // Happenings in time order. A classical plan is sequential: each step ends before the next
  // starts. In a timed plan steps may overlap; at one instant ends come before starts (a step
  // may start when another ends), ties in plan order. A step of zero duration ends at its start.
  std::vector<Happening> hs;
  for (std::size_t k = 0; k < res.size(); ++k) {
    hs.push_back({std::round(res[k].start_s * 1e6) / 1e6, false, static_cast<int>(k)});
    if (!res[k].instant) hs.push_back({std::round(res[k].end_s * 1e6) / 1e6, true, static_cast<int>(k)});
  }
  if (timed) {
    std::stable_sort(hs.begin(), hs.end(), [](const Happening& x, const Happening& y) {
      if (x.key_s != y.key_s) return x.key_s < y.key_s;
      return x.is_end && !y.is_end;
    });
  }

  Checker c(domain, problem);
  std::vector<int> active;  // running steps with an over-all condition, in start order
  std::size_t checked_at = 0;  // c.changes_ when the running steps were last checked
  std::vector<double> cost(res.size(), 0.0);
  auto time_text = [](double t) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.3f", t);
    return std::string(buf);
  };
  // After a happening, every step still running must have its over-all condition.
  auto invariants_hold = [&](std::size_t by, bool by_end, ValidationResult& out) {
    if (c.changes_ == checked_at) return true;
    checked_at = c.changes_;
    for (int j : active) {
      Resolved& o = res[j];
      if (c.eval(o.action->over_all, o.binding, o.action->variables)) continue;
      out = failed(static_cast<std::size_t>(j),
                   "over all: " + c.explain(o.action->over_all, o.binding, o.action->variables) + " after step " +
                       std::to_string(by + 1) + " " + call_text(steps[by]) + (by_end ? " ends" : " starts") +
                       " at " + time_text(by_end ? res[by].end_s : res[by].start_s));
      return false;
    }
    return true;
  };
  auto finish = [&](std::size_t k) -> bool {
    Resolved& s = res[k];
    const Action& a = *s.action;
    if (!c.eval(a.over_all, s.binding, a.variables)) {
      failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables));
      return false;
    }
    if (!c.eval(a.at_end, s.binding, a.variables)) {
      failed(k, "at end: " + c.explain(a.at_end, s.binding, a.variables));
      return false;
    }
    cost[k] += c.apply(a.end_effect, s.binding, a.variables);
    if (auto it = std::find(active.begin(), active.end(), static_cast<int>(k)); it != active.end()) active.erase(it);
    return invariants_hold(k, true, r);
  };
  for (const Happening& h : hs) {
    const auto k = static_cast<std::size_t>(h.step);
    Resolved& s = res[k];
    const Action& a = *s.action;
    if (h.is_end) {
      if (!finish(k)) return r;
      continue;
    }
    const char* start = a.durative ? "at start: " : "precondition: ";
    if (!c.eval(a.at_start, s.binding, a.variables)) return failed(k, start + c.explain(a.at_start, s.binding, a.variables));
    if (!c.eval(a.over_all, s.binding, a.variables))
      return failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables));
    cost[k] += c.apply(a.start_effect, s.binding, a.variables);
    if (!c.eval(a.over_all, s.binding, a.variables))
      return failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables));
    if (!invariants_hold(k, false, r)) return r;
    if (a.over_all.kind != FormulaKind::True) active.push_back(h.step);
    if (s.instant && !finish(k)) return r;
  }
  for (double x : cost) r.cost += domain.uses_action_costs ? x : 1.0;
  std::vector<int> gb(problem.goal_variables.size(), -1);
  if (!c.eval(problem.goal, gb, problem.goal_variables)) {
    r.valid = false;
    r.step = -1;
    r.reason = "goal not reached: " + c.explain(problem.goal, gb, problem.goal_variables);
    return r;
  }
  r.valid = true;
  return r;
}

}  // namespace proxnav::pddl
