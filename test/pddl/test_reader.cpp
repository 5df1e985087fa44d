// Reader tests: the reference domain, case and comments, and every error class with its location.
#include <gtest/gtest.h>

#include <random>

#include "pddl_test_util.hpp"

namespace proxnav::pddl {
namespace {
using testing::data;
using testing::domains;

struct Caught {
  bool thrown = false;
  bool unsupported = false;
  int line = 0, column = 0;
  std::string message, what, feature;
};

Caught domain_error(const std::string& text) {
  Caught c;
  try {
    parse_domain(text, "d.pddl");
  } catch (const UnsupportedFeature& e) {
    c = {true, true, e.line(), e.column(), e.message(), e.what(), e.feature()};
  } catch (const LoadError& e) {
    c = {true, false, e.line(), e.column(), e.message(), e.what(), {}};
  }
  return c;
}

Caught problem_error(const Domain& d, const std::string& text) {
  Caught c;
  try {
    parse_problem(d, text, "p.pddl");
  } catch (const UnsupportedFeature& e) {
    c = {true, true, e.line(), e.column(), e.message(), e.what(), e.feature()};
  } catch (const LoadError& e) {
    c = {true, false, e.line(), e.column(), e.message(), e.what(), {}};
  }
  return c;
}

TEST(PddlSexpr, PositionsCaseAndComments) {
  const auto v = parse_sexprs("; header\n(Define (DOMAIN x) ; tail\n  (:Types A))", "f");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].line, 2);
  EXPECT_EQ(v[0].column, 1);
  EXPECT_EQ(v[0].items[0].atom, "define");
  EXPECT_EQ(v[0].items[2].items[1].atom, "a");
  EXPECT_EQ(v[0].items[2].items[1].line, 3);
  EXPECT_EQ(v[0].items[2].items[1].column, 11);
}

// A UTF-8 byte-order mark is skipped (it was "found 'M-oM-;M-?'"); positions count from after it.
TEST(PddlSexpr, AByteOrderMarkIsSkipped) {
  const auto v = parse_sexprs("\xEF\xBB\xBF(define (domain x))", "f");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].items[0].atom, "define");
  EXPECT_EQ(v[0].line, 1);
  const auto plan = parse_plan_text("\xEF\xBB\xBF" "0.000: (move r1 home hall)  [10.000]\n", "p.txt");
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].line, 1);
}

TEST(PddlSexpr, UnbalancedAndDeepInput) {
  try {
    parse_sexprs("(define (domain d)\n  (:predicates (p))", "t.pddl");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 20);
    EXPECT_NE(e.message().find("expected ')' to close the '(' opened at line 1, column 1"), std::string::npos);
  }
  try {
    parse_sexprs("(define (domain d)))", "t.pddl");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "t.pddl:1:20: unexpected ')' (no list is open)");
  }
  try {
    parse_sexprs(std::string(100000, '('), "t.pddl");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "t.pddl:1:201: nesting deeper than 200 levels");
  }
  ParseLimits small;
  small.max_bytes = 10;
  EXPECT_THROW(parse_sexprs("(define (domain d))", "t", small), LoadError);
}

TEST(PddlReader, ReferenceDomainLoads) {
  const Domain d = read_domain_file(domains("reference/social_navigation.pddl"));
  EXPECT_EQ(d.name, "social_navigation");
  EXPECT_EQ(d.requirements.size(), 5u);
  EXPECT_EQ(d.type_names.size(), 4u);  // object robot waypoint agent_id
  EXPECT_EQ(d.predicates.size(), 5u);
  ASSERT_EQ(d.actions.size(), 4u);
  const Action& escort = d.actions[d.action_index.at("escort")];
  EXPECT_TRUE(escort.durative);
  EXPECT_DOUBLE_EQ(escort.duration_s, 5.0);
  EXPECT_EQ(escort.at_start.kind, FormulaKind::True);
  ASSERT_EQ(escort.end_effect.children.size(), 1u);
  const Action& move = d.actions[d.action_index.at("move")];
  EXPECT_EQ(move.num_parameters, 3);
  EXPECT_EQ(move.at_start.children.size(), 2u);
  EXPECT_EQ(move.start_effect.children.size(), 1u);
  EXPECT_FALSE(move.start_effect.children[0].positive);
}

TEST(PddlReader, TypeHierarchyAndEither) {
  const Domain d = read_domain_file(data("typed.pddl"));
  const int puppy = d.type_index.at("puppy"), dog = d.type_index.at("dog"), animal = d.type_index.at("animal");
  EXPECT_TRUE(d.is_subtype(puppy, animal));
  EXPECT_TRUE(d.is_subtype(puppy, 0));
  EXPECT_FALSE(d.is_subtype(animal, dog));
  const Action& feed = d.actions[d.action_index.at("feed")];
  EXPECT_EQ(feed.variables[0].types.size(), 2u);  // (either dog robot)
  EXPECT_TRUE(d.functions.empty());
}

TEST(PddlReader, ErrorsCarryLocations) {
  Caught c = domain_error("(define (domain d)\n(:types a)\n(:predicates (p ?x - b)))");
  EXPECT_EQ(c.line, 3);
  EXPECT_EQ(c.column, 22);
  EXPECT_EQ(c.message, "unknown type 'b'");

  c = domain_error("(define (domain d)\n(:predicates (p))\n(:action a :parameters () :precondition (q) :effect (p)))");
  EXPECT_EQ(c.what, "d.pddl:3:41: unknown predicate 'q'");

  c = domain_error("(define (domain d)\n(:predicates (p ?x))\n(:action a :parameters (?y) :precondition (p ?y ?y) :effect (p ?y)))");
  EXPECT_EQ(c.line, 3);
  EXPECT_EQ(c.column, 43);
  EXPECT_EQ(c.message, "predicate 'p' takes 1 argument, got 2");

  c = domain_error("(define (domain d)\n(:predicates (p ?x))\n(:action a :parameters (?y) :precondition (p ?z) :effect (p ?y)))");
  EXPECT_EQ(c.what, "d.pddl:3:46: unknown variable '?z'");

  c = domain_error("(define (domain d)\n(:predicates (p))\n(:action a :parameters () :effect (p))\n(:action a :parameters () :effect (p)))");
  EXPECT_EQ(c.line, 4);
  EXPECT_EQ(c.message, "action 'a' declared twice");

  c = domain_error("(define (problem d))");
  EXPECT_EQ(c.what, "d.pddl:1:9: expected a domain file, found (problem ...)");

  c = domain_error("");
  EXPECT_EQ(c.what, "d.pddl:1:1: expected (define (domain NAME) ...), found end of file");

  c = domain_error("(define (domain d) (:requirements :strips :teleport))");
  EXPECT_EQ(c.what, "d.pddl:1:43: unknown requirement ':teleport'");

  c = domain_error("(define (domain d) (:predicates (p)) (:action a :parameters () :effect (p) :cost 3))");
  EXPECT_EQ(c.line, 1);
  EXPECT_EQ(c.column, 76);
  EXPECT_EQ(c.message, "expected :parameters, :precondition or :effect, found ':cost'");
}

// The PDDL BNF allows each of these sections at most once. Until session 24 a second one
// replaced the first: with a second (:goal ...) `plan` printed an empty plan for a problem whose
// first goal was unmet, and `validate` called it valid; two (:metric ...): the last won.
TEST(PddlReader, ASectionGivenTwiceIsRefused) {
  Caught c = domain_error("(define (domain d)\n(:predicates (p) (g))\n(:predicates (h))\n"
                          "(:action a :parameters () :precondition (p) :effect (g)))");
  EXPECT_FALSE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:3:1: second (:predicates ...) section (the first is at line 2:1)");
  for (const std::string sec : {"(:requirements :strips)", "(:types t)", "(:constants k)", "(:functions (f))"}) {
    c = domain_error("(define (domain d) " + sec + "\n " + sec + " (:predicates (p)))");
    EXPECT_EQ(c.line, 2) << sec;
    EXPECT_EQ(c.column, 2) << sec;
    EXPECT_EQ(c.message, "second (" + sec.substr(1, sec.find(' ') - 1) + " ...) section (the first is at line 1:20)");
  }
  // Actions repeat, of course.
  const Domain d = parse_domain("(define (domain d) (:requirements :strips :action-costs) (:predicates (p) (g))\n"
                                " (:functions (total-cost))\n"
                                " (:action a :parameters () :effect (p)) (:action b :parameters () :precondition (p) :effect (g)))");
  EXPECT_EQ(d.actions.size(), 2u);

  const std::string head = "(define (problem q) (:domain d)\n";
  c = problem_error(d, head + "(:goal (g))\n(:goal (p)))");
  EXPECT_EQ(c.what, "p.pddl:3:1: second (:goal ...) section (the first is at line 2:1)");
  c = problem_error(d, head + "(:goal (g)) (:metric minimize (total-cost))\n(:metric minimize (total-time)))");
  EXPECT_EQ(c.what, "p.pddl:3:1: second (:metric ...) section (the first is at line 2:13)");
  c = problem_error(d, head + "(:objects o) (:init (p)) (:init) (:goal (g)))");
  EXPECT_EQ(c.what, "p.pddl:2:26: second (:init ...) section (the first is at line 2:14)");
  c = problem_error(d, head + "(:objects o) (:objects k) (:goal (g)))");
  EXPECT_EQ(c.what, "p.pddl:2:14: second (:objects ...) section (the first is at line 2:1)");
  c = problem_error(d, head + "(:requirements :strips) (:requirements :typing) (:goal (g)))");
  EXPECT_EQ(c.what, "p.pddl:2:25: second (:requirements ...) section (the first is at line 2:1)");
  c = problem_error(d, head + "(:domain d) (:goal (g)))");
  EXPECT_EQ(c.what, "p.pddl:2:1: second (:domain ...) section (the first is at line 1:21)");
}

// Every standard requirement flag may be declared; using what it allows and proxnav does not
// support is still refused where it is used. Until session 24 :time, :ucpop, :domain-axioms and
// the other PDDL 1.2-only flags were "unknown requirement" errors (exit 2).
TEST(PddlReader, EveryStandardRequirementMayBeDeclared) {
  const std::string all =
      ":strips :typing :disjunctive-preconditions :equality :existential-preconditions :universal-preconditions "
      ":quantified-preconditions :conditional-effects :action-expansions :foreach-expansions :dag-expansions "
      ":domain-axioms :subgoals-through-axioms :safety-constraints :expression-evaluation :fluents "
      ":adl :ucpop :negative-preconditions :durative-actions :duration-inequalities "
      ":continuous-effects :time :derived-predicates :timed-initial-literals :preferences :constraints "
      ":numeric-fluents :object-fluents :action-costs";
  const Domain d = parse_domain("(define (domain d) (:requirements " + all + ") (:predicates (p)))", "d.pddl");
  EXPECT_EQ(d.requirements.size(), 30u);
  EXPECT_EQ(d.requirements[22], ":time");
  const Problem p = parse_problem(d, "(define (problem q) (:domain d) (:requirements :time :ucpop) (:goal (p)))");
  EXPECT_EQ(p.name, "q");
  Caught c = domain_error("(define (domain d) (:requirements :strips :time :domain-axioms) (:predicates (p))\n"
                          "(:action a :parameters () :effect (when (p) (p))))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:2:35: unsupported feature: conditional effect 'when'");
  c = domain_error("(define (domain d) (:requirements :time :strips :teleport))");
  EXPECT_EQ(c.what, "d.pddl:1:49: unknown requirement ':teleport'");
  // An open world changes what every negation means, with no construct to refuse: refused as
  // declared (planned closed-world, (not (q)) held in the initial state).
  c = domain_error("(define (domain d) (:requirements :strips :open-world) (:predicates (p)))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:1:43: unsupported feature: requirement ':open-world' (proxnav plans under the "
                    "closed-world assumption)");
  // The sections the newly accepted flags allow are unsupported (exit 3), not unknown (exit 2).
  for (const char* sec : {"(:process p :parameters ())", "(:event e :parameters ())", "(:axiom :vars ())"}) {
    c = domain_error(std::string("(define (domain d) (:requirements :time :domain-axioms) (:predicates (p)) ") + sec + ")");
    EXPECT_TRUE(c.unsupported) << sec << ": " << c.what;
  }
}

TEST(PddlReader, NonFiniteNumbersAreRejected) {
  // An overflowing exponent: a duration or an action cost must still be a finite number.
  Caught c = domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters ()\n"
                          " :duration (= ?duration 1e999) :effect (at end (p))))");
  EXPECT_EQ(c.what, "d.pddl:3:25: expected a finite duration, found 1e999");
  c = domain_error("(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (total-cost))\n"
                   "(:action a :parameters () :effect (and (p) (increase (total-cost) 1e999))))");
  EXPECT_EQ(c.what, "d.pddl:2:67: expected a finite action cost, found 1e999");
}

// PDDL numbers are decimals. Until session 24 they were read with strtod, which also took hex,
// nan, inf and infinity: (= ?duration 0x10) was 16 s, and with a constant named nan,
// (not (= ?p nan)) was refused as a numeric comparison.
TEST(PddlReader, NumbersAreDecimalsAndNanIsAName) {
  Caught c = domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters ()\n"
                          " :duration (= ?duration 0x10) :effect (at end (p))))");
  EXPECT_FALSE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:3:25: expected a number, got '0x10'");
  c = domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters ()\n"
                   " :duration (= ?duration nan) :effect (at end (p))))");
  EXPECT_EQ(c.what, "d.pddl:3:25: expected a number, got 'nan'");
  c = domain_error("(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (total-cost))\n"
                   "(:action a :parameters () :effect (and (p) (increase (total-cost) inf))))");
  EXPECT_EQ(c.what, "d.pddl:2:67: expected a number, got 'inf'");
  // A variable or an expression is still a duration proxnav does not support (exit 3).
  c = domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters (?x)\n"
                   " :duration (= ?duration ?x) :effect (at end (p))))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.feature, "non-constant duration");
  // So is a bare 0-ary function (PDDL 3.1's <f-head> ::= <function-symbol>): a fluent, not a
  // typo for a number (review of session 24: it had become "expected a number", exit 2).
  c = domain_error("(define (domain d) (:predicates (p)) (:functions (dur))\n(:durative-action a :parameters ()\n"
                   " :duration (= ?duration dur) :effect (at end (p))))");
  EXPECT_TRUE(c.unsupported) << c.what;
  EXPECT_EQ(c.feature, "non-constant duration");
  c = domain_error("(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (total-cost) (c))\n"
                   "(:action a :parameters () :effect (and (p) (increase (total-cost) c))))");
  EXPECT_TRUE(c.unsupported) << c.what;
  EXPECT_EQ(c.feature, "non-constant action cost");

  const auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain n) (:requirements :strips :typing :equality :durative-actions) (:types person)\n"
      " (:constants nan bob - person) (:predicates (greeted ?p - person))\n"
      " (:durative-action greet :parameters (?p - person) :duration (= ?duration 16)\n"
      "  :condition (at start (not (= ?p nan))) :effect (at end (greeted ?p))))",
      "n.pddl"));
  EXPECT_EQ(d->actions[0].duration_s, 16.0);
  EXPECT_EQ(d->constants.size(), 2u);
  EXPECT_EQ(d->constants[0].name, "nan");
  auto p = std::make_shared<Problem>(parse_problem(
      *d, "(define (problem q) (:domain n) (:objects inf infinity 1e5x - person) (:goal (and (greeted bob) (greeted inf))))",
      "q.pddl"));
  EXPECT_EQ(p->objects.size(), 5u);
  const SolveResult r = solve(d, p);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  EXPECT_EQ(r.plan.steps.size(), 2u);
  c = problem_error(*d, "(define (problem q) (:domain n) (:goal (not (greeted nan))))");
  EXPECT_FALSE(c.thrown) << c.what;
}

TEST(PddlReader, TypeHierarchyDepthAndCycles) {
  // Fuzzing regression (test/fuzz/corpus/fuzz_pddl_domain/regress_deep_type_chain.pddl): a long
  // parent chain made the cycle check quadratic (a 1.5 MB domain ran for hours).
  Caught c = domain_error(read_text_file(
      std::string(PROXNAV_SOURCE_DIR) + "/test/fuzz/corpus/fuzz_pddl_domain/regress_deep_type_chain.pddl", 1 << 20));
  EXPECT_EQ(c.what, "d.pddl:1:20: type hierarchy deeper than 100 levels at 't1'");
  c = domain_error("(define (domain d) (:types a - b b - a))");
  EXPECT_EQ(c.what, "d.pddl:1:20: cyclic type hierarchy involving 'b'");
  std::string either = "(define (domain d) (:types";
  for (int i = 0; i < 101; ++i) either += " t" + std::to_string(i);
  either += ") (:predicates (p ?x - (either";
  for (int i = 0; i < 101; ++i) either += " t" + std::to_string(i);
  c = domain_error(either + "))))");
  EXPECT_EQ(c.message, "(either ...) with more than 100 types");
}

TEST(PddlReader, UnsupportedFeaturesAreNamed) {
  Caught c = domain_error("(define (domain d) (:requirements :adl)\n (:predicates (p) (q))\n"
                          " (:action a :parameters () :effect (when (p) (q))))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.feature, "conditional effect 'when'");
  EXPECT_EQ(c.what, "d.pddl:3:36: unsupported feature: conditional effect 'when'");

  c = domain_error("(define (domain d) (:predicates (p)) (:functions (fuel))\n"
                   "(:action a :parameters () :precondition (> (fuel) 1) :effect (p)))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.line, 2);
  EXPECT_EQ(c.column, 41);
  EXPECT_EQ(c.feature, "numeric comparison '>'");

  c = domain_error("(define (domain d) (:predicates (p)) (:functions (fuel))\n"
                   "(:action a :parameters () :effect (and (p) (increase (fuel) 1))))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.feature, "numeric effect 'increase'");
  EXPECT_EQ(c.column, 44);

  c = domain_error("(define (domain d) (:predicates (p))\n(:derived (p) (p)))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:2:1: unsupported feature: derived predicates");

  c = domain_error("(define (domain d) (:requirements :durative-actions) (:predicates (p))\n"
                   "(:durative-action a :parameters () :duration (<= ?duration 4) :condition () :effect ()))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.feature, "duration inequalities");
  // A range, PDDL 2.1's usual form, was a parse error ("expected (= ?duration NUMBER)", exit 2).
  c = domain_error("(define (domain d) (:requirements :durative-actions :duration-inequalities) (:predicates (p))\n"
                   "(:durative-action a :parameters ()\n :duration (and (>= ?duration 1) (<= ?duration 5))"
                   " :condition () :effect ()))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:3:12: unsupported feature: duration inequalities");
}

// PDDL 2.1's (forall (VARS) DA-GD) around timed conditions and effects. A condition in that
// form was a parse error ("expected (at start ...)"), its effect twin "unsupported".
TEST(PddlReader, ForallAroundTimedConditionsAndEffects) {
  const Domain d = parse_domain(
      "(define (domain f) (:requirements :typing :durative-actions :adl)\n"
      " (:types place) (:predicates (lit) (at ?p - place) (seen ?p - place))\n"
      " (:durative-action go :parameters () :duration (= ?duration 2)\n"
      "  :condition (and (at start (lit)) (forall (?x - place) (and (at start (at ?x)) (over all (lit)))))\n"
      "  :effect (forall (?y - place) (and (at end (seen ?y)) (at start (not (at ?y)))))))",
      "f.pddl");
  const Action& a = d.actions[0];
  ASSERT_EQ(a.at_start.kind, FormulaKind::And);
  ASSERT_EQ(a.at_start.children.size(), 2u);
  const Formula& q = a.at_start.children[1];
  EXPECT_EQ(q.kind, FormulaKind::Forall);
  EXPECT_EQ(q.loc.line, 4);
  EXPECT_EQ(q.loc.column, 36);
  ASSERT_EQ(q.bound.size(), 1u);
  EXPECT_EQ(a.variables[q.bound[0]].name, "?x");
  EXPECT_EQ(q.children[0].kind, FormulaKind::Atom);
  ASSERT_EQ(a.over_all.kind, FormulaKind::And);
  EXPECT_EQ(a.over_all.children[0].kind, FormulaKind::Forall);  // over ?x, though (lit) does not use it
  ASSERT_EQ(a.end_effect.children.size(), 1u);
  EXPECT_EQ(a.end_effect.children[0].kind, EffectKind::Forall);
  ASSERT_EQ(a.start_effect.children.size(), 1u);
  EXPECT_EQ(a.start_effect.children[0].kind, EffectKind::Forall);
  EXPECT_FALSE(a.start_effect.children[0].children[0].positive);

  // Planned and validated: go needs every place visited at its start, and marks them all seen.
  const auto dp = std::make_shared<Domain>(d);
  const auto p = std::make_shared<Problem>(parse_problem(
      *dp, "(define (problem f1) (:domain f) (:objects a b - place) (:init (lit) (at a) (at b))"
           " (:goal (and (seen a) (seen b) (not (at a)))))", "f1.pddl"));
  SearchOptions o;
  const SolveResult r = solve(dp, p, o);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  ASSERT_EQ(r.plan.steps.size(), 1u);
  EXPECT_EQ(format_popf(r.plan), ";;;; Solution Found\n0.000: (go)  [2.000]\n");
  const auto p2 = std::make_shared<Problem>(parse_problem(
      *dp, "(define (problem f2) (:domain f) (:objects a b - place) (:init (lit) (at a))"
           " (:goal (seen a)))", "f2.pddl"));
  EXPECT_EQ(solve(dp, p2, o).status, SearchStatus::Unsolvable);  // (at b) is false at the start

  // An untimed part inside such a forall is still an error, at the part.
  Caught c = domain_error(
      "(define (domain f) (:requirements :durative-actions :adl) (:predicates (p))\n"
      "(:durative-action a :parameters () :duration (= ?duration 1) :condition ()\n"
      " :effect (forall (?x) (p))))");
  EXPECT_FALSE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:3:23: expected (at start EFFECT) or (at end EFFECT), found '(p)'");
}

// Durations are bounded where plan times stay exact on the microsecond grid (a 1e11 s action
// was planned, then failed the planner's own validation as "internal error").
TEST(PddlReader, DurationsBeyondTheMicrosecondGridAreRefused) {
  Caught c = domain_error(
      "(define (domain d) (:requirements :durative-actions) (:predicates (p))\n"
      "(:durative-action a :parameters () :duration (= ?duration 1e11) :condition () :effect (at end (p))))");
  EXPECT_FALSE(c.unsupported);
  EXPECT_EQ(c.what, "d.pddl:2:59: expected a duration of at most 1e9 s, found 1e11 (plan times are kept to the "
                    "microsecond, which doubles hold exactly only that far)");
  c = domain_error(
      "(define (domain d) (:requirements :durative-actions) (:predicates (p))\n"
      "(:durative-action a :parameters () :duration (= ?duration 1e9) :condition () :effect (at end (p))))");
  EXPECT_FALSE(c.thrown);
}

// Initial function values: the function's arguments are checked as an atom's (an unknown object
// or a wrong count passed without a word).
TEST(PddlReader, InitialFunctionValuesAreChecked) {
  const Domain d = parse_domain(
      "(define (domain g) (:requirements :typing :fluents) (:types place) (:predicates (p))\n"
      " (:functions (dist ?a ?b - place) (total-cost) - number)\n"
      " (:action a :parameters () :precondition () :effect (p)))",
      "g.pddl");
  ASSERT_EQ(d.function_params.size(), 2u);
  EXPECT_EQ(d.function_params[0].size(), 2u);
  const std::string head = "(define (problem q) (:domain g) (:objects a b - place)\n (:init ";
  Caught c = problem_error(d, head + "(= (dist a b) 3) (= (total-cost) 0)) (:goal (p)))");
  EXPECT_FALSE(c.thrown) << c.what;
  c = problem_error(d, head + "(= (dist a c) 3)) (:goal (p)))");
  EXPECT_EQ(c.what, "p.pddl:2:20: unknown object 'c'");
  c = problem_error(d, head + "(= (dist a) 3)) (:goal (p)))");
  EXPECT_EQ(c.what, "p.pddl:2:12: function 'dist' takes 2 arguments, got 1");
  c = problem_error(d, head + "(= (total-cost a) 3)) (:goal (p)))");
  EXPECT_EQ(c.what, "p.pddl:2:12: function 'total-cost' takes 0 arguments, got 1");
}

TEST(PddlReader, ProblemErrors) {
  const Domain d = read_domain_file(domains("reference/social_navigation.pddl"));
  Caught c = problem_error(d, "(define (problem p) (:domain social_navigation)\n(:objects r - robot)\n(:init (robot_at r kitchen))\n(:goal (and)))");
  EXPECT_EQ(c.what, "p.pddl:3:20: unknown object 'kitchen'");

  c = problem_error(d, "(define (problem p) (:domain social_navigation)\n(:objects r - robot w - waypoint)\n(:init (robot_at w r))\n(:goal (and)))");
  EXPECT_EQ(c.line, 3);
  EXPECT_EQ(c.column, 18);
  EXPECT_EQ(c.message, "object 'w' of type waypoint does not fit argument 1 of 'robot_at' (type robot)");

  c = problem_error(d, "(define (problem p) (:domain other) (:goal (and)))");
  EXPECT_EQ(c.column, 30);
  EXPECT_EQ(c.message, "problem is for domain 'other' but the domain file defines 'social_navigation'");

  c = problem_error(d, "(define (problem p) (:domain social_navigation)\n(:objects r - robott) (:goal (and)))");
  EXPECT_EQ(c.what, "p.pddl:2:15: unknown type 'robott'");

  c = problem_error(d, "(define (problem p) (:domain social_navigation) (:objects i - agent_id)\n(:goal (approached i i)))");
  EXPECT_EQ(c.what, "p.pddl:2:8: predicate 'approached' takes 1 argument, got 2");

  c = problem_error(d, "(define (problem p) (:domain social_navigation) (:init (at 3 (approached x))) (:goal (and)))");
  EXPECT_TRUE(c.unsupported);
  EXPECT_EQ(c.feature, "timed initial literals");

  c = problem_error(d, "(define (problem p) (:domain social_navigation) (:goal (and)) (:metric maximize (total-cost)))");
  EXPECT_TRUE(c.unsupported);

  c = problem_error(d, "(define (problem p) (:domain social_navigation) (:objects i - agent_id)");
  EXPECT_TRUE(c.thrown);
  EXPECT_EQ(c.line, 1);
  EXPECT_NE(c.message.find("unexpected end of file"), std::string::npos);
}

TEST(PddlReader, TruncatedAndMutatedFilesNeverCrash) {
  const std::string text = read_text_file(domains("reference/social_navigation.pddl"), 1 << 20);
  std::mt19937_64 rng(42);
  int errors = 0, ok = 0;
  for (std::size_t cut = 0; cut <= text.rfind(')'); cut += 7) {
    try {
      parse_domain(text.substr(0, cut), "cut.pddl");
      ++ok;
    } catch (const LoadError&) {
      ++errors;
    }
  }
  EXPECT_EQ(ok, 0);  // every strict prefix is incomplete
  const std::string chars = "()?-: ;abz\n\t=0";
  for (int k = 0; k < 400; ++k) {
    std::string m = text;
    for (int j = 0; j < 3; ++j) m[rng() % m.size()] = chars[rng() % chars.size()];
    try {
      const Domain d = parse_domain(m, "m.pddl");
      (void)d;
    } catch (const LoadError&) {
    }
  }
  EXPECT_GT(errors, 0);
}

}  // namespace
}  // namespace proxnav::pddl
