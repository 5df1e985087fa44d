// Validator tests: plan-file reader errors, and wrong plans rejected with the failing step and cause.
#include <gtest/gtest.h>

#include "pddl_test_util.hpp"
#include "proxnav/pddl/validator.hpp"

namespace proxnav::pddl {
namespace {
using testing::domains;
using testing::load_files;

ValidationResult check(const std::string& plan_text) {
  const auto l = load_files(domains("social_nav.pddl"), domains("problems/approach_return_home.pddl"));
  return validate_plan(*l.domain, *l.problem, parse_plan_text(plan_text, "plan.txt"));
}

TEST(PddlPlanText, ReadsBothFormats) {
  const auto lines = parse_plan_text(";;;; Solution Found\n\n0.000: (Move r1 home hall)  [10.000]\n(approach r1 p1 hall) ; note\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].action, "move");
  EXPECT_EQ(lines[0].args, (std::vector<std::string>{"r1", "home", "hall"}));
  EXPECT_DOUBLE_EQ(*lines[0].start_s, 0.0);
  EXPECT_DOUBLE_EQ(*lines[0].duration_s, 10.0);
  EXPECT_EQ(lines[0].line, 3);
  EXPECT_FALSE(lines[1].start_s.has_value());
  EXPECT_EQ(lines[1].line, 4);
}

TEST(PddlPlanText, ErrorsHaveLineAndColumn) {
  auto what = [](const std::string& t) {
    try {
      parse_plan_text(t, "plan.txt");
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(what("(a b)\nmove r1 a b\n"), "plan.txt:2:1: expected '(' or a start time such as '0.000:'");
  EXPECT_EQ(what("0.0 (a b)"), "plan.txt:1:5: expected ':' after the start time");
  EXPECT_EQ(what("0.0: (a b"), "plan.txt:1:10: expected ')' to close the action");
  EXPECT_EQ(what("0.0: (a b) [5"), "plan.txt:1:14: expected ']' after the duration");
  EXPECT_EQ(what("()"), "plan.txt:1:3: expected an action name after '('");
  // Non-finite numbers (strtod reads nan, inf and overflowing exponents).
  EXPECT_EQ(what("nan: (a b) [5]"), "plan.txt:1:1: expected a finite start time");
  EXPECT_EQ(what("0.0: (a b) [1e999]"), "plan.txt:1:13: expected a finite duration");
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
  EXPECT_NE(r.reason.find("duration 3.000000 differs from the domain's 10.000000"), std::string::npos);
  // Negative at-start condition: return_home while already home.
  r = check("(return_home r1 home home)\n");
  EXPECT_EQ(r.reason, "step 1 (return_home r1 home home): at start: (robot_at r1 home) is true, must be false");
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

  // The same steps one after the other are valid; so is a step starting exactly when the one
  // before it ends (ends come first at one instant), with or without written durations.
  EXPECT_TRUE(check("(move r1 home hall)\n(move r1 hall living_room)\n(approach r1 p1 living_room)\n"
                    "(return_home r1 living_room home)\n")
                  .valid);
  r = check("0: (move r1 home hall)\n10: (move r1 hall living_room)\n20: (approach r1 p1 living_room)\n"
            "25: (return_home r1 living_room home)\n");
  EXPECT_TRUE(r.valid) << r.reason;
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
}

TEST(PddlValidator, ConcurrentStepsThatDoNotInterfereAreValid) {
  // Two robots moving at the same time, each along its own link.
  const auto l = testing::load_text(domains("social_nav.pddl"),
                                    "(define (problem two) (:domain social_nav)\n"
                                    " (:objects r1 r2 - robot home hall kitchen - waypoint)\n"
                                    " (:init (robot_at r1 home) (robot_at r2 hall) (connected home hall)"
                                    " (connected hall kitchen))\n"
                                    " (:goal (and (robot_at r1 hall) (robot_at r2 kitchen))))\n");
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

}  // namespace
}  // namespace proxnav::pddl
