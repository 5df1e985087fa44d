// Mission files: YAML naming a scenario, a PDDL task, bindings, condition and a timeline of events,
// loaded into a mission::MissionSpec for the MissionRunner (`proxnav run MISSION`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "proxnav/mission/mission_spec.hpp"
#include "proxnav/simulation/world_spec.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/io/scenario_yaml.hpp"

namespace proxnav::io {

/// Format (README "Mission files"; paths are relative to the mission file):
///   name: approach_and_return                  # default: the file's stem
///   description: ...                           # free text
///   scenario: ../house.yaml                    # a scenario file (YAML or PedSim XML), or an
///                                              # inline scenario mapping (scenario format)
///   domain: ../../domains/social_nav.pddl
///   problem: ../../domains/problems/approach_return_home.pddl
///   goals: ["(approached p1)", "(robot_at r1 home)"]   # optional: replaces the problem's goal
///   bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}}
///             # objects not listed: type robot -> the robot, else a person or waypoint of the
///             # same id, else unbound
///   condition: proposed | default | concentric
///   profiles: FILE | {file: FILE, <profile>: {sigma_side: 1.2, ...}}
///   navigation: {...}                          # io/navigation_yaml.hpp
///   actions:
///     approach: {cost_threshold, intimate_radius, max_nudge, profile, timeout_s, xy_tolerance,
///                yaw_tolerance, check_yaw, reselect_distance, reselect_turn}
///     escort:   {... , side_points: [[x, y], ...], fallback_points, fallback_cost_threshold,
///                reselect_period_s, stop_time_s, still_speed, heading_filter_s, stall_s}
///     follow:   {... , behind_distances: [m, ...], reselect_period_s, stop_time_s, still_speed,
///                max_duration_s, heading_filter_s}
///     move:     {timeout_s, xy_tolerance, yaw_tolerance, check_yaw, home_waypoint}
///   metrics: {intimate_radius, personal_radius, sample_rate_hz, ruler_profiles: {CONDITION: PROFILE}}
///   events:
///     - {at: 12.0, set_activity: {person: p1, activity: cooking}}
///     - {on: {end: approach, delay: 2.0}, start_route: {person: p1, waypoints: [a, b],
///                                                       cycle: false, speed: 0.25}}
///     # changes: set_activity, start_route, set_behaviour {person, behaviour: standing |
///     # rotating (heading, rate)}, set_pose {person, pose: [x, y, yaw]}, set_active {person,
///     # active}, set_profile_param {profile, param, value}, new_goal: "(approached p2)",
///     # add_wall: [x1, y1, x2, y2]
///   limits: {max_time_s, max_replans, at_start_timeout_s, planner_timeout_s, replan_delay_s,
///            revert_unfinished_steps}
/// Unknown keys, bad values, unknown entities, PDDL objects or actions: LoadError with the
/// mission file's line:column of the offending node and what was expected.
/// `seed` spreads the agents of a PedSim XML scenario over their dx/dy (`run --seed`).
mission::MissionSpec load_mission(const std::filesystem::path& path, std::uint64_t seed = 0);

/// Same from text: `file` labels errors, relative paths resolve against `base_dir`.
mission::MissionSpec parse_mission_yaml(const std::string& text, const std::string& file,
                                        const std::filesystem::path& base_dir, std::uint64_t seed = 0);

/// A mission spec with the scenario's world, static map (its map_server map, else its walls
/// rasterised) and costmap configuration, and the defaults that follow from them (selector robot
/// radius, r_i of the social layer for the selectors and the metrics); no task yet.
/// Throws std::invalid_argument when the scenario has no robot start or neither map nor walls.
mission::MissionSpec mission_from_scenario(const Scenario& scenario);

/// The static map of a world given only as wall segments: a grid covering the walls, the robot
/// start, the people and the waypoints plus `margin_m`, with every cell a wall touches lethal.
/// Throws std::invalid_argument when the grid would exceed the map_server size limits.
costmap::Costmap2D rasterise_walls(const simulation::WorldSpec& world,
                                   double resolution_m = kWallsMapResolution,
                                   double margin_m = kWallsMapMargin);

}  // namespace proxnav::io
