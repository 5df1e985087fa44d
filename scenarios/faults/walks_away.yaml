# Fault: the person walks away during the approach. p1 faces the robot; when the approach
# starts she turns and walks 1.5 m away (0.4 m/s) towards the kitchen door, then stands there
# facing it. The approach re-targets whenever she has moved 0.15 m or turned 0.3 rad (a new
# frontal point on her current heading ray) and succeeds in front of her where she stops.
name: fault_walks_away
description: the approached person walks away; the approach re-targets and succeeds where she stops
scenario:
  name: house_walks_away
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot: {start: [-1.0, -3.0, 0.0], radius: 0.22, max_v: 0.3}
  waypoints:
    - {id: home, x: -1.0, y: -3.0, r: 0.3}
    - {id: by_the_door, x: 4.0, y: -3.0, r: 0.2}
  people:
    - {id: p1, pose: [2.5, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_approach_and_return.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
actions:
  approach: {intimate_radius: 0.45, timeout_s: 120}
metrics: {intimate_radius: 0.45}
events:
  - on: {start: approach}
    start_route: {person: p1, waypoints: [by_the_door], cycle: false, speed: 0.4}
limits: {max_time_s: 300, max_replans: 2}
