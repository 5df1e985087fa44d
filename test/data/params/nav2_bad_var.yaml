global_costmap:
  global_costmap:
    ros__parameters:
      social_layer:
        action_names: ["approaching"]
        approaching:
          var_h: wide
