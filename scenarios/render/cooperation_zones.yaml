# Cooperation sectors (headings point up): approaching (front), following (behind), escorting
# (both sides), and the concentric baseline of Lu et al. for comparison:
#   proxnav render scenarios/render/cooperation_zones.yaml --out docs/img/cooperation_zones.png
title: "Cooperation zones: approaching, following, escorting; concentric baseline"
area: {size: [14.0, 4.0], origin: [-7.0, -2.0], resolution: 0.025}
people:
  - {id: a, x: -5.25, y: 0.0, yaw: 1.5708, activity: approaching}
  - {id: f, x: -1.75, y: 0.0, yaw: 1.5708, activity: following}
  - {id: e, x: 1.75, y: 0.0, yaw: 1.5708, activity: escorting}
  - {id: c, x: 5.25, y: 0.0, yaw: 1.5708, activity: concentric}
costmap:
  plugins: [social_layer]
  social_layer: {plugin: social}
render: {scale: 2, layer: master, label_offset: 1.25}   # labels above the 1.2 m zones
