# A Nav2-style parameter file in the layout of the reference implementation (ROS 2 Eloquent,
# Nav2 0.3.x). `proxnav profiles --params scenarios/params/nav2_social_params.yaml` finds the
# social layer block (the mapping with `action_names`) wherever it sits and converts
# var -> sigma = var / 2, clipping every zone at personal_z_radius.
amcl:
  ros__parameters:
    use_sim_time: True
    base_frame_id: "base_footprint"
    global_frame_id: "map"
    max_particles: 2000
    min_particles: 500

controller_server:
  ros__parameters:
    use_sim_time: True
    controller_frequency: 20.0
    FollowPath:
      plugin: "dwb_core::DWBLocalPlanner"
      max_vel_x: 0.3
      max_vel_theta: 1.0

local_costmap:
  local_costmap:
    ros__parameters:
      update_frequency: 5.0
      publish_frequency: 2.0
      global_frame: odom
      robot_base_frame: base_link
      rolling_window: true
      width: 3
      height: 3
      resolution: 0.05
      robot_radius: 0.22
      plugins: ["obstacle_layer", "inflation_layer"]
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        cost_scaling_factor: 3.0
        inflation_radius: 0.55

global_costmap:
  global_costmap:
    ros__parameters:
      update_frequency: 1.0
      publish_frequency: 1.0
      global_frame: map
      robot_base_frame: base_link
      use_sim_time: True
      robot_radius: 0.22
      resolution: 0.05
      plugins: ["static_layer", "obstacle_layer", "people_filter", "inflation_layer", "social_layer"]
      obstacle_layer:
        plugin: "nav2_costmap_2d::ObstacleLayer"
        enabled: True
        observation_sources: scan
        scan:
          topic: /scan
          max_obstacle_height: 2.0
          clearing: True
          marking: True
          data_type: "LaserScan"
      people_filter:
        plugin: "nav2_social_costmap_plugin::PeopleFilterLayer"
        enabled: True
        filter_radius: 0.45
      static_layer:
        plugin: "nav2_costmap_2d::StaticLayer"
        map_subscribe_transient_local: True
      inflation_layer:
        plugin: "nav2_costmap_2d::InflationLayer"
        cost_scaling_factor: 3.0
        inflation_radius: 0.55
      social_layer:
        plugin: "nav2_social_costmap_plugin::SocialLayer"
        enabled: True
        intimate_z_radius: 0.45
        personal_z_radius: 1.2
        orientation_info: True
        action_names: ["approaching", "following", "escorting"]
        approaching:
          var_h: 0.8
          var_s: 1.0
          var_r: 1.0
          n_activity_zones: 1
          activity_zone_alpha: 0.7853
          activity_zone_phi: 0.0
        following:
          var_h: 1.0
          var_s: 1.0
          var_r: 0.7
          n_activity_zones: 1
          activity_zone_alpha: 0.7853
          activity_zone_phi: 3.1416
        escorting:
          var_h: 1.0
          var_s: 1.0
          var_r: 1.0
          n_activity_zones: 2
          activity_zone_phi: 1.5707
