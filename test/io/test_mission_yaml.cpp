// Mission YAML loader: the bundled missions load, bindings resolve, malformed files give lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "proxnav/common/load_error.hpp"
#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::io {
namespace {

namespace fs = std::filesystem;
using mission::Condition;
using mission::MissionEvent;
using mission::Trigger;

fs::path missions_dir() { return proxnav::testing::source_dir() / "scenarios" / "missions"; }

/// A mission text in the bundled missions folder, so its relative paths resolve like theirs.
mission::MissionSpec parse(const std::string& text) {
  return parse_mission_yaml(text, "m.yaml", missions_dir());
}

/// The 1-based line of the LoadError `text` raises (-1 if none), and its message.
std::pair<int, std::string> error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const LoadError& e) {
    return {e.line(), e.what()};
  }
  return {-1, ""};
}

const char* kHeader =
    "scenario: ../house.yaml\n"
    "domain: ../../domains/social_nav.pddl\n"
    "problem: ../../domains/problems/mission_approach_and_return.pddl\n";

TEST(MissionYaml, EveryBundledMissionLoads) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(missions_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const mission::MissionSpec spec = load_mission(entry.path());
    EXPECT_EQ(spec.name, entry.path().stem().string());
    EXPECT_TRUE(spec.domain && spec.problem);
    EXPECT_GT(spec.static_map.size_x(), 0);
    EXPECT_FALSE(spec.bindings.empty());
    ++n;
  }
  EXPECT_GE(n, 6);
}

// The scenario's rates.planner is the navigator's replan rate (it was read and ignored); the
// mission's navigation.replan_frequency overrides it, and other navigation keys keep it.
TEST(MissionYaml, ScenarioPlannerRateIsTheReplanRateUnlessTheMissionSetsOne) {
  const std::string scenario =
      "scenario:\n  map: ../maps/house.yaml\n  robot: {start: [-1, -3, 0]}\n  rates: {planner: 4}\n"
      "  people: [{id: p1, pose: [2.5, -3, 3.14]}]\n"
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n";
  EXPECT_DOUBLE_EQ(parse(scenario).navigation.replan_period_s, 0.25);
  EXPECT_DOUBLE_EQ(parse(scenario + "navigation: {goal_timeout: 30}\n").navigation.replan_period_s, 0.25);
  EXPECT_DOUBLE_EQ(parse(scenario + "navigation: {replan_frequency: 2}\n").navigation.replan_period_s, 0.5);
  EXPECT_DOUBLE_EQ(parse(kHeader).navigation.replan_period_s, 1.0);  // house.yaml: planner 1
  // A tick of 1000 s overran the time limit by minutes.
  std::string slow = scenario;
  slow.replace(slow.find("planner: 4"), 10, "sim: 0.5");
  EXPECT_EQ(error_of(slow).second, "m.yaml:4:16: scenario.rates.sim: expected 1 to 10000 Hz (a tick is at most 1 s)");
}

TEST(MissionYaml, ApproachAndReturnBindingsAndDefaults) {
  const auto spec = load_mission(missions_dir() / "approach_and_return.yaml");
  EXPECT_EQ(spec.condition, Condition::kProposed);
  ASSERT_EQ(spec.bindings.count("r1"), 1u);
  EXPECT_EQ(spec.bindings.at("r1").kind, actions::EntityKind::kRobot);
  EXPECT_EQ(spec.bindings.at("p1").kind, actions::EntityKind::kPerson);
  EXPECT_EQ(spec.bindings.at("p1").entity, "p1");
  EXPECT_EQ(spec.bindings.at("living_room").kind, actions::EntityKind::kWaypoint);
  EXPECT_EQ(spec.bindings.at("living_room").entity, "home");
  // The house map: 400 x 300 cells at 0.05 m from (-6, -8).
  EXPECT_EQ(spec.static_map.size_x(), 400);
  EXPECT_EQ(spec.static_map.size_y(), 300);
  EXPECT_DOUBLE_EQ(spec.world.robot.start.x, -1.0);
  EXPECT_DOUBLE_EQ(spec.actions.approach.selector.intimate_radius, 0.45);
  EXPECT_DOUBLE_EQ(spec.actions.approach.selector.robot_radius, 0.22);
  EXPECT_DOUBLE_EQ(spec.metrics.intimate_radius, 0.45);
  EXPECT_DOUBLE_EQ(spec.limits.max_time_s, 300.0);
  EXPECT_EQ(spec.limits.max_replans, 2);
  EXPECT_TRUE(spec.limits.revert_unfinished_steps);
  EXPECT_DOUBLE_EQ(spec.actions.escort.heading_filter_s, 1.0);
  EXPECT_DOUBLE_EQ(spec.actions.follow.heading_filter_s, 0.0);
  const auto filtered = parse(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
                              "actions: {escort: {heading_filter_s: 0}, follow: {heading_filter_s: 0.5}}\n");
  EXPECT_DOUBLE_EQ(filtered.actions.escort.heading_filter_s, 0.0);
  EXPECT_DOUBLE_EQ(filtered.actions.follow.heading_filter_s, 0.5);
  EXPECT_FALSE(parse(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
                     "limits: {revert_unfinished_steps: false}\n")
                   .limits.revert_unfinished_steps);
}

// The files a mission was read from, with what each is: the CLI checks its outputs against them.
TEST(MissionYaml, TheSpecListsTheFilesItWasReadFrom) {
  const auto spec = load_mission(missions_dir() / "approach_and_return.yaml");
  std::vector<std::string> got;
  for (const auto& [path, what] : spec.inputs) got.push_back(path.lexically_normal().filename().string() + ": " + what);
  EXPECT_EQ(got, (std::vector<std::string>{"approach_and_return.yaml: the mission file",
                                           "house.yaml: the scenario file",
                                           "house_walls.yaml: the walls file house.yaml reads",
                                           "house.yaml: the map YAML house.yaml reads",
                                           "house.pgm: the map image house.yaml reads",
                                           "social_nav.pddl: the PDDL domain approach_and_return.yaml reads",
                                           "mission_approach_and_return.pddl: the PDDL problem approach_and_return.yaml reads"}));
}

TEST(MissionYaml, EventsOfTheCombinedMission) {
  const auto spec = load_mission(missions_dir() / "combined.yaml");
  ASSERT_EQ(spec.events.size(), 2u);
  EXPECT_EQ(spec.events[0].kind, MissionEvent::Kind::kStartRoute);
  EXPECT_EQ(spec.events[0].trigger.kind, Trigger::Kind::kActionStart);
  EXPECT_EQ(spec.events[0].trigger.action, "escort");
  EXPECT_EQ(spec.events[0].route.waypoints.size(), 3u);
  EXPECT_FALSE(spec.events[0].route.cycle);
  EXPECT_DOUBLE_EQ(*spec.events[0].speed_mps, 0.25);
  EXPECT_EQ(spec.events[1].kind, MissionEvent::Kind::kSetActivity);
  EXPECT_EQ(spec.events[1].trigger.kind, Trigger::Kind::kActionEnd);
  EXPECT_DOUBLE_EQ(spec.events[1].trigger.delay_s, 1.0);
  EXPECT_EQ(spec.events[1].activity, "cooking");
}

TEST(MissionYaml, InlineScenarioErrorsPointIntoTheMissionFile) {
  const std::string text =
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "scenario:\n"
      "  walls: [[0, 0, 4, 0]]\n"
      "  robot: {start: [1, 1, 0], radius: -1}\n";
  const auto [line, what] = error_of(text);
  EXPECT_EQ(line, 5) << what;
  EXPECT_NE(what.find("robot.radius"), std::string::npos) << what;
}

TEST(MissionYaml, WallsOnlyScenarioIsRasterised) {
  const std::string text =
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "bindings: {living_room: {waypoint: home}}\n"
      "scenario:\n"
      "  walls: [[0, 0, 4, 0]]\n"
      "  robot: {start: [1, 1, 0]}\n"
      "  waypoints: [{id: home, x: 1, y: 1}]\n"
      "  people: [{id: p1, pose: [3, 1, 3.14]}]\n";
  const auto spec = parse(text);
  // Walls x 0..4 at y 0, robot and people up to y 1, margin 1 m: origin (-1, -1), 0.05 m cells.
  EXPECT_DOUBLE_EQ(spec.static_map.origin_x(), -1.0);
  EXPECT_DOUBLE_EQ(spec.static_map.origin_y(), -1.0);
  EXPECT_EQ(spec.static_map.cost_at(2.0, 0.0).value(), costmap::kLethalObstacle);
  EXPECT_EQ(spec.static_map.cost_at(2.0, 0.5).value(), costmap::kFreeSpace);
  // p1 and home bound by their ids, r1 by its type.
  EXPECT_EQ(spec.bindings.at("p1").entity, "p1");
  EXPECT_EQ(spec.bindings.at("r1").kind, actions::EntityKind::kRobot);
  EXPECT_EQ(spec.bindings.at("home").entity, "home");
}

// A mission on a PedSim XML scenario: the seed (run's --seed) spreads its agents over dx/dy,
// the same seed the same way.
TEST(MissionYaml, TheSeedSpreadsThePedsimAgentsOfItsScenario) {
  proxnav::testing::TempDir dir;
  proxnav::testing::write_text(dir / "s.xml",
                               "<scenario>\n"
                               "  <obstacle x1=\"-5\" y1=\"-5\" x2=\"5\" y2=\"-5\"/>\n"
                               "  <waypoint id=\"home\" x=\"-3\" y=\"0\" r=\"0.5\"/>\n"
                               "  <agent x=\"-3\" y=\"0\" n=\"1\" dx=\"0\" dy=\"0\" type=\"2\"/>\n"
                               "  <agent x=\"2\" y=\"1\" n=\"2\" dx=\"2\" dy=\"2\" type=\"0\"/>\n"
                               "</scenario>\n");
  const fs::path domains = proxnav::testing::source_dir() / "domains";
  proxnav::testing::write_text(dir / "m.yaml",
                               "scenario: s.xml\n"
                               "domain: " + (domains / "social_nav.pddl").string() + "\n"
                               "problem: " + (domains / "problems/mission_approach_and_return.pddl").string() + "\n"
                               "bindings: {living_room: {waypoint: home}}\n");
  const auto a = load_mission(dir / "m.yaml", 1);
  const auto b = load_mission(dir / "m.yaml", 2);
  const auto a2 = load_mission(dir / "m.yaml", 1);
  ASSERT_EQ(a.world.people.size(), 2u);
  ASSERT_EQ(b.world.people.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& p = a.world.people[i].pose;
    EXPECT_GE(p.x, 1.0);
    EXPECT_LE(p.x, 3.0);
    EXPECT_GE(p.y, 0.0);
    EXPECT_LE(p.y, 2.0);
    EXPECT_EQ(p.x, a2.world.people[i].pose.x);
    EXPECT_EQ(p.y, a2.world.people[i].pose.y);
    EXPECT_NE(p.x, b.world.people[i].pose.x) << i;
  }
  EXPECT_DOUBLE_EQ(a.world.robot.start.x, -3.0);
}

// Every activity a mission names must have a profile in the catalog it runs with: a person's or
// a region's in the scenario, a set_activity event's. A profile the mission adds counts.
TEST(MissionYaml, UnknownActivitiesAreLocatedInTheFileThatNamesThem) {
  const std::string task =
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "bindings: {living_room: {waypoint: home}}\n";
  const std::string scenario =
      "scenario:\n"
      "  walls: [[0, 0, 4, 0]]\n"
      "  robot: {start: [1, 1, 0]}\n"
      "  waypoints: [{id: home, x: 1, y: 1}]\n";
  auto [line, what] = error_of(task + scenario + "  people: [{id: p1, pose: [3, 1, 3.14], activity: juggling}]\n");
  EXPECT_EQ(line, 8);
  EXPECT_NE(what.find("m.yaml:8:51: scenario.people[0].activity: unknown activity 'juggling' (profiles: cooking,"),
            std::string::npos)
      << what;
  std::tie(line, what) = error_of(task + scenario + "  people: [{id: p1, pose: [3, 1, 3.14]}]\n" +
                                  "  regions: [{id: r, box: [0, 0, 1, 1], activity: nope}]\n");
  EXPECT_NE(what.find("m.yaml:9:50: scenario.regions[0].activity: unknown activity 'nope'"), std::string::npos) << what;
  std::tie(line, what) = error_of(task + scenario + "  people: [{id: p1, pose: [3, 1, 3.14]}]\n" +
                                  "events:\n  - {at: 1, set_activity: {person: p1, activity: cokking}}\n");
  EXPECT_NE(what.find("m.yaml:10:50: events[0].set_activity.activity: unknown profile 'cokking'"), std::string::npos)
      << what;
  // A profile the mission defines is known.
  const auto spec = parse(task + scenario + "  people: [{id: p1, pose: [3, 1, 3.14], activity: juggling}]\n" +
                          "profiles: {juggling: {sigma_front: 1.0}}\n");
  EXPECT_EQ(spec.world.people.at(0).activity, "juggling");
}

// A walker sent at 1e5 m/s stepped through the walls and stood frozen until the time limit.

// Explicit bindings remember where the file gives them (the runner names them in its messages).
TEST(MissionYaml, BindingsRememberWhereTheFileGivesThem) {
  const auto spec = parse(
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "bindings:\n"
      "  r1: robot\n"
      "  living_room: {waypoint: home}\n"
      "scenario: ../house.yaml\n");
  EXPECT_EQ(spec.binding_sources, (std::map<std::string, std::string>{{"r1", "m.yaml:4:3"}, {"living_room", "m.yaml:5:3"}}));
  EXPECT_EQ(spec.bindings.at("p1").entity, "p1");  // implicit: the scenario's person of that name
  EXPECT_EQ(spec.binding_sources.count("p1"), 0u);
}

// An inline scenario's keys are named by their path in the mission file, below `scenario`.
TEST(MissionYaml, InlineScenarioKeysAreNamedBelowScenario) {
  const std::string head =
      "domain: ../../domains/social_nav.pddl\n"
      "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
      "bindings: {living_room: {waypoint: home}}\n"
      "scenario:\n"
      "  walls: [[0, 0, 4, 0]]\n"
      "  waypoints: [{id: home, x: 1, y: 1}]\n";
  auto [line, what] = error_of(head + "  robot: {start: [1, 1, 0]}\n  people: [{id: p1, pose: [3]}]\n");
  EXPECT_EQ(line, 8);
  EXPECT_EQ(what, "m.yaml:8:27: scenario.people[0].pose: expected a list of 2 to 3 numbers");
  std::tie(line, what) = error_of(head + "  robot: {start: [1, 1, 0], radius: -1}\n");
  EXPECT_NE(what.find("m.yaml:7:37: scenario.robot.radius: expected a radius > 0 and <= 5 [m]"), std::string::npos) << what;
  std::tie(line, what) = error_of(head + "  robot: {start: [1, 1, 0]}\n  costmap:\n    social_layer: {amplitude: x}\n");
  EXPECT_EQ(line, 9);
  EXPECT_NE(what.find(": scenario.costmap.social_layer.amplitude: "), std::string::npos) << what;
  std::tie(line, what) = error_of(head + "  robot: {start: [1, 1, 0]}\n  colour: red\n");
  EXPECT_NE(what.find("m.yaml:8:3: scenario.colour: unknown key"), std::string::npos) << what;
}
TEST(MissionYaml, AStartRouteSpeedIsAPersonsSpeed) {
  const auto [line, what] =
      error_of(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
               "events:\n  - {at: 1, start_route: {person: p1, waypoints: [home], speed: 1e5}}\n");
  EXPECT_EQ(line, 6);
  EXPECT_NE(what.find("m.yaml:6:65: events[0].start_route.speed: expected a speed > 0 and <= 10 [m/s]"),
            std::string::npos)
      << what;
}

// Events that would put a person off the house map (x -6..14, y -8..7) are refused at load: a
// set_pose there, or a set_active that switches on a person the scenario left off it.
TEST(MissionYaml, EventsThatPutAPersonOffTheMapAreLocated) {
  const std::string task = "domain: ../../domains/social_nav.pddl\n"
                           "problem: ../../domains/problems/mission_approach_and_return.pddl\n"
                           "bindings: {living_room: {waypoint: home}}\n";
  const std::string scenario = "scenario:\n  map: ../maps/house.yaml\n  robot: {start: [-1, -3, 0]}\n"
                               "  waypoints: [{id: home, x: -1, y: -3}]\n"
                               "  people: [{id: p1, pose: [2.5, -3, 3.14]}, {id: p2, pose: [50, 50, 0], active: false}]\n";
  auto [line, what] = error_of(task + scenario + "events:\n  - at: 1.0\n    set_pose: {person: p1, pose: [80, 80]}\n");
  EXPECT_EQ(what, "m.yaml:11:34: events[0].set_pose.pose: (80, 80) is off the map, which covers x -6..14, y -8..7 m "
                  "(to take her away: set_active false)");
  std::tie(line, what) = error_of(task + scenario + "events:\n  - at: 1.0\n    set_active: {person: p2, active: true}\n");
  EXPECT_EQ(what, "m.yaml:10:5: events[0]: set_active switches p2 on where the scenario puts her, but (50, 50) is off "
                  "the map, which covers x -6..14, y -8..7 m; no set_pose event brings her onto it");
  // With a set_pose that brings her in (at any time: the order is the mission's business), it loads.
  const auto spec = parse(task + scenario + "events:\n  - at: 1.0\n    set_pose: {person: p2, pose: [0, -3]}\n"
                                     "  - at: 1.0\n    set_active: {person: p2, active: true}\n");
  EXPECT_EQ(spec.events.size(), 2u);
  // A UTF-8 byte-order mark before an inline scenario on line 1 keeps its keys whole (the block
  // was cut 3 columns early: "scenario.o: unknown key").
  std::tie(line, what) = error_of("\xEF\xBB\xBFscenario: {map: ../maps/house.yaml, robot: {start: [50, 0, 0]}}\n" + task);
  EXPECT_EQ(what, "m.yaml:1:52: scenario.robot.start: (50, 0) is off the map, which covers x -6..14, y -8..7 m (" +
                      (missions_dir() / "../maps/house.yaml").string() + ")");
}

TEST(MissionYaml, GoalsReplaceTheProblemGoal) {
  const auto spec = parse(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
                          "goals: [\"(approached p1)\"]\n");
  ASSERT_TRUE(spec.problem);
  EXPECT_EQ(spec.problem->goal.kind, pddl::FormulaKind::And);
  EXPECT_EQ(spec.problem->goal.children.size(), 1u);
}

struct BadCase {
  const char* name;
  std::string tail;   // appended after kHeader (lines 1-3)
  int line;           // expected 1-based line
  const char* words;  // expected in the message
};

class MissionYamlErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(MissionYamlErrors, LocatedError) {
  const BadCase& c = GetParam();
  const auto [line, what] = error_of(std::string(kHeader) + c.tail);
  EXPECT_EQ(line, c.line) << what;
  EXPECT_NE(what.find(c.words), std::string::npos) << what;
  EXPECT_EQ(what.rfind("m.yaml:", 0), 0u) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MissionYamlErrors,
    ::testing::Values(
        BadCase{"UnknownTopKey", "conditon: proposed\n", 4, "unknown key"},
        BadCase{"BadCondition", "condition: polite\n", 4, "expected proposed, default or concentric"},
        BadCase{"UnknownPerson", "bindings:\n  p1: {person: p9}\n", 5, "unknown person 'p9'"},
        BadCase{"UnknownWaypoint", "bindings:\n  living_room: {waypoint: attic}\n", 5,
                "unknown waypoint 'attic'"},
        BadCase{"UnknownObject", "bindings:\n  r7: robot\n", 5, "no object 'r7'"},
        // PDDL names are case-insensitive: HOME after home rebound the same object.
        BadCase{"BindingKeysDifferingInCase", "bindings:\n  home: {waypoint: home}\n  HOME: {waypoint: kitchen}\n", 6,
                "bindings.HOME: binds the PDDL object 'home' again (PDDL names are case-insensitive; it is bound at "
                "m.yaml:5:3)"},
        // The simulation has one robot; a second PDDL object bound to it made a false SUCCESS.
        BadCase{"TwoObjectsBoundToTheRobot", "bindings:\n  r1: robot\n  home: robot\n", 5,
                "bindings: more than one PDDL object is the robot: r1 (m.yaml:5:3), home (m.yaml:6:3)"},
        // The names the actions use: a profile typo changed the zones, an unknown home waypoint
        // failed every return_home at run time.
        BadCase{"UnknownApproachProfile", "actions:\n  approach: {profile: aproaching}\n", 5,
                "actions.approach.profile: unknown profile 'aproaching' (known: "},
        BadCase{"UnknownFollowProfile", "actions:\n  follow: {profile: folowing}\n", 5,
                "actions.follow.profile: unknown profile 'folowing'"},
        BadCase{"UnknownHomeWaypoint", "actions:\n  move: {home_waypoint: nowhere}\n", 5,
                "actions.move.home_waypoint: unknown waypoint 'nowhere' (the scenario has: home, "},
        BadCase{"BadBindingValue", "bindings:\n  p1: human\n", 5, "expected robot, {person: ID}"},
        BadCase{"UnknownActionKey", "actions:\n  approach: {cost_treshold: 20}\n", 5, "unknown key"},
        BadCase{"BadThreshold", "actions:\n  approach: {cost_threshold: 300}\n", 5, "integer in 1..255"},
        BadCase{"NegativeTimeout", "actions:\n  move: {timeout_s: -1}\n", 5, "expected a number > 0"},
        BadCase{"MetricsRadii", "metrics: {intimate_radius: 2.0}\n", 4, "personal_radius must be larger"},
        BadCase{"RulerCondition", "metrics:\n  ruler_profiles: {polite: default}\n", 5,
                "metrics.ruler_profiles.polite: expected a condition"},
        BadCase{"RulerProfile", "metrics:\n  ruler_profiles: {default: juggling}\n", 5,
                "metrics.ruler_profiles.default: unknown profile 'juggling'"},
        BadCase{"LimitsType", "limits:\n  max_replans: many\n", 5, "expected a number"},
        // An endless mission keeps every tick's sample: the limit is one simulated day.
        BadCase{"LimitsMaxTimeAboveADay", "limits:\n  max_time_s: 1e300\n", 5,
                "limits.max_time_s: expected at most 86400 s (one simulated day)"},
        // The nudge compensates grid rounding; +inf hung the selector, 1e6 took seconds.
        BadCase{"MaxNudgeAboveOneMetre", "actions:\n  approach: {max_nudge: 1.5}\n", 5,
                "actions.approach.max_nudge: expected a number <= 1 m (negative: one cell diagonal)"},
        BadCase{"HeadingFilterNegative", "actions:\n  escort: {heading_filter_s: -1}\n", 5,
                "actions.escort.heading_filter_s: expected a number >= 0"},
        BadCase{"LimitsRevertType", "limits:\n  revert_unfinished_steps: maybe\n", 5,
                "limits.revert_unfinished_steps: expected true or false"},
        BadCase{"EventNoTrigger", "events:\n  - set_active: {person: p1, active: false}\n", 5,
                "give exactly one trigger"},
        BadCase{"EventUnknownAction", "events:\n  - on: {end: dance}\n    set_active: {person: p1, active: false}\n",
                5, "no action 'dance'"},
        BadCase{"EventUnknownPerson", "events:\n  - at: 1\n    set_activity: {person: nobody, activity: cooking}\n",
                6, "unknown person 'nobody'"},
        BadCase{"EventRouteWaypoint",
                "events:\n  - at: 1\n    start_route:\n      person: p1\n      waypoints: [home, attic]\n", 8,
                "unknown waypoint 'attic'"},
        BadCase{"EventTwoChanges",
                "events:\n  - at: 1\n    set_active: {person: p1, active: false}\n    new_goal: \"(approached p1)\"\n",
                7, "one change per event"},
        BadCase{"EventBadGoal", "events:\n  - at: 1\n    new_goal: \"(danced p1)\"\n", 6, "new_goal"},
        BadCase{"EventBadProfileParam",
                "events:\n  - at: 1\n    set_profile_param: {profile: cooking, param: colour, value: 1}\n", 6,
                "cannot set cooking.colour"},
        BadCase{"EventUnknownProfile",
                "events:\n  - at: 1\n    set_profile_param: {profile: juggling, param: sigma_front, value: 1}\n",
                6, "unknown profile 'juggling'"},
        BadCase{"EventWall", "events:\n  - at: 1\n    add_wall: [1, 2, 3]\n", 6, "list of 4 numbers"},
        BadCase{"BadGoalLiteral", "goals:\n  - \"(approached p1)\"\n  - \"(approached nobody)\"\n", 6, "goals[1]"},
        BadCase{"NavigationKey", "navigation:\n  planner: {plugin: teleport}\n", 5, "teleport"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(MissionYaml, MissingFilesAndSections) {
  auto [line, what] = error_of("scenario: nowhere.yaml\n");
  EXPECT_EQ(line, 1) << what;
  EXPECT_NE(what.find("file not found"), std::string::npos) << what;
  std::tie(line, what) = error_of("domain: ../../domains/social_nav.pddl\n");
  EXPECT_NE(what.find("missing key 'scenario'"), std::string::npos) << what;
  std::tie(line, what) = error_of("scenario: ../house.yaml\ndomain: ../../domains/social_nav.pddl\n");
  EXPECT_EQ(line, 2) << what;
  EXPECT_NE(what.find("give both 'domain' and 'problem'"), std::string::npos) << what;
  std::tie(line, what) = error_of("scenario: [1, 2]\n");
  EXPECT_EQ(line, 1) << what;
  std::tie(line, what) = error_of("scenario: ../house.yaml\nname: [\n");
  EXPECT_GT(line, 0) << what;  // YAML syntax error with its position
}

TEST(MissionYaml, ProfilesInlineOverride) {
  const auto spec = parse(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
                          "profiles:\n  cooking: {sigma_side: 1.25}\n");
  ASSERT_NE(spec.profiles.find("cooking"), nullptr);
  EXPECT_DOUBLE_EQ(spec.profiles.get("cooking").sigma_side, 1.25);
  EXPECT_NE(spec.profiles.find("approaching"), nullptr);  // built-ins kept
}

TEST(MissionYaml, RulerProfilesPerCondition) {
  const auto spec = parse(std::string(kHeader) + "bindings: {living_room: {waypoint: home}}\n" +
                          "metrics:\n  ruler_profiles: {default: default, concentric: standing}\n");
  ASSERT_EQ(spec.ruler_profiles.size(), 2u);
  EXPECT_EQ(spec.ruler_profiles.at(proxnav::mission::Condition::kDefault), "default");
  EXPECT_EQ(spec.ruler_profiles.at(proxnav::mission::Condition::kConcentric), "standing");
  EXPECT_EQ(spec.ruler_profiles.count(proxnav::mission::Condition::kProposed), 0u);
}

TEST(MissionYaml, AliasesCannotMultiplyTheWork) {
  // Fuzzing regression: 401 events starting one 5000-waypoint route through a YAML alias.
  const auto path = proxnav::testing::source_dir() / "test/fuzz/corpus/fuzz_mission_yaml/regress_alias_route_bomb.yaml";
  const auto [line, what] = error_of(proxnav::testing::read_text(path));
  EXPECT_EQ(what, "m.yaml:5:50: events[30].start_route.waypoints: too many list items for the file's size (more "
                  "than 151790 in a file of 51790 bytes; an alias counts at every use)");
}

}  // namespace
}  // namespace proxnav::io
