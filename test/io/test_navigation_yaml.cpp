#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/navigation_yaml.hpp"

namespace proxnav::io {
namespace {

const char* kFull = R"(navigation:
  planner:
    plugin: ompl_bitstar
    allow_unknown: true
    neutral_cost: 1.0
    cost_factor: 3.0
    max_iterations: 0
    smooth_path: false
    smoother: {shortcut: true, resample_step: 0.05, relax_iterations: 10, w_data: 0.2, w_smooth: 0.3}
    ompl: {time_limit: 0.2, max_iterations: 5000, seed: 7, range: 0.5, shortcut: true}
  controller:
    desired_linear_vel: 0.25
    max_angular_vel: 1.5
    lookahead_dist: 0.5
    min_lookahead_dist: 0.25
    max_lookahead_dist: 1.0
    lookahead_time: 2.0
    use_velocity_scaled_lookahead_dist: true
    min_approach_linear_velocity: 0.04
    approach_velocity_scaling_dist: 0.5
    use_regulated_linear_velocity_scaling: true
    regulated_linear_scaling_min_radius: 0.8
    regulated_linear_scaling_min_speed: 0.1
    use_cost_regulated_linear_velocity_scaling: false
    inflation_cost_scaling_factor: 3.0
    inscribed_radius: 0.22
    cost_scaling_dist: 0.5
    cost_scaling_gain: 1.0
    use_rotate_to_heading: true
    rotate_to_heading_angular_vel: 1.2
    rotate_to_heading_min_angle: 0.6
    max_angular_accel: 3.0
    transform_tolerance: 0.1
  goal_checker: {xy_goal_tolerance: 0.15, yaw_goal_tolerance: 0.25, check_yaw: false}
  progress_checker: {required_movement_radius: 0.3, movement_time_allowance: 8.0}
  motion_guard: {enabled: false, horizon: 0.2, evade_margin: 0.1, evade_speed: 0.2, braking_margin: 0.02}
  recovery: {after: 3.0, margin_cells: 1, backup_distance: 0.15, backup_speed: 0.05}
  replan_frequency: 2.0
  goal_timeout: 60
  max_planning_failures: 2
)";

TEST(NavigationYaml, ReadsEveryKey) {
  const auto p = parse_navigator_params_text(kFull, "nav.yaml", "navigation");
  EXPECT_EQ(p.planner.plugin, "ompl_bitstar");
  EXPECT_TRUE(p.planner.cost.allow_unknown);
  EXPECT_DOUBLE_EQ(p.planner.cost.cost_factor, 3.0);
  EXPECT_FALSE(p.smooth_path);
  EXPECT_EQ(p.smoother.relax_iterations, 10);
  EXPECT_DOUBLE_EQ(p.smoother.resample_step_m, 0.05);
  EXPECT_DOUBLE_EQ(p.planner.ompl.time_limit_s, 0.2);
  EXPECT_EQ(p.planner.ompl.max_iterations, 5000);
  EXPECT_EQ(p.planner.ompl.seed, 7u);
  EXPECT_DOUBLE_EQ(p.controller.desired_linear_vel, 0.25);
  EXPECT_DOUBLE_EQ(p.controller.max_lookahead_dist, 1.0);
  EXPECT_TRUE(p.controller.use_velocity_scaled_lookahead_dist);
  EXPECT_DOUBLE_EQ(p.controller.min_approach_linear_vel, 0.04);
  EXPECT_FALSE(p.controller.use_cost_regulated_linear_velocity_scaling);
  EXPECT_DOUBLE_EQ(p.controller.rotate_to_heading_min_angle, 0.6);
  EXPECT_DOUBLE_EQ(p.tolerance.xy_m, 0.15);
  EXPECT_DOUBLE_EQ(p.tolerance.yaw_rad, 0.25);
  EXPECT_FALSE(p.tolerance.check_yaw);
  EXPECT_DOUBLE_EQ(p.required_movement_radius_m, 0.3);
  EXPECT_DOUBLE_EQ(p.movement_time_allowance_s, 8.0);
  EXPECT_DOUBLE_EQ(p.replan_period_s, 0.5);
  EXPECT_DOUBLE_EQ(p.goal_timeout_s, 60.0);
  EXPECT_EQ(p.max_planning_failures, 2);
  EXPECT_FALSE(p.guard.enabled);
  EXPECT_DOUBLE_EQ(p.guard.horizon_s, 0.2);
  EXPECT_DOUBLE_EQ(p.guard.evade_margin_m, 0.1);
  EXPECT_DOUBLE_EQ(p.guard.evade_speed_mps, 0.2);
  EXPECT_DOUBLE_EQ(p.guard.braking_margin_m, 0.02);
  EXPECT_DOUBLE_EQ(p.recovery_after_s, 3.0);
  EXPECT_EQ(p.recovery_margin_cells, 1);
  EXPECT_DOUBLE_EQ(p.recovery_backup_m, 0.15);
  EXPECT_DOUBLE_EQ(p.recovery_backup_speed, 0.05);
}

TEST(NavigationYaml, EmptyBlockGivesDefaults) {
  const auto p = parse_navigator_params_text("navigation: {}\n", "nav.yaml", "navigation");
  EXPECT_EQ(p.planner.plugin, "astar");
  EXPECT_DOUBLE_EQ(p.controller.desired_linear_vel, 0.3);
  EXPECT_DOUBLE_EQ(p.tolerance.xy_m, 0.1);
  EXPECT_DOUBLE_EQ(p.replan_period_s, 1.0);
  EXPECT_TRUE(p.guard.enabled);
  EXPECT_DOUBLE_EQ(p.guard.horizon_s, 0.1);
  EXPECT_DOUBLE_EQ(p.guard.braking_margin_m, 0.01);
  EXPECT_DOUBLE_EQ(p.recovery_after_s, 2.0);
  EXPECT_EQ(p.recovery_margin_cells, 2);
  EXPECT_DOUBLE_EQ(p.recovery_backup_m, 0.25);
  EXPECT_DOUBLE_EQ(p.recovery_backup_speed, 0.1);
  const auto q = parse_navigator_params(YAML::Node(), "x.yaml", "nav");
  EXPECT_EQ(q.max_planning_failures, 3);
  EXPECT_TRUE(std::isinf(parse_navigator_params_text("replan_frequency: 0\n", "n", "").replan_period_s));
}

std::string error_of(const std::string& text, const std::string& key = "navigation") {
  try {
    parse_navigator_params_text(text, "nav.yaml", key);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(NavigationYaml, UnknownKeysNameTheKeyPath) {
  EXPECT_EQ(error_of("navigation:\n  controller:\n    lookahead: 0.5\n"),
            "nav.yaml:3:5: navigation.controller.lookahead: unknown key (expected one of: "
            "approach_velocity_scaling_dist, cost_scaling_dist, cost_scaling_gain, desired_linear_vel, "
            "inflation_cost_scaling_factor, inscribed_radius, lookahead_dist, lookahead_time, "
            "max_angular_accel, max_angular_vel, max_lookahead_dist, min_approach_linear_velocity, "
            "min_collision_lookahead_dist, min_lookahead_dist, regulated_linear_scaling_min_radius, regulated_linear_scaling_min_speed, "
            "rotate_to_heading_angular_vel, rotate_to_heading_min_angle, transform_tolerance, "
            "use_collision_aware_lookahead, use_cost_regulated_linear_velocity_scaling, use_regulated_linear_velocity_scaling, "
            "use_rotate_to_heading, use_velocity_scaled_lookahead_dist)");
  EXPECT_EQ(error_of("navigation:\n  planner:\n    ompl: {seeds: 3}\n"),
            "nav.yaml:3:12: navigation.planner.ompl.seeds: unknown key (expected one of: max_iterations, "
            "range, seed, shortcut, time_limit)");
  EXPECT_EQ(error_of("navigation:\n  speed: 1\n").substr(0, 44), "nav.yaml:2:3: navigation.speed: unknown key ");
}

TEST(NavigationYaml, BadValues) {
  EXPECT_EQ(error_of("navigation:\n  controller: {desired_linear_vel: -0.3}\n"),
            "nav.yaml:2:36: navigation.controller.desired_linear_vel: expected a number > 0, got -0.3");
  EXPECT_EQ(error_of("navigation:\n  goal_checker:\n    xy_goal_tolerance: .nan\n"),
            "nav.yaml:3:24: navigation.goal_checker.xy_goal_tolerance: expected a finite number, got '.nan'");
  EXPECT_EQ(error_of("navigation:\n  goal_timeout: soon\n"),
            "nav.yaml:2:17: navigation.goal_timeout: expected a number, got 'soon'");
  EXPECT_EQ(error_of("navigation:\n  planner: {plugin: dijkstra}\n"),
            "nav.yaml:2:21: navigation.planner.plugin: unknown planner 'dijkstra' (expected one of: "
            "astar, ompl_rrtstar, ompl_informed_rrtstar, ompl_prmstar, ompl_bitstar)");
  EXPECT_EQ(error_of("navigation:\n  max_planning_failures: 0\n"),
            "nav.yaml:2:26: navigation.max_planning_failures: expected an integer in [1, 1000000], got 0");
  EXPECT_EQ(error_of("navigation:\n  planner: {smooth_path: maybe}\n"),
            "nav.yaml:2:26: navigation.planner.smooth_path: expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("navigation:\n  controller: [1, 2]\n"),
            "nav.yaml:2:15: navigation.controller: expected a mapping");
  EXPECT_EQ(error_of("navigation:\n  controller: {min_lookahead_dist: 2.0}\n"),
            "nav.yaml: navigation.controller.min_lookahead_dist: must not exceed max_lookahead_dist");
  EXPECT_EQ(error_of("other: {}\n"), "nav.yaml: navigation: missing");
  EXPECT_EQ(error_of("navigation:\n  motion_guard: {horizon: 0}\n"),
            "nav.yaml:2:27: navigation.motion_guard.horizon: expected a number > 0, got 0");
  EXPECT_EQ(error_of("navigation:\n  motion_guard: {enable: false}\n").substr(0, 62),
            "nav.yaml:2:18: navigation.motion_guard.enable: unknown key (ex");
  EXPECT_EQ(error_of("navigation:\n  recovery: {margin_cells: 50}\n"),
            "nav.yaml:2:28: navigation.recovery.margin_cells: expected an integer in [0, 20], got 50");
}

}  // namespace
}  // namespace proxnav::io
