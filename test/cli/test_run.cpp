// End-to-end tests of `proxnav run`: every bundled mission succeeds under `proposed` and writes
// its five outputs; a bad mission file is an input error with file:line.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "proxnav_test/helpers.hpp"
#include "proxnav_test/missions.hpp"

namespace {

namespace fs = std::filesystem;
using proxnav::testing::endless_follow_mission;
using proxnav::testing::kRunOutputs;
using proxnav::testing::house_mission;
using proxnav::testing::read_text;
using proxnav::testing::run_command;
using proxnav::testing::source_dir;
using proxnav::testing::TempDir;
using proxnav::testing::write_text;

std::string exe() { return PROXNAV_EXE; }

class BundledMission : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledMission, SucceedsAndWritesAllOutputs) {
  TempDir dir;
  const fs::path mission = source_dir() / "scenarios" / "missions" / (std::string(GetParam()) + ".yaml");
  const auto r = run_command(exe() + " run " + mission.string() + " --condition proposed --quiet --out " +
                             dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("result: SUCCESS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Psi ruler"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Psi geometric"), std::string::npos) << r.out;
  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;

  EXPECT_EQ(read_text(dir / "plan.txt").rfind(";;;; Solution Found", 0), 0u);
  std::istringstream events(read_text(dir / "events.jsonl"));
  std::string line;
  int n = 0;
  while (std::getline(events, line)) {
    const auto j = nlohmann::json::parse(line);  // throws on a malformed line
    for (const char* k : {"time_s", "source", "kind", "action", "progress", "text"})
      EXPECT_TRUE(j.contains(k)) << line;
    ++n;
  }
  EXPECT_GT(n, 2);
  const auto m = nlohmann::json::parse(read_text(dir / "metrics.json"));
  EXPECT_EQ(m["success"], true);
  EXPECT_EQ(m["cancelled"], false);
  EXPECT_EQ(m["condition"], "proposed");
  EXPECT_FALSE(m["actions"].empty());
  EXPECT_FALSE(m["metrics"]["segments"].empty());
  // The robot's body never entered anyone's intimate zone.
  EXPECT_EQ(m["metrics"]["psi_intimate_percent"], 0.0);
  EXPECT_EQ(m["metrics"]["collisions"]["total"], 0);
  const std::string png = read_text(dir / "mission.png");
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(read_text(dir / "trajectory.csv").rfind("time_s,", 0), 0u);
}

INSTANTIATE_TEST_SUITE_P(Missions, BundledMission,
                         ::testing::Values("approach_and_return", "escort_doorway", "follow_walker",
                                           "combined", "replan_blocked", "reference_approach"));

TEST(RunCommand, ReplanBlockedReplans) {
  TempDir dir;
  const auto r = run_command(exe() + " run " +
                             (source_dir() / "scenarios/missions/replan_blocked.yaml").string() +
                             " --quiet --out " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string plan = read_text(dir / "plan.txt");
  EXPECT_NE(plan.find("; replan 1"), std::string::npos) << plan;
  const auto m = nlohmann::json::parse(read_text(dir / "metrics.json"));
  EXPECT_GE(m["plans"].get<int>(), 2);
  const std::string events = read_text(dir / "events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"replanning\""), std::string::npos);
  // The approach side is blocked by p2 until she walks away at t = 3 s: the first attempts fail
  // with the selector's reason, the delayed replans (2 s) recover.
  EXPECT_NE(events.find("no free candidate: front r_i 0.45: occupied (254)"), std::string::npos);
  EXPECT_EQ(m["plans"].get<int>(), 3);
  ASSERT_EQ(m["actions"].size(), 4u);
  EXPECT_EQ(m["actions"][0]["outcome"], "failed");
  EXPECT_EQ(m["actions"][2]["outcome"], "succeeded");
  EXPECT_NEAR(m["actions"][1]["start_s"].get<double>() - m["actions"][0]["end_s"].get<double>(), 2.0, 0.06);
}

TEST(RunCommand, BadMissionIsAnInputErrorWithItsLine) {
  TempDir dir;
  const fs::path bad = dir / "bad.yaml";
  write_text(bad, house_mission("mission_approach_and_return", "condition: polite\n", false));
  const auto r = run_command(exe() + " run " + bad.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ":4:12:"), std::string::npos) << r.err;
}

TEST(RunCommand, UnusableOutputDirectoryIsAnInputError) {
  TempDir dir;
  write_text(dir / "out", "a file\n");
  const fs::path mission = source_dir() / "scenarios" / "missions" / "approach_and_return.yaml";
  const auto r = run_command(exe() + " run " + mission.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "out").string() + ": cannot create the output directory: Not a directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(dir / "out"), "a file\n");
}

// A directory that exists but takes no files fails before the run, like one that cannot be made.
TEST(RunCommand, AnOutputDirectoryThatTakesNoFilesIsAnInputErrorBeforeTheRun) {
  const fs::path mission = source_dir() / "scenarios" / "missions" / "approach_and_return.yaml";
  const auto r = run_command(exe() + " run " + mission.string() + " --quiet --out /proc/self");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("error: /proc/self: cannot write into the output directory: "), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // nothing ran
}

// An output name taken by a directory fails the writing before any file is written: no
// metrics.json vouches for a set that is not there.
TEST(RunCommand, AnOutputNameTakenByADirectoryWritesNoFile) {
  TempDir dir;
  fs::create_directories(dir / "out" / "trajectory.csv");
  const fs::path mission = source_dir() / "scenarios" / "missions" / "approach_and_return.yaml";
  const auto r = run_command(exe() + " run " + mission.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find((dir / "out" / "trajectory.csv").string() + ": cannot write: it exists and is not a regular file"),
            std::string::npos)
      << r.err;
  for (const char* f : kRunOutputs) EXPECT_FALSE(fs::is_regular_file(dir / "out" / f)) << f;
}

// A run into a directory that holds an earlier run's outputs removes that run's metrics.json
// before it writes: a write that fails half way (here the file size limit) leaves no
// metrics.json of the earlier mission beside the new plan.txt.
TEST(RunCommand, AWriteThatFailsLeavesNoEarlierMetricsJson) {
  TempDir dir;
  const fs::path missions = source_dir() / "scenarios" / "missions";
  const auto first = run_command(exe() + " run " + (missions / "approach_and_return.yaml").string() + " --quiet --out " +
                                 (dir / "out").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "out" / "metrics.json"));
  // 250 blocks: plan.txt fits, events.jsonl and trajectory.csv of combined (200+ kB) do not.
  const auto second = run_command("(trap '' XFSZ; ulimit -f 250; " + exe() + " run " +
                                  (missions / "combined.yaml").string() + " --quiet --out " + (dir / "out").string() +
                                  ")");
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find(": cannot write: File too large"), std::string::npos) << second.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  EXPECT_NE(read_text(dir / "out" / "plan.txt").find("(escort r1 p1"), std::string::npos);  // combined's
}

// The default output directory is out/NAME with NAME made one plain directory name: a mission
// named "../../escaped" writes inside out/, not two levels up.
TEST(RunCommand, TheDefaultOutputDirectoryStaysInsideOut) {
  TempDir dir;
  fs::create_directories(dir / "a" / "b");
  write_text(dir / "m.yaml", house_mission("mission_approach_and_return", "name: ../../escaped\nlimits: {max_time_s: 2}\n"));
  const auto r = run_command("cd " + (dir / "a" / "b").string() + " && " + exe() + " run " + (dir / "m.yaml").string() +
                             " --quiet");
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the 2 s limit: failed, but written
  EXPECT_TRUE(fs::is_regular_file(dir / "a" / "b" / "out" / "_.._.._escaped" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "a" / "escaped"));
  EXPECT_FALSE(fs::exists(dir / "escaped"));
}

TEST(RunCommand, FailedMissionStillWritesOutputs) {
  TempDir dir;
  // p1 is bound, but the time limit is too short for the approach: the mission fails (exit 1).
  const fs::path m = dir / "short.yaml";
  write_text(m, house_mission("mission_approach_and_return", "limits: {max_time_s: 2}\n"));
  const auto r = run_command(exe() + " run " + m.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("result: FAILED"), std::string::npos) << r.out;
  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(read_text(dir / "out" / "metrics.json"));
  EXPECT_EQ(j["success"], false);
  EXPECT_NE(j["reason"].get<std::string>().find("time limit"), std::string::npos) << j["reason"];
}

// A mission with no plan ends before its first tick: 0 Ψ samples, so its shares have no figure
// (0 of 0 is not 0 %).
TEST(RunCommand, ARunWithoutPsiSamplesPrintsNoShare) {
  TempDir dir;
  const fs::path m = dir / "noplan.yaml";
  write_text(m, house_mission("mission_approach_and_return", "goals: [\"(escorted_to p1 home)\"]\n"));
  const auto r = run_command(exe() + " run " + m.string() + " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("every tick, 0 samples): n/a (no sample)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("; every tick): n/a (no sample)\n"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.00 %"), std::string::npos) << r.out;
}

TEST(RunCommand, SigintCancelsAndStillWritesOutputs) {
  TempDir dir;
  // A follow that cannot end by itself (p1 never walks), with a long time limit.
  const fs::path m = dir / "endless.yaml";
  write_text(m, endless_follow_mission());
  const auto r = run_command("timeout --preserve-status -s INT 1 " + exe() + " run " + m.string() +
                             " --quiet --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 130) << r.out << r.err;
  EXPECT_NE(r.out.find("result: CANCELLED"), std::string::npos) << r.out;
  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(read_text(dir / "out" / "metrics.json"));
  EXPECT_EQ(j["cancelled"], true);
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["actions"][0]["outcome"], "cancelled");
}

TEST(RunCommand, JsonOutput) {
  TempDir dir;
  const auto r = run_command(exe() + " run " +
                             (source_dir() / "scenarios/missions/reference_approach.yaml").string() +
                             " --quiet --json --out " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mission"], "reference_approach");
  EXPECT_EQ(j["seed"], 1);
}

TEST(RunCommand, StatusLinesOnStderr) {
  TempDir dir;
  const auto r = run_command(exe() + " run " +
                             (source_dir() / "scenarios/missions/reference_approach.yaml").string() +
                             " --out " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("approach r2d2 person1"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);  // not a terminal: plain lines only
}

}  // namespace

// An action label wider than its column (34 characters) still gets a space before the outcome,
// so the columns never run together.
TEST(RunCommand, ALongActionLabelKeepsItsColumnsApart) {
  TempDir dir;
  const std::string place = "the_living_room_next_to_the_window";  // 34 characters
  std::string problem = read_text(source_dir() / "domains/problems/mission_approach_and_return.pddl");
  for (std::size_t at = 0; (at = problem.find("living_room", at)) != std::string::npos; at += place.size())
    problem.replace(at, std::string("living_room").size(), place);
  write_text(dir / "long.pddl", problem);
  write_text(dir / "long.yaml",
             "scenario: " + (source_dir() / "scenarios/house.yaml").string() + "\n" +
                 "domain: " + (source_dir() / "domains/social_nav.pddl").string() + "\n" +
                 "problem: " + (dir / "long.pddl").string() + "\n" +
                 "bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, " + place +
                 ": {waypoint: home}}\nlimits: {max_time_s: 300}\n");
  const auto r = run_command(exe() + " run " + (dir / "long.yaml").string() + " --quiet --out " +
                             (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("\n1  approach r1 p1 " + place + " succeeded  0.0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n2  return_home r1 " + place + " home succeeded  "), std::string::npos) << r.out;
}

// A new_goal is read as the loader checks it, as any PDDL goal: "(NOT ...)" and "(and ...)"
// loaded, then failed to parse at run time ("unexpected '('"), were dropped, and the mission
// reported SUCCESS with the goal never added.
TEST(RunCommand, NewGoalEventsTakeAnyPddlGoal) {
  TempDir dir;
  auto run_with = [&](const std::string& goal) {
    write_text(dir / "m.yaml", house_mission("mission_approach_and_return",
                                             "events: [{at: 2.0, new_goal: \"" + goal + "\"}]\n"
                                             "limits: {max_time_s: 60, max_replans: 2}\n"));
    return run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --out " + (dir / "o").string());
  };
  for (const char* g : {"(not (robot_at r1 home))", "(NOT (robot_at r1 home))", "(and (not(robot_at r1 home)))"}) {
    const auto r = run_with(g);
    EXPECT_EQ(r.exit_code, 1) << g;
    // The chain names the requested replan and the summary counts it (it printed
    // "plans: 1 (0 replans)" beside a bare "replan 1: no plan: ...").
    EXPECT_NE(r.out.find("result: FAILED (replan 1 requested: new goal " + std::string(g) +
                         "; replan 1: no plan: unsolvable: goal can never be reached"),
              std::string::npos) << g << "\n" << r.out;
    EXPECT_NE(r.out.find("plans: 1 (1 replan, 1 of them found no plan)"), std::string::npos) << r.out;
    const auto m = nlohmann::json::parse(read_text(dir / "o" / "metrics.json"));
    EXPECT_EQ(m["plans"], 1);
    EXPECT_EQ(m["replans"], 1);
    const std::string events = read_text(dir / "o" / "events.jsonl");
    EXPECT_EQ(events.find("event_failed"), std::string::npos) << g;
    EXPECT_NE(events.find("new_goal " + std::string(g)), std::string::npos) << g;
  }
  const auto r = run_with("(AND (approached p1) (robot_at r1 home))");  // already the goal: still reached
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(read_text(dir / "o" / "events.jsonl").find("event_failed"), std::string::npos);
}

// A replan is written to plan.txt as the first plan is: durations and starts to the microsecond
// where needed ("[0.333]" and "0.334:" for a 0.3333333 s approach did not validate).
TEST(RunCommand, ReplansInPlanTxtKeepTheirPrecision) {
  TempDir dir;
  std::string domain = read_text(source_dir() / "domains/social_nav.pddl");
  const std::string five = "(= ?duration 5)";
  ASSERT_NE(domain.find(five), std::string::npos);
  domain.replace(domain.find(five), five.size(), "(= ?duration 0.3333333)");
  write_text(dir / "d.pddl", domain);
  write_text(dir / "m.yaml", "scenario: " + (source_dir() / "scenarios/house.yaml").string() +
                                 "\ndomain: d.pddl\nproblem: " +
                                 (source_dir() / "domains/problems/mission_approach_and_return.pddl").string() +
                                 "\nbindings: {living_room: {waypoint: home}}\n"
                                 "events: [{at: 2, new_goal: \"(approached p1)\"}]\nlimits: {max_time_s: 60}\n");
  const auto r = run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string plans = read_text(dir / "o" / "plan.txt");
  const std::string first = "0.000: (approach r1 p1 living_room)  [0.333333]\n0.334333: (return_home r1 living_room home)  [15.000]\n";
  EXPECT_EQ(plans, ";;;; Solution Found\n" + first + "; replan 1\n;;;; Solution Found\n" + first);
}

// A plan step that no executor performs fails the plan before it runs, as an unbindable one
// does: the robot approached first (2.81 m) and the wave then failed, three times over. The
// mission cannot run as written: an input error, exit 2 (until session 24 exit 1, as a mission
// that failed on its way); the outputs of the t = 0 run are written.
TEST(RunCommand, APlanStepWithoutAnExecutorFailsBeforeTheRobotMoves) {
  TempDir dir;
  std::string domain = read_text(source_dir() / "domains/social_nav.pddl");
  const std::string pred = "(followed ?p - person)";
  ASSERT_NE(domain.find(pred), std::string::npos);
  domain.replace(domain.find(pred), pred.size(), pred + " (waved ?p - person)");
  domain.insert(domain.rfind(')'), "(:durative-action wave :parameters (?r - robot ?p - person)\n"
                                   " :duration (= ?duration 2) :condition (at start (approached ?p))\n"
                                   " :effect (at end (waved ?p)))\n");
  write_text(dir / "d.pddl", domain);
  write_text(dir / "p.pddl", "(define (problem pw) (:domain social_nav)\n"
                             " (:objects r1 - robot p1 - person home living_room - waypoint)\n"
                             " (:init (robot_at r1 living_room) (home r1 home) (person_at p1 living_room))\n"
                             " (:goal (waved p1)))\n");
  write_text(dir / "m.yaml", "scenario: " + (source_dir() / "scenarios/house.yaml").string() +
                                 "\ndomain: d.pddl\nproblem: p.pddl\nbindings: {living_room: {waypoint: home}}\n"
                                 "limits: {max_time_s: 60, max_replans: 2}\n");
  const auto r = run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --json --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + (dir / "m.yaml").string() +
                       ": the mission cannot run as written: no plan: the planner's plan cannot run with the "
                       "mission's bindings: step 2: no executor for action 'wave' with 2 arguments\n");
  const auto j = nlohmann::json::parse(read_text(dir / "o" / "metrics.json"));
  EXPECT_EQ(j["reason"], "no plan: the planner's plan cannot run with the mission's bindings: step 2: no executor for "
                         "action 'wave' with 2 arguments");
  EXPECT_EQ(j["sim_time_s"], 0.0);  // the mission ends at t = 0: the robot never moved
  EXPECT_EQ(j["metrics"]["d_t_m"], 0.0);
  EXPECT_TRUE(j["actions"].empty());
}

// A collision is logged at its tick on the clock, as trajectory.csv's rows are (it had the world's
// summed dt: 2.0500000000000007 against 2.05, so joining the two files on time failed).
TEST(RunCommand, CollisionEventsAreTimedOnTheClock) {
  TempDir dir;
  write_text(dir / "m.yaml", house_mission("mission_approach_and_return",
                                           "events: [{at: 2, add_wall: [-0.6, -4, -0.6, -2]}]\n"
                                           "limits: {max_time_s: 60, max_replans: 2}\n"));
  const auto r = run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --out " + (dir / "o").string());
  ASSERT_NE(r.exit_code, 2) << r.err;
  const std::string events = read_text(dir / "o" / "events.jsonl");
  EXPECT_NE(events.find("{\"time_s\":2.05,\"source\":\"world\",\"kind\":\"collision\""), std::string::npos) << events;
  EXPECT_NE(read_text(dir / "o" / "trajectory.csv").find("\n2.05,"), std::string::npos);
}

// The action table gives start and duration to the tick (0.05 s): one decimal printed 12.65 as
// 12.7, so a step that started at 5.05 read 5.0, where the one before it ended.
TEST(RunCommand, TheActionTableGivesTimesToTheTick) {
  TempDir dir;
  const auto r = run_command(exe() + " run " + (source_dir() / "scenarios/missions/approach_and_return.yaml").string() +
                             " --quiet --out " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1  approach r1 p1 living_room        succeeded  0.00     12.65   2.81"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2  return_home r1 living_room home   succeeded  12.65    12.05   2.68"), std::string::npos) << r.out;
}

// An --out where one of run's fixed output names is an input (a problem file called plan.txt)
// is refused before the run: the run would have replaced it.
TEST(RunCommand, AnOutputNameThatIsAnInputIsRefused) {
  TempDir dir;
  const std::string problem = read_text(source_dir() / "domains/problems/mission_approach_and_return.pddl");
  write_text(dir / "plan.txt", problem);
  write_text(dir / "m.yaml", "scenario: " + (source_dir() / "scenarios/house.yaml").string() +
                                 "\ndomain: " + (source_dir() / "domains/social_nav.pddl").string() +
                                 "\nproblem: plan.txt\nbindings: {living_room: {waypoint: home}}\n");
  const auto r = run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --out " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "error: " + (dir / "plan.txt").string() +
                       " is the PDDL problem m.yaml reads; the run would replace it (give another --out)\n");
  EXPECT_EQ(read_text(dir / "plan.txt"), problem);
  EXPECT_FALSE(std::filesystem::exists(dir / "metrics.json"));
}

// An event on the last action's end fires before the mission ends (it waited for a tick that
// never came, so a new_goal there was dropped while the mission reported SUCCESS), and an event
// that never fires is on record with why.
TEST(RunCommand, EventsOnTheLastActionsEndFireAndUnfiredOnesAreLogged) {
  TempDir dir;
  write_text(dir / "p.pddl", "(define (problem pg) (:domain social_nav)\n"
                             " (:objects r1 - robot p1 - person home living_room - waypoint)\n"
                             " (:init (robot_at r1 home) (home r1 home) (person_at p1 home)"
                             " (connected home living_room) (connected living_room home))\n"
                             " (:goal (approached p1)))\n");
  write_text(dir / "m.yaml", "scenario: " + (source_dir() / "scenarios/house.yaml").string() +
                                 "\ndomain: " + (source_dir() / "domains/social_nav.pddl").string() +
                                 "\nproblem: p.pddl\nbindings: {home: {waypoint: home}, living_room: {waypoint: living}}\n"
                                 "events:\n  - on: {end: approach}\n    new_goal: \"(robot_at r1 living_room)\"\n"
                                 "  - on: {end: follow}\n    set_activity: {person: p1, activity: cooking}\n"
                                 "  - at: 500\n    set_activity: {person: p1, activity: standing}\n"
                                 "limits: {max_time_s: 100}\n");
  const auto r = run_command(exe() + " run " + (dir / "m.yaml").string() + " --quiet --out " + (dir / "o").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("plans: 2 (1 replan)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("move r1 home living_room"), std::string::npos) << r.out;  // the new goal was planned for
  const std::string events = read_text(dir / "o" / "events.jsonl");
  EXPECT_NE(events.find("\"kind\":\"event\",\"action\":\"\",\"progress\":0.0,\"text\":\"new_goal (robot_at r1 living_room)\""),
            std::string::npos) << events;
  EXPECT_NE(events.find("\"kind\":\"event_not_fired\",\"action\":\"\",\"progress\":0.0,\"text\":\"set_activity p1 cooking: "
                        "no end of follow in this run\""), std::string::npos) << events;
  EXPECT_NE(events.find("\"text\":\"set_activity p1 standing: due at 500 s, after the mission ended at "),
            std::string::npos) << events;
}
