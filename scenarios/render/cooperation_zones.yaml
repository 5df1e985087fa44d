# Cooperation sectors (headings point up): approaching (front), following (behind), escorting
# (both sides), and the concentric baseline of Lu et al. for comparison:
#   proxnav render scenarios/render/cooperation_zones.yaml --out docs/img/cooperation_zones.png
title: "Cooperation zones: approaching, following, escorting; concentric baseline"
area: {size: [14.0, 4.5], origin: [-7.0, -2.25], resolution: 0.05}
people:
  - {id: a, x: -5.25, y: 0.0, yaw: 1.5708, activity: approaching}
  - {id: f, x: -1.75, y: 0.0, yaw: 1.5708, activity: following}
  - {id: e, x: 1.75, y: 0.0, yaw: 1.5708, activity: escorting}
  - {id: c, x: 5.25, y: 0.0, yaw: 1.5708, activity: concentric}
costmap:
  plugins: [social_layer]
  social_layer: {plugin: social}
render: {scale: 4, layer: master}
