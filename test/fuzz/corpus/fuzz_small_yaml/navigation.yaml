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
replan_frequency: 2.0
goal_timeout: 60
max_planning_failures: 2
