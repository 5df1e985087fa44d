# The follow experiment (issue 6, not measured by the paper): p1 starts in the living room west
# of the doorway (x = 5, y in [-3.6, -2.4]) and walks through it to the kitchen at 0.2 m/s; the
# robot starts 1 m behind p1 and follows until p1 stops at the end of the route.
name: experiment_follow
description: follow a walking person through the doorway into the kitchen
scenario:
  name: house_follow
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-0.5, -3.0, 0.0]
    radius: 0.22
    max_v: 0.3
  rates: {sim: 20, costmap: 5, planner: 1, controller: 20}
  waypoints:
    - {id: start,        x: -0.5, y: -3.0, r: 0.3}   # the robot's start
    - {id: door_living,  x:  4.3, y: -3.0, r: 0.3}
    - {id: door_kitchen, x:  5.7, y: -3.0, r: 0.3}
    - {id: kitchen,      x: 10.0, y: -3.0, r: 0.4}
  people:
    - id: p1
      pose: [0.5, -3.0, 0.0]          # 1 m ahead of the robot, facing the doorway
      radius: 0.25
      activity: standing
      behaviour: standing
  costmap:
    social_layer: {intimate_radius: 0.4}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/experiment_follow.pddl
bindings: {r1: robot, p1: {person: p1}, living_room: {waypoint: start}}
condition: proposed
actions:
  follow: {intimate_radius: 0.4}
metrics: {intimate_radius: 0.4, personal_radius: 1.2}
events:
  - on: {start: follow, delay: 1.0}
    start_route: {person: p1, waypoints: [door_living, door_kitchen, kitchen], cycle: false, speed: 0.2}
limits: {max_time_s: 200}
