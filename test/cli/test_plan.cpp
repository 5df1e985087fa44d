// End-to-end tests of `proxnav plan` and `proxnav validate`: outputs and exit codes 0-4.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "proxnav_test/helpers.hpp"

namespace {
using proxnav::testing::run_command;
using proxnav::testing::source_dir;
using proxnav::testing::TempDir;
using proxnav::testing::write_text;

std::string exe() { return std::string(PROXNAV_EXE); }
std::string dom(const std::string& p) { return (source_dir() / "domains" / p).string(); }
std::string dat(const std::string& p) { return (source_dir() / "test/pddl/data" / p).string(); }

TEST(CliPlan, SolvesSocialDomainInPopfFormat) {
  const auto r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            ";;;; Solution Found\n"
            "0.000: (move r1 home hall)  [10.000]\n"
            "10.001: (move r1 hall living_room)  [10.000]\n"
            "20.002: (approach r1 p1 living_room)  [5.000]\n"
            "25.003: (return_home r1 living_room home)  [15.000]\n");
}

TEST(CliPlan, ReferenceDomainClassicalAndJson) {
  auto r = run_command(exe() + " plan " + dom("reference/social_navigation.pddl") + " " +
                       dom("reference/problems/escort.pddl") + " --format classical");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "(escort r2d2 person1)\n");
  r = run_command(exe() + " plan " + dom("reference/social_navigation.pddl") + " " +
                  dom("reference/problems/approach.pddl") + " --json");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("\"status\": \"solved\""), std::string::npos);
  EXPECT_NE(r.out.find("\"action\": \"approach\""), std::string::npos);
}

TEST(CliPlan, PlanThenValidateRoundTrip) {
  TempDir tmp;
  for (const char* fmt : {"popf", "classical"}) {
    const auto r = run_command(exe() + " plan " + dat("logistics.pddl") + " " + dat("logistics-1.pddl") + " --format " + fmt);
    ASSERT_EQ(r.exit_code, 0);
    write_text(tmp / "plan.txt", r.out);
    const auto v = run_command(exe() + " validate " + dat("logistics.pddl") + " " + dat("logistics-1.pddl") + " " +
                               (tmp / "plan.txt").string());
    EXPECT_EQ(v.exit_code, 0) << v.err;
    EXPECT_EQ(v.out.rfind("valid: ", 0), 0u);
  }
}

TEST(CliPlan, OptimalMode) {
  const auto r = run_command(exe() + " plan " + dat("costs.pddl") + " " + dat("costs-1.pddl") + " --optimal --format classical");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "(drive s m)\n(drive m g)\n");
}

TEST(CliPlan, ExitCodes) {
  // 1: unsolvable.
  auto r = run_command(exe() + " plan " + dat("gripper.pddl") + " " + dat("unsolvable.pddl"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unsolvable"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
  // A bad --timeout names the option and what it expects (CLI11 quoted the largest double).
  r = run_command(exe() + " plan " + dat("counter.pddl") + " " + dat("counter-30.pddl") + " --timeout -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--timeout: expected a number >= 0, got '-1'"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
  // 4: timeout.
  r = run_command(exe() + " plan " + dat("counter.pddl") + " " + dat("counter-30.pddl") + " --timeout 0.05");
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_NE(r.err.find("timeout"), std::string::npos);
  // 2: parse error with location; missing file; bad usage.
  TempDir tmp;
  write_text(tmp / "bad.pddl", "(define (problem p) (:domain social_nav)\n  (:objects r1 - robot)\n  (:init (robot_at r1 nowhere))\n  (:goal (and)))\n");
  r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + (tmp / "bad.pddl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "bad.pddl").string() + ":3:23: unknown object 'nowhere'\n");
  write_text(tmp / "trunc.pddl", "(define (problem p) (:domain social_nav)\n  (:objects r1 - robot)\n  (:init (robot_at r1");
  r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + (tmp / "trunc.pddl").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("trunc.pddl:3:22: unexpected end of file"), std::string::npos) << r.err;
  r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + (tmp / "missing.pddl").string());
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(exe() + " plan " + dom("social_nav.pddl"));
  EXPECT_EQ(r.exit_code, 2);
  r = run_command(exe() + " plan a b --format xml");
  EXPECT_EQ(r.exit_code, 2);
  // 3: unsupported feature.
  write_text(tmp / "when.pddl", "(define (domain w) (:requirements :adl)\n (:predicates (p) (q))\n"
                                " (:action a :parameters () :effect (when (p) (q))))\n");
  write_text(tmp / "w1.pddl", "(define (problem w1) (:domain w) (:goal (q)))\n");
  r = run_command(exe() + " plan " + (tmp / "when.pddl").string() + " " + (tmp / "w1.pddl").string());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.err, "error: " + (tmp / "when.pddl").string() + ":3:36: unsupported feature: conditional effect 'when'\n");
}

// Durations that are not whole milliseconds: the plan was printed with three decimals
// ("0.334: (step2)  [0.333]") and its own validator refused it (duration differs; with 0.0004 s
// the next start was printed 0.6 ms after the end). Times now lie on the microsecond grid that
// validate compares on, each start epsilon after the end as validate computes it.
TEST(CliPlan, PlansWithFractionalDurationsValidate) {
  TempDir tmp;
  write_text(tmp / "d.pddl",
             "(define (domain fr) (:requirements :strips :durative-actions) (:predicates (a) (b) (c) (d))\n"
             " (:durative-action s1 :parameters () :duration (= ?duration 0.3333336)\n"
             "  :condition (at start (a)) :effect (at end (b)))\n"
             " (:durative-action s2 :parameters () :duration (= ?duration 0.3333336)\n"
             "  :condition (at start (b)) :effect (at end (c)))\n"
             " (:durative-action s3 :parameters () :duration (= ?duration 0.0004)\n"
             "  :condition (at start (c)) :effect (at end (d))))\n");
  write_text(tmp / "p.pddl", "(define (problem p) (:domain fr) (:init (a)) (:goal (d)))\n");
  const auto r = run_command(exe() + " plan " + (tmp / "d.pddl").string() + " " + (tmp / "p.pddl").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            ";;;; Solution Found\n"
            "0.000: (s1)  [0.333334]\n"
            "0.334334: (s2)  [0.333334]\n"
            "0.668668: (s3)  [0.0004]\n");
  write_text(tmp / "plan.txt", r.out);
  const auto v = run_command(exe() + " validate " + (tmp / "d.pddl").string() + " " + (tmp / "p.pddl").string() +
                             " " + (tmp / "plan.txt").string());
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.out, "valid: 3 steps, cost 3\n");
}

// With --json every outcome is on stdout: a parse error or an unsupported feature printed no JSON
// (only exits 1 and 4 did), so a script could tell them apart by the exit code alone.
TEST(CliPlan, JsonReportsParseErrorsAndUnsupportedFeatures) {
  TempDir tmp;
  write_text(tmp / "bad.pddl", "(define (problem p) (:domain social_nav)\n  (:objects r1 - robot)\n  (:init (robot_at r1 nowhere))\n  (:goal (and)))\n");
  auto r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + (tmp / "bad.pddl").string() + " --json");
  EXPECT_EQ(r.exit_code, 2);
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "parse_error");
  EXPECT_EQ(j["reason"], (tmp / "bad.pddl").string() + ":3:23: unknown object 'nowhere'");
  write_text(tmp / "when.pddl", "(define (domain w) (:requirements :adl)\n (:predicates (p) (q))\n"
                                " (:action a :parameters () :effect (when (p) (q))))\n");
  write_text(tmp / "w1.pddl", "(define (problem w1) (:domain w) (:goal (q)))\n");
  r = run_command(exe() + " plan " + (tmp / "when.pddl").string() + " " + (tmp / "w1.pddl").string() + " --json");
  EXPECT_EQ(r.exit_code, 3);
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unsupported");
  EXPECT_EQ(j["reason"], (tmp / "when.pddl").string() + ":3:36: unsupported feature: conditional effect 'when'");
  // validate: the same, with "valid": false; a checked plan says "valid" or "invalid".
  write_text(tmp / "p.txt", "0.000: (move r1 home\n");
  const std::string base = exe() + " validate " + dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl") + " ";
  r = run_command(base + (tmp / "p.txt").string() + " --json");
  EXPECT_EQ(r.exit_code, 2);
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["status"], "parse_error");
  write_text(tmp / "p.txt", "(move r1 home hall)\n");
  r = run_command(base + (tmp / "p.txt").string() + " --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "invalid");
}

TEST(CliValidate, RejectsWrongPlans) {
  TempDir tmp;
  const std::string base = exe() + " validate " + dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl") + " ";
  write_text(tmp / "p1.txt", "(move r1 home hall)\n(approach r1 p1 hall)\n");
  auto r = run_command(base + (tmp / "p1.txt").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + (tmp / "p1.txt").string() +
                       ":2: invalid plan: step 2 (approach r1 p1 hall): at start: (person_at p1 hall) is false\n");
  write_text(tmp / "p2.txt", "(move r1 home hall)\n");
  r = run_command(base + (tmp / "p2.txt").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("goal not reached: (approached p1) is false"), std::string::npos);
  write_text(tmp / "p3.txt", "(move r1 home)\n");
  r = run_command(base + (tmp / "p3.txt").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("takes 3 arguments, got 2"), std::string::npos);
  write_text(tmp / "p4.txt", "(move r1 home hall)\n5.0 (approach r1 p1 hall)\n");
  r = run_command(base + (tmp / "p4.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "p4.txt").string() + ":2:5: expected ':' after the start time\n");
  // Start times on some lines only: a parse error (the times were dropped and this overlap passed).
  write_text(tmp / "p5.txt", "0.000: (move r1 home hall)  [10.000]\n5.000: (move r1 hall living_room)  [10.000]\n"
                             "(approach r1 p1 living_room)\n(return_home r1 living_room home)\n");
  r = run_command(base + (tmp / "p5.txt").string() + " --json");
  EXPECT_EQ(r.exit_code, 2);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "parse_error");
  EXPECT_EQ(j["reason"], (tmp / "p5.txt").string() +
                             ":3:1: expected a start time such as '0.000:' before the action, as line 1 has: a plan "
                             "gives start times for all its steps or for none");
}

// A goal that grounds to more disjuncts than its limit is a limit (exit 4, JSON "limit"), as a
// precondition's is; it escaped as a bare "error:" with exit 1, the code for unsolvable.
TEST(CliPlan, AGoalOverItsDisjunctLimitExitsFour) {
  TempDir tmp;
  write_text(tmp / "d.pddl", "(define (domain eo) (:requirements :typing :adl) (:types o) (:predicates (p ?x - o) (q ?x - o))\n"
                             " (:action mp :parameters (?x - o) :precondition () :effect (p ?x))\n"
                             " (:action mq :parameters (?x - o) :precondition () :effect (q ?x)))\n");
  std::string objs;
  for (int i = 0; i < 20; ++i) objs += " o" + std::to_string(i);
  write_text(tmp / "p.pddl", "(define (problem e) (:domain eo) (:objects" + objs +
                                 " - o) (:init) (:goal (forall (?x - o) (or (p ?x) (q ?x)))))\n");
  const auto r = run_command(exe() + " plan " + (tmp / "d.pddl").string() + " " + (tmp / "p.pddl").string() + " --json");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "limit");
  EXPECT_EQ(j["reason"], "grounding: goal: condition has more than 100000 disjuncts after grounding");
}

TEST(CliPlan, EveryBundledProblemPlansToAValidPlan) {
  // The planner's schedule leaves epsilon (0.001) between steps, so its output passes the
  // validator's epsilon check (at its default) in either format.
  TempDir tmp;
  int problems = 0;
  for (const auto& entry : std::filesystem::directory_iterator(source_dir() / "domains/problems")) {
    if (entry.path().extension() != ".pddl") continue;
    ++problems;
    for (const char* fmt : {"popf", "classical"}) {
      const std::string args = dom("social_nav.pddl") + " " + entry.path().string();
      const auto r = run_command(exe() + " plan " + args + " --format " + fmt);
      ASSERT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.err;
      write_text(tmp / "plan.txt", r.out);
      const auto v = run_command(exe() + " validate " + args + " " + (tmp / "plan.txt").string());
      EXPECT_EQ(v.exit_code, 0) << entry.path() << " " << fmt << "\n" << v.err;
    }
  }
  EXPECT_EQ(problems, 12);
}

TEST(CliValidate, EpsilonOption) {
  TempDir tmp;
  const std::string base = exe() + " validate " + dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl") + " ";
  // The second move starts at the instant the first ends.
  const std::string plan = (tmp / "p.txt").string();
  write_text(tmp / "p.txt",
             "0.000: (move r1 home hall)  [10.000]\n10.000: (move r1 hall living_room)  [10.000]\n"
             "20.002: (approach r1 p1 living_room)  [5.000]\n25.003: (return_home r1 living_room home)  [15.000]\n");
  auto r = run_command(base + plan);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "error: " + plan +
                       ":2: invalid plan: step 2 (move r1 hall living_room) at start 10.000 and step 1 (move r1 home "
                       "hall) at end 10.000 are mutex: step 1 adds (robot_at r1 hall), which step 2 reads; mutex "
                       "happenings must be at least 0.001 apart\n");
  r = run_command(base + plan + " --epsilon 0.001 --json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("\"line\": 2"), std::string::npos) << r.out;
  // --epsilon 0: no check; at one instant ends come before starts.
  r = run_command(base + plan + " --epsilon 0");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "valid: 4 steps, cost 4\n");
  // The planner's own gaps are 0.001: a larger epsilon (VAL's default 0.01) rejects them.
  const auto p = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl"));
  ASSERT_EQ(p.exit_code, 0);
  write_text(tmp / "planner.txt", p.out);
  r = run_command(base + (tmp / "planner.txt").string() + " --epsilon 0.01");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(":3: invalid plan: step 2 (move r1 hall living_room) at start 10.001 and step 1 (move r1 home "
                       "hall) at end 10.000 are mutex"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("must be at least 0.010 apart\n"), std::string::npos) << r.err;
  // Bad values are input errors naming the option.
  for (const auto& [value, message] : std::vector<std::pair<std::string, std::string>>{
           {"-0.001", "--epsilon: expected a number >= 0, got '-0.001'"},
           {"abc", "--epsilon: expected a finite number, got 'abc'"},
           {"nan", "--epsilon: expected a finite number, got 'nan'"},
           {"inf", "--epsilon: expected a finite number, got 'inf'"},
           {"0x1", "--epsilon: expected a finite number, got '0x1'"}}) {
    r = run_command(base + plan + " --epsilon " + value);
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find(message), std::string::npos) << value << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << value;
  }
}

// Output that cannot be written is a failure: until session 24 `plan ... > /dev/full` (and
// validate, --json) exited 0 with the plan lost. A command that failed anyway keeps its code.
TEST(CliPlan, AFailedWriteToStandardOutputExitsOne) {
  const std::string files = dom("social_nav.pddl") + " " + dom("problems/approach_return_home.pddl");
  TempDir tmp;
  auto r = run_command(exe() + " plan " + files);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  write_text(tmp / "plan.txt", r.out);
  for (const std::string& args : std::vector<std::string>{" plan " + files, " plan " + files + " --json", " plan " + files + " --format classical",
                                 " validate " + files + " " + (tmp / "plan.txt").string(),
                                 // Written during the command (std::endl), not at the final flush:
                                 // the reason is the failed write's (it printed "write error").
                                 " --version", " profiles --json"}) {
    r = run_command(exe() + args + " >/dev/full");
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err, "error: cannot write to standard output: No space left on device\n") << args;
  }
  r = run_command(exe() + " plan " + files + " >/dev/null");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // Unsolvable (exit 1) and a load error (exit 2) keep their codes.
  r = run_command(exe() + " plan " + dat("gripper.pddl") + " " + dat("unsolvable.pddl") + " >/dev/full");
  EXPECT_EQ(r.exit_code, 1);
  r = run_command(exe() + " plan " + dom("social_nav.pddl") + " " + (tmp / "missing.pddl").string() + " --json >/dev/full");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: cannot write to standard output: No space left on device\n"), std::string::npos) << r.err;
}

}  // namespace
