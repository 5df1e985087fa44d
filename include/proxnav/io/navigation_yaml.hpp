// Reader of the navigator's parameters (planner, smoother, RPP controller, goal/progress checkers).
// Nav2 parameter names where Nav2 has them; unknown keys and bad values are LoadErrors.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "proxnav/navigation/navigator.hpp"

namespace proxnav::io {

/// Reads a navigator block (the mapping `node`, found at `key_path` in `file`, used in messages):
///   planner: plugin (astar | ompl_rrtstar | ompl_informed_rrtstar | ompl_prmstar | ompl_bitstar),
///            allow_unknown, neutral_cost (> 0), cost_factor (>= 0), max_iterations (>= 0),
///            smooth_path, smoother {shortcut, resample_step, relax_iterations, w_data, w_smooth},
///            ompl {time_limit, max_iterations, seed, range, shortcut}
///   controller: Nav2 RPP names (desired_linear_vel, lookahead_dist, min_lookahead_dist,
///            max_lookahead_dist, lookahead_time, use_velocity_scaled_lookahead_dist,
///            min_approach_linear_velocity, approach_velocity_scaling_dist,
///            use_regulated_linear_velocity_scaling, regulated_linear_scaling_min_radius,
///            regulated_linear_scaling_min_speed, use_cost_regulated_linear_velocity_scaling,
///            inflation_cost_scaling_factor, cost_scaling_dist, cost_scaling_gain,
///            use_rotate_to_heading, rotate_to_heading_angular_vel, rotate_to_heading_min_angle,
///            max_angular_accel) plus max_angular_vel and inscribed_radius; transform_tolerance is
///            accepted and ignored (no TF here)
///   goal_checker: xy_goal_tolerance, yaw_goal_tolerance, check_yaw
///   progress_checker: required_movement_radius, movement_time_allowance
///   replan_frequency [Hz] (0 = only on goal change / blocked path), goal_timeout [s] (0 = none),
///   max_planning_failures (>= 1)
/// Every key is optional (the values of `base`, by default NavigatorParams'). A null node gives `base`.
/// Throws LoadError "file:line:col: key.path: message" for unknown keys, wrong types, negative or
/// non-finite numbers and unknown planner names.
navigation::NavigatorParams parse_navigator_params(const YAML::Node& node, const std::string& file,
                                                   const std::string& key_path,
                                                   navigation::NavigatorParams base = {});

/// Parses YAML text and reads the block at dot-separated `key_path` ("" = the document root) on
/// top of `base`; a missing key on the path is "file: key.path: missing".
navigation::NavigatorParams parse_navigator_params_text(const std::string& text, const std::string& file,
                                                        const std::string& key_path,
                                                        navigation::NavigatorParams base = {});

}  // namespace proxnav::io
