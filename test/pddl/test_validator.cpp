// Validator tests: plan-file reader errors, and wrong plans rejected with the failing step and cause.
#include <gtest/gtest.h>

#include "pddl_test_util.hpp"
#include "proxnav/pddl/validator.hpp"

namespace proxnav::pddl {
namespace {
using testing::data;
using testing::domains;
using testing::load_files;

/// The reader's error for plan text read as "plan.txt", or "no error".
std::string what(const std::string& plan_text) {
  try {
    parse_plan_text(plan_text, "plan.txt");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

ValidationResult check(const std::string& plan_text, double epsilon_s = kPlanEpsilon) {
  const auto l = load_files(domains("social_nav.pddl"), domains("problems/approach_return_home.pddl"));
  return validate_plan(*l.domain, *l.problem, parse_plan_text(plan_text, "plan.txt"), epsilon_s);
}

/// Two robots, r1 at home and r2 in the hall, each with its own link to move along
/// (home -> hall, hall -> kitchen).
testing::Loaded two_robots() {
  return testing::load_text(domains("social_nav.pddl"),
                            "(define (problem two) (:domain social_nav)\n"
                            " (:objects r1 r2 - robot home hall kitchen - waypoint)\n"
                            " (:init (robot_at r1 home) (robot_at r2 hall) (connected home hall)"
                            " (connected hall kitchen))\n"
                            " (:goal (and (robot_at r1 hall) (robot_at r2 kitchen))))\n");
}

/// approach_return_home's plan with the second move starting at `second_move` (10.001 in the
/// planner's schedule, the first move's end + epsilon).
std::string plan_with_second_move_at(const std::string& second_move) {
  return "0.000: (move r1 home hall)  [10.000]\n" + second_move +
         ": (move r1 hall living_room)  [10.000]\n"
         "20.002: (approach r1 p1 living_room)  [5.000]\n25.003: (return_home r1 living_room home)  [15.000]\n";
}

TEST(PddlPlanText, ReadsBothFormats) {
  auto lines = parse_plan_text(";;;; Solution Found\n\n0.000: (Move r1 home hall)  [10.000]\n1e1: (approach r1 p1 hall) [5]\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].action, "move");
  EXPECT_EQ(lines[0].args, (std::vector<std::string>{"r1", "home", "hall"}));
  EXPECT_DOUBLE_EQ(*lines[0].start_s, 0.0);
  EXPECT_DOUBLE_EQ(*lines[0].duration_s, 10.0);
  EXPECT_EQ(lines[0].duration_decimals, 3);
  EXPECT_EQ(lines[0].line, 3);
  EXPECT_DOUBLE_EQ(*lines[1].start_s, 10.0);
  EXPECT_EQ(lines[1].duration_decimals, -1);  // no decimal point: compared exactly
  lines = parse_plan_text("(move r1 home hall)\n(approach r1 p1 hall) ; note\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_FALSE(lines[1].start_s.has_value());
  EXPECT_FALSE(lines[1].duration_s.has_value());
  EXPECT_EQ(lines[1].line, 2);
  EXPECT_EQ(parse_plan_text("0: (a) [1.5e-3]")[0].duration_decimals, -1);
}

// A start time on some lines only: the validator checked such a plan as a sequence and dropped
// the times written (a plan that overlaps two moves passed as valid).
TEST(PddlPlanText, StartTimesOnSomeLinesOnlyAreRefused) {
  EXPECT_EQ(what("0.000: (move r1 home hall)  [10.000]\n5.000: (move r1 hall living_room)  [10.000]\n"
                 "  (approach r1 p1 living_room)\n"),
            "plan.txt:3:3: expected a start time such as '0.000:' before the action, as line 1 has: a plan gives "
            "start times for all its steps or for none");
  EXPECT_EQ(what("; sequential\n(move r1 home hall)\n\n 5.000: (move r1 hall living_room)\n"),
            "plan.txt:4:2: expected no start time, as line 2 has none: a plan gives start times for all its steps "
            "or for none");
}

TEST(PddlPlanText, TimesBeyondTheMicrosecondGridAreRefused) {
  EXPECT_EQ(what("1000000000: (a) [1]"), "no error");
  EXPECT_EQ(what("1000000000.5: (a) [1]"),
            "plan.txt:1:1: expected a start time of at most 1e9 s (times are kept to the microsecond, which doubles "
            "hold exactly only that far)");
  EXPECT_EQ(what("0: (a) [2e9]"),
            "plan.txt:1:9: expected a duration of at most 1e9 s (times are kept to the microsecond, which doubles "
            "hold exactly only that far)");
}

TEST(PddlPlanText, ErrorsHaveLineAndColumn) {
  EXPECT_EQ(what("(a b)\nmove r1 a b\n"), "plan.txt:2:1: expected '(' or a start time such as '0.000:'");
  EXPECT_EQ(what("0.0 (a b)"), "plan.txt:1:5: expected ':' after the start time");
  EXPECT_EQ(what("0.0: (a b"), "plan.txt:1:10: expected ')' to close the action");
  EXPECT_EQ(what("0.0: (a b) [5"), "plan.txt:1:14: expected ']' after the duration");
  EXPECT_EQ(what("()"), "plan.txt:1:3: expected an action name after '('");
  // Overflowing exponents are not finite.
  EXPECT_EQ(what("1e999: (a b) [5]"), "plan.txt:1:1: expected a finite start time");
  EXPECT_EQ(what("0.0: (a b) [1e999]"), "plan.txt:1:13: expected a finite duration");
  // Numbers are decimals. Until session 24 they were read with strtod, which also took hex
  // (0x1A: was a start time of 26 s, [0x10] a duration of 16 s), nan, inf and infinity.
  EXPECT_EQ(what("0x1A: (a b) [5]"), "plan.txt:1:1: expected a start time such as '0.000:', got '0x1A'");
  EXPECT_EQ(what("1.5.2: (a b) [5]"), "plan.txt:1:1: expected a start time such as '0.000:', got '1.5.2'");
  EXPECT_EQ(what("nan: (a b) [5]"), "plan.txt:1:1: expected '(' or a start time such as '0.000:'");
  EXPECT_EQ(what("infinity: (a b) [5]"), "plan.txt:1:1: expected '(' or a start time such as '0.000:'");
  EXPECT_EQ(what("0: (a b) [0x10]"), "plan.txt:1:11: expected a duration number, got '0x10'");
  EXPECT_EQ(what("0: (a b) [inf]"), "plan.txt:1:11: expected a duration number, got 'inf'");
  EXPECT_EQ(what("0: (a b) []"), "plan.txt:1:11: expected a duration number");
  // Blanks inside the brackets, on either side. Until session 24 "[10.000 ]" was "expected ']'
  // after the duration" while "[ 10.000]" was read.
  for (const char* text : {"0: (a) [ 10.000]", "0: (a) [10.000 ]", "0: (a) [\t10.000\t]", "0: (a) [  10.000  ]  "}) {
    const auto l = parse_plan_text(text, "plan.txt");
    ASSERT_EQ(l.size(), 1u) << text;
    EXPECT_EQ(*l[0].duration_s, 10.0) << text;
    EXPECT_EQ(l[0].duration_decimals, 3) << text;
  }
  EXPECT_EQ(what("0: (a) [10 0]"), "plan.txt:1:12: expected ']' after the duration");
  EXPECT_EQ(what("0: (a) [ ]"), "plan.txt:1:10: expected a duration number");
  // Still read: a sign, a leading or trailing '.', an exponent.
  const auto lines = parse_plan_text("+1.5: (a) [.5]\n2.: (b) [1e1]\n3E0: (c) [10.]\n", "plan.txt");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(*lines[0].start_s, 1.5);
  EXPECT_EQ(*lines[0].duration_s, 0.5);
  EXPECT_EQ(*lines[1].start_s, 2.0);
  EXPECT_EQ(*lines[1].duration_s, 10.0);
  EXPECT_EQ(*lines[2].start_s, 3.0);
  EXPECT_EQ(*lines[2].duration_s, 10.0);
  // At the time as written (a negative one was reported at the '(' after it, column 11 here).
  EXPECT_EQ(what("  -5.000: (a b) [5]"), "plan.txt:1:3: expected a non-negative start time");
}

TEST(PddlValidator, AcceptsCorrectPlans) {
  const auto r = check(
      "0.000: (move r1 home hall)  [10.000]\n10.001: (move r1 hall living_room)  [10.000]\n"
      "20.002: (approach r1 p1 living_room)  [5.000]\n25.003: (return_home r1 living_room home)  [15.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
  // Classical form, same plan.
  EXPECT_TRUE(check("(move r1 home hall)\n(move r1 hall living_room)\n(approach r1 p1 living_room)\n"
                    "(return_home r1 living_room home)\n").valid);
}

TEST(PddlValidator, RejectsWrongPlans) {
  auto r = check("(move r1 home hall)\n(approach r1 p1 hall)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.reason, "step 2 (approach r1 p1 hall): at start: (person_at p1 hall) is false");

  r = check("(move r1 home living_room)\n");
  EXPECT_EQ(r.reason, "step 1 (move r1 home living_room): at start: (connected home living_room) is false");

  r = check("(move r1 home hall)\n(move r1 hall living_room)\n(approach r1 p1 living_room)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, -1);
  EXPECT_EQ(r.reason, "goal not reached: (robot_at r1 home) is false");

  r = check("(move r1 home)\n");
  EXPECT_EQ(r.reason, "step 1 (move r1 home): action 'move' takes 3 arguments, got 2");
  r = check("(teleport r1 home)\n");
  EXPECT_EQ(r.reason, "step 1 (teleport r1 home): unknown action 'teleport'");
  r = check("(move r1 home attic)\n");
  EXPECT_EQ(r.reason, "step 1 (move r1 home attic): unknown object 'attic'");
  r = check("(move p1 home hall)\n");
  EXPECT_EQ(r.reason, "step 1 (move p1 home hall): object 'p1' does not have the type of parameter ?r");
  r = check("0.000: (move r1 home hall)  [3.000]\n");
  EXPECT_NE(r.reason.find("duration 3.000 differs from the domain's 10.000"), std::string::npos);
  // Negative at-start condition: return_home while already home.
  r = check("(return_home r1 home home)\n");
  EXPECT_EQ(r.reason, "step 1 (return_home r1 home home): at start: (robot_at r1 home) is true, must be false");
}

// Lines built in code may mix the forms the reader refuses; the validator refuses them too.
TEST(PddlValidator, StepsWithAndWithoutStartTimesAreInvalid) {
  const auto l = load_files(domains("social_nav.pddl"), domains("problems/approach_return_home.pddl"));
  auto lines = parse_plan_text("0.000: (move r1 home hall)  [10.000]\n5.000: (move r1 hall living_room)  [10.000]\n");
  lines[1].start_s.reset();
  auto r = validate_plan(*l.domain, *l.problem, lines);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.reason, "step 2 (move r1 hall living_room): has no start time, but step 1 has one: a plan gives start "
                      "times for all its steps or for none");
  lines[1].start_s = 5.0;
  lines[0].start_s.reset();
  r = validate_plan(*l.domain, *l.problem, lines);
  EXPECT_EQ(r.reason, "step 2 (move r1 hall living_room): has a start time, but step 1 has none: a plan gives start "
                      "times for all its steps or for none");
}

// popf prints every plain :action step with [0.001] (as OPTIC does); a plain action takes no
// time, so its written duration is not compared (it failed: "duration 0.001 differs from the
// domain's 0.000").
TEST(PddlValidator, PopfDurationsOfPlainActionsAreNotChecked) {
  const auto l = testing::load_text(data("gripper.pddl"), testing::gripper_problem(2));
  const auto r = validate_plan(*l.domain, *l.problem,
                               parse_plan_text("0.000: (pick ball1 a left)  [0.001]\n"
                                               "0.000: (pick ball2 a right)  [0.001]\n"
                                               "0.001: (move a b)  [0.001]\n"
                                               "0.002: (drop ball1 b left)  [0.001]\n"
                                               "0.002: (drop ball2 b right)  [7]\n"));
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 5.0);
}

// popf prints three decimals: [0.333] for a duration of 1/3 s is that duration, rounded as
// written; [0.334] is not. A duration written with more digits is held to them.
TEST(PddlValidator, DurationsAreComparedToTheirWrittenPrecision) {
  const auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain third) (:requirements :durative-actions)"
      " (:predicates (done))"
      " (:durative-action s :parameters () :duration (= ?duration 0.3333333)"
      "  :condition () :effect (at end (done))))",
      "third.pddl"));
  const auto p = std::make_shared<Problem>(
      parse_problem(*d, "(define (problem t) (:domain third) (:init) (:goal (done)))", "t.pddl"));
  auto verdict = [&](const std::string& plan) {
    const auto r = validate_plan(*d, *p, parse_plan_text(plan));
    return r.valid ? std::string("valid") : r.reason;
  };
  EXPECT_EQ(verdict("0.000: (s)  [0.333]"), "valid");
  EXPECT_EQ(verdict("0.000: (s)  [0.33]"), "valid");
  EXPECT_EQ(verdict("0.000: (s)  [0.333333]"), "valid");
  EXPECT_EQ(verdict("0.000: (s)  [0.334]"), "step 1 (s): duration 0.334 differs from the domain's 0.333333");
  EXPECT_EQ(verdict("0.000: (s)  [0.3333]"), "valid");
  EXPECT_EQ(verdict("0.000: (s)  [0.3334]"), "step 1 (s): duration 0.3334 differs from the domain's 0.333333");
  EXPECT_EQ(verdict("0.000: (s)  [0]"), "step 1 (s): duration 0.000 differs from the domain's 0.333333");
  // "[0.]" is "[0]": no decimal written, so to the microsecond. Until session 24 a trailing '.'
  // counted as 0 decimals, +-0.5 s, and [0.] passed for 0.3333333 s ([10.] for 10.4 s).
  EXPECT_EQ(parse_plan_text("0: (s) [10.]")[0].duration_decimals, -1);
  EXPECT_EQ(verdict("0.000: (s)  [0.]"), "step 1 (s): duration 0.000 differs from the domain's 0.333333");
  EXPECT_EQ(verdict("0.000: (s)  [0.3]"), "valid");  // one decimal written: +-0.05 s
}

// A condition that is not one literal is named by its place in the file it is written in: the
// domain for an action's, the problem for the goal (both were given as "line L:C" beside the
// plan file's name, as if in the plan).
TEST(PddlValidator, ConditionsAreLocatedInTheirOwnFile) {
  const auto d = std::make_shared<Domain>(parse_domain(
      "(define (domain ex) (:requirements :adl)\n"
      " (:predicates (p) (q))\n"
      " (:action a :parameters () :precondition (or (p) (q)) :effect (p)))",
      "ex-domain.pddl"));
  const auto p = std::make_shared<Problem>(parse_problem(
      *d, "(define (problem e) (:domain ex) (:init)\n (:goal (or (p) (q))))", "ex-problem.pddl"));
  auto r = validate_plan(*d, *p, parse_plan_text("(a)\n"));
  EXPECT_EQ(r.reason, "step 1 (a): precondition: condition at ex-domain.pddl:3:42 is not satisfied");
  r = validate_plan(*d, *p, {});
  EXPECT_EQ(r.reason, "goal not reached: condition at ex-problem.pddl:2:9 is not satisfied");
}

TEST(PddlValidator, TimedLinesAreOrderedByStart) {
  const auto r = check(
      "10.001: (move r1 hall living_room)  [10.000]\n0.000: (move r1 home hall)  [10.000]\n"
      "25.003: (return_home r1 living_room home)  [15.000]\n20.002: (approach r1 p1 living_room)  [5.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
}

TEST(PddlValidator, OverlappingStepsSeeEachOthersEffects) {
  // The second move starts at 5 s while the first (10 s) is still running: the robot has left
  // home (at-start effect) but is not yet in the hall. Checked one after the other it would pass.
  auto r = check("0.000: (move r1 home hall)  [10.000]\n5.000: (move r1 hall living_room)  [10.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.reason, "step 2 (move r1 hall living_room): at start: (robot_at r1 hall) is false");

  // return_home starts at 22 s, inside approach's 20.002-25.002 s: its at-start effect deletes
  // (robot_at r1 living_room), which approach needs over all.
  r = check("0.000: (move r1 home hall)  [10.000]\n10.001: (move r1 hall living_room)  [10.000]\n"
            "20.002: (approach r1 p1 living_room)  [5.000]\n22.000: (return_home r1 living_room home)  [15.000]\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, 2);
  EXPECT_EQ(r.line, 3);
  EXPECT_EQ(r.reason,
            "step 3 (approach r1 p1 living_room): over all: (robot_at r1 living_room) is false after step 4 "
            "(return_home r1 living_room home) starts at 22.000");

  // The same steps one after the other are valid; so is each step starting epsilon after the
  // one before it ends, with or without written durations. (Starting exactly at the end is a
  // mutex under PDDL 2.1: PddlValidator.MutexHappeningsMustBeEpsilonApart.)
  EXPECT_TRUE(check("(move r1 home hall)\n(move r1 hall living_room)\n(approach r1 p1 living_room)\n"
                    "(return_home r1 living_room home)\n")
                  .valid);
  r = check("0: (move r1 home hall)\n10.001: (move r1 hall living_room)\n20.002: (approach r1 p1 living_room)\n"
            "25.003: (return_home r1 living_room home)\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
}

TEST(PddlValidator, ConcurrentStepsThatDoNotInterfereAreValid) {
  // Two robots moving at the same time, each along its own link.
  const auto l = two_robots();
  auto r = validate_plan(*l.domain, *l.problem,
                         parse_plan_text("0.000: (move r1 home hall)  [10.000]\n"
                                         "0.000: (move r2 hall kitchen)  [10.000]\n"));
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
  // r2 starting 4 s later still overlaps r1's move and is still valid; r1 cannot start a
  // second move from the hall before its first one ends at 10 s.
  EXPECT_TRUE(validate_plan(*l.domain, *l.problem,
                            parse_plan_text("0.000: (move r1 home hall)  [10.000]\n"
                                            "4.000: (move r2 hall kitchen)  [10.000]\n"))
                  .valid);
  r = validate_plan(*l.domain, *l.problem,
                    parse_plan_text("0.000: (move r1 home hall)  [10.000]\n"
                                    "9.999: (move r1 hall kitchen)  [10.000]\n"));
  EXPECT_EQ(r.reason, "step 2 (move r1 hall kitchen): at start: (robot_at r1 hall) is false");
}

TEST(PddlValidator, MutexHappeningsMustBeEpsilonApart) {
  // The first move's end adds (robot_at r1 hall), which the second move's start reads: PDDL 2.1
  // lets them be no closer than epsilon (0.001, the planner's and popf's).
  const std::string why =
      "step 2 (move r1 hall living_room) at start 10.000 and step 1 (move r1 home hall) at end 10.000 are mutex: "
      "step 1 adds (robot_at r1 hall), which step 2 reads; mutex happenings must be at least 0.001 apart";
  auto r = check(plan_with_second_move_at("10.000"));
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.reason, why);
  // Half an epsilon apart: the message shows the time to the microsecond.
  r = check(plan_with_second_move_at("10.0005"));
  EXPECT_EQ(r.reason,
            "step 2 (move r1 hall living_room) at start 10.0005 and step 1 (move r1 home hall) at end 10.000 are "
            "mutex: step 1 adds (robot_at r1 hall), which step 2 reads; mutex happenings must be at least 0.001 "
            "apart");
  r = check(plan_with_second_move_at("10.0009"));
  EXPECT_EQ(r.step, 1);
  // Exactly epsilon apart (10.000 and 10.001 as printed) is separated.
  r = check(plan_with_second_move_at("10.001"));
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
  // Another epsilon: VAL's default tolerance (-t 0.01) rejects the planner's own gaps.
  r = check(plan_with_second_move_at("10.001"), 0.01);
  EXPECT_EQ(r.reason,
            "step 2 (move r1 hall living_room) at start 10.001 and step 1 (move r1 home hall) at end 10.000 are "
            "mutex: step 1 adds (robot_at r1 hall), which step 2 reads; mutex happenings must be at least 0.010 "
            "apart");
  r = check("0: (move r1 home hall)\n10.01: (move r1 hall living_room)\n20.02: (approach r1 p1 living_room)\n"
            "25.03: (return_home r1 living_room home)\n",
            0.01);
  EXPECT_TRUE(r.valid) << r.reason;
}

TEST(PddlValidator, EpsilonZeroRunsEndsBeforeStartsAtOneInstant) {
  // The check off: at one instant ends come before starts, so the second move sees the first
  // one's end (the validator's behaviour before the epsilon check), and half an epsilon is fine.
  auto r = check(plan_with_second_move_at("10.000"), 0.0);
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
  EXPECT_TRUE(check(plan_with_second_move_at("10.0005"), 0.0).valid);
  r = check("0: (move r1 home hall)\n10: (move r1 hall living_room)\n20: (approach r1 p1 living_room)\n"
            "25: (return_home r1 living_room home)\n",
            0.0);
  EXPECT_TRUE(r.valid) << r.reason;
  // Off or on, a start before the end it needs is still a false condition.
  r = check(plan_with_second_move_at("9.999"), 0.0);
  EXPECT_EQ(r.reason, "step 2 (move r1 hall living_room): at start: (robot_at r1 hall) is false");
  EXPECT_EQ(check(plan_with_second_move_at("9.999")).reason, r.reason);
  // A classical plan is sequential: no epsilon applies.
  EXPECT_TRUE(check("(move r1 home hall)\n(move r1 hall living_room)\n(approach r1 p1 living_room)\n"
                    "(return_home r1 living_room home)\n",
                    0.01)
                  .valid);
}

TEST(PddlValidator, OverAllConditionIsReadAtBothEnds) {
  // approach runs 20.002-25.002 with (over all (robot_at r1 living_room)); return_home's start
  // deletes that atom. At approach's end instant it is a mutex (the over-all condition is checked
  // at the end point, so the order at one instant would decide); VAL, which checks invariants on
  // the open interval, would accept this plan. epsilon later it is valid.
  const std::string head =
      "0.000: (move r1 home hall)  [10.000]\n10.001: (move r1 hall living_room)  [10.000]\n"
      "20.002: (approach r1 p1 living_room)  [5.000]\n";
  auto r = check(head + "25.002: (return_home r1 living_room home)  [15.000]\n");
  EXPECT_EQ(r.step, 3);
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.reason,
            "step 4 (return_home r1 living_room home) at start 25.002 and step 3 (approach r1 p1 living_room) at end "
            "25.002 are mutex: step 4 deletes (robot_at r1 living_room), which step 3 reads; mutex happenings must "
            "be at least 0.001 apart");
  EXPECT_TRUE(check(head + "25.002: (return_home r1 living_room home)  [15.000]\n", 0.0).valid);
  EXPECT_TRUE(check(head + "25.003: (return_home r1 living_room home)  [15.000]\n").valid);
  // Inside the interval, a change to the over-all atom is the running step's failure as before.
  r = check(head + "22.000: (return_home r1 living_room home)  [15.000]\n");
  EXPECT_EQ(r.reason,
            "step 3 (approach r1 p1 living_room): over all: (robot_at r1 living_room) is false after step 4 "
            "(return_home r1 living_room home) starts at 22.000");
}

TEST(PddlValidator, SimultaneousHappeningsOnOtherAtomsAreValid) {
  // Interference is on ground atoms: (robot_at r1 hall) and (robot_at r2 hall) are different.
  const auto l = two_robots();
  auto run = [&](const std::string& text) { return validate_plan(*l.domain, *l.problem, parse_plan_text(text)); };
  // r2 leaves the hall at the instant r1 arrives there.
  auto r = run("0.000: (move r1 home hall)  [10.000]\n10.000: (move r2 hall kitchen)  [10.000]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  // Both moves read (connected hall kitchen) at one instant: two readers do not interfere.
  const auto both = testing::load_text(domains("social_nav.pddl"),
                                       "(define (problem both) (:domain social_nav)\n"
                                       " (:objects r1 r2 - robot hall kitchen - waypoint)\n"
                                       " (:init (robot_at r1 hall) (robot_at r2 hall) (connected hall kitchen))\n"
                                       " (:goal (and (robot_at r1 kitchen) (robot_at r2 kitchen))))\n");
  r = validate_plan(*both.domain, *both.problem,
                    parse_plan_text("0.000: (move r1 hall kitchen)  [10.000]\n0.000: (move r2 hall kitchen)  [10.000]\n"));
  EXPECT_TRUE(r.valid) << r.reason;
  // The same robot twice at one instant is a mutex: each start deletes what the other reads.
  r = run("0.000: (move r1 home hall)  [10.000]\n0.000: (move r1 home hall)  [10.000]\n"
          "0.000: (move r2 hall kitchen)  [10.000]\n");
  EXPECT_EQ(r.reason,
            "step 2 (move r1 home hall) at start 0.000 and step 1 (move r1 home hall) at start 0.000 are mutex: "
            "step 1 deletes (robot_at r1 home), which step 2 reads; mutex happenings must be at least 0.001 apart");
}

TEST(PddlValidator, PlainActionsInATimedPlanAreHappeningsToo) {
  // costs.pddl's drive is a plain (instantaneous) action: one happening per step.
  const auto l = load_files(data("costs.pddl"), data("costs-1.pddl"));
  auto run = [&](const std::string& text) { return validate_plan(*l.domain, *l.problem, parse_plan_text(text)); };
  auto r = run("0.000: (drive s m)\n0.000: (drive m g)\n");
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.reason,
            "step 2 (drive m g) at 0.000 and step 1 (drive s m) at 0.000 are mutex: step 1 adds (at m), which step 2 "
            "reads; mutex happenings must be at least 0.001 apart");
  r = run("0.000: (drive s m)\n0.001: (drive m g)\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 6.0);
}

TEST(PddlValidator, StepShorterThanEpsilonIsNotMutexWithItself) {
  // A flash lasts 0.4 ms: its start deletes (off l1) and its end adds it back, within epsilon of
  // each other; a step's own start and end are ordered by its duration, not checked as a pair.
  const auto l = load_files(data("flash.pddl"), data("flash-1.pddl"));
  auto run = [&](const std::string& text) { return validate_plan(*l.domain, *l.problem, parse_plan_text(text)); };
  auto r = run("0.000: (flash l1)  [0.0004]\n0.000: (flash l2)  [0.0004]\n");
  EXPECT_TRUE(r.valid) << r.reason;
  // A second flash of l1 when the first ends is a mutex: the first pair in time is the two
  // starts, 0.4 ms apart (the first deletes (off l1), which the second reads).
  r = run("0.000: (flash l1)  [0.0004]\n0.0004: (flash l1)  [0.0004]\n0.002: (flash l2)  [0.0004]\n");
  EXPECT_EQ(r.reason,
            "step 2 (flash l1) at start 0.0004 and step 1 (flash l1) at start 0.000 are mutex: step 1 deletes "
            "(off l1), which step 2 reads; mutex happenings must be at least 0.001 apart");
  r = run("0.000: (flash l1)  [0.0004]\n0.0014: (flash l1)  [0.0004]\n0.002: (flash l2)  [0.0004]\n");
  EXPECT_TRUE(r.valid) << r.reason;
}

}  // namespace
}  // namespace proxnav::pddl
