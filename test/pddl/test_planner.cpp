// Planner tests: optimal plan lengths/costs on classical domains, greedy plans (validated inside
// solve()), unsolvable problems, timeouts, the reference and social domains, and the executor API.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "pddl_test_util.hpp"
#include "proxnav/pddl/validator.hpp"

namespace proxnav::pddl {
namespace {
using testing::data;
using testing::domains;
using testing::load_files;
using testing::load_text;
using testing::plan;

std::vector<std::string> names(const SolveResult& r) {
  std::vector<std::string> out;
  for (const auto& s : r.plan.steps) {
    std::string n = s.action;
    for (const auto& a : s.args) n += " " + a;
    out.push_back(n);
  }
  return out;
}

TEST(PddlPlanner, GripperOptimalLengths) {
  // Two grippers: 2n pick/drop plus 2*ceil(n/2)-1 moves = 3n-1 for even n, 3n for odd n.
  const int expected[] = {0, 3, 5, 9, 11, 15, 17};
  for (int n = 1; n <= 6; ++n) {
    const auto l = load_text(data("gripper.pddl"), testing::gripper_problem(n));
    const SolveResult r = plan(l, SearchMode::Optimal);
    ASSERT_EQ(r.status, SearchStatus::Solved) << n;
    EXPECT_EQ(r.plan.steps.size(), static_cast<std::size_t>(expected[n])) << "gripper-" << n;
  }
}

TEST(PddlPlanner, GripperGreedyPlansAreValid) {
  for (int n : {1, 2, 3, 5, 8, 12}) {
    const auto l = load_text(data("gripper.pddl"), testing::gripper_problem(n));
    const SolveResult r = plan(l);
    ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
    EXPECT_GE(r.plan.steps.size(), static_cast<std::size_t>(3 * n - 1));
    std::vector<PlanLine> lines;
    for (const auto& s : r.plan.steps) lines.push_back({s.action, s.args, std::nullopt, std::nullopt, 0, 0});
    EXPECT_TRUE(validate_plan(*l.domain, *l.problem, lines).valid);
  }
}

TEST(PddlPlanner, GroundingSizes) {
  const auto l = load_text(data("gripper.pddl"), testing::gripper_problem(2));
  const GroundResult g = ground(l.domain, l.problem);
  ASSERT_TRUE(g.task);
  // facts: at-robby x2, at ball x room 4, free x2, carry 4 = 12; actions: move 4 (incl. a->a),
  // pick 8, drop 8 = 20.
  EXPECT_EQ(g.task->num_facts(), 12u);
  EXPECT_EQ(g.task->actions().size(), 20u);
}

TEST(PddlPlanner, BlocksWorld) {
  auto l = load_files(data("blocks.pddl"), data("sussman.pddl"));
  SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.plan.steps.size(), 6u);
  l = load_text(data("blocks.pddl"), testing::blocks_problem(3));
  r = plan(l, SearchMode::Optimal);
  EXPECT_EQ(r.plan.steps.size(), 6u);  // reverse a 3-tower
  l = load_text(data("blocks.pddl"), testing::blocks_problem(8));
  r = plan(l);
  EXPECT_EQ(r.status, SearchStatus::Solved);
}

TEST(PddlPlanner, LogisticsTypedHierarchy) {
  const auto l = load_files(data("logistics.pddl"), data("logistics-1.pddl"));
  const SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.plan.steps.size(), 9u);
  EXPECT_EQ(plan(l).status, SearchStatus::Solved);
}

TEST(PddlPlanner, EitherNegativePreconditionsEquality) {
  const auto l = load_files(data("typed.pddl"), data("typed-1.pddl"));
  const SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  EXPECT_EQ(r.plan.steps.size(), 5u);
  // tom is a cat: feed takes (either dog robot); rex is a puppy (a dog) and a domain constant.
  EXPECT_TRUE(r.task->find_actions("feed", {"tom"}).empty());
  EXPECT_EQ(r.task->find_actions("feed", {"rex"}).size(), 1u);
  EXPECT_TRUE(r.task->find_actions("befriend", {"rex", "rex"}).empty());  // (not (= ?a ?b))
}

TEST(PddlPlanner, ActionCostsOptimal) {
  const auto l = load_files(data("costs.pddl"), data("costs-1.pddl"));
  const SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_DOUBLE_EQ(r.plan.cost, 6.0);
  EXPECT_EQ(names(r), (std::vector<std::string>{"drive s m", "drive m g"}));
}

TEST(PddlPlanner, QuantifiersDisjunctionImplication) {
  const auto l = load_files(data("adl.pddl"), data("adl-1.pddl"));
  const SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  EXPECT_EQ(r.plan.steps.size(), 6u);
  EXPECT_EQ(r.plan.steps.back().action, "all-off");
  EXPECT_EQ(plan(l).status, SearchStatus::Solved);
}

TEST(PddlPlanner, UnsolvableAndTimeout) {
  auto l = load_files(data("gripper.pddl"), data("unsolvable.pddl"));
  SolveResult r = plan(l);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.reason, "reachable state space exhausted without reaching the goal");
  EXPECT_EQ(plan(l, SearchMode::Optimal).status, SearchStatus::Unsolvable);

  // Goal fact that no action can add: pruned by relaxed reachability.
  l = load_text(domains("reference/social_navigation.pddl"),
                "(define (problem p) (:domain social_navigation) (:objects r - robot a b - waypoint)"
                " (:init (robot_at r a)) (:goal (robot_at r b)))");
  r = plan(l);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.expanded, 0u);

  l = load_files(data("counter.pddl"), data("counter-30.pddl"));
  r = plan(l, SearchMode::Greedy, 0.05);
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  l = load_text(data("gripper.pddl"), testing::gripper_problem(40));
  EXPECT_EQ(plan(l, SearchMode::Optimal, 0.05).status, SearchStatus::Timeout);
}

/// `n` objects of type o and actions that make (p ?x) or (q ?x) true, for the grounding limits.
testing::Loaded either_or(int n, const std::string& goal, const std::string& extra_action = "") {
  std::string objs;
  for (int i = 0; i < n; ++i) objs += " o" + std::to_string(i);
  auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain eo) (:requirements :typing :adl) (:types o) (:predicates (p ?x - o) (q ?x - o) (done))\n"
      " (:action mp :parameters (?x - o) :precondition () :effect (p ?x))\n"
      " (:action mq :parameters (?x - o) :precondition () :effect (q ?x))" + extra_action + ")",
      "eo.pddl"));
  auto p = std::make_shared<Problem>(
      parse_problem(*d, "(define (problem e) (:domain eo) (:objects" + objs + " - o) (:init) (:goal " + goal + "))", "e.pddl"));
  return {d, p};
}

// A goal whose DNF outgrows its limit is a limit (exit 4 in `plan`), as a precondition's is.
// The goal's grounding ran outside the limit's handler, so the exception escaped solve(): `plan`
// printed a bare "error:" with exit 1 (unsolvable) and no JSON, and `run` wrote no outputs.
TEST(PddlPlanner, AGoalOverItsDisjunctLimitIsALimit) {
  auto l = either_or(20, "(forall (?x - o) (or (p ?x) (q ?x)))");
  SolveResult r = plan(l);
  EXPECT_EQ(r.status, SearchStatus::LimitReached);
  EXPECT_EQ(r.reason, "grounding: goal: condition has more than 100000 disjuncts after grounding");
  l = either_or(12, "(forall (?x - o) (or (p ?x) (q ?x)))");  // 4 096 disjuncts: within it
  r = plan(l);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  EXPECT_EQ(r.plan.steps.size(), 12u);
}

// The deadline is checked inside one condition's quantifiers (every 1024 bindings): a forall
// over 40^6 bindings ran on for minutes past --timeout, in an action's precondition or in the
// goal. Both now end as timeouts; the reason names the caller's limit, not what the search had
// left of it after grounding.
TEST(PddlPlanner, TheTimeoutHoldsInsideQuantifiers) {
  const std::string six = "(forall (?a ?b ?c ?d ?e ?f - o) (p ?a))";
  auto l = either_or(40, "(done)", "\n (:action fin :parameters () :precondition " + six + " :effect (done))");
  SolveResult r = plan(l, SearchMode::Greedy, 0.2);
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_EQ(r.reason, "timeout while grounding");
  l = either_or(40, six);
  r = plan(l, SearchMode::Greedy, 0.2);
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_EQ(r.reason, "timeout while grounding");

  l = load_files(data("counter.pddl"), data("counter-30.pddl"));
  r = plan(l, SearchMode::Greedy, 0.05);
  ASSERT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_EQ(r.reason, "timeout after 0.05 s");
}

/// One action with seven parameters of type n over `n` objects whose precondition is `pre`, a
/// static literal over ?a and ?g only; `init` is the problem's initial state.
testing::Loaded seven_params(int n, const std::string& pre, const std::string& init) {
  std::string objs;
  for (int i = 0; i < n; ++i) objs += " o" + std::to_string(i);
  auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain H) (:requirements :strips :typing :negative-preconditions) (:types n)\n"
      " (:predicates (link ?x ?y - n) (goal-reached))\n"
      " (:action big :parameters (?a ?b ?c ?d ?e ?f ?g - n) :precondition " + pre + " :effect (goal-reached)))",
      "h.pddl"));
  auto p = std::make_shared<Problem>(parse_problem(
      *d, "(define (problem P) (:domain H) (:objects" + objs + " - n) (:init " + init + ") (:goal (goal-reached)))", "p.pddl"));
  return {d, p};
}

// Until session 24 grounding checked the deadline only when a binding was complete: with a
// static literal over the first and the last parameter that no binding satisfies, 16^7 bindings
// were tried and rejected at the last level, none completed, and `--timeout 1` ran 7.5-39 s.
// The deadline is now checked per candidate tried. And a positive static literal now filters
// each parameter's candidates by the initial facts first: with no (link ...) fact at all, ?a has
// no candidate, and the problem is unsolvable at once instead of after those 16^7 tries.
TEST(PddlPlanner, TheTimeoutHoldsWhileEarlyChecksRejectEveryBinding) {
  std::string all_links;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) all_links += " (link o" + std::to_string(i) + " o" + std::to_string(j) + ")";
  auto l = seven_params(16, "(not (link ?a ?g))", all_links);
  SolveResult r = plan(l, SearchMode::Greedy, 0.5);
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_EQ(r.reason, "timeout while grounding");

  l = seven_params(16, "(link ?a ?g)", "");
  r = plan(l, SearchMode::Greedy, 0.5);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.reason, "goal can never be reached (no reachable fact satisfies it)");
  // The filter keeps what the facts allow: one link, o3 to o1, leaves the 4^5 bindings of ?b..?f.
  l = seven_params(4, "(link ?a ?g)", "(link o3 o1)");
  r = plan(l);
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  ASSERT_EQ(r.plan.steps.size(), 1u);
  EXPECT_EQ(r.plan.steps[0].args.front(), "o3");
  EXPECT_EQ(r.plan.steps[0].args.back(), "o1");
  EXPECT_EQ(r.task->actions().size(), 1024u);  // 4^5
}

// The search reads the clock per generated state. Until session 24 it read it every 32
// expansions or 1 024 generated states; here the root alone has 64 001 successors, each costs an
// FF evaluation over as many actions (milliseconds), and `--timeout 3` over 60 objects ran 18 s.
// The count, not a time, is asserted: the old check could stop no earlier than the 1 024th state.
TEST(PddlPlanner, TheTimeoutHoldsBetweenExpensiveEvaluations) {
  std::string objs;
  for (int i = 0; i < 40; ++i) objs += " o" + std::to_string(i);
  auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain S) (:requirements :strips :typing :negative-preconditions) (:types n)\n"
      " (:predicates (r ?a ?b ?c - n) (blocked) (g))\n"
      " (:action set :parameters (?a ?b ?c - n) :precondition () :effect (and (r ?a ?b ?c) (blocked)))\n"
      " (:action fin :parameters () :precondition (not (blocked)) :effect (g)))",
      "s.pddl"));
  auto p = std::make_shared<Problem>(parse_problem(
      *d, "(define (problem P) (:domain S) (:objects" + objs + " - n) (:init (blocked)) (:goal (g)))", "p.pddl"));
  const SolveResult r = plan({d, p}, SearchMode::Greedy, 1.0);
  EXPECT_EQ(r.status, SearchStatus::Timeout);
  EXPECT_LT(r.generated, 1024u);
}

// A limit beyond 1e9 s is no limit. Until session 24 converting 1e10 s to steady_clock's
// nanoseconds overflowed to a deadline in the past: `--timeout 1e10` timed out at once.
TEST(PddlPlanner, AHugeTimeoutIsNoLimit) {
  auto l = load_text(data("gripper.pddl"), testing::gripper_problem(4));
  for (double t : {1e9, 1e10, 1e12, 1e300, std::numeric_limits<double>::infinity()}) {
    for (SearchMode m : {SearchMode::Greedy, SearchMode::Optimal}) {
      const SolveResult r = plan(l, m, t);
      ASSERT_EQ(r.status, SearchStatus::Solved) << t << ": " << r.reason;
      if (m == SearchMode::Optimal) {
        EXPECT_EQ(r.plan.steps.size(), 11u) << t;
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(deadline_after(t0, 1e10).has_value());
  EXPECT_FALSE(deadline_after(t0, 0.0).has_value());
  EXPECT_FALSE(deadline_after(t0, std::nan("")).has_value());
  ASSERT_TRUE(deadline_after(t0, 1e9).has_value());
  EXPECT_EQ(*deadline_after(t0, 1e9) - t0, std::chrono::seconds(1'000'000'000));
}

// A plan whose makespan passes 1e9 s (each action within the bound) is a limit with its reason;
// it was printed off the microsecond grid (10000000000.000999) or failed its own validation.
TEST(PddlPlanner, AMakespanBeyondTheMicrosecondGridIsALimit) {
  auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain long) (:requirements :durative-actions) (:predicates (a) (b))\n"
      " (:durative-action s1 :parameters () :duration (= ?duration 6e8) :condition () :effect (at end (a)))\n"
      " (:durative-action s2 :parameters () :duration (= ?duration 6e8) :condition (at start (a))"
      " :effect (at end (b))))",
      "long.pddl"));
  auto p = std::make_shared<Problem>(parse_problem(*d, "(define (problem l) (:domain long) (:init) (:goal (b)))", "l.pddl"));
  SolveResult r = plan({d, p});
  EXPECT_EQ(r.status, SearchStatus::LimitReached);
  EXPECT_EQ(r.reason, "the plan found ends at 1.2e+09 s, after 1e9 s: plan times are kept to the microsecond, which "
                      "doubles hold exactly only that far");
  EXPECT_TRUE(r.plan.steps.empty());
  p = std::make_shared<Problem>(parse_problem(*d, "(define (problem l) (:domain long) (:init) (:goal (a)))", "l.pddl"));
  r = plan({d, p});
  ASSERT_EQ(r.status, SearchStatus::Solved) << r.reason;
  EXPECT_EQ(format_popf(r.plan), ";;;; Solution Found\n0.000: (s1)  [600000000.000]\n");
}

// A problem that needs two durative actions to overlap: the planner's plans are sequential, so
// it has none, and the verdict says so and names the fact that holds only while an action runs
// (it said only "goal can never be reached", which overlapping plans contradict: validate
// accepts one).
TEST(PddlPlanner, UnsolvableForSequentialPlansSaysSo) {
  const auto l = load_text(data("match.pddl"),
                           "(define (problem m) (:domain match) (:init (have-match) (handfree)) (:goal (mended)))");
  const SolveResult r = plan(l);
  EXPECT_EQ(r.status, SearchStatus::Unsolvable);
  EXPECT_EQ(r.reason,
            "goal can never be reached (no reachable fact satisfies it) with sequential plans; the planner does not "
            "overlap durative actions, and this domain has a fact that holds only while an action runs: (light) "
            "while light-match runs");
  EXPECT_TRUE(validate_plan(*l.domain, *l.problem,
                            parse_plan_text("0.000: (light-match)  [5.000]\n0.001: (mend)  [3.000]\n", "plan.txt"))
                  .valid);
}

// (:metric minimize (total-time)) was accepted and ignored: --optimal took the one 100 s action.
// Now a sequential plan's makespan is minimised (each action costs its duration + epsilon);
// without the metric the fewest actions win, as before.
TEST(PddlPlanner, OptimalMinimisesMakespanUnderTotalTime) {
  const std::string problem = "(define (problem p) (:domain makespan) (:init (a)) (:goal (g))";
  auto l = load_text(data("makespan.pddl"), problem + " (:metric minimize (total-time)))");
  SolveResult r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(names(r), (std::vector<std::string>{"f1", "f2"}));
  EXPECT_DOUBLE_EQ(r.plan.makespan_s, 2.001);
  EXPECT_DOUBLE_EQ(r.plan.cost, 2.0);  // the plan's cost is still its action count
  l = load_text(data("makespan.pddl"), problem + ")");
  r = plan(l, SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(names(r), (std::vector<std::string>{"slow"}));
}

// PlanSys2's rule, shared by planner, validator and executor: an over-all condition must hold
// before the at-start effects too, so an action cannot make its own over-all condition true.
TEST(PddlPlanner, OverAllMustHoldBeforeTheStartEffects) {
  const std::string problem = "(define (problem p) (:domain self_overall) (:init (ready)) (:goal (done)))";
  auto l = load_text(data("self_overall.pddl"), problem);
  EXPECT_EQ(plan(l).status, SearchStatus::Unsolvable);
  const ValidationResult v = validate_plan(*l.domain, *l.problem, parse_plan_text("0.000: (work)  [5.000]\n", "plan.txt"));
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.reason, "step 1 (work): over all: (busy) is false");
  // With (busy) in the initial state the same action plans and validates.
  l = load_text(data("self_overall.pddl"), "(define (problem p) (:domain self_overall) (:init (ready) (busy)) (:goal (done)))");
  const SolveResult r = plan(l);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_TRUE(validate_plan(*l.domain, *l.problem, parse_plan_text("0.000: (work)  [5.000]\n", "plan.txt")).valid);
}

TEST(PddlPlanner, ReferenceDomainProblems) {
  const std::string dom = domains("reference/social_navigation.pddl");
  auto r = plan(load_files(dom, domains("reference/problems/approach.pddl")));
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(format_popf(r.plan), ";;;; Solution Found\n0.000: (approach r2d2 person1)  [5.000]\n");
  r = plan(load_files(dom, domains("reference/problems/approach_escort_follow.pddl")), SearchMode::Optimal);
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(r.plan.steps.size(), 5u);
  EXPECT_NEAR(r.plan.makespan_s, 25.004, 1e-9);
  r = plan(load_files(dom, domains("reference/problems/escort.pddl")));
  EXPECT_EQ(format_classical(r.plan), "(escort r2d2 person1)\n");
}

TEST(PddlPlanner, SocialDomainProblems) {
  const std::string dom = domains("social_nav.pddl");
  auto r = plan(load_files(dom, domains("problems/approach_escort_return.pddl")));
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(names(r), (std::vector<std::string>{"move r1 home hall", "move r1 hall living_room",
                                                "approach r1 p1 living_room", "escort r1 p1 living_room kitchen",
                                                "return_home r1 kitchen home"}));
  EXPECT_EQ(format_popf(r.plan),
            ";;;; Solution Found\n"
            "0.000: (move r1 home hall)  [10.000]\n"
            "10.001: (move r1 hall living_room)  [10.000]\n"
            "20.002: (approach r1 p1 living_room)  [5.000]\n"
            "25.003: (escort r1 p1 living_room kitchen)  [20.000]\n"
            "45.004: (return_home r1 kitchen home)  [15.000]\n");
  for (const char* p : {"approach_return_home", "escort_kitchen", "follow"}) {
    r = plan(load_files(dom, domains(std::string("problems/") + p + ".pddl")), SearchMode::Optimal);
    EXPECT_EQ(r.status, SearchStatus::Solved) << p;
  }
  EXPECT_EQ(r.plan.steps.back().action, "follow");
  EXPECT_EQ(r.plan.steps.size(), 4u);
}

TEST(PddlPlanner, DeterministicPlans) {
  const auto l = load_text(data("gripper.pddl"), testing::gripper_problem(7));
  EXPECT_EQ(names(plan(l)), names(plan(l)));
}

TEST(PddlExecutorApi, PhasesStatesAndReplanning) {
  const auto l = load_files(domains("social_nav.pddl"), domains("problems/approach_escort_return.pddl"));
  const GroundResult g = ground(l.domain, l.problem);
  ASSERT_TRUE(g.task);
  const Task& t = *g.task;
  const auto esc = t.find_actions("escort", {"r1", "p1", "living_room", "kitchen"});
  ASSERT_EQ(esc.size(), 1u);
  const GroundAction& a = t.actions()[esc[0]];
  EXPECT_DOUBLE_EQ(a.duration_s, 20.0);
  std::vector<std::string> start_pos, end_add, start_del;
  for (FactId f : a.at_start.pos) start_pos.push_back(t.fact_name(f));
  for (FactId f : a.end_effect.add) end_add.push_back(t.fact_name(f));
  for (FactId f : a.start_effect.del) start_del.push_back(t.fact_name(f));
  std::sort(start_pos.begin(), start_pos.end());
  // (destination kitchen) is static and folded away.
  EXPECT_EQ(start_pos, (std::vector<std::string>{"(approached p1)", "(person_at p1 living_room)", "(robot_at r1 living_room)"}));
  EXPECT_NE(std::find(end_add.begin(), end_add.end(), "(accompanied p1)"), end_add.end());
  EXPECT_NE(std::find(start_del.begin(), start_del.end(), "(robot_at r1 living_room)"), start_del.end());

  // The executor edits a state: the robot got to the hall on its own.
  State s = t.initial_state();
  EXPECT_TRUE(t.set_fact(s, "robot_at", {"r1", "home"}, false));
  EXPECT_TRUE(t.set_fact(s, "robot_at", {"r1", "hall"}, true));
  EXPECT_FALSE(t.set_fact(s, "robot_at", {"r1", "garage"}, true));
  EXPECT_FALSE(holds(a.at_start, s));
  SearchResult r = search(t, s, t.goal());
  ASSERT_EQ(r.status, SearchStatus::Solved);
  EXPECT_EQ(t.action_name(r.plan[0]), "(move r1 hall living_room)");
  EXPECT_EQ(r.plan.size(), 4u);
  // Apply the first step by phases.
  const GroundAction& m = t.actions()[r.plan[0]];
  EXPECT_TRUE(holds(m.at_start, s));
  apply(m.start_effect, s);
  EXPECT_TRUE(holds(m.at_end, s));
  apply(m.end_effect, s);
  EXPECT_TRUE(s.holds(*t.find_fact("robot_at", {"r1", "living_room"})));

  // New goal.
  std::vector<TypedVar> vars;
  const Formula f = parse_goal(*l.domain, *l.problem, "(and (followed p1) (robot_at r1 home))", vars);
  const Goal goal = t.ground_goal(f, vars);
  r = search(t, s, goal, {SearchMode::Optimal, 0.0, 1000000});
  ASSERT_EQ(r.status, SearchStatus::Solved);
  const Plan p = schedule(t, r.plan);
  EXPECT_EQ(format_classical(p), "(approach r1 p1 living_room)\n(follow r1 p1 living_room)\n(return_home r1 living_room home)\n");
  EXPECT_EQ(simulate(t, s, goal, r.plan), "");
  EXPECT_NE(simulate(t, t.initial_state(), goal, r.plan), "");
}

}  // namespace
}  // namespace proxnav::pddl
