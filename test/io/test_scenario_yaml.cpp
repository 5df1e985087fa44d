#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/proxemics/social_layer.hpp"
#include "proxnav/simulation/world.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;
namespace sim = proxnav::simulation;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_scenario_yaml(yaml, "s.yaml", proxnav::testing::source_dir());
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ScenarioYaml, SmallFileLoadsEverything) {
  const Scenario s = load_scenario(proxnav::testing::source_dir() / "test/data/scenarios/small.yaml");
  EXPECT_EQ(s.name, "small");
  EXPECT_FALSE(s.map_yaml);
  EXPECT_FALSE(s.costmap);
  ASSERT_EQ(s.world.walls.size(), 6u);  // 2 segments + 4 box edges
  EXPECT_DOUBLE_EQ(s.world.walls[2].a.x(), 4.0);
  EXPECT_DOUBLE_EQ(s.world.walls[2].b.x(), 5.0);
  EXPECT_TRUE(s.world.robot.start_given);
  EXPECT_DOUBLE_EQ(s.world.robot.start.yaw, 0.5);
  EXPECT_DOUBLE_EQ(s.world.robot.max_v_mps, 0.4);
  EXPECT_DOUBLE_EQ(s.world.robot.radius_m, 0.22);
  EXPECT_EQ(s.world.laser.beams, 180);
  EXPECT_DOUBLE_EQ(s.world.laser.range_max_m, 5.0);
  EXPECT_DOUBLE_EQ(s.world.rates.costmap_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.world.rates.sim_hz, 20.0);
  ASSERT_EQ(s.world.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.world.waypoints[0].radius_m, 0.3);
  EXPECT_DOUBLE_EQ(s.world.waypoints[1].radius_m, 0.5);
  ASSERT_EQ(s.world.regions.size(), 2u);
  EXPECT_FALSE(s.world.regions[0].heading_known);
  EXPECT_EQ(s.world.regions[1].polygon.size(), 3u);
  ASSERT_EQ(s.world.people.size(), 4u);
  const auto& w1 = s.world.people[1];
  EXPECT_EQ(w1.type, sim::PersonType::kChild);
  EXPECT_EQ(w1.behaviour.kind, sim::BehaviourKind::kWalking);
  EXPECT_EQ(w1.behaviour.route.waypoints, (std::vector<std::string>{"b", "a"}));
  EXPECT_FALSE(w1.behaviour.route.cycle);
  EXPECT_DOUBLE_EQ(*w1.behaviour.speed_mps, 0.8);
  EXPECT_EQ(s.world.people[2].behaviour.kind, sim::BehaviourKind::kRotating);
  EXPECT_DOUBLE_EQ(s.world.people[2].behaviour.rate_radps, 0.3);
  EXPECT_EQ(s.world.people[3].behaviour.script.size(), 2u);
  // It runs.
  sim::World w(s.world, 3);
  for (int i = 0; i < 20; ++i) w.step(0.05, {0.1, 0.0});
  EXPECT_NEAR(w.person("s1")->pose.y, 1.2, 1e-9);
}

TEST(ScenarioYaml, ErrorsAreLocated) {
  EXPECT_EQ(error_of("name: x\nrobot:\n  radius: 0.2\n  max_vel: 1\n"),
            "s.yaml:4:3: robot.max_vel: unknown key (expected one of: start, radius, max_v, "
            "max_reverse, max_w, acc_v, acc_w)");
  EXPECT_EQ(error_of("peple: []\n"),
            "s.yaml:1:1: peple: unknown key (expected one of: name, description, map, walls, boxes, "
            "robot, laser, rates, social_force, waypoints, regions, people, costmap)");
  EXPECT_EQ(error_of("robot:\n  radius: -1\n"), "s.yaml:2:11: robot.radius: expected a radius > 0 and <= 5 [m]");
  EXPECT_EQ(error_of("robot:\n  radius: .nan\n"), "s.yaml:2:11: robot.radius: expected a finite number");
  EXPECT_EQ(error_of("robot: {start: [1]}\n"),
            "s.yaml:1:16: robot.start: expected a list of 2 to 3 numbers");
  EXPECT_EQ(error_of("people:\n  - {id: a, pose: [0, 0], behaviour: walking, route: [nowhere]}\n"),
            "s.yaml:2:55: people[0].route[0]: unknown waypoint 'nowhere'");
  EXPECT_EQ(error_of("people:\n  - {id: a, pose: [0, 0], heading: 1}\n"),
            "s.yaml:2:36: people[0].heading: not used by behaviour 'standing'");
  EXPECT_EQ(error_of("people:\n  - {id: a, pose: [0, 0]}\n  - {id: a, pose: [1, 0]}\n"),
            "s.yaml:3:10: people[1].id: duplicate person id 'a'");
  EXPECT_EQ(error_of("people:\n  - {id: a, pose: [0, 0], behaviour: dancing}\n"),
            "s.yaml:2:38: people[0].behaviour: expected standing, rotating, walking or scripted, got 'dancing'");
  EXPECT_EQ(error_of("laser: {beams: 1e9}\n"),
            "s.yaml:1:16: laser.beams: expected an integer in 1..100000");
  EXPECT_EQ(error_of("map: nowhere/map.yaml\n"),
            "s.yaml:1:6: map: file not found: " + (proxnav::testing::source_dir() / "nowhere/map.yaml").string());
  EXPECT_EQ(error_of("map: scenarios\n"),
            "s.yaml:1:6: map: expected a file, found a directory: " + (proxnav::testing::source_dir() / "scenarios").string());
  EXPECT_EQ(error_of("robot: [1, 2\n").substr(0, 9), "s.yaml:2:");  // YAML syntax error, located
  EXPECT_EQ(error_of("regions:\n  - {id: r, activity: bathroom}\n"),
            "s.yaml:2:5: regions[0]: give exactly one of 'box' or 'polygon'");
  // A value left empty is placed just after its key's ':', not at the next token (yaml-cpp
  // marks the null there: the next line's key, or past a comment and a blank line).
  EXPECT_EQ(error_of("robot:\n  radius:\n  max_v: 0.3\n"), "s.yaml:2:10: robot.radius: expected a number");
  EXPECT_EQ(error_of("robot:\n  radius:   # none\n\n  max_v: 0.3\n"), "s.yaml:2:10: robot.radius: expected a number");
  EXPECT_EQ(error_of("robot: {max_v: , radius: 0.2}\n"), "s.yaml:1:15: robot.max_v: expected a number");
  EXPECT_EQ(error_of("robot:\n  radius:\n"), "s.yaml:2:10: robot.radius: expected a number");  // at the end
  EXPECT_EQ(error_of("robot:\n  radius: ~\n"), "s.yaml:2:11: robot.radius: expected a number");  // explicit null
  // A byte-order mark takes no column: line 1 is placed as without it (it was 3 columns off).
  EXPECT_EQ(error_of("\xEF\xBB\xBFrobot: {max_v: , radius: 0.2}\n"), "s.yaml:1:15: robot.max_v: expected a number");
  EXPECT_EQ(error_of("\xEF\xBB\xBFname:\nrobot: {radius: 0.2}\n"), error_of("name:\nrobot: {radius: 0.2}\n"));
  EXPECT_EQ(error_of("name:\nrobot: {radius: 0.2}\n").substr(0, 11), "s.yaml:1:6:");
}

// Values that loaded and then broke the run without a word (a hostile-input audit): a robot that
// cannot move or turn, a walker fast enough to step through walls (the world stopped her dead
// every tick), a social layer that draws nothing.
TEST(ScenarioYaml, ValuesThatSilentlyBrokeTheRunAreRefused) {
  EXPECT_EQ(error_of("robot: {max_v: 0}\n"), "s.yaml:1:16: robot.max_v: expected a number > 0");
  EXPECT_EQ(error_of("robot: {max_w: 0}\n"), "s.yaml:1:16: robot.max_w: expected a number > 0");
  EXPECT_EQ(error_of("waypoints: [{id: a, x: 0, y: 0}]\n"
                     "people:\n  - {id: w, pose: [0, 0], behaviour: walking, route: [a], speed: 1e6}\n"),
            "s.yaml:3:66: people[0].speed: expected a speed > 0 and <= 10 [m/s]");
  EXPECT_EQ(error_of("social_force: {speed_max: 20}\n"),
            "s.yaml:1:27: social_force.speed_max: expected a speed > 0 and <= 10 [m/s]");
  // A step of 1e-9 s asked for 5e7 substeps a tick (never finished); 1e-12 overflowed the count
  // to one coarse 0.05 s step.
  EXPECT_EQ(error_of("social_force: {step: 1e-9}\n"),
            "s.yaml:1:22: social_force.step: expected a step >= 0.001 s (at most 50 substeps per 0.05 s tick)");
  EXPECT_EQ(error_of("social_force: {step: 0.001}\n"), "no error");
  // A wall from -1e308 to 1e308 loaded, and the robot drove through it (infinite length, NaN
  // direction); a box edge likewise.
  EXPECT_EQ(error_of("walls: {segments: [[-1e308, 2.5, 1e308, 2.5]]}\n"),
            "s.yaml:1:21: walls.segments[0][0]: expected a coordinate within ±1e9 m of the origin");
  EXPECT_EQ(error_of("boxes: [[0, 0, 1, 2e9]]\n"),
            "s.yaml:1:19: boxes[0][3]: expected a coordinate within ±1e9 m of the origin");
  // A second document was dropped without a word: its people were not in the run.
  EXPECT_EQ(error_of("robot: {start: [0, 0, 0]}\n---\npeople: [{id: p1, pose: [1, 1, 0]}]\n"),
            "s.yaml:2:1: a second YAML document (a scenario file holds one; the first would be read and this one "
            "ignored)");
  // Text after a flow collection that ends the document: yaml-cpp started empty documents there
  // for ever (a fuzzed walls file hung the loader).
  EXPECT_EQ(error_of("[5, 13], y in [-7, 0]\n"), "s.yaml:1:8: YAML syntax error: text after the end of the document");
  // A file that ends with `---` (or a null document) has nothing to ignore.
  EXPECT_EQ(error_of("robot: {start: [0, 0, 0]}\n---\n"), "no error");
  EXPECT_EQ(error_of("robot: {start: [0, 0, 0]}\n---\n~\n---\n"), "no error");
  EXPECT_EQ(error_of("costmap:\n  plugins: [social_layer]\n  social_layer: {plugin: social, cutoff: 300}\n"),
            "s.yaml:3:17: costmap.social_layer.cutoff: must be below amplitude (300 >= 254: no zone would be drawn)");
  EXPECT_EQ(error_of("costmap:\n  plugins: [social_layer]\n"
                     "  social_layer: {plugin: social, intimate_radius: 2, personal_radius: 1}\n"),
            "s.yaml:3:17: costmap.social_layer: personal_radius must be greater than intimate_radius");
  // A body of 1e300 m ran, printed a 60-digit clearance, then hung for minutes drawing its disc.
  EXPECT_EQ(error_of("robot: {radius: 1e300}\n"), "s.yaml:1:17: robot.radius: expected a radius > 0 and <= 5 [m]");
  EXPECT_EQ(error_of("people:\n  - {id: p, pose: [0, 0], radius: 6}\n"),
            "s.yaml:2:35: people[0].radius: expected a radius > 0 and <= 5 [m]");
  EXPECT_EQ(error_of("costmap:\n  plugins: [social_layer]\n  social_layer: {plugin: social, robot_radius: 60}\n"),
            "s.yaml:3:17: costmap.social_layer: radii at most 50 m");
  EXPECT_EQ(error_of("costmap:\n  plugins: [obstacle_layer]\n  obstacle_layer: {plugin: obstacle, robot_radius: 60}\n"),
            "s.yaml:3:52: costmap.obstacle_layer.robot_radius: at most 50 m");
}

// Without a map, a run rasterises the walls over everything the scenario places. A person at
// x = 1e9 made that map too large, and the run said "rasterise_walls: the walls span more than
// the map size limit", naming neither the file nor the person.
TEST(ScenarioYaml, KeepRobotOutIsMarkedGivenOnlyWhenTheFileSetsIt) {
  const auto load = [](const std::string& y) { return parse_scenario_yaml(y, "s.yaml", proxnav::testing::source_dir()); };
  const Scenario given = load("social_force: {keep_robot_out: 0.5}\n");
  EXPECT_DOUBLE_EQ(given.world.social_force.keep_robot_out_m, 0.5);
  EXPECT_TRUE(given.world.social_force.keep_robot_out_given);
  EXPECT_FALSE(load("social_force: {lambda: 2.0}\n").world.social_force.keep_robot_out_given);
  EXPECT_FALSE(load("name: x\n").world.social_force.keep_robot_out_given);
}

TEST(ScenarioYaml, AnElementBeyondTheWallsMapLimitIsNamed) {
  const std::string limit =
      " m: more than the map size limit (its walls are rasterised at 0.05 m/cell with a 1 m margin, at most 20000 "
      "cells a side and 100000000 in all: 998 m a side at most); a scenario with a map: has no such limit";
  const std::string walls = "walls: [[0, 0, 10, 0]]\nrobot: {start: [1, 1, 0]}\n";
  EXPECT_EQ(error_of(walls + "people:\n  - {id: a, pose: [2, 2]}\n  - {id: b, pose: [1e9, 0]}\n"),
            "s.yaml:5:19: people[1].pose: this person makes the scenario span 1e+09 x 2" + limit);
  EXPECT_EQ(error_of(walls + "waypoints: [{id: w, x: 0, y: -999}]\n"),
            "s.yaml:3:13: waypoints[0]: this waypoint makes the scenario span 10 x 1000" + limit);
  EXPECT_EQ(error_of("walls: [[0, 0, 0, 1e6]]\n"),
            "s.yaml:1:8: walls: these walls make the scenario span 0 x 1e+06" + limit);
  EXPECT_EQ(error_of("walls: [[0, 0, 10, 0]]\nrobot: {start: [600, 600, 0]}\n"),
            "s.yaml:2:16: robot.start: this robot start makes the scenario span 600 x 600" + limit);
  // With a map the walls are not rasterised, so there is no such limit; within it, it loads.
  EXPECT_EQ(error_of("map: scenarios/maps/house.yaml\npeople:\n  - {id: b, pose: [1e9, 0]}\n"), "no error");
  EXPECT_EQ(error_of(walls + "people:\n  - {id: b, pose: [900, 0]}\n"), "no error");
}

TEST(ScenarioYaml, OccupiedCellsBecomeBoxes) {
  costmap::Costmap2D m(6, 4, 1.0, -1.0, -2.0);
  // Two rows of the same run (one box 2x2) and one separate cell.
  m.set_cost(1, 0, 254);
  m.set_cost(2, 0, 254);
  m.set_cost(1, 1, 254);
  m.set_cost(2, 1, 254);
  m.set_cost(5, 3, 254);
  const auto segs = segments_from_occupied_cells(m);
  ASSERT_EQ(segs.size(), 8u);
  EXPECT_DOUBLE_EQ(segs[0].a.x(), 0.0);  // box x in [0, 2], y in [-2, 0]
  EXPECT_DOUBLE_EQ(segs[0].a.y(), -2.0);
  EXPECT_DOUBLE_EQ(segs[1].b.x(), 2.0);
  EXPECT_DOUBLE_EQ(segs[1].b.y(), 0.0);
  EXPECT_DOUBLE_EQ(segs[4].a.x(), 4.0);  // cell (5, 3): x in [4, 5], y in [1, 2]
  EXPECT_DOUBLE_EQ(segs[4].a.y(), 1.0);
}

TEST(ScenarioYaml, BundledHouseLoadsAndRuns) {
  const Scenario s = load_scenario(proxnav::testing::source_dir() / "scenarios/house.yaml");
  EXPECT_EQ(s.name, "house");
  ASSERT_TRUE(s.map_yaml);
  EXPECT_EQ(s.map_yaml->filename(), "house.yaml");
  ASSERT_TRUE(s.walls_file);
  EXPECT_EQ(s.world.walls.size(), 12u + 4u * 4u);  // walls + furniture box edges
  EXPECT_EQ(s.world.waypoints.size(), 14u);
  ASSERT_EQ(s.world.people.size(), 1u);
  EXPECT_EQ(s.world.people[0].id, "p1");
  sim::World w(s.world, 1);
  EXPECT_DOUBLE_EQ(w.robot().pose.x, -1.0);
  const auto scan = w.scan();
  EXPECT_NEAR(scan.ranges[180], 3.25, 1e-9);  // p1's disc, 3.5 m ahead minus 0.25
  EXPECT_NEAR(scan.ranges[90], 4.0, 1e-9);    // the y = -7 wall's centre line, straight down
  EXPECT_NEAR(scan.ranges[270], 3.0, 1e-9);   // the y = 0 wall
}

TEST(ScenarioYaml, MapOnlyScenarioDerivesWallsFromTheMap) {
  proxnav::testing::TempDir tmp;
  proxnav::testing::write_text(tmp / "s.yaml",
                               "map: " + (proxnav::testing::source_dir() / "scenarios/maps/house.yaml").string() +
                                   "\nrobot: {start: [-1, -3, 0]}\n");
  const Scenario s = load_scenario(tmp / "s.yaml");
  EXPECT_FALSE(s.walls_file);
  ASSERT_GT(s.world.walls.size(), 40u);
  EXPECT_EQ(s.world.walls.size() % 4, 0u);
  sim::World w(s.world, 1);
  const auto scan = w.scan();
  EXPECT_NEAR(scan.ranges[90], 3.95, 0.051);   // the 0.10 m thick y = -7 wall's inner face
  EXPECT_NEAR(scan.ranges[270], 2.95, 0.051);  // the y = 0 wall's lower face
}

TEST(ScenarioYaml, APlaceOffTheMapIsALocatedError) {
  // scenarios/maps/house.yaml: 400 x 300 cells of 0.05 m from (-6, -8), so x -6..14, y -8..7.
  proxnav::testing::TempDir tmp;
  const std::string map = (proxnav::testing::source_dir() / "scenarios/maps/house.yaml").string();
  auto error_in = [&](const std::string& body) {
    proxnav::testing::write_text(tmp / "s.yaml", "map: " + map + "\n" + body);
    return proxnav::testing::load_error_of([&] { load_scenario(tmp / "s.yaml"); });
  };
  const std::string where = (tmp / "s.yaml").string();
  // The map's edges to the nanometre (0.1 + 0.05 printed 0.15000000000000002).
  EXPECT_EQ(off_map_text(5, 5, costmap::Costmap2D(1, 1, 0.05, 0.1, 0.1)),
            "(5, 5) is off the map, which covers x 0.1..0.15, y 0.1..0.15 m");
  EXPECT_EQ(error_in("robot: {start: [14.5, -3, 0]}\n"),
            where + ":2:16: robot.start: (14.5, -3) is off the map, which covers x -6..14, y -8..7 m (" + map + ")");
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\nwaypoints:\n  - {id: a, x: 1, y: 1}\n  - {id: b, x: 1, y: -9}\n"),
            where + ":5:5: waypoints[1]: (1, -9) is off the map, which covers x -6..14, y -8..7 m (" + map + ")");
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: p1, pose: [-7, 0, 0]}\n"),
            where + ":4:20: people[0].pose: (-7, 0) is off the map, which covers x -6..14, y -8..7 m (" + map + ")");
  // A person who is not active yet may wait off the map (an event brings her in).
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: p1, pose: [-7, 0, 0], active: false}\n"),
            "no error");
  // A scripted person stands where her script's first row puts her from the first tick: that
  // row is checked, not `pose`.
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: s, pose: [2.5, -3, 0], behaviour: scripted,"
                     " script: [[0, 50, 50, 0], [10, 2, -3, 0]]}\n"),
            where + ":4:63: people[0].script[0]: (50, 50) is off the map, which covers x -6..14, y -8..7 m (" + map + ")");
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: s, pose: [50, 50, 0], behaviour: scripted,"
                     " script: [[0, 2.5, -3, 0]]}\n"),
            "no error");
  // Coordinates as given (shortest round trip), so a point just past an edge does not print as
  // the edge itself; -0 prints as 0.
  EXPECT_EQ(error_in("robot: {start: [-6.0000000001, -0.0, 0]}\n"),
            where + ":2:16: robot.start: (-6.0000000001, 0) is off the map, which covers x -6..14, y -8..7 m (" + map + ")");
  // The map's far edges are off it, its origin on it (cells [origin, origin + size)).
  EXPECT_EQ(error_in("robot: {start: [-6, -8, 0]}\n"), "no error");
  EXPECT_NE(error_in("robot: {start: [-1, 7, 0]}\n").find("robot.start: (-1, 7) is off the map"), std::string::npos);

  // The map is read once, into the scenario, and the mission uses it.
  proxnav::testing::write_text(tmp / "s.yaml", "map: " + map + "\nrobot: {start: [-1, -3, 0]}\n");
  const Scenario s = load_scenario(tmp / "s.yaml");
  ASSERT_TRUE(s.static_map);
  EXPECT_EQ(s.static_map->size_x(), 400);
  EXPECT_EQ(s.static_map->size_y(), 300);
  // parse_scenario_yaml alone reads no map and checks nothing against one; mission_from_scenario
  // then reads the map and checks.
  const Scenario p = parse_scenario_yaml("map: " + map + "\nrobot: {start: [40, -3, 0]}\n", "s.yaml", tmp.path());
  EXPECT_FALSE(p.static_map);
  ASSERT_EQ(p.place_mentions.size(), 1u);
  EXPECT_EQ(p.place_mentions[0].key_path, "robot.start");
  try {
    mission_from_scenario(p);
    ADD_FAILURE() << "a robot start off the map was assembled into a mission";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:2:16: robot.start: (40, -3) is off the map, which covers x -6..14, y -8..7 m (" +
                                         map + ")");
  }
}

// A robot start whose disc overlaps a lethal map cell, a wall segment or an active person's disc
// is a located error when the scenario is loaded with its map: the run recorded a collision at
// 0.10 s the robot never made. A start merely near a wall (an inflated cost) loads.
TEST(ScenarioYaml, ARobotStartOnSomethingIsALocatedError) {
  proxnav::testing::TempDir tmp;
  const auto maps = proxnav::testing::source_dir() / "scenarios/maps";
  const std::string head = "map: " + (maps / "house.yaml").string() + "\nwalls: " + (maps / "house_walls.yaml").string() + "\n";
  auto error_in = [&](const std::string& body) {
    proxnav::testing::write_text(tmp / "s.yaml", head + body);
    return proxnav::testing::load_error_of([&] { load_scenario(tmp / "s.yaml"); });
  };
  const std::string where = (tmp / "s.yaml").string();
  // On the doorway wall x = 5 (a wall 0.1 m thick), inside the table box [-4.2, -6.2, -3, -5.2].
  EXPECT_EQ(error_in("robot: {start: [5.0, -5.0, 0], radius: 0.22}\n"),
            where + ":3:16: robot.start: (5, -5) puts the robot (radius 0.22 m) on an occupied map cell at "
                    "(4.975, -5.025)");
  EXPECT_EQ(error_in("robot: {start: [-3.6, -5.7, 0]}\n"),
            where + ":3:16: robot.start: (-3.6, -5.7) puts the robot (radius 0.22 m) on an occupied map cell at "
                    "(-3.625, -5.725)");
  // 0.25 m from the wall's centre line: its cells reach 0.05 m from it, the disc 0.22 m; 0.26 m
  // clears them (within the inflated band, where a start is allowed).
  EXPECT_NE(error_in("robot: {start: [4.75, -5.0, 0], radius: 0.22}\n").find("on an occupied map cell at (4.975, "),
            std::string::npos);
  EXPECT_EQ(error_in("robot: {start: [4.72, -5.0, 0], radius: 0.22}\n"), "no error");
  // On a person where she stands from the first tick; one not active yet may stand there.
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: p1, pose: [-0.7, -3, 0], radius: 0.25}\n"),
            where + ":3:16: robot.start: (-1, -3) puts the robot (radius 0.22 m) on person p1 (radius 0.25 m at "
                    "(-0.7, -3)), 0.300 m centre to centre");
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: p1, pose: [-0.7, -3, 0], active: false}\n"),
            "no error");
  EXPECT_EQ(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: p1, pose: [-0.5, -3, 0], radius: 0.25}\n"),
            "no error");  // 0.50 m: the discs (0.47 m) do not touch
  EXPECT_NE(error_in("robot: {start: [-1, -3, 0]}\npeople:\n  - {id: s, pose: [5, 5, 0], behaviour: scripted,"
                     " script: [[0, -1.2, -3, 0], [5, 5, 5, 0]]}\n")
                .find("on person s (radius 0.25 m at (-1.2, -3))"),
            std::string::npos);
  // A wall of walls: that the map does not hold (a free stretch of the living room).
  EXPECT_EQ(error_in("robot: {start: [0, -5, 0]}\nboxes: [[0.1, -5.5, 0.5, -4.5]]\n"),
            where + ":3:16: robot.start: (0, -5) puts the robot (radius 0.22 m) on the wall segment (0.1, -4.5)..(0.1, "
                    "-5.5), 0.100 m from its centre");

  // A mission's scenario is held to it too, also when mission_from_scenario reads the map.
  const Scenario p = parse_scenario_yaml(head + "robot: {start: [5, -5, 0]}\n", "s.yaml", tmp.path());
  try {
    mission_from_scenario(p);
    ADD_FAILURE() << "a robot start in a wall was assembled into a mission";
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 43), "s.yaml:3:16: robot.start: (5, -5) puts the ");
  }
}

// Without a map the walls are the truth: a start on a wall segment is a located error when the
// scenario becomes a mission (until session 23 it loaded and the run recorded a collision at
// t = 0.05 s), and a start 0.23 m from a wall loads although the cells rasterised from the wall
// reach within a cell of the disc.
TEST(ScenarioYaml, AWallsOnlyRobotStartIsCheckedAgainstTheWalls) {
  const std::string walls = "walls: {segments: [[-2, 1, 2, 1], [-2, -1, 2, -1]]}\n";
  const Scenario on = parse_scenario_yaml(walls + "robot: {start: [0, 0.85, 0]}\n", "w.yaml", {});
  try {
    (void)mission_from_scenario(on);
    ADD_FAILURE() << "a robot start on a wall was assembled into a mission";
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "w.yaml:2:16: robot.start: (0, 0.85) puts the robot (radius 0.22 m) on the wall segment "
                           "(-2, 1)..(2, 1), 0.150 m from its centre");
  }
  const Scenario near = parse_scenario_yaml(walls + "robot: {start: [0, 0.77, 0]}\n", "w.yaml", {});
  EXPECT_NO_THROW((void)mission_from_scenario(near));
}

// Walls derived from a map are held to the limit a walls list is: a 1000 x 1000 checkerboard
// makes 2 000 000 segments (until session 23 it loaded, and a 1 s simulate ran for minutes).
TEST(ScenarioYaml, WallsDerivedFromAMapAreBounded) {
  proxnav::testing::TempDir tmp;
  std::string pgm = "P5 1000 1000 255\n";
  for (int y = 0; y < 1000; ++y)
    for (int x = 0; x < 1000; ++x) pgm += static_cast<char>((x + y) % 2 == 0 ? 0 : 255);
  proxnav::testing::write_text(tmp / "c.pgm", pgm);
  proxnav::testing::write_text(tmp / "c.yaml", "image: c.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  proxnav::testing::write_text(tmp / "s.yaml", "map: c.yaml\nrobot: {start: [1, 1, 0]}\n");
  EXPECT_EQ(proxnav::testing::load_error_of([&] { load_scenario(tmp / "s.yaml"); }),
            (tmp / "c.yaml").string() + ": the map's occupied and unknown cells make 2000000 wall segments, more than 1000000 "
                                         "(give the scenario a walls file, or a map with fewer separate occupied areas)");
  // UTM coordinates (about 1e7 m) load; a map beyond the walls' bound is named, not "wall 0".
  proxnav::testing::write_text(tmp / "u.pgm", std::string("P5 2 2 255\n") + std::string(4, '\xff'));
  proxnav::testing::write_text(tmp / "u.yaml", "image: u.pgm\nresolution: 0.05\norigin: [500000, 4649776, 0]\n");
  proxnav::testing::write_text(tmp / "us.yaml", "map: u.yaml\n");
  EXPECT_EQ(proxnav::testing::load_error_of([&] { load_scenario(tmp / "us.yaml"); }), "no error");
  proxnav::testing::write_text(tmp / "u.yaml", "image: u.pgm\nresolution: 0.05\norigin: [1e9, 0, 0]\n");
  EXPECT_EQ(proxnav::testing::load_error_of([&] { load_scenario(tmp / "us.yaml"); }),
            (tmp / "u.yaml").string() + ": the map reaches 1000000000.1 m from the origin; the walls derived from it "
                                        "must lie within ±1e9 m (give the scenario a walls file, or move the map's origin)");
  // An origin beyond the bound is refused by the map loader itself, at its place.
  proxnav::testing::write_text(tmp / "u.yaml", "image: u.pgm\nresolution: 0.05\norigin: [2e9, 0, 0]\n");
  EXPECT_EQ(proxnav::testing::load_error_of([&] { load_scenario(tmp / "us.yaml"); }),
            (tmp / "u.yaml").string() + ":3:10: 'origin[0]': expected a number within ±1e9 m, got 2e+09");
}

TEST(ScenarioYaml, CostmapSectionGoesToTheCostmapParser) {
  const Scenario s = parse_scenario_yaml("costmap: {}\n", "s.yaml", proxnav::testing::source_dir());
  ASSERT_TRUE(s.costmap);
  EXPECT_FALSE(s.costmap->layers.empty());
}

TEST(ScenarioYaml, AliasesCannotMultiplyTheWork) {
  // Fuzzing regression: 401 people sharing one 5000-waypoint route through a YAML alias are
  // 2 million route entries from a 39 kB file (10^9 with larger numbers: a hang, then out of memory).
  // The work allowed grows with the file's size (alias uses count), so this stops at person 27.
  const auto path = proxnav::testing::source_dir() / "test/fuzz/corpus/fuzz_scenario_yaml/regress_alias_route_bomb.yaml";
  EXPECT_EQ(error_of(proxnav::testing::read_text(path)),
            "s.yaml:5:55: people[27].route: too many list items for the file's size (more than 139040 in a file of "
            "39040 bytes; an alias counts at every use)");
}

// The layers' robot-size parameters follow the scenario's robot, as Nav2 takes them from the
// footprint; a layer block's own value wins. A 0.35 m robot kept the social layer's 0.22 m
// inscribed ring (and the inflation's 0.22 m), so its approach goal, chosen for 0.35 m, lay in
// cells the costmap called free for the robot's centre and the guard stopped it short.
TEST(ScenarioYaml, CostmapLayersAreSizedForTheRobot) {
  auto radii = [](const proxemics::CostmapConfig& c) {
    const auto& ob = std::get<costmap::ObstacleLayer::Params>(c.find("obstacle_layer")->params);
    const auto& in = std::get<costmap::InflationLayer::Params>(c.find("inflation_layer")->params);
    const auto& so = std::get<proxemics::SocialLayer::Params>(c.find("social_layer")->params);
    return std::vector<double>{ob.robot_radius, in.inscribed_radius, so.robot_radius};
  };
  const auto src = proxnav::testing::source_dir();
  Scenario s = parse_scenario_yaml("robot: {radius: 0.35}\ncostmap: {inflation_layer: {inflation_radius: 0.7}}\n",
                                   "s.yaml", src);
  EXPECT_EQ(radii(*s.costmap), (std::vector<double>{0.35, 0.35, 0.35}));
  s = parse_scenario_yaml("robot: {radius: 0.35}\ncostmap:\n  plugins: [obstacle_layer, inflation_layer, social_layer]\n"
                          "  social_layer: {plugin: social, robot_radius: 0.3}\n",
                          "s.yaml", src);
  EXPECT_EQ(radii(*s.costmap), (std::vector<double>{0.35, 0.35, 0.3}));
  EXPECT_EQ(radii(proxemics::CostmapConfig::defaults()), (std::vector<double>{0.22, 0.22, 0.22}));
}

// An id that is not UTF-8 loaded, and the run's JSON outputs then threw "incomplete UTF-8
// string" (exit 1). Every string the reader takes is checked.
TEST(ScenarioYaml, TextThatIsNotUtf8IsLocated) {
  const std::string head = "walls: [[0, 0, 8, 0], [0, 4, 8, 4], [0, 0, 0, 4], [8, 0, 8, 4]]\n"
                           "robot: {start: [1, 1, 0], radius: 0.2}\n";
  EXPECT_EQ(error_of(head + "people:\n  - {id: \"p\xe9\", pose: [6, 3, 0]}\n"),
            "s.yaml:4:10: people[0].id: expected UTF-8 text (byte 2 of 'p\\xe9' is not; save the file as UTF-8)");
  EXPECT_EQ(error_of("name: caf\xe9\n" + head),
            "s.yaml:1:7: name: expected UTF-8 text (byte 4 of 'caf\\xe9' is not; save the file as UTF-8)");
  // UTF-8 ids load as they are.
  const Scenario s = parse_scenario_yaml(head + "people:\n  - {id: \"caf\xc3\xa9\", pose: [6, 3, 0]}\n", "s.yaml",
                                         proxnav::testing::source_dir());
  EXPECT_EQ(s.world.people[0].id, "caf\xc3\xa9");
}
