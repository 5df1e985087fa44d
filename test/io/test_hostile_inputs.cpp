// Hostile inputs: for every file kind proxnav reads, the message the user sees for a truncated
// file, wrong types, huge numbers, NaN/inf, missing keys, unknown elements, deep nesting, an empty
// file and (where the format has them) alias or count bombs. Each must be a LoadError located at
// file:line:col (or a key path), never a crash, a hang or an allocation of the claimed size.
// The README's hostile-input table is built from these assertions.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>
#include <string>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/costmap_render.hpp"
#include "proxnav/io/csv.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/nav2_params.hpp"
#include "proxnav/io/navigation_yaml.hpp"
#include "proxnav/io/pedsim_xml.hpp"
#include "proxnav/io/profile_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/io/walls_yaml.hpp"
#include "proxnav/pddl/plan.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::io {
namespace {

namespace fs = std::filesystem;
using proxnav::testing::source_dir;

std::string what_of(const std::function<void()>& load) {
  try {
    load();
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// ---- PDDL ---------------------------------------------------------------------------------------

std::string domain_error(const std::string& text) {
  return what_of([&] { (void)pddl::parse_domain(text, "d.pddl"); });
}

TEST(HostileInputs, PddlDomain) {
  EXPECT_EQ(domain_error(""), "d.pddl:1:1: expected (define (domain NAME) ...), found end of file");
  EXPECT_EQ(domain_error("(define (domain d)\n  (:predicates (p)"),
            "d.pddl:2:19: unexpected end of file: expected ')' to close the '(' opened at line 2, column 3");
  EXPECT_EQ(domain_error("(define (domain (d)))"), "d.pddl:1:9: expected (domain NAME), found '(domain (d))'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p ?x - robot)))"),
            "d.pddl:1:41: unknown type 'robot'");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters ()\n"
                         " :duration (= ?duration 1e999) :effect (at end (p))))"),
            "d.pddl:3:25: expected a finite duration, found 1e999");
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters ()\n"
                         " :duration (= ?duration nan) :effect (at end (p))))"),
            "d.pddl:3:25: expected a number, got 'nan'");  // nan is a name, not a number
  EXPECT_EQ(domain_error("(define (domain d) (:predicates (p))\n(:durative-action a :parameters () :effect (at end (p))))"),
            "d.pddl:2:1: durative action 'a' has no :duration");
  EXPECT_EQ(domain_error("(define (domain d) (:axioms (p)))"),
            "d.pddl:1:20: expected :requirements, :types, :constants, :predicates, :functions, :action or "
            ":durative-action, found ':axioms'");
  EXPECT_EQ(domain_error("(define (domain d) (:requirements :teleport))"),
            "d.pddl:1:35: unknown requirement ':teleport'");
  EXPECT_EQ(domain_error(repeat("(", 100000)), "d.pddl:1:201: nesting deeper than 200 levels");
  // A 100000-level type chain: rejected before the subtype checks walk it (they would take hours).
  std::string chain = "(define (domain d) (:types";
  for (int i = 0; i < 100000; ++i) chain += " t" + std::to_string(i) + " - t" + std::to_string(i + 1);
  EXPECT_EQ(domain_error(chain + "))"), "d.pddl:1:20: type hierarchy deeper than 100 levels at 't1'");
  EXPECT_EQ(domain_error("(define (domain d) (:types a - b b - a))"),
            "d.pddl:1:20: cyclic type hierarchy involving 'b'");
}

const pddl::Domain& tiny_domain() {
  static const pddl::Domain d = pddl::parse_domain(
      "(define (domain d) (:requirements :typing :action-costs) (:types robot place)\n"
      " (:predicates (at ?r - robot ?p - place)) (:functions (total-cost)))",
      "d.pddl");
  return d;
}

std::string problem_error(const std::string& text) {
  return what_of([&] { (void)pddl::parse_problem(tiny_domain(), text, "p.pddl"); });
}

TEST(HostileInputs, PddlProblem) {
  const std::string head = "(define (problem p) (:domain d) (:objects r1 - robot a - place)\n";
  EXPECT_EQ(problem_error(""), "p.pddl:1:1: expected (define (problem NAME) ...), found end of file");
  EXPECT_EQ(problem_error(head + "(:init (at r1 a)"),
            "p.pddl:2:17: unexpected end of file: expected ')' to close the '(' opened at line 2, column 1");
  EXPECT_EQ(problem_error(head + "(:init (at a r1)) (:goal (at r1 a)))"),
            "p.pddl:2:12: object 'a' of type place does not fit argument 1 of 'at' (type robot)");
  EXPECT_EQ(problem_error(head + "(:init (= (total-cost) 1e999)) (:goal (at r1 a)))"),
            "p.pddl:2:24: expected a finite number");
  EXPECT_EQ(problem_error(head + "(:init (= (total-cost) nan)) (:goal (at r1 a)))"),
            "p.pddl:2:24: expected a number, got 'nan'");
  EXPECT_EQ(problem_error(head + "(:init (at r1 a)))"), "p.pddl:1:1: problem has no (:goal ...) section");
  EXPECT_EQ(problem_error(head + "(:init (at r1 b)) (:goal (at r1 a)))"), "p.pddl:2:15: unknown object 'b'");
  EXPECT_EQ(problem_error(head + "(:situation) (:goal (at r1 a)))"),
            "p.pddl:2:1: expected :domain, :requirements, :objects, :init, :goal or :metric, found ':situation'");
  EXPECT_EQ(problem_error(head + "(:goal " + repeat("(and ", 300) + ")))"),
            "p.pddl:2:998: nesting deeper than 200 levels");
}

std::string plan_error(const std::string& text) {
  return what_of([&] { (void)pddl::parse_plan_text(text, "plan.txt"); });
}

TEST(HostileInputs, PddlPlan) {
  EXPECT_TRUE(pddl::parse_plan_text("", "plan.txt").empty());  // empty: no steps (validate reports the goal)
  EXPECT_EQ(plan_error("0.000: (approach r1 p1"), "plan.txt:1:23: expected ')' to close the action");
  EXPECT_EQ(plan_error("soon: (approach r1 p1)"), "plan.txt:1:1: expected '(' or a start time such as '0.000:'");
  EXPECT_EQ(plan_error("0.000: (approach r1 p1) [five]"), "plan.txt:1:26: expected a duration number, got 'five'");
  EXPECT_EQ(plan_error("1e999: (approach r1 p1)"), "plan.txt:1:1: expected a finite start time");
  EXPECT_EQ(plan_error("0.0: (approach r1 p1) [nan]"), "plan.txt:1:24: expected a duration number, got 'nan'");
  EXPECT_EQ(plan_error("0.0: (approach r1 p1) [5] extra"), "plan.txt:1:27: expected end of line");
  EXPECT_EQ(plan_error("((approach r1 p1))"), "plan.txt:1:2: expected an object name, found '('");
}

// ---- scenario YAML and PedSim XML ---------------------------------------------------------------

std::string scenario_error(const std::string& text) {
  return what_of([&] { (void)parse_scenario_yaml(text, "s.yaml", source_dir() / "scenarios"); });
}

TEST(HostileInputs, ScenarioYaml) {
  EXPECT_EQ(scenario_error(""), "s.yaml: a scenario is a mapping (name, map, walls, robot, people, ...)");
  EXPECT_EQ(scenario_error("robot: {start: [0, 0, 0]\nwalls: [[0, 0, 1, 0]]\n"),
            "s.yaml:2:1: YAML syntax error: end of map flow not found");
  EXPECT_EQ(scenario_error("robot: {start: [0, zero, 0]}\n"), "s.yaml:1:20: robot.start[1]: expected a number, got 'zero'");
  EXPECT_EQ(scenario_error("robot: {radius: 1e999}\n"), "s.yaml:1:17: robot.radius: expected a number, got '1e999'");
  EXPECT_EQ(scenario_error("robot: {radius: .nan}\n"), "s.yaml:1:17: robot.radius: expected a finite number");
  EXPECT_EQ(scenario_error("laser: {beams: 4294967297}\n"), "s.yaml:1:16: laser.beams: expected an integer in 1..100000");
  EXPECT_EQ(scenario_error("people:\n  - {pose: [1, 1]}\n"), "s.yaml:2:5: people[0]: missing key 'id'");
  EXPECT_EQ(scenario_error("robt: {radius: 0.3}\n"),
            "s.yaml:1:1: robt: unknown key (expected one of: name, description, map, walls, boxes, robot, laser, "
            "rates, social_force, waypoints, regions, people, costmap)");
  EXPECT_EQ(scenario_error("walls: " + repeat("[", 5000) + repeat("]", 5000) + "\n"),
            "s.yaml:1:10008: YAML nested too deeply (500 levels)");
  // Alias bombs (one long route named by every person): test_scenario_yaml.cpp, AliasesCannotMultiplyTheWork.
}

std::string pedsim_error(const std::string& text) {
  return what_of([&] { (void)parse_pedsim_xml(text, "t.xml", 1); });
}

TEST(HostileInputs, PedsimXml) {
  EXPECT_EQ(pedsim_error(""), "t.xml:1:1: malformed XML: No document element found");
  EXPECT_EQ(pedsim_error("<scenario>\n  <agent x=\"1\""), "t.xml:2:14: malformed XML: Error parsing start element tag");
  EXPECT_EQ(pedsim_error("<scenario><waypoint id=\"w\" x=\"one\" y=\"0\"/></scenario>"),
            "t.xml:1:11: <waypoint>: attribute 'x': expected a finite number, got 'one'");
  EXPECT_EQ(pedsim_error("<scenario><waypoint id=\"w\" x=\"1e999\" y=\"0\"/></scenario>"),
            "t.xml:1:11: <waypoint>: attribute 'x': expected a finite number, got '1e999'");
  EXPECT_EQ(pedsim_error("<scenario><obstacle x1=\"nan\" y1=\"0\" x2=\"1\" y2=\"0\"/></scenario>"),
            "t.xml:1:11: <obstacle>: attribute 'x1': expected a finite number, got 'nan'");
  EXPECT_EQ(pedsim_error("<scenario><agent x=\"0\" y=\"0\" n=\"1e18\"/></scenario>"),
            "t.xml:1:11: <agent>: too many agents (at most 10000)");
  EXPECT_EQ(pedsim_error("<scenario><obstacle x1=\"0\" y1=\"0\" x2=\"1\"/></scenario>"),
            "t.xml:1:11: <obstacle>: missing attribute 'y2'");
  EXPECT_EQ(pedsim_error("<world/>"), "t.xml:1:1: <world>: expected the root element <scenario> (or <welcome>)");
  // pugixml takes both; XML does not (the first x1 won without a word).
  EXPECT_EQ(pedsim_error("<scenario>\n  <obstacle x1=\"-5\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\"/>\n</scenario>"),
            "t.xml:2:3: <obstacle>: attribute 'x1' given twice on <obstacle>");
  EXPECT_EQ(pedsim_error("<scenario/>\n<scenario/>\n"),
            "t.xml:2:1: <scenario>: a second root element <scenario> (an XML file has one root)");
  // Unknown elements are listed, never silently dropped (the outermost one; the known elements
  // inside are read, as pedsim_ros's stream reader reads them); deep nesting is walked without
  // recursion.
  const Scenario s = parse_pedsim_xml("<scenario>\n<queue id=\"q\"/>\n" + repeat("<a>", 100000) +
                                          repeat("</a>", 100000) + "</scenario>",
                                      "t.xml", 1);
  EXPECT_EQ(s.unsupported, (std::vector<std::string>{"queue q", "a (line 3)"}));
  // One agent group of 10000 copying a 1000-waypoint route: 10^7 route entries.
  std::string routes = "<scenario><waypoint id=\"w\" x=\"0\" y=\"0\"/>\n<agent x=\"0\" y=\"0\" n=\"10000\">" +
                       repeat("<addwaypoint id=\"w\"/>", 1000) + "</agent></scenario>";
  EXPECT_EQ(pedsim_error(routes), "t.xml:2:1: <agent>: routes too long in all (agents x waypoints above 2000000)");
}

// ---- mission YAML -------------------------------------------------------------------------------

std::string mission_error(const std::string& text) {
  return what_of([&] { (void)parse_mission_yaml(text, "m.yaml", source_dir() / "scenarios/missions"); });
}

constexpr const char* kMission =
    "scenario: ../house.yaml\n"
    "domain: ../../domains/social_nav.pddl\n"
    "problem: ../../domains/problems/mission_approach_and_return.pddl\n";

TEST(HostileInputs, MissionYaml) {
  EXPECT_EQ(mission_error(""), "m.yaml: a mission is a mapping (name, scenario, domain, problem, ...)");
  EXPECT_EQ(mission_error(std::string(kMission) + "limits: {max_time_s: 30"),
            "m.yaml:4:1: YAML syntax error: end of map flow not found");
  EXPECT_EQ(mission_error(std::string(kMission) + "limits: {max_replans: [1]}\n"),
            "m.yaml:4:23: limits.max_replans: expected a number");
  EXPECT_EQ(mission_error(std::string(kMission) + "limits: {max_time_s: 1e999}\n"),
            "m.yaml:4:22: limits.max_time_s: expected a number, got '1e999'");
  EXPECT_EQ(mission_error(std::string(kMission) + "limits: {max_time_s: .inf}\n"),
            "m.yaml:4:22: limits.max_time_s: expected a finite number");
  EXPECT_EQ(mission_error(std::string(kMission) + "limits: {max_replans: 1e12}\n"),
            "m.yaml:4:23: limits.max_replans: expected an integer in 0..1000");
  EXPECT_EQ(mission_error("scenario: ../house.yaml\n"),
            "m.yaml:1:1: missing keys 'domain' and 'problem' (the PDDL task of the mission)");
  EXPECT_EQ(mission_error(std::string(kMission) + "event: []\n"),
            "m.yaml:4:1: event: unknown key (expected one of: name, description, scenario, domain, problem, goals, "
            "bindings, condition, profiles, navigation, actions, metrics, events, limits)");
  EXPECT_EQ(mission_error(std::string(kMission) + "events: " + repeat("[", 5000) + repeat("]", 5000) + "\n"),
            "m.yaml:4:10009: YAML nested too deeply (500 levels)");
  // Alias bombs (one long route started by every event): test_mission_yaml.cpp, AliasesCannotMultiplyTheWork.
}

// ---- map_server YAML + image --------------------------------------------------------------------

std::string map_error(const std::string& yaml, const std::string& image) {
  return what_of([&] { (void)parse_map_server(yaml, "map.yaml", image, "maps"); });
}

constexpr const char* kMapYaml = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
const std::string kPgm = "P2\n2 1\n255\n0 255\n";

TEST(HostileInputs, MapServer) {
  EXPECT_EQ(map_error("", kPgm), "map.yaml: expected a mapping with keys image, resolution, origin, ...");
  EXPECT_EQ(map_error(kMapYaml, ""), "maps/m.pgm:1:1: unsupported image format: expected a PGM (P5 or P2) or PNG file");
  EXPECT_EQ(map_error("image: m.pgm\nresolution: [0.05\n", kPgm).substr(0, 11), "map.yaml:3:");
  EXPECT_EQ(map_error(kMapYaml, "P5\n4 2\n255\nabc"),
            "maps/m.pgm: truncated PGM pixel data: expected 8 bytes from byte offset 11, found 3");
  EXPECT_EQ(map_error(kMapYaml, "P2\n20000 5000\n255\n0 0 0\n"),
            "maps/m.pgm: truncated PGM pixel data: 100000000 pixel values need at least 200000000 bytes from "
            "byte offset 17, found 7");
  EXPECT_EQ(map_error("image: m.pgm\nresolution: fine\norigin: [0, 0, 0]\n", kPgm),
            "map.yaml:2:13: 'resolution': expected a number, found 'fine'");
  EXPECT_EQ(map_error(kMapYaml, "P5\n100000 100000\n255\n"),
            "maps/m.pgm:2:1: image width out of range: expected 1..20000, found 100000");
  EXPECT_EQ(map_error(kMapYaml, "P5\n99999999999999999999 1\n255\n"),
            "maps/m.pgm:2:1: image width out of range: expected 1..20000, found 99999999999999999999");
  EXPECT_EQ(map_error(kMapYaml, "P5\n20000 20000\n255\n"),
            "maps/m.pgm:2:7: image 20000x20000 exceeds the size limit (20000 per side, 100000000 cells)");
  EXPECT_EQ(map_error(kMapYaml, "P5\n2 1\n0\n\x01\x01"),
            "maps/m.pgm:3:1: maximum grey value out of range: expected 1..65535, found 0");
  EXPECT_EQ(map_error("image: m.pgm\nresolution: .nan\norigin: [0, 0, 0]\n", kPgm),
            "map.yaml:2:13: 'resolution': expected a finite number");
  EXPECT_EQ(map_error("image: m.pgm\nresolution: 0.05\norigin: [0, 0, -.inf]\n", kPgm),
            "map.yaml:3:16: 'origin[2]': expected a finite number");
  EXPECT_EQ(map_error("image: m.pgm\nresolution: 0.05\n", kPgm), "map.yaml: origin: missing required key [x, y, yaw]");
  EXPECT_EQ(map_error(std::string(kMapYaml) + "colour: red\n", kPgm),
            "map.yaml:4:1: unknown key 'colour' (expected image, resolution, origin, negate, occupied_thresh, "
            "free_thresh, mode)");
  EXPECT_EQ(map_error("image: " + repeat("[", 5000) + repeat("]", 5000) + "\n", kPgm),
            "map.yaml:1:10008: YAML nested too deeply (500 levels)");
  EXPECT_EQ(map_error(kMapYaml, std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16)).substr(0, 23), "maps/m.pgm: invalid PNG");
}

// The smaller YAML files go through the same parser front end: deep nesting and syntax errors
// read the same everywhere.
TEST(HostileInputs, EveryYamlLoaderReportsDeepNestingAndSyntaxAlike) {
  const std::string deep = "a: " + repeat("[", 5000) + repeat("]", 5000) + "\n";
  const std::string nested = "f.yaml:1:10004: YAML nested too deeply (500 levels)";
  EXPECT_EQ(what_of([&] { parse_walls(deep, "f.yaml"); }), nested);
  EXPECT_EQ(what_of([&] { parse_profiles_text(deep, "f.yaml"); }), nested);
  EXPECT_EQ(what_of([&] { parse_navigator_params_text(deep, "f.yaml", ""); }), nested);
  EXPECT_EQ(what_of([&] { parse_nav2_social_text(deep, "f.yaml", ""); }), nested);
  const std::string open_map = "a: {b: 1\nc: 2\n";
  const std::string syntax = "f.yaml:2:2: YAML syntax error: end of map flow not found";
  EXPECT_EQ(what_of([&] { parse_walls(open_map, "f.yaml"); }), syntax);
  EXPECT_EQ(what_of([&] { parse_profiles_text(open_map, "f.yaml"); }), syntax);
  EXPECT_EQ(what_of([&] { parse_navigator_params_text(open_map, "f.yaml", ""); }), syntax);
  EXPECT_EQ(what_of([&] { parse_nav2_social_text(open_map, "f.yaml", ""); }), syntax);
}

// yaml-cpp keeps both of two equal keys and a lookup finds the first (the map loader took the
// last): every YAML loader now refuses the second, at its line and column.
TEST(HostileInputs, EveryYamlLoaderRefusesADuplicateKey) {
  EXPECT_EQ(what_of([&] { parse_walls("resolution: 0.05\nsize: [4, 4]\nsize: [40, 40]\n", "f.yaml"); }),
            "f.yaml:3:1: duplicate key 'size' (first at line 2; a key may appear once in a mapping)");
  EXPECT_EQ(what_of([&] {
              parse_profiles_text("profiles:\n  cooking: {sigma_side: 1}\n  cooking: {sigma_side: 2}\n", "f.yaml");
            }),
            "f.yaml:3:3: duplicate key 'cooking' (first at line 2; a key may appear once in a mapping)");
  EXPECT_EQ(what_of([&] {
              (void)parse_map_server("image: a.pgm\nresolution: 0.05\nresolution: 5\norigin: [0, 0, 0]\n", "m.yaml", "");
            }),
            "m.yaml:3:1: duplicate key 'resolution' (first at line 2; a key may appear once in a mapping)");
  const std::string mission = "scenario: ../house.yaml\ncondition: proposed\nlimits: {max_time_s: 5, max_time_s: 9}\n";
  EXPECT_EQ(what_of([&] { (void)parse_mission_yaml(mission, "m.yaml", source_dir() / "scenarios" / "missions"); }),
            "m.yaml:3:25: duplicate key 'max_time_s' (first at line 3; a key may appear once in a mapping)");
  // Keys inside a list's mappings too; equal keys in different mappings are fine.
  const std::string people = "people:\n  - {id: a, pose: [0, 0, 0]}\n  - {id: b, pose: [1, 0, 0], id: c}\n";
  EXPECT_EQ(what_of([&] { (void)parse_scenario_yaml(people, "s.yaml", source_dir()); }),
            "s.yaml:3:30: duplicate key 'id' (first at line 3; a key may appear once in a mapping)");
}

// yaml-cpp read a NUL as the start of an escape ("unknown escape character: y"); every YAML loader
// now names the control byte at its line and column. Tabs and CRLF line ends stay allowed.
TEST(HostileInputs, EveryYamlLoaderNamesAControlByte) {
  const std::string because = " (YAML text holds no control characters but tab and line breaks)";
  EXPECT_EQ(what_of([&] { parse_walls(std::string("resolution: 0.05\nsize: [4\0, 4]\n", 28), "f.yaml"); }),
            "f.yaml:2:9: control byte 0x00" + because);
  EXPECT_EQ(what_of([&] { parse_profiles_text("profiles:\n  cooking: {sigma_side: 1\x1b}\n", "f.yaml"); }),
            "f.yaml:2:26: control byte 0x1b" + because);
  EXPECT_EQ(what_of([&] { (void)parse_map_server("image: a.pgm\x7f\n", "m.yaml", ""); }),
            "m.yaml:1:13: control byte 0x7f" + because);
  EXPECT_EQ(what_of([&] { parse_walls("resolution: 0.05\r\norigin: [0, 0]\r\nsize:\t[4, 4]\r\n", "f.yaml"); }),
            "no error");
}

// Nine levels of mappings, each naming the one below ten times through an alias: 862 bytes that
// name 10^9 mappings. The Nav2 search for the social block visits each aliased mapping once, so
// it answers at once; a block after the bomb is found.
TEST(HostileInputs, Nav2ParamsMappingAliasBomb) {
  std::ostringstream bomb;
  bomb << "l0: &l0 {a: 1, b: 2, c: 3, d: 4, e: 5, f: 6, g: 7, h: 8, i: 9, j: 10}\n";
  for (int i = 1; i <= 8; ++i) {
    bomb << 'l' << i << ": &l" << i << " {";
    for (int k = 0; k < 10; ++k) bomb << (k ? ", k" : "k") << k << ": *l" << i - 1;
    bomb << "}\n";
  }
  const std::string text = bomb.str();
  EXPECT_EQ(text.size(), 862u);
  EXPECT_EQ(what_of([&] { parse_nav2_social_text(text, "p.yaml"); }),
            "p.yaml: no social layer block found (no mapping has 'action_names')");
  const auto found = parse_nav2_social_text(text + "social: {action_names: [approaching]}\n", "p.yaml");
  EXPECT_EQ(found.key_path, "social");
}

// Nodes built in code have no source position, so repeats of one node cannot be told apart: the
// search gives up after 20 000 mappings. Six levels, each naming the one below ten times: 10^6.
TEST(HostileInputs, Nav2ParamsSearchBudgetForNodesBuiltInCode) {
  YAML::Node level(YAML::NodeType::Map);
  level["a"] = 1;
  for (int i = 1; i <= 6; ++i) {
    YAML::Node up(YAML::NodeType::Map);
    for (char k = '0'; k <= '9'; ++k) up[std::string{'k', k}] = level;
    level = up;
  }
  EXPECT_EQ(what_of([&] { parse_nav2_social(level, "p.yaml", ""); }),
            "p.yaml: no social layer block found in the first 20000 mappings (aliases repeating parts of "
            "the file?); name it with --key");
}

// Every loader reads its file through read_file_limited: a device that never ends (/dev/zero, or
// a pipe that keeps writing) stops at the loader's limit with a message, and a directory is named
// as one. Before, the scenario, walls, profile, params and render loaders read until memory ran out.
TEST(HostileInputs, EveryLoaderStopsAtItsLimitOnAnEndlessFile) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  const fs::path z = "/dev/zero";
  EXPECT_EQ(what_of([&] { load_scenario(z); }), "/dev/zero: file larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_mission(z); }), "/dev/zero: file larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_walls(z); }), "/dev/zero: walls file larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_profiles(z); }), "/dev/zero: profile file larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_nav2_social(z); }), "/dev/zero: params file larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_render_config(z); }), "/dev/zero: render config larger than 16 MiB");
  EXPECT_EQ(what_of([&] { load_map_server_file(z); }), "/dev/zero: map YAML file larger than 1 MiB");
  EXPECT_EQ(what_of([&] { pddl::read_domain_file("/dev/zero"); }), "/dev/zero: file larger than 16 MiB");
  const fs::path dir = source_dir() / "scenarios";
  EXPECT_EQ(what_of([&] { load_scenario(dir); }), dir.string() + ": cannot open file: it is a directory");
  EXPECT_EQ(what_of([&] { pddl::read_domain_file(dir.string()); }),
            dir.string() + ": cannot open file: it is a directory");
  EXPECT_EQ(what_of([&] { read_csv(dir); }), dir.string() + ": cannot open file: it is a directory");
}

}  // namespace
}  // namespace proxnav::io
