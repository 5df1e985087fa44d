// Lifted plan validation: a set of ground atoms as the state, formulas evaluated directly.
#include "proxnav/pddl/validator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>
#include <set>
#include <unordered_map>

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
  /// `file` is where `f` is written (the domain for an action's conditions, the problem for the
  /// goal): a condition that is not one literal is named by its place there.
  std::string explain(const Formula& f, std::vector<int>& b, const std::vector<TypedVar>& vars,
                      const std::string& file) const {
    if (f.kind == FormulaKind::And) {
      for (const auto& c : f.children)
        if (!eval(c, b, vars)) return explain(c, b, vars, file);
    }
    const std::string at = (file.empty() ? "line " : file + ":") + std::to_string(f.loc.line) + ":" +
                           std::to_string(f.loc.column);
    if (f.kind == FormulaKind::Atom) return atom_name(atom(f.predicate, f.terms, b)) + " is false";
    if (f.kind == FormulaKind::Not && f.children[0].kind == FormulaKind::Atom)
      return atom_name(atom(f.children[0].predicate, f.children[0].terms, b)) + " is true, must be false";
    if (f.kind == FormulaKind::Equal || (f.kind == FormulaKind::Not && f.children[0].kind == FormulaKind::Equal))
      return "equality condition at " + at + " is false";
    return "condition at " + at + " is not satisfied";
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

  /// The ground atoms `f` reads, under every binding of its quantified variables.
  void reads(const Formula& f, std::vector<int>& b, const std::vector<TypedVar>& vars, std::vector<Atom>& out) const {
    switch (f.kind) {
      case FormulaKind::True:
      case FormulaKind::Equal: return;
      case FormulaKind::Atom: out.push_back(atom(f.predicate, f.terms, b)); return;
      case FormulaKind::Not:
      case FormulaKind::And:
      case FormulaKind::Or:
      case FormulaKind::Imply:
        for (const auto& c : f.children) reads(c, b, vars, out);
        return;
      case FormulaKind::Exists:
      case FormulaKind::Forall:
        all_bindings(f.bound, 0, b, vars, true, [&] {
          reads(f.children[0], b, vars, out);
          return false;
        });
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

/// A happening: a step starting or ending. `key_us` is its time in whole microseconds, so times
/// that differ only by decimal rounding (10.001 + 10 vs 20.001) count as simultaneous.
struct Happening {
  double key_us = 0.0;
  bool is_end = false;
  int step = 0;
};

/// How a happening uses an atom: its condition reads it, or its effects add or delete it.
enum Use { kReads = 0, kAdds = 1, kDeletes = 2 };
/// The ground atoms a happening reads, adds and deletes, each list sorted, without repeats.
using Touch = std::array<std::vector<Atom>, 3>;

struct AtomHash {
  std::size_t operator()(const Atom& a) const {
    std::size_t h = a.size();
    for (int x : a) h ^= static_cast<std::size_t>(x) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h;
  }
};

/// PDDL 2.1's rule that mutex happenings be at least epsilon apart (Fox & Long 2003, JAIR 20,
/// mutex actions; VAL's tolerance). Two happenings of different steps interfere on an atom when
/// they use it differently: one's effects add or delete what the other's condition reads, or
/// one adds what the other deletes (two readers, two adders or two deleters do not interfere).
/// Happenings enter in time order and leave in the same order; every atom counts its uses by the
/// happenings in the window, so a leaving happening is checked against all later ones in the
/// window in time linear in its own atoms, however many happenings share the window.
class SeparationCheck {
 public:
  struct Conflict {
    std::size_t other = 0;  ///< index of the later happening
    Atom atom;
    Use mine = kReads;    ///< how the leaving happening uses the atom
    Use theirs = kReads;  ///< how the later one does
  };

  /// Adds happening `h` (index in time order), the start or end of `step`, with its atoms.
  void enter(std::size_t h, int step, bool is_end, const Touch& touch) {
    Entry& e = window_.emplace_back();
    e.h = h;
    e.step = step;
    for (int u = 0; u < 3; ++u)
      for (const Atom& a : touch[u]) {
        Node& n = *counts_.try_emplace(a).first;
        ++n.second[u];
        e.nodes[u].push_back(&n);
      }
    // A step shorter than epsilon has its end in the window with its start; the two are ordered
    // by the step's duration and never checked against each other.
    if (!is_end) {
      starts_[step] = &e;
    } else if (auto it = starts_.find(step); it != starts_.end()) {
      it->second->own_end = &e;
    }
  }

  /// Removes happening `h`, the earliest in the window, and returns the earliest later happening
  /// of another step in the window that it interferes with.
  std::optional<Conflict> leave(std::size_t h) {
    if (window_.empty() || window_.front().h != h) return std::nullopt;  // not entered
    Entry& e = window_.front();
    for (int u = 0; u < 3; ++u)
      for (Node* n : e.nodes[u]) --n->second[u];
    bool any = false;
    for (int u = 0; u < 3 && !any; ++u)
      for (const Node* n : e.nodes[u]) {
        int others = 0;
        for (int v = 0; v < 3; ++v)
          if (v != u) others += n->second[v] - (e.own_end ? uses(*e.own_end, v, n) : 0);
        if (others > 0) {
          any = true;
          break;
        }
      }
    std::optional<Conflict> found;
    for (std::size_t k = 1; any && !found && k < window_.size(); ++k) {
      const Entry& o = window_[k];
      if (&o == e.own_end) continue;
      for (int v = 0; v < 3 && !found; ++v)
        for (const Node* n : o.nodes[v]) {
          const int u = use_of(e, n, v);
          if (u < 0) continue;
          found = Conflict{o.h, n->first, static_cast<Use>(u), static_cast<Use>(v)};
          break;
        }
    }
    std::vector<Node*> unused;
    for (int u = 0; u < 3; ++u)
      for (Node* n : e.nodes[u])
        if (n->second == std::array<int, 3>{0, 0, 0}) unused.push_back(n);
    std::sort(unused.begin(), unused.end());
    unused.erase(std::unique(unused.begin(), unused.end()), unused.end());
    for (Node* n : unused) counts_.erase(counts_.find(n->first));
    if (auto it = starts_.find(e.step); it != starts_.end() && it->second == &e) starts_.erase(it);
    window_.pop_front();
    return found;
  }

 private:
  using Node = std::pair<const Atom, std::array<int, 3>>;
  struct Entry {
    std::size_t h = 0;
    int step = 0;
    std::array<std::vector<Node*>, 3> nodes;  ///< per use, the atoms' counters
    const Entry* own_end = nullptr;           ///< the step's end, when it is in the window too
  };

  static int uses(const Entry& e, int v, const Node* n) {
    return std::find(e.nodes[v].begin(), e.nodes[v].end(), n) != e.nodes[v].end() ? 1 : 0;
  }
  /// A use of `n` by `e` other than `v`, or -1.
  static int use_of(const Entry& e, const Node* n, int v) {
    for (int u = 0; u < 3; ++u)
      if (u != v && uses(e, u, n)) return u;
    return -1;
  }

  std::unordered_map<Atom, std::array<int, 3>, AtomHash> counts_;  // node addresses are stable
  std::deque<Entry> window_;                                       // as are deque ends' elements
  std::unordered_map<int, Entry*> starts_;                         // step -> its start in the window
};


}  // namespace

ValidationResult validate_plan(const Domain& domain, const Problem& problem, std::vector<PlanLine> steps,
                               double epsilon_s) {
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

  for (std::size_t k = 1; !timed && k < steps.size(); ++k)
    if (steps[k].start_s.has_value() != steps[0].start_s.has_value())
      return failed(k, std::string(steps[0].start_s ? "has no start time, but step 1 has one"
                                                    : "has a start time, but step 1 has none") +
                           ": a plan gives start times for all its steps or for none");
  if (timed && !steps.empty() && steps.back().start_s && *steps.back().start_s > kMaxPlanTime)
    return failed(steps.size() - 1, "starts after 1e9 s, beyond the microsecond grid plan times are kept on");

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
    // A plain action takes no time: the duration popf prints for it ([0.001]) is not checked.
    // A durative one's is compared to the precision it is written with ("[0.333]" for 1/3 s), at
    // least to the microsecond.
    if (s.duration_s && a.durative) {
      const double unit = s.duration_decimals >= 0 ? std::pow(10.0, -s.duration_decimals) : 0.0;
      if (std::fabs(*s.duration_s - a.duration_s) > std::max(1e-6, 0.5 * unit * (1.0 + 1e-9)))
        return failed(k, "duration " + plan_time_text(*s.duration_s) + " differs from the domain's " +
                             plan_time_text(a.duration_s));
    }
    res[k].action = &a;
    res[k].binding = std::move(b);
    res[k].start_s = timed ? *s.start_s : static_cast<double>(k);
    res[k].end_s = timed ? res[k].start_s + a.duration_s : res[k].start_s;
    res[k].instant = !timed || res[k].end_s - res[k].start_s <= 1e-6;
  }

  // Happenings in time order. A classical plan is sequential: each step ends before the next
  // starts. In a timed plan steps may overlap; at one instant ends come before starts, ties in
  // plan order (with epsilon > 0, happenings at one instant do not interfere, so their order does
  // not change the verdict). A step of zero duration ends at its start.
  std::vector<Happening> hs;
  for (std::size_t k = 0; k < res.size(); ++k) {
    hs.push_back({std::round(res[k].start_s * 1e6), false, static_cast<int>(k)});
    if (!res[k].instant) hs.push_back({std::round(res[k].end_s * 1e6), true, static_cast<int>(k)});
  }
  if (timed) {
    std::stable_sort(hs.begin(), hs.end(), [](const Happening& x, const Happening& y) {
      if (x.key_us != y.key_us) return x.key_us < y.key_us;
      return x.is_end && !y.is_end;
    });
  }
  // Epsilon in whole microseconds, as the times are compared (at least one when on: mutex
  // happenings then may not be simultaneous); 0 turns the check off, as does a classical plan.
  const double eps_us = timed && epsilon_s > 0 ? std::max(1.0, std::round(epsilon_s * 1e6)) : 0.0;
  auto crowded = [&](std::size_t i) {  // another happening less than epsilon before or after
    return eps_us > 0 && ((i > 0 && hs[i].key_us - hs[i - 1].key_us < eps_us) ||
                          (i + 1 < hs.size() && hs[i + 1].key_us - hs[i].key_us < eps_us));
  };

  Checker c(domain, problem);
  std::vector<int> active;  // running steps with an over-all condition, in start order
  std::size_t checked_at = 0;  // c.changes_ when the running steps were last checked
  std::vector<double> cost(res.size(), 0.0);
  // The atoms happening `h` reads, adds and deletes. A step's over-all condition counts as read
  // at its start and at its end, where it is checked (PlanSys2's phases): a change to one of its
  // atoms within epsilon of either end point would make the outcome depend on the order.
  auto touch = [&](const Happening& h) {
    Touch t;
    Resolved& s = res[h.step];
    const Action& a = *s.action;
    double no_cost = 0.0;
    if (!h.is_end) {
      c.reads(a.at_start, s.binding, a.variables, t[kReads]);
      c.collect(a.start_effect, s.binding, a.variables, t[kAdds], t[kDeletes], no_cost);
    }
    c.reads(a.over_all, s.binding, a.variables, t[kReads]);
    if (h.is_end || s.instant) {
      c.reads(a.at_end, s.binding, a.variables, t[kReads]);
      c.collect(a.end_effect, s.binding, a.variables, t[kAdds], t[kDeletes], no_cost);
    }
    for (auto& atoms : t) {
      std::sort(atoms.begin(), atoms.end());
      atoms.erase(std::unique(atoms.begin(), atoms.end()), atoms.end());
    }
    return t;
  };
  auto part_text = [&](const Happening& h) {
    const Resolved& s = res[h.step];
    return "step " + std::to_string(h.step + 1) + " " + call_text(steps[h.step]) +
           (s.instant ? " at " : h.is_end ? " at end " : " at start ") + plan_time_text(h.key_us / 1e6);
  };
  // Happening `i` and the later `k.other` are mutex on `k.atom`; the later one is the failing step.
  auto mutex_failure = [&](std::size_t i, const SeparationCheck::Conflict& k) {
    const Happening& a = hs[i];
    const Happening& b = hs[k.other];
    static const char* const kVerb[] = {"reads", "adds", "deletes"};
    // Name the change first: "step 1 adds (p), which step 2 reads".
    const bool a_first = k.mine != kReads;
    const Happening& first = a_first ? a : b;
    const Happening& second = a_first ? b : a;
    r.valid = false;
    r.step = b.step;
    r.line = steps[b.step].line;
    r.reason = part_text(b) + " and " + part_text(a) + " are mutex: step " + std::to_string(first.step + 1) + " " +
               kVerb[a_first ? k.mine : k.theirs] + " " + c.atom_name(k.atom) + ", which step " +
               std::to_string(second.step + 1) + " " + kVerb[a_first ? k.theirs : k.mine] +
               "; mutex happenings must be at least " + plan_time_text(eps_us / 1e6) + " apart";
    return r;
  };
  // After a happening, every step still running must have its over-all condition.
  auto invariants_hold = [&](std::size_t by, bool by_end, ValidationResult& out) {
    if (c.changes_ == checked_at) return true;
    checked_at = c.changes_;
    for (int j : active) {
      Resolved& o = res[j];
      if (c.eval(o.action->over_all, o.binding, o.action->variables)) continue;
      out = failed(static_cast<std::size_t>(j),
                   "over all: " + c.explain(o.action->over_all, o.binding, o.action->variables, domain.file) + " after step " +
                       std::to_string(by + 1) + " " + call_text(steps[by]) + (by_end ? " ends" : " starts") +
                       " at " + plan_time_text(by_end ? res[by].end_s : res[by].start_s));
      return false;
    }
    return true;
  };
  auto finish = [&](std::size_t k) -> bool {
    Resolved& s = res[k];
    const Action& a = *s.action;
    if (!c.eval(a.over_all, s.binding, a.variables)) {
      failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables, domain.file));
      return false;
    }
    if (!c.eval(a.at_end, s.binding, a.variables)) {
      failed(k, "at end: " + c.explain(a.at_end, s.binding, a.variables, domain.file));
      return false;
    }
    cost[k] += c.apply(a.end_effect, s.binding, a.variables);
    if (auto it = std::find(active.begin(), active.end(), static_cast<int>(k)); it != active.end()) active.erase(it);
    return invariants_hold(k, true, r);
  };
  SeparationCheck separation;
  std::size_t entered = 0;  // happenings [0, entered) have been offered to `separation`
  for (std::size_t i = 0; i < hs.size(); ++i) {
    const Happening& h = hs[i];
    if (crowded(i)) {
      // Enter every later happening less than epsilon after this one, then check it against them.
      entered = std::max(entered, i);
      for (; entered < hs.size() && hs[entered].key_us - h.key_us < eps_us; ++entered)
        if (crowded(entered)) separation.enter(entered, hs[entered].step, hs[entered].is_end, touch(hs[entered]));
      if (auto conflict = separation.leave(i)) return mutex_failure(i, *conflict);
    }
    const auto k = static_cast<std::size_t>(h.step);
    Resolved& s = res[k];
    const Action& a = *s.action;
    if (h.is_end) {
      if (!finish(k)) return r;
      continue;
    }
    const char* start = a.durative ? "at start: " : "precondition: ";
    if (!c.eval(a.at_start, s.binding, a.variables)) return failed(k, start + c.explain(a.at_start, s.binding, a.variables, domain.file));
    if (!c.eval(a.over_all, s.binding, a.variables))
      return failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables, domain.file));
    cost[k] += c.apply(a.start_effect, s.binding, a.variables);
    if (!c.eval(a.over_all, s.binding, a.variables))
      return failed(k, "over all: " + c.explain(a.over_all, s.binding, a.variables, domain.file));
    if (!invariants_hold(k, false, r)) return r;
    if (a.over_all.kind != FormulaKind::True) active.push_back(h.step);
    if (s.instant && !finish(k)) return r;
  }
  for (double x : cost) r.cost += domain.uses_action_costs ? x : 1.0;
  std::vector<int> gb(problem.goal_variables.size(), -1);
  if (!c.eval(problem.goal, gb, problem.goal_variables)) {
    r.valid = false;
    r.step = -1;
    r.reason = "goal not reached: " + c.explain(problem.goal, gb, problem.goal_variables, problem.file);
    return r;
  }
  r.valid = true;
  return r;
}

}  // namespace proxnav::pddl
