my_robot:
  costmap:
    social:
      intimate_z_radius: 0.4
      personal_z_radius: 1.0
      orientation_info: false
      action_names: [talking, default]
      talking:
        var_h: 0.6
        var_s: 0.8
        var_r: 1.0
other:
  social_layer:
    action_names: [nope]
