// Grounding: type-filtered parameter enumeration with early static checks, static-predicate
// folding, DNF of conditions, durative-to-classical compilation, relaxed-reachability pruning.
#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>

#include "proxnav/pddl/plan.hpp"
#include "proxnav/pddl/task.hpp"

namespace proxnav::pddl {

bool holds(const Conjunction& c, const State& s) {
  for (FactId f : c.pos)
    if (!s.holds(f)) return false;
  for (FactId f : c.neg)
    if (s.holds(f)) return false;
  return true;
}

void apply(const GroundEffect& e, State& s) {
  for (FactId f : e.del) s.set(f, false);
  for (FactId f : e.add) s.set(f, true);
}

namespace detail {
namespace {
using Lits = std::vector<int>;  // encoded literal 2*fact + (negative ? 1 : 0), sorted, unique
using Dnf = std::vector<Lits>;  // no term = false; one empty term = true

struct LimitExceeded : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// The grounding deadline passed inside one condition's or effect's quantifiers.
struct DeadlineReached : std::runtime_error {
  DeadlineReached() : std::runtime_error("the grounding deadline passed") {}
};

/// Sorts and dedups; false when the term holds a fact and its negation.
bool normalize(Lits& c) {
  std::sort(c.begin(), c.end());
  c.erase(std::unique(c.begin(), c.end()), c.end());
  for (std::size_t k = 1; k < c.size(); ++k)
    if ((c[k] >> 1) == (c[k - 1] >> 1)) return false;
  return true;
}

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}
}  // namespace

class Grounder {
 public:
  Grounder(Task& t, std::size_t max_dnf) : t_(t), max_dnf_(max_dnf) {}

  bool intern_ = true;
  /// Checked every 1024 quantifier bindings: one forall over many objects can take longer than
  /// the whole search is allowed (throws DeadlineReached).
  std::optional<std::chrono::steady_clock::time_point> deadline_;

  int fact_id(int pred, const std::vector<int>& args) {
    key_.assign(1, pred);
    key_.insert(key_.end(), args.begin(), args.end());
    auto it = t_.fact_index_.find(key_);
    if (it != t_.fact_index_.end()) return it->second;
    if (!intern_) return -1;
    const int id = static_cast<int>(t_.facts_.size());
    t_.facts_.push_back({pred, args});
    t_.fact_index_.emplace(key_, id);
    return id;
  }

  bool static_true(int pred, const std::vector<int>& args) {
    key_.assign(1, pred);
    key_.insert(key_.end(), args.begin(), args.end());
    return t_.static_true_.count(key_) > 0;
  }

  std::vector<int> args_of(const std::vector<Term>& terms, const std::vector<int>& b) const {
    std::vector<int> a;
    a.reserve(terms.size());
    for (const Term& x : terms) a.push_back(x.is_variable ? b[x.index] : x.index);
    return a;
  }

  Dnf product(const Dnf& a, const Dnf& b) const {
    Dnf out;
    for (const Lits& x : a) {
      for (const Lits& y : b) {
        Lits c = x;
        c.insert(c.end(), y.begin(), y.end());
        if (!normalize(c)) continue;
        out.push_back(std::move(c));
        if (out.size() > max_dnf_) throw LimitExceeded("condition has more than " + std::to_string(max_dnf_) + " disjuncts after grounding");
      }
    }
    return out;
  }

  Dnf merge(Dnf a, Dnf b) const {
    for (auto& c : b) a.push_back(std::move(c));
    if (a.size() > max_dnf_) throw LimitExceeded("condition has more than " + std::to_string(max_dnf_) + " disjuncts after grounding");
    // A true term makes the whole disjunction true.
    for (const auto& c : a)
      if (c.empty()) return Dnf{Lits{}};
    return a;
  }

  const std::vector<int>& candidates(const TypedVar& v) {
    auto it = cand_cache_.find(v.types);
    if (it != cand_cache_.end()) return it->second;
    std::vector<int> out;
    for (int ty : v.types) out.insert(out.end(), t_.objects_of_type_[ty].begin(), t_.objects_of_type_[ty].end());
    sort_unique(out);
    return cand_cache_.emplace(v.types, std::move(out)).first->second;
  }

  /// DNF of `f` (negated when `neg`) under binding `b` (variable slots of `vars`).
  Dnf dnf(const Formula& f, std::vector<int>& b, const std::vector<TypedVar>& vars, bool neg) {
    static const Dnf kTrue{Lits{}};
    static const Dnf kFalse{};
    switch (f.kind) {
      case FormulaKind::True:
        return neg ? kFalse : kTrue;
      case FormulaKind::Equal: {
        const int x = f.terms[0].is_variable ? b[f.terms[0].index] : f.terms[0].index;
        const int y = f.terms[1].is_variable ? b[f.terms[1].index] : f.terms[1].index;
        return ((x == y) != neg) ? kTrue : kFalse;
      }
      case FormulaKind::Atom: {
        const auto a = args_of(f.terms, b);
        if (t_.static_pred_[f.predicate]) return (static_true(f.predicate, a) != neg) ? kTrue : kFalse;
        const int id = fact_id(f.predicate, a);
        if (id < 0) return neg ? kTrue : kFalse;  // a fact outside the task is never true
        return Dnf{Lits{2 * id + (neg ? 1 : 0)}};
      }
      case FormulaKind::Not:
        return dnf(f.children[0], b, vars, !neg);
      case FormulaKind::And:
      case FormulaKind::Or: {
        const bool conj = (f.kind == FormulaKind::And) != neg;
        Dnf acc = conj ? kTrue : kFalse;
        for (const auto& c : f.children) {
          Dnf d = dnf(c, b, vars, neg);
          acc = conj ? product(acc, d) : merge(std::move(acc), std::move(d));
          if (conj && acc.empty()) break;
        }
        return acc;
      }
      case FormulaKind::Imply: {
        // a -> c  ==  (not a) or c
        Dnf na = dnf(f.children[0], b, vars, !neg);
        Dnf c = dnf(f.children[1], b, vars, neg);
        return neg ? product(dnf(f.children[0], b, vars, false), c) : merge(std::move(na), std::move(c));
      }
      case FormulaKind::Exists:
      case FormulaKind::Forall: {
        const bool conj = (f.kind == FormulaKind::Forall) != neg;
        Dnf acc = conj ? kTrue : kFalse;
        quantify(f.bound, 0, b, vars, [&] {
          Dnf d = dnf(f.children[0], b, vars, neg);
          acc = conj ? product(acc, d) : merge(std::move(acc), std::move(d));
        });
        return acc;
      }
    }
    return kFalse;
  }

  template <class F>
  void quantify(const std::vector<int>& slots, std::size_t k, std::vector<int>& b,
                const std::vector<TypedVar>& vars, F&& f) {
    if (k == slots.size()) {
      if ((++bindings_ & 1023) == 0 && deadline_ && std::chrono::steady_clock::now() > *deadline_)
        throw DeadlineReached{};
      return f();
    }
    for (int o : candidates(vars[slots[k]])) {
      b[slots[k]] = o;
      quantify(slots, k + 1, b, vars, f);
    }
  }

  void effect(const Effect& e, std::vector<int>& b, const std::vector<TypedVar>& vars,
              GroundEffect& out, double& cost) {
    switch (e.kind) {
      case EffectKind::And:
        for (const auto& c : e.children) effect(c, b, vars, out, cost);
        return;
      case EffectKind::Literal: {
        const int id = fact_id(e.predicate, args_of(e.terms, b));
        if (id >= 0) (e.positive ? out.add : out.del).push_back(id);
        return;
      }
      case EffectKind::Forall:
        quantify(e.bound, 0, b, vars, [&] { effect(e.children[0], b, vars, out, cost); });
        return;
      case EffectKind::IncreaseCost:
        cost += e.amount;
        return;
    }
  }

  static void finish(GroundEffect& e) {
    sort_unique(e.add);
    sort_unique(e.del);
    std::vector<int> del;
    std::set_difference(e.del.begin(), e.del.end(), e.add.begin(), e.add.end(), std::back_inserter(del));
    e.del = std::move(del);
  }

  static Conjunction to_conj(const Lits& l) {
    Conjunction c;
    for (int x : l) ((x & 1) ? c.neg : c.pos).push_back(x >> 1);
    return c;
  }

  /// Grounds one binding of action `a` into t_.actions_ (one per DNF combination).
  void emit(const Action& a, int action_id, std::vector<int>& b) {
    const Dnf ds = dnf(a.at_start, b, a.variables, false);
    if (ds.empty()) return;
    const Dnf dov = dnf(a.over_all, b, a.variables, false);
    if (dov.empty()) return;
    const Dnf de = dnf(a.at_end, b, a.variables, false);
    if (de.empty()) return;
    GroundAction g;
    g.action = action_id;
    g.args.assign(b.begin(), b.begin() + a.num_parameters);
    g.duration_s = a.duration_s;
    double cost = 0.0;
    effect(a.start_effect, b, a.variables, g.start_effect, cost);
    effect(a.end_effect, b, a.variables, g.end_effect, cost);
    g.cost = t_.domain_->uses_action_costs ? cost : 1.0;
    // A sequential plan's makespan is the sum of its durations plus epsilon between steps.
    g.search_cost = t_.problem_->minimize_time ? a.duration_s + kPlanEpsilon : g.cost;
    finish(g.start_effect);
    finish(g.end_effect);
    // Classical effect of start-then-end: add = end.add + (start.add - end.del);
    // del = (start.del + end.del) - add.
    for (int f : g.end_effect.add) g.effect.add.push_back(f);
    for (int f : g.start_effect.add)
      if (!std::binary_search(g.end_effect.del.begin(), g.end_effect.del.end(), f)) g.effect.add.push_back(f);
    for (int f : g.start_effect.del) g.effect.del.push_back(f);
    for (int f : g.end_effect.del) g.effect.del.push_back(f);
    finish(g.effect);
    const auto& sadd = g.start_effect.add;
    const auto& sdel = g.start_effect.del;
    for (const Lits& s : ds) {
      for (const Lits& o : dov) {
        for (const Lits& e : de) {
          Lits pre = s;
          pre.insert(pre.end(), o.begin(), o.end());
          bool possible = true;
          // over all and at end must hold after the start effects: regress them.
          auto regress = [&](const Lits& l) {
            for (int x : l) {
              const int f = x >> 1;
              const bool added = std::binary_search(sadd.begin(), sadd.end(), f);
              const bool deleted = std::binary_search(sdel.begin(), sdel.end(), f);
              if ((x & 1) == 0) {
                if (added) continue;
                if (deleted) possible = false;
                pre.push_back(x);
              } else {
                if (added) possible = false;
                if (deleted) continue;
                pre.push_back(x);
              }
            }
          };
          regress(o);
          regress(e);
          if (!possible || !normalize(pre)) continue;
          GroundAction copy = g;
          copy.at_start = to_conj(s);
          copy.over_all = to_conj(o);
          copy.at_end = to_conj(e);
          copy.pre = to_conj(pre);
          t_.actions_.push_back(std::move(copy));
        }
      }
    }
  }

  /// Each parameter's candidates (its type's objects), kept only where every positive static
  /// atom among the action's top-level conditions that has the parameter at position j has some
  /// initial fact with the object at position j. A necessary condition, so no binding is lost; it
  /// cuts a parameter whose static atom is checked only at a deeper level (`(link ?a ?g)` with
  /// five parameters between them) before the levels in between are enumerated. The order of the
  /// candidates, and so of the ground actions, is unchanged.
  std::vector<std::vector<int>> static_candidates(const Action& a) {
    std::vector<std::vector<int>> out;
    for (int k = 0; k < a.num_parameters; ++k) out.push_back(candidates(a.variables[static_cast<std::size_t>(k)]));
    std::vector<const Formula*> atoms;
    std::vector<const Formula*> stack{&a.at_start, &a.over_all, &a.at_end};
    while (!stack.empty()) {
      const Formula* f = stack.back();
      stack.pop_back();
      if (f->kind == FormulaKind::And)
        for (const auto& c : f->children) stack.push_back(&c);
      else if (f->kind == FormulaKind::Atom && t_.static_pred_[f->predicate])
        atoms.push_back(f);
    }
    for (const Formula* f : atoms) {
      const std::size_t arity = f->terms.size();
      std::vector<std::vector<char>> seen(arity, std::vector<char>(t_.problem_->objects.size(), 0));
      for (const auto& [key, unused] : t_.static_true_) {
        (void)unused;
        if (key[0] != f->predicate || key.size() != arity + 1) continue;
        for (std::size_t j = 0; j < arity; ++j) seen[j][static_cast<std::size_t>(key[j + 1])] = 1;
      }
      for (std::size_t j = 0; j < arity; ++j) {
        const Term& x = f->terms[j];
        if (!x.is_variable || x.index >= a.num_parameters) continue;
        auto& c = out[static_cast<std::size_t>(x.index)];
        c.erase(std::remove_if(c.begin(), c.end(), [&](int o) { return !seen[j][static_cast<std::size_t>(o)]; }), c.end());
      }
    }
    return out;
  }

  Task& t_;
  std::size_t max_dnf_;
  std::size_t bindings_ = 0;
  std::vector<int> key_;
  std::map<std::vector<int>, std::vector<int>> cand_cache_;
};

}  // namespace detail

namespace {

/// A top-level conjunct of a precondition that only reads statics/equality: checked as soon as
/// the parameters it uses are bound, to cut the enumeration early.
struct EarlyCheck {
  const Formula* f;
  bool neg;
};

void collect_early(const Formula& f, const Domain& d, const std::vector<char>& static_pred,
                   int num_params, std::vector<std::vector<EarlyCheck>>& at_level) {
  if (f.kind == FormulaKind::And) {
    for (const auto& c : f.children) collect_early(c, d, static_pred, num_params, at_level);
    return;
  }
  const Formula* g = &f;
  bool neg = false;
  if (g->kind == FormulaKind::Not) {
    g = &g->children[0];
    neg = true;
  }
  if (!(g->kind == FormulaKind::Equal || (g->kind == FormulaKind::Atom && static_pred[g->predicate]))) return;
  int level = -1;
  for (const Term& t : g->terms) {
    if (!t.is_variable) continue;
    if (t.index >= num_params) return;
    level = std::max(level, t.index);
  }
  if (level < 0) return;  // no parameter: the full DNF handles it
  at_level[level].push_back({g, neg});
}

}  // namespace

GroundResult ground(std::shared_ptr<const Domain> domain, std::shared_ptr<const Problem> problem,
                    const GroundingOptions& options) {
  GroundResult result;
  auto task = std::make_shared<Task>();
  Task& t = *task;
  t.domain_ = domain;
  t.problem_ = problem;
  const Domain& d = *domain;
  const Problem& p = *problem;

  // Fluent predicates are those some effect touches; the rest are folded with the initial state.
  t.static_pred_.assign(d.predicates.size(), 1);
  std::vector<const Effect*> stack;
  for (const auto& a : d.actions) {
    stack = {&a.start_effect, &a.end_effect};
    while (!stack.empty()) {
      const Effect* e = stack.back();
      stack.pop_back();
      if (e->kind == EffectKind::Literal) t.static_pred_[e->predicate] = 0;
      for (const auto& c : e->children) stack.push_back(&c);
    }
  }
  t.objects_of_type_.assign(d.type_names.size(), {});
  for (std::size_t ty = 0; ty < d.type_names.size(); ++ty)
    for (std::size_t o = 0; o < p.objects.size(); ++o)
      if (d.has_type(p.objects[o].types, {static_cast<int>(ty)})) t.objects_of_type_[ty].push_back(static_cast<int>(o));

  detail::Grounder g(t, options.max_dnf_terms);
  g.deadline_ = options.deadline;
  std::vector<FactId> init_facts;
  for (const auto& a : p.init) {
    if (t.static_pred_[a.predicate]) {
      std::vector<int> key{a.predicate};
      key.insert(key.end(), a.args.begin(), a.args.end());
      t.static_true_.emplace(std::move(key), 1);
    } else {
      init_facts.push_back(g.fact_id(a.predicate, a.args));
    }
  }

  std::size_t counter = 0;
  try {
    for (std::size_t ai = 0; ai < d.actions.size(); ++ai) {
      const Action& a = d.actions[ai];
      std::vector<std::vector<EarlyCheck>> early(std::max(1, a.num_parameters));
      for (const Formula* f : {&a.at_start, &a.over_all, &a.at_end})
        collect_early(*f, d, t.static_pred_, a.num_parameters, early);
      const auto cands = g.static_candidates(a);
      std::vector<int> b(a.variables.size(), -1);
      bool stop = false;
      // Depth-first enumeration of parameter bindings, pruned by the early static checks.
      auto rec = [&](auto&& self, int k) -> void {
        if (stop) return;
        if (k == a.num_parameters) {
          g.emit(a, static_cast<int>(ai), b);
          if (t.actions_.size() > options.max_actions) {
            stop = true;
            result.error = "more than " + std::to_string(options.max_actions) + " ground actions";
          }
          return;
        }
        for (int o : cands[k]) {
          // Counted per candidate tried, not per complete binding: when an early check at a
          // deep level rejects every binding, millions are tried and none completes.
          if ((++counter & 1023) == 0 && options.deadline && std::chrono::steady_clock::now() > *options.deadline) {
            stop = true;
            result.timed_out = true;
            return;
          }
          b[k] = o;
          bool ok = true;
          for (const EarlyCheck& c : early[k]) {
            const auto r = g.dnf(*c.f, b, a.variables, c.neg);
            if (r.empty()) {
              ok = false;
              break;
            }
          }
          if (ok) self(self, k + 1);
          if (stop) return;
        }
      };
      rec(rec, 0);
      if (stop) break;
    }
  } catch (const detail::LimitExceeded& e) {
    result.error = e.what();
  } catch (const detail::DeadlineReached&) {
    result.timed_out = true;
  }
  if (result.timed_out || !result.error.empty()) return result;

  // Relaxed reachability from the initial state (negative conditions ignored).
  const std::size_t nf = t.facts_.size();
  std::vector<char> reached(nf, 0);
  std::vector<char> op_ok(t.actions_.size(), 0);
  if (options.prune_unreachable) {
    std::vector<std::vector<int>> ops_of_fact(nf);
    std::vector<int> missing(t.actions_.size());
    std::vector<int> queue;
    for (std::size_t o = 0; o < t.actions_.size(); ++o) {
      missing[o] = static_cast<int>(t.actions_[o].pre.pos.size());
      for (FactId f : t.actions_[o].pre.pos) ops_of_fact[f].push_back(static_cast<int>(o));
    }
    auto reach = [&](FactId f) {
      if (!reached[f]) {
        reached[f] = 1;
        queue.push_back(f);
      }
    };
    for (FactId f : init_facts) reach(f);
    auto fire = [&](std::size_t o) {
      op_ok[o] = 1;
      for (FactId f : t.actions_[o].effect.add) reach(f);
    };
    for (std::size_t o = 0; o < t.actions_.size(); ++o)
      if (missing[o] == 0) fire(o);
    while (!queue.empty()) {
      const FactId f = queue.back();
      queue.pop_back();
      for (int o : ops_of_fact[f])
        if (--missing[o] == 0) fire(static_cast<std::size_t>(o));
    }
  } else {
    std::fill(reached.begin(), reached.end(), 1);
    std::fill(op_ok.begin(), op_ok.end(), 1);
  }

  // Compact facts and actions.
  std::vector<int> remap(nf, -1);
  std::vector<AtomIds> facts;
  t.fact_index_.clear();
  for (std::size_t f = 0; f < nf; ++f) {
    if (!reached[f]) continue;
    remap[f] = static_cast<int>(facts.size());
    std::vector<int> key{t.facts_[f].predicate};
    key.insert(key.end(), t.facts_[f].args.begin(), t.facts_[f].args.end());
    t.fact_index_.emplace(std::move(key), remap[f]);
    facts.push_back(std::move(t.facts_[f]));
  }
  t.facts_ = std::move(facts);
  auto fix = [&](std::vector<FactId>& v) {
    std::vector<FactId> out;
    for (FactId f : v)
      if (remap[f] >= 0) out.push_back(remap[f]);
    v = std::move(out);
  };
  std::vector<GroundAction> kept;
  for (std::size_t o = 0; o < t.actions_.size(); ++o) {
    if (!op_ok[o]) continue;
    GroundAction& a = t.actions_[o];
    for (Conjunction* c : {&a.at_start, &a.over_all, &a.at_end, &a.pre}) {
      fix(c->pos);
      fix(c->neg);
    }
    for (GroundEffect* e : {&a.start_effect, &a.end_effect, &a.effect}) {
      fix(e->add);
      fix(e->del);
    }
    kept.push_back(std::move(a));
  }
  t.actions_ = std::move(kept);
  t.init_ = State(t.facts_.size());
  for (FactId f : init_facts)
    if (remap[f] >= 0) t.init_.set(remap[f], true);
  try {
    t.goal_ = t.ground_goal(p.goal, p.goal_variables, options.deadline);
  } catch (const detail::LimitExceeded& e) {
    result.error = std::string("goal: ") + e.what();
    return result;
  } catch (const detail::DeadlineReached&) {
    result.timed_out = true;
    return result;
  }
  result.task = std::move(task);
  return result;
}

Goal Task::ground_goal(const Formula& goal, const std::vector<TypedVar>& variables,
                       std::optional<std::chrono::steady_clock::time_point> deadline) const {
  detail::Grounder g(const_cast<Task&>(*this), kMaxGoalDisjuncts);
  g.intern_ = false;  // lookup only: the task is not modified
  g.deadline_ = deadline;
  std::vector<int> b(variables.size(), -1);
  Goal out;
  for (const auto& l : g.dnf(goal, b, variables, false)) out.disjuncts.push_back(detail::Grounder::to_conj(l));
  return out;
}

std::string Task::fact_name(FactId f) const {
  const AtomIds& a = facts_[f];
  std::string s = "(" + domain_->predicates[a.predicate].name;
  for (int o : a.args) s += " " + problem_->objects[o].name;
  return s + ")";
}

std::optional<FactId> Task::find_fact(const std::string& predicate, const std::vector<std::string>& args) const {
  auto pit = domain_->predicate_index.find(predicate);
  if (pit == domain_->predicate_index.end()) return std::nullopt;
  std::vector<int> key{pit->second};
  for (const auto& n : args) {
    auto oit = problem_->object_index.find(n);
    if (oit == problem_->object_index.end()) return std::nullopt;
    key.push_back(oit->second);
  }
  auto it = fact_index_.find(key);
  if (it == fact_index_.end()) return std::nullopt;
  return it->second;
}

bool Task::set_fact(State& s, const std::string& predicate, const std::vector<std::string>& args, bool value) const {
  const auto f = find_fact(predicate, args);
  if (!f) return false;
  s.set(*f, value);
  return true;
}

std::vector<std::string> Task::fact_names(const State& s) const {
  std::vector<std::string> out;
  for (std::size_t f = 0; f < facts_.size(); ++f)
    if (s.holds(static_cast<FactId>(f))) out.push_back(fact_name(static_cast<FactId>(f)));
  return out;
}

std::string Task::action_name(int op) const {
  const GroundAction& a = actions_[op];
  std::string s = "(" + domain_->actions[a.action].name;
  for (int o : a.args) s += " " + problem_->objects[o].name;
  return s + ")";
}

std::vector<int> Task::find_actions(const std::string& name, const std::vector<std::string>& args) const {
  std::vector<int> out;
  auto ait = domain_->action_index.find(name);
  if (ait == domain_->action_index.end()) return out;
  std::vector<int> ids;
  for (const auto& n : args) {
    auto oit = problem_->object_index.find(n);
    if (oit == problem_->object_index.end()) return out;
    ids.push_back(oit->second);
  }
  for (std::size_t o = 0; o < actions_.size(); ++o)
    if (actions_[o].action == ait->second && actions_[o].args == ids) out.push_back(static_cast<int>(o));
  return out;
}

}  // namespace proxnav::pddl
