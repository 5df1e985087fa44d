# The four activity shapes of the paper's Fig. 2 side by side in free space (headings point up):
#   proxnav render scenarios/render/activity_shapes.yaml --out docs/img/activity_shapes.png
title: "Activity profiles (paper Fig. 2): cooking, running, standing, bathroom"
area: {size: [26.0, 13.0], origin: [-8.0, -5.0], resolution: 0.05}
people:
  - {id: cook, x: -4.0, y: 0.0, yaw: 1.5708, activity: cooking}
  - {id: runner, x: 1.5, y: -2.0, yaw: 1.5708, activity: running}
  - {id: stander, x: 6.0, y: 0.0, yaw: 1.5708, activity: standing}
  - {id: bather, x: 12.5, y: 0.0, activity: bathroom, heading_known: false}
costmap:
  plugins: [social_layer]
  social_layer: {plugin: social}
render: {scale: 2, layer: master}
