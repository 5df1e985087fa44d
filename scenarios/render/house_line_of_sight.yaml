# house_activities.yaml with social_layer.line_of_sight: zones end at the walls (README picture):
#   proxnav render scenarios/render/house_line_of_sight.yaml --out docs/img/house_line_of_sight.png
title: "House, line of sight: the zones stop at the walls"
map: ../maps/house.yaml
robot: {x: 0.5, y: -5.5, yaw: 0.5}
people:
  - {id: cook, x: 11.8, y: -4.0, yaw: 0.0, activity: cooking}        # facing the counter at x 12.3
  - {id: jogger, x: -4.2, y: -3.8, yaw: 0.0, activity: running, speed: 1.5}
  - {id: guest, x: 2.5, y: -3.0, yaw: 3.14159, activity: standing}   # the experiments' person
  - {id: bather, x: 6.0, y: 3.0, activity: bathroom, heading_known: false}
  - {id: visitor, x: 10.5, y: 3.0, yaw: -1.5708, activity: approaching}
costmap:
  plugins: [static_layer, obstacle_layer, people_filter, inflation_layer, social_layer]
  static_layer: {plugin: static}
  obstacle_layer: {plugin: obstacle}
  people_filter: {plugin: people_filter, filter_radius: 0.45}
  inflation_layer: {plugin: inflation, inflation_radius: 0.55, cost_scaling_factor: 3.0}
  social_layer: {plugin: social, intimate_radius: 0.45, robot_radius: 0.22, line_of_sight: true}
render: {scale: 2, layer: master, labels: true, legend: true}
