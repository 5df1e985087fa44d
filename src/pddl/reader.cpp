// PDDL reader: s-expressions (sexpr.hpp) to the lifted model, with a location on every error.
#include "proxnav/pddl/reader.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/pddl/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <type_traits>

namespace proxnav::pddl {
namespace {

// Requirement flags we accept when declared: every standard one of PDDL 1.2, 2.1 (and PDDL+'s
// :time), 2.2, 3.0 and 3.1. Declaring a flag is harmless; only constructs that are actually used
// and not supported are rejected (at their location). Until session 24 the PDDL 1.2-only flags
// (:ucpop, :domain-axioms, ...) and :time were "unknown requirement" errors.
const std::set<std::string> kKnownRequirements = {
    // PDDL 1.2
    ":strips", ":typing", ":disjunctive-preconditions", ":equality", ":existential-preconditions",
    ":universal-preconditions", ":quantified-preconditions", ":conditional-effects", ":action-expansions",
    ":foreach-expansions", ":dag-expansions", ":domain-axioms", ":subgoals-through-axioms",
    ":safety-constraints", ":expression-evaluation", ":fluents", ":open-world", ":true-negation", ":adl",
    ":ucpop",
    // PDDL 2.1 and PDDL+
    ":negative-preconditions", ":durative-actions", ":duration-inequalities", ":continuous-effects", ":time",
    // PDDL 2.2
    ":derived-predicates", ":timed-initial-literals",
    // PDDL 3.0 and 3.1
    ":preferences", ":constraints", ":numeric-fluents", ":object-fluents", ":action-costs"};

/// Limits that keep type checks cheap (each walks the hierarchy).
constexpr int kMaxTypeDepth = 100;              ///< parent chain length from a type to object
constexpr std::size_t kMaxEitherTypes = 100;    ///< types in one (either ...)

/// A PDDL number (plan.hpp's number_prefix: decimals, no hex, nan or inf, which are names).
bool is_number(const std::string& s, double* out = nullptr) {
  const auto v = parse_number(s);
  if (v && out) *out = *v;
  return v.has_value();
}

/// Variables visible while parsing one action or goal.
struct Scope {
  std::vector<TypedVar>* vars = nullptr;
  std::vector<std::pair<std::string, int>> visible;  // name -> slot (innermost last)
  const std::vector<Object>* objects = nullptr;
  const std::unordered_map<std::string, int>* object_index = nullptr;
  bool in_problem = false;
};

class Reader {
 public:
  /// `mut` is the domain being built (domain mode) or nullptr (problem/goal mode: read only).
  Reader(std::string file, const Domain& domain, Domain* mut)
      : file_(std::move(file)), d_(domain), dm_(mut) {}
  Domain& m() const { return *dm_; }
  /// A declared function's name (a bare 0-ary function is a numeric fluent, not a typo).
  bool is_function(const std::string& name) const {
    return std::find(m().functions.begin(), m().functions.end(), name) != m().functions.end();
  }

  [[noreturn]] void fail(const SExpr& e, const std::string& msg) const {
    throw LoadError(file_, e.line, e.column, msg);
  }
  [[noreturn]] void unsupported(const SExpr& e, const std::string& feature,
                                const std::string& detail = {}) const {
    throw UnsupportedFeature(file_, e.line, e.column, feature,
                             "unsupported feature: " + feature + (detail.empty() ? "" : " (" + detail + ")"));
  }
  static std::string describe(const SExpr& e) {
    if (!e.is_list) return "'" + e.atom + "'";
    std::string s = to_string(e);
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return "'" + s + "'";
  }
  const std::string& symbol(const SExpr& e, const std::string& what) const {
    if (e.is_list) fail(e, "expected " + what + ", found " + describe(e));
    return e.atom;
  }
  const SExpr& item(const SExpr& list, std::size_t k, const std::string& what) const {
    if (k >= list.items.size()) {
      SExpr at;
      at.line = list.end_line;
      at.column = list.end_column;
      fail(at, "expected " + what + " before ')'");
    }
    return list.items[k];
  }

  // ---- top level -------------------------------------------------------------------------------
  /// Refuses a second section named `h` when `h` is one of `once`: the PDDL BNF allows each of
  /// them at most once, and a second one replaced the first (a second :goal made a problem whose
  /// first goal was unmet "solved" by an empty plan).
  void once_only(const SExpr& sec, const std::string& h, const std::set<std::string>& once,
                 std::map<std::string, const SExpr*>& seen) const {
    if (!once.count(h)) return;
    const auto [it, fresh] = seen.emplace(h, &sec);
    if (!fresh)
      fail(sec, "second (" + h + " ...) section (the first is at line " + std::to_string(it->second->line) + ":" +
                    std::to_string(it->second->column) + ")");
  }

  const SExpr& define_block(const std::vector<SExpr>& top, const std::string& kind) const {
    if (top.empty()) {
      SExpr at;
      at.line = 1;
      at.column = 1;
      fail(at, "expected (define (" + kind + " NAME) ...), found end of file");
    }
    const SExpr& def = top.front();
    if (!def.has_head("define")) fail(def, "expected (define (" + kind + " NAME) ...), found " + describe(def));
    if (top.size() > 1) fail(top[1], "expected end of file after the (define ...) block");
    const SExpr& head = item(def, 1, "(" + kind + " NAME)");
    if (!head.has_head(kind) || head.items.size() != 2 || head.items[1].is_list) {
      if (head.is_list && !head.items.empty() && !head.items[0].is_list && head.items[0].atom != kind &&
          (head.items[0].atom == "domain" || head.items[0].atom == "problem"))
        fail(head, "expected a " + kind + " file, found (" + head.items[0].atom + " ...)");
      fail(head, "expected (" + kind + " NAME), found " + describe(head));
    }
    return def;
  }

  void requirements(const SExpr& sec, std::vector<std::string>* out) const {
    for (std::size_t k = 1; k < sec.items.size(); ++k) {
      const std::string& r = symbol(sec.items[k], "a requirement such as :strips");
      if (!kKnownRequirements.count(r)) fail(sec.items[k], "unknown requirement '" + r + "'");
      // These change what every negation means (an open world: unknown is not false), with no
      // construct to refuse where it is used; planned closed-world they gave wrong plans.
      if (r == ":open-world" || r == ":true-negation")
        unsupported(sec.items[k], "requirement '" + r + "' (proxnav plans under the closed-world assumption)");
      if (out) out->push_back(r);
    }
  }

  // ---- types -----------------------------------------------------------------------------------
  int add_type(const std::string& name) {
    auto it = d_.type_index.find(name);
    if (it != d_.type_index.end()) return it->second;
    const int id = static_cast<int>(d_.type_names.size());
    m().type_names.push_back(name);
    m().type_parent.push_back(0);
    m().type_index.emplace(name, id);
    return id;
  }

  std::vector<int> type_spec(const SExpr& e) const {
    if (e.is_list) {
      if (!e.has_head("either") || e.items.size() < 2)
        fail(e, "expected a type name or (either TYPE...), found " + describe(e));
      std::vector<int> out;
      for (std::size_t k = 1; k < e.items.size(); ++k) {
        const auto t = type_spec(e.items[k]);
        out.insert(out.end(), t.begin(), t.end());
      }
      if (out.size() > kMaxEitherTypes)
        fail(e, "(either ...) with more than " + std::to_string(kMaxEitherTypes) + " types");
      return out;
    }
    auto it = d_.type_index.find(e.atom);
    if (it == d_.type_index.end()) fail(e, "unknown type '" + e.atom + "'");
    return {it->second};
  }

  /// Walks "a b - t c - u d" from index `start`; calls f(name_expr, types) for every name.
  template <class F>
  void typed_list(const SExpr& list, std::size_t start, bool variables, F&& f) const {
    std::vector<const SExpr*> pending;
    for (std::size_t k = start; k < list.items.size(); ++k) {
      const SExpr& e = list.items[k];
      if (e.is_atom("-")) {
        if (pending.empty()) fail(e, std::string("expected a ") + (variables ? "variable" : "name") + " before '-'");
        const SExpr& t = item(list, k + 1, "a type after '-'");
        const auto types = type_spec(t);
        for (const SExpr* p : pending) f(*p, types);
        pending.clear();
        ++k;
        continue;
      }
      if (e.is_list) fail(e, std::string("expected a ") + (variables ? "variable such as ?x" : "name") + ", found " + describe(e));
      if (variables && e.atom[0] != '?') fail(e, "expected a variable such as ?x, found '" + e.atom + "'");
      if (!variables && e.atom[0] == '?') fail(e, "expected a name, found variable '" + e.atom + "'");
      pending.push_back(&e);
    }
    for (const SExpr* p : pending) f(*p, std::vector<int>{0});
  }

  void types_section(const SExpr& sec) {
    std::set<int> declared;
    std::vector<const SExpr*> pending;
    auto declare = [&](const SExpr& parent_expr) {
      int parent = 0;
      if (parent_expr.is_list) {
        if (parent_expr.has_head("either")) unsupported(parent_expr, "either in :types", "a type may have one parent");
        fail(parent_expr, "expected a parent type name, found " + describe(parent_expr));
      }
      parent = add_type(parent_expr.atom);
      for (const SExpr* p : pending) {
        if (p->atom == "object") {
          if (parent != 0) fail(*p, "type 'object' is the root and cannot have a parent");
          continue;
        }
        const int t = add_type(p->atom);
        if (declared.count(t)) fail(*p, "type '" + p->atom + "' declared twice");
        declared.insert(t);
        m().type_parent[t] = parent;
      }
      pending.clear();
    };
    for (std::size_t k = 1; k < sec.items.size(); ++k) {
      const SExpr& e = sec.items[k];
      if (e.is_atom("-")) {
        if (pending.empty()) fail(e, "expected a type name before '-'");
        declare(item(sec, k + 1, "a parent type after '-'"));
        ++k;
        continue;
      }
      symbol(e, "a type name");
      if (e.atom[0] == '?' || e.atom[0] == ':') fail(e, "expected a type name, found '" + e.atom + "'");
      pending.push_back(&e);
    }
    SExpr obj;
    obj.atom = "object";
    declare(obj);
    // Every chain must reach object within kMaxTypeDepth steps (subtype checks walk the chain, so
    // a deeper one would make them slow); a chain that does not is either cyclic or too deep.
    for (std::size_t t = 0; t < d_.type_names.size(); ++t) {
      int k = static_cast<int>(t);
      for (int steps = 0; k > 0; ++steps) {
        if (steps > kMaxTypeDepth) {
          std::set<int> seen;
          for (k = static_cast<int>(t); k > 0 && seen.insert(k).second;) k = d_.type_parent[k];
          if (k > 0) fail(sec, "cyclic type hierarchy involving '" + d_.type_names[t] + "'");
          fail(sec, "type hierarchy deeper than " + std::to_string(kMaxTypeDepth) + " levels at '" +
                        d_.type_names[t] + "'");
        }
        k = d_.type_parent[k];
      }
    }
    m().type_parent[0] = -1;
  }

  void add_objects(const SExpr& sec, std::vector<Object>& objects,
                   std::unordered_map<std::string, int>& index, const std::string& what) const {
    typed_list(sec, 1, false, [&](const SExpr& n, const std::vector<int>& types) {
      auto it = index.find(n.atom);
      if (it != index.end()) {
        if (objects[it->second].types != types)
          fail(n, what + " '" + n.atom + "' declared twice with different types");
        return;
      }
      index.emplace(n.atom, static_cast<int>(objects.size()));
      objects.push_back({n.atom, types});
    });
  }

  void predicates_section(const SExpr& sec) {
    for (std::size_t k = 1; k < sec.items.size(); ++k) {
      const SExpr& p = sec.items[k];
      if (!p.is_list || p.items.empty() || p.items[0].is_list)
        fail(p, "expected a predicate declaration such as (robot_at ?r - robot ?wp - waypoint), found " + describe(p));
      const std::string& name = p.items[0].atom;
      if (d_.predicate_index.count(name)) fail(p, "predicate '" + name + "' declared twice");
      Predicate pred;
      pred.name = name;
      typed_list(p, 1, true, [&](const SExpr& v, const std::vector<int>& types) {
        pred.params.push_back({v.atom, types});
      });
      m().predicate_index.emplace(name, static_cast<int>(d_.predicates.size()));
      m().predicates.push_back(std::move(pred));
    }
  }

  void functions_section(const SExpr& sec) {
    for (std::size_t k = 1; k < sec.items.size(); ++k) {
      const SExpr& f = sec.items[k];
      if (f.is_atom("-")) {
        const SExpr& t = item(sec, k + 1, "a function type after '-'");
        if (!t.is_atom("number")) unsupported(t, "object fluents", "function type '" + to_string(t) + "'");
        ++k;
        continue;
      }
      if (!f.is_list || f.items.empty() || f.items[0].is_list)
        fail(f, "expected a function declaration such as (total-cost), found " + describe(f));
      m().functions.push_back(f.items[0].atom);
      auto& params = m().function_params.emplace_back();
      typed_list(f, 1, true, [&](const SExpr& v, const std::vector<int>& types) { params.push_back({v.atom, types}); });
    }
  }

  // ---- terms and formulas ------------------------------------------------------------------------
  Term term(const SExpr& e, Scope& s, std::vector<int>* types_out) const {
    if (e.is_list) fail(e, "expected a variable or object name, found " + describe(e));
    if (e.atom[0] == '?') {
      for (auto it = s.visible.rbegin(); it != s.visible.rend(); ++it) {
        if (it->first == e.atom) {
          if (types_out) *types_out = (*s.vars)[it->second].types;
          return {true, it->second};
        }
      }
      fail(e, "unknown variable '" + e.atom + "'");
    }
    auto it = s.object_index->find(e.atom);
    if (it == s.object_index->end())
      fail(e, std::string(s.in_problem ? "unknown object '" : "unknown constant '") + e.atom + "'");
    if (types_out) *types_out = (*s.objects)[it->second].types;
    return {false, it->second};
  }

  std::string type_list_name(const std::vector<int>& types) const {
    if (types.size() == 1) return d_.type_names[types[0]];
    std::string s = "(either";
    for (int t : types) s += " " + d_.type_names[t];
    return s + ")";
  }

  /// Parses the arguments of an atom of predicate `pid` with arity and type checks.
  std::vector<Term> atom_args(const SExpr& e, int pid, Scope& s) const {
    const Predicate& p = d_.predicates[pid];
    const std::size_t n = e.items.size() - 1;
    if (n != p.params.size())
      fail(e, "predicate '" + p.name + "' takes " + std::to_string(p.params.size()) + " argument" +
                  (p.params.size() == 1 ? "" : "s") + ", got " + std::to_string(n));
    std::vector<Term> terms;
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<int> types;
      const Term t = term(e.items[k + 1], s, &types);
      const auto& want = p.params[k].types;
      bool ok = false;
      if (t.is_variable) {
        for (int a : types)
          for (int b : want) ok = ok || d_.is_subtype(a, b) || d_.is_subtype(b, a);
      } else {
        ok = d_.has_type(types, want);
      }
      if (!ok)
        fail(e.items[k + 1], std::string(t.is_variable ? "variable '" : "object '") + e.items[k + 1].atom +
                                 "' of type " + type_list_name(types) + " does not fit argument " +
                                 std::to_string(k + 1) + " of '" + p.name + "' (type " + type_list_name(want) + ")");
      terms.push_back(t);
    }
    return terms;
  }

  int predicate_of(const SExpr& e) const {
    const std::string& name = e.items[0].atom;
    auto it = d_.predicate_index.find(name);
    if (it == d_.predicate_index.end()) {
      if (std::find(d_.functions.begin(), d_.functions.end(), name) != d_.functions.end())
        unsupported(e, "numeric fluents", "function '" + name + "' used as a condition");
      fail(e, "unknown predicate '" + name + "'");
    }
    return it->second;
  }

  void bind_vars(const SExpr& list, Scope& s, std::vector<int>& bound) const {
    if (!list.is_list) fail(list, "expected a variable list such as (?x - type), found " + describe(list));
    typed_list(list, 0, true, [&](const SExpr& v, const std::vector<int>& types) {
      const int slot = static_cast<int>(s.vars->size());
      s.vars->push_back({v.atom, types});
      s.visible.emplace_back(v.atom, slot);
      bound.push_back(slot);
    });
  }

  static bool is_timed(const SExpr& e, const char* a, const char* b) {
    return e.is_list && e.items.size() == 3 && e.items[0].is_atom(a) && e.items[1].is_atom(b);
  }

  Formula formula(const SExpr& e, Scope& s) const {
    Formula f;
    f.loc = {e.line, e.column};
    if (!e.is_list) fail(e, "expected a condition in parentheses, found " + describe(e));
    if (e.items.empty()) return f;  // () = true
    const SExpr& h = e.items[0];
    if (h.is_list) fail(h, "expected a predicate name or connective, found " + describe(h));
    const std::string& op = h.atom;
    if (op == "and" || op == "or") {
      f.kind = op == "and" ? FormulaKind::And : FormulaKind::Or;
      for (std::size_t k = 1; k < e.items.size(); ++k) f.children.push_back(formula(e.items[k], s));
      return f;
    }
    if (op == "not") {
      if (e.items.size() != 2) fail(e, "expected (not CONDITION) with one argument");
      f.kind = FormulaKind::Not;
      f.children.push_back(formula(e.items[1], s));
      return f;
    }
    if (op == "imply") {
      if (e.items.size() != 3) fail(e, "expected (imply CONDITION CONDITION)");
      f.kind = FormulaKind::Imply;
      f.children.push_back(formula(e.items[1], s));
      f.children.push_back(formula(e.items[2], s));
      return f;
    }
    if (op == "exists" || op == "forall") {
      if (e.items.size() != 3) fail(e, "expected (" + op + " (VARIABLES) CONDITION)");
      f.kind = op == "exists" ? FormulaKind::Exists : FormulaKind::Forall;
      const std::size_t mark = s.visible.size();
      bind_vars(e.items[1], s, f.bound);
      f.children.push_back(formula(e.items[2], s));
      s.visible.resize(mark);
      return f;
    }
    if (op == "=") {
      if (e.items.size() != 3) fail(e, "expected (= TERM TERM)");
      if (e.items[1].is_list || e.items[2].is_list || is_number(e.items[1].atom) || is_number(e.items[2].atom))
        unsupported(e, "numeric comparison '='");
      f.kind = FormulaKind::Equal;
      f.terms.push_back(term(e.items[1], s, nullptr));
      f.terms.push_back(term(e.items[2], s, nullptr));
      return f;
    }
    if (op == "<" || op == ">" || op == "<=" || op == ">=") unsupported(e, "numeric comparison '" + op + "'");
    if (op == "when") unsupported(e, "conditional effect 'when'", "found in a condition");
    if (op == "preference") unsupported(e, "preferences");
    if ((is_timed(e, "at", "start") || is_timed(e, "at", "end") || is_timed(e, "over", "all")) &&
        e.items[2].is_list && !d_.predicate_index.count(op))
      fail(e, "timed condition (" + op + " " + e.items[1].atom + " ...) is only allowed in a durative action's :condition");
    f.kind = FormulaKind::Atom;
    f.predicate = predicate_of(e);
    f.terms = atom_args(e, f.predicate, s);
    return f;
  }

  Effect effect(const SExpr& e, Scope& s) {
    Effect x;
    x.loc = {e.line, e.column};
    if (!e.is_list) fail(e, "expected an effect in parentheses, found " + describe(e));
    if (e.items.empty()) return x;
    const SExpr& h = e.items[0];
    if (h.is_list) fail(h, "expected a predicate name or 'and'/'not'/'forall', found " + describe(h));
    const std::string& op = h.atom;
    if (op == "and") {
      for (std::size_t k = 1; k < e.items.size(); ++k) x.children.push_back(effect(e.items[k], s));
      return x;
    }
    if (op == "not") {
      if (e.items.size() != 2) fail(e, "expected (not ATOM) with one argument");
      const SExpr& a = e.items[1];
      if (!a.is_list || a.items.empty() || a.items[0].is_list)
        fail(a, "expected an atom such as (robot_at ?r ?wp), found " + describe(a));
      x.kind = EffectKind::Literal;
      x.positive = false;
      x.predicate = predicate_of(a);
      x.terms = atom_args(a, x.predicate, s);
      return x;
    }
    if (op == "forall") {
      if (e.items.size() != 3) fail(e, "expected (forall (VARIABLES) EFFECT)");
      x.kind = EffectKind::Forall;
      const std::size_t mark = s.visible.size();
      bind_vars(e.items[1], s, x.bound);
      x.children.push_back(effect(e.items[2], s));
      s.visible.resize(mark);
      return x;
    }
    if (op == "when") unsupported(e, "conditional effect 'when'");
    if (op == "increase") {
      if (e.items.size() == 3 && e.items[1].has_head("total-cost") && e.items[1].items.size() == 1) {
        double v = 0;
        if (!e.items[2].is_list && e.items[2].atom[0] != '?' && !is_function(e.items[2].atom) &&
            !is_number(e.items[2].atom, &v))
          fail(e.items[2], "expected a number, got '" + e.items[2].atom + "'");
        if (e.items[2].is_list || !is_number(e.items[2].atom, &v))
          unsupported(e.items[2], "non-constant action cost", "expected a number");
        if (!std::isfinite(v)) fail(e.items[2], "expected a finite action cost, found " + e.items[2].atom);
        if (v < 0) fail(e.items[2], "expected a non-negative action cost, found " + e.items[2].atom);
        x.kind = EffectKind::IncreaseCost;
        x.amount = v;
        m().uses_action_costs = true;
        return x;
      }
      unsupported(e, "numeric effect 'increase'", "only (increase (total-cost) N) is supported");
    }
    if (op == "decrease" || op == "assign" || op == "scale-up" || op == "scale-down")
      unsupported(e, "numeric effect '" + op + "'");
    if (is_timed(e, "at", "start") || is_timed(e, "at", "end") || is_timed(e, "over", "all")) {
      if (e.items[2].is_list && !d_.predicate_index.count(op))
        fail(e, "timed effect (" + op + " " + e.items[1].atom + " ...) is only allowed in a durative action's :effect");
    }
    x.kind = EffectKind::Literal;
    x.predicate = predicate_of(e);
    x.terms = atom_args(e, x.predicate, s);
    return x;
  }

  static void append(Formula& into, Formula f) {
    if (into.kind == FormulaKind::True) {
      into.kind = FormulaKind::And;
    }
    into.children.push_back(std::move(f));
  }

  /// A `(forall (VARS) ...)` around timed conditions or effects, outermost first: PDDL 2.1's
  /// `(forall (?x) (at start (p ?x)))` is stored as `(at start (forall (?x) (p ?x)))`, which means
  /// the same (forall distributes over the conjunction of the timed parts).
  struct Binder {
    std::vector<int> bound;
    SourceLoc loc;
  };

  template <class T>
  static T quantified(T inner, const std::vector<Binder>& binders) {
    for (auto it = binders.rbegin(); it != binders.rend(); ++it) {
      T q;
      if constexpr (std::is_same_v<T, Formula>) {
        q.kind = FormulaKind::Forall;
      } else {
        q.kind = EffectKind::Forall;
      }
      q.bound = it->bound;
      q.loc = it->loc;
      q.children.push_back(std::move(inner));
      inner = std::move(q);
    }
    return inner;
  }

  /// Reads the variables of a `(forall (VARS) BODY)` that holds timed parts, calls `body` with
  /// them in scope, then closes the scope.
  template <class F>
  void timed_forall(const SExpr& e, Scope& s, std::vector<Binder>& binders, F&& body) const {
    if (e.items.size() != 3) fail(e, "expected (forall (VARIABLES) BODY)");
    const std::size_t mark = s.visible.size();
    binders.push_back({{}, {e.line, e.column}});
    bind_vars(e.items[1], s, binders.back().bound);
    body(e.items[2]);
    binders.pop_back();
    s.visible.resize(mark);
  }

  void timed_condition(const SExpr& e, Scope& s, Action& a, std::vector<Binder>& binders) const {
    if (!e.is_list) fail(e, "expected a durative condition, found " + describe(e));
    if (e.items.empty()) return;
    if (e.has_head("and")) {
      for (std::size_t k = 1; k < e.items.size(); ++k) timed_condition(e.items[k], s, a, binders);
      return;
    }
    if (e.has_head("forall"))
      return timed_forall(e, s, binders, [&](const SExpr& body) { timed_condition(body, s, a, binders); });
    Formula* into = nullptr;
    if (e.items.size() == 3 && is_timed(e, "at", "start")) into = &a.at_start;
    if (e.items.size() == 3 && is_timed(e, "at", "end")) into = &a.at_end;
    if (e.items.size() == 3 && is_timed(e, "over", "all")) into = &a.over_all;
    if (!into) fail(e, "expected (at start ...), (over all ...) or (at end ...), found " + describe(e));
    append(*into, quantified(formula(e.items[2], s), binders));
  }

  void timed_effect(const SExpr& e, Scope& s, Action& a, std::vector<Binder>& binders) {
    if (!e.is_list) fail(e, "expected a durative effect, found " + describe(e));
    if (e.items.empty()) return;
    if (e.has_head("and")) {
      for (std::size_t k = 1; k < e.items.size(); ++k) timed_effect(e.items[k], s, a, binders);
      return;
    }
    if (e.has_head("forall"))
      return timed_forall(e, s, binders, [&](const SExpr& body) { timed_effect(body, s, a, binders); });
    if (is_timed(e, "at", "start"))
      return a.start_effect.children.push_back(quantified(effect(e.items[2], s), binders));
    if (is_timed(e, "at", "end")) return a.end_effect.children.push_back(quantified(effect(e.items[2], s), binders));
    if (e.has_head("increase")) return a.end_effect.children.push_back(quantified(effect(e, s), binders));
    if (e.has_head("when")) unsupported(e, "conditional effect 'when'");
    if (e.items.size() >= 2 && (e.items[1].is_atom("#t") || e.items[1].is_atom("?duration")))
      unsupported(e, "continuous effects");
    fail(e, "expected (at start EFFECT) or (at end EFFECT), found " + describe(e));
  }

  void parameters(const SExpr& list, Scope& s, Action& a) const {
    if (!list.is_list) fail(list, "expected a parameter list such as (?r - robot), found " + describe(list));
    typed_list(list, 0, true, [&](const SExpr& v, const std::vector<int>& types) {
      for (const auto& p : a.variables)
        if (p.name == v.atom) fail(v, "parameter '" + v.atom + "' declared twice");
      s.visible.emplace_back(v.atom, static_cast<int>(a.variables.size()));
      a.variables.push_back({v.atom, types});
    });
    a.num_parameters = static_cast<int>(a.variables.size());
  }

  void duration(const SExpr& e, Action& a) const {
    const SExpr* d = &e;
    if (d->has_head("and") && d->items.size() == 2) d = &d->items[1];
    // PDDL 2.1's (and (>= ?duration 1) (<= ?duration 5)): valid, not supported (it was a parse error).
    if (d->has_head("and")) {
      for (std::size_t i = 1; i < d->items.size(); ++i) {
        const SExpr& c = d->items[i];
        if (c.is_list && c.items.size() == 3 && !c.items[0].is_list &&
            (c.items[0].atom == "<=" || c.items[0].atom == ">=" || c.items[0].atom == "<" || c.items[0].atom == ">"))
          unsupported(*d, "duration inequalities");
      }
    }
    if (!d->is_list || d->items.size() != 3 || d->items[0].is_list)
      fail(*d, "expected (= ?duration NUMBER), found " + describe(*d));
    const std::string& op = d->items[0].atom;
    if (op == "<=" || op == ">=" || op == "<" || op == ">") unsupported(*d, "duration inequalities");
    if (op != "=" || !d->items[1].is_atom("?duration"))
      fail(*d, "expected (= ?duration NUMBER), found " + describe(*d));
    double v = 0;
    // A bare 0-ary function (PDDL 3.1's <f-head> ::= <function-symbol>) is a fluent: unsupported.
    if (!d->items[2].is_list && d->items[2].atom[0] != '?' && !is_function(d->items[2].atom) &&
        !is_number(d->items[2].atom, &v))
      fail(d->items[2], "expected a number, got '" + d->items[2].atom + "'");
    if (d->items[2].is_list || !is_number(d->items[2].atom, &v))
      unsupported(d->items[2], "non-constant duration", "expected a number");
    if (!std::isfinite(v)) fail(d->items[2], "expected a finite duration, found " + d->items[2].atom);
    if (v < 0) fail(d->items[2], "expected a non-negative duration");
    if (v > kMaxPlanTime)
      fail(d->items[2], "expected a duration of at most 1e9 s, found " + d->items[2].atom +
                            " (plan " + kMaxPlanTimeWhy + ")");
    a.duration_s = v;
  }

  void action(const SExpr& sec, bool durative) {
    Action a;
    a.durative = durative;
    a.loc = {sec.line, sec.column};
    a.name = symbol(item(sec, 1, "an action name"), "an action name");
    if (d_.action_index.count(a.name)) fail(sec.items[1], "action '" + a.name + "' declared twice");
    Scope s;
    s.vars = &a.variables;
    s.objects = &d_.constants;
    s.object_index = &d_.constant_index;
    bool seen_duration = false;
    std::set<std::string> seen;
    for (std::size_t k = 2; k < sec.items.size(); k += 2) {
      const SExpr& key = sec.items[k];
      const std::string expected = durative ? ":parameters, :duration, :condition or :effect"
                                            : ":parameters, :precondition or :effect";
      if (key.is_list) fail(key, "expected " + expected + ", found " + describe(key));
      const SExpr& val = item(sec, k + 1, "a value after " + key.atom);
      if (!seen.insert(key.atom).second) fail(key, key.atom + " given twice");
      if (key.atom == ":parameters") {
        if (k != 2) fail(key, ":parameters must come first");
        parameters(val, s, a);
      } else if (durative && key.atom == ":duration") {
        duration(val, a);
        seen_duration = true;
      } else if (durative && key.atom == ":condition") {
        std::vector<Binder> binders;
        timed_condition(val, s, a, binders);
      } else if (!durative && key.atom == ":precondition") {
        a.at_start = formula(val, s);
      } else if (key.atom == ":effect") {
        if (durative) {
          std::vector<Binder> binders;
          timed_effect(val, s, a, binders);
        } else {
          a.end_effect = effect(val, s);
        }
      } else {
        fail(key, "expected " + expected + ", found " + describe(key));
      }
    }
    if (durative && !seen_duration) fail(sec, "durative action '" + a.name + "' has no :duration");
    m().action_index.emplace(a.name, static_cast<int>(d_.actions.size()));
    m().actions.push_back(std::move(a));
  }

  void domain(const std::vector<SExpr>& top) {
    const SExpr& def = define_block(top, "domain");
    m().file = file_;
    m().name = def.items[1].items[1].atom;
    m().type_names = {"object"};
    m().type_parent = {-1};
    m().type_index = {{"object", 0}};
    static const std::set<std::string> kOnce = {":requirements", ":types", ":constants", ":predicates", ":functions"};
    std::map<std::string, const SExpr*> seen;
    for (std::size_t k = 2; k < def.items.size(); ++k) {
      const SExpr& sec = def.items[k];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list)
        fail(sec, "expected a section such as (:predicates ...), found " + describe(sec));
      const std::string& h = sec.items[0].atom;
      once_only(sec, h, kOnce, seen);
      if (h == ":requirements") requirements(sec, &m().requirements);
      else if (h == ":types") types_section(sec);
      else if (h == ":constants") add_objects(sec, m().constants, m().constant_index, "constant");
      else if (h == ":predicates") predicates_section(sec);
      else if (h == ":functions") functions_section(sec);
      else if (h == ":action") action(sec, false);
      else if (h == ":durative-action") action(sec, true);
      else if (h == ":derived") unsupported(sec, "derived predicates");
      else if (h == ":constraints") unsupported(sec, "constraints");
      // PDDL+ (:time) and PDDL 1.2 axioms (:domain-axioms) may be declared; their sections are
      // unsupported (exit 3), not unknown.
      else if (h == ":process") unsupported(sec, "PDDL+ processes");
      else if (h == ":event") unsupported(sec, "PDDL+ events");
      else if (h == ":axiom") unsupported(sec, "axioms");
      else
        fail(sec, "expected :requirements, :types, :constants, :predicates, :functions, :action or "
                  ":durative-action, found '" + h + "'");
    }
  }

  // ---- problem -----------------------------------------------------------------------------------
  void init_section(const SExpr& sec, Problem& p) const {
    Scope s;
    s.objects = &p.objects;
    s.object_index = &p.object_index;
    s.in_problem = true;
    std::vector<TypedVar> none;
    s.vars = &none;
    for (std::size_t k = 1; k < sec.items.size(); ++k) {
      const SExpr& e = sec.items[k];
      if (!e.is_list || e.items.empty() || e.items[0].is_list)
        fail(e, "expected an initial atom such as (robot_at r1 wp1), found " + describe(e));
      const std::string& h = e.items[0].atom;
      if (h == "=") {
        if (e.items.size() != 3 || !e.items[1].is_list || e.items[1].items.empty() || e.items[1].items[0].is_list)
          fail(e, "expected (= (FUNCTION ARGS) NUMBER)");
        const SExpr& call = e.items[1];
        const std::string& fn = call.items[0].atom;
        const auto fit = std::find(d_.functions.begin(), d_.functions.end(), fn);
        if (fit == d_.functions.end()) fail(call, "unknown function '" + fn + "'");
        // Its arguments are checked as an atom's are, though the value is not used.
        const auto& want = d_.function_params[static_cast<std::size_t>(fit - d_.functions.begin())];
        if (call.items.size() - 1 != want.size())
          fail(call, "function '" + fn + "' takes " + std::to_string(want.size()) + " argument" +
                         (want.size() == 1 ? "" : "s") + ", got " + std::to_string(call.items.size() - 1));
        for (std::size_t a = 0; a < want.size(); ++a) {
          std::vector<int> types;
          (void)term(call.items[a + 1], s, &types);
          if (!d_.has_type(types, want[a].types))
            fail(call.items[a + 1], "object '" + call.items[a + 1].atom + "' of type " + type_list_name(types) +
                                        " does not fit argument " + std::to_string(a + 1) + " of '" + fn +
                                        "' (type " + type_list_name(want[a].types) + ")");
        }
        double v = 0;
        if (!e.items[2].is_list && !is_number(e.items[2].atom, &v))
          fail(e.items[2], "expected a number, got '" + e.items[2].atom + "'");
        if (e.items[2].is_list || !std::isfinite(v)) fail(e.items[2], "expected a finite number");
        continue;  // numeric values are only used for total-cost, which starts at 0
      }
      if (h == "at" && e.items.size() == 3 && !e.items[1].is_list && is_number(e.items[1].atom))
        unsupported(e, "timed initial literals");
      if (h == "not") continue;  // closed world: negative literals are implied
      const int pid = predicate_of(e);
      const auto terms = atom_args(e, pid, s);
      AtomIds a;
      a.predicate = pid;
      for (const Term& t : terms) a.args.push_back(t.index);
      p.init.push_back(std::move(a));
    }
  }

  void problem(const std::vector<SExpr>& top, Problem& p) {
    const SExpr& def = define_block(top, "problem");
    p.file = file_;
    p.name = def.items[1].items[1].atom;
    p.objects = d_.constants;
    p.object_index = d_.constant_index;
    bool have_goal = false, have_domain = false;
    static const std::set<std::string> kOnce = {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"};
    std::map<std::string, const SExpr*> seen;
    for (std::size_t k = 2; k < def.items.size(); ++k) {
      const SExpr& sec = def.items[k];
      if (!sec.is_list || sec.items.empty() || sec.items[0].is_list)
        fail(sec, "expected a section such as (:init ...), found " + describe(sec));
      const std::string& h = sec.items[0].atom;
      once_only(sec, h, kOnce, seen);
      if (h == ":domain") {
        const std::string& dn = symbol(item(sec, 1, "the domain name"), "the domain name");
        if (dn != d_.name) fail(sec.items[1], "problem is for domain '" + dn + "' but the domain file defines '" + d_.name + "'");
        p.domain_name = dn;
        have_domain = true;
      } else if (h == ":requirements") {
        requirements(sec, nullptr);
      } else if (h == ":objects") {
        add_objects(sec, p.objects, p.object_index, "object");
      } else if (h == ":init") {
        init_section(sec, p);
      } else if (h == ":goal") {
        if (sec.items.size() != 2) fail(sec, "expected (:goal CONDITION) with one condition");
        Scope s;
        s.vars = &p.goal_variables;
        s.objects = &p.objects;
        s.object_index = &p.object_index;
        s.in_problem = true;
        p.goal = formula(sec.items[1], s);
        have_goal = true;
      } else if (h == ":metric") {
        const SExpr& dir = item(sec, 1, "minimize or maximize");
        const SExpr& what = item(sec, 2, "a metric expression");
        if (dir.is_atom("minimize") && what.has_head("total-cost") && what.items.size() == 1) {
          p.minimize_cost = true;
        } else if (dir.is_atom("minimize") && what.has_head("total-time") && what.items.size() == 1) {
          p.minimize_time = true;  // --optimal: actions cost their duration + epsilon
        } else {
          unsupported(sec, "metric " + to_string(sec), "only (:metric minimize (total-cost)) and (:metric minimize (total-time)) are supported");
        }
      } else if (h == ":constraints") {
        unsupported(sec, "constraints");
      } else {
        fail(sec, "expected :domain, :requirements, :objects, :init, :goal or :metric, found '" + h + "'");
      }
    }
    if (!have_domain) fail(def, "problem has no (:domain NAME) section");
    if (!have_goal) fail(def, "problem has no (:goal ...) section");
  }

  Formula goal_only(const SExpr& e, const Problem& p, std::vector<TypedVar>& vars) const {
    Scope s;
    s.vars = &vars;
    s.objects = &p.objects;
    s.object_index = &p.object_index;
    s.in_problem = true;
    return formula(e, s);
  }

 private:
  std::string file_;
  const Domain& d_;
  Domain* dm_;
};

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  return read_file_limited(path, max_bytes);
}

Domain parse_domain(std::string_view text, const std::string& file, const ParseLimits& limits) {
  const auto top = parse_sexprs(text, file, limits);
  Domain d;
  Reader r(file, d, &d);
  r.domain(top);
  return d;
}

Domain read_domain_file(const std::string& path, const ParseLimits& limits) {
  return parse_domain(read_text_file(path, limits.max_bytes), path, limits);
}

Problem parse_problem(const Domain& domain, std::string_view text, const std::string& file,
                      const ParseLimits& limits) {
  const auto top = parse_sexprs(text, file, limits);
  Problem p;
  Reader r(file, domain, nullptr);
  r.problem(top, p);
  return p;
}

Problem read_problem_file(const Domain& domain, const std::string& path, const ParseLimits& limits) {
  return parse_problem(domain, read_text_file(path, limits.max_bytes), path, limits);
}

Formula parse_goal(const Domain& domain, const Problem& problem, std::string_view text,
                   std::vector<TypedVar>& goal_variables, const std::string& file) {
  const auto top = parse_sexprs(text, file);
  if (top.size() != 1) {
    throw LoadError(file, 1, 1, "expected exactly one goal condition");
  }
  Reader r(file, domain, nullptr);
  return r.goal_only(top[0], problem, goal_variables);
}

}  // namespace proxnav::pddl
