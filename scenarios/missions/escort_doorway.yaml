# Escort p1 from the living room through the 1.2 m doorway at x = 5 into the kitchen. p1 walks
# at 0.25 m/s once the escort starts, close to the robot's top speed of 0.3 m/s; the robot starts
# 1 m behind p1 and aims for her right side, but gains on her too slowly to reach it: it trails
# 1.1-1.5 m behind-right in the open (bearing -115 to -165 degrees), straight behind in the
# doorway, and behind-right again after it. `proxnav experiment escort` (0.2 m/s) shows the
# side position and the drop behind.
name: escort_doorway
description: escort a slow walker through the doorway into the kitchen
scenario:
  name: house_escort
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [1.0, -3.0, 0.0]             # 1 m behind p1, facing the same way
    radius: 0.22
    max_v: 0.3
  waypoints:
    - {id: living_room,  x: 2.0, y: -3.0, r: 0.3}
    - {id: door_living,  x: 4.3, y: -3.0, r: 0.3}
    - {id: door_kitchen, x: 5.7, y: -3.0, r: 0.3}
    - {id: kitchen,      x: 8.0, y: -3.0, r: 0.4}
  people:
    - {id: p1, pose: [2.0, -3.0, 0.0], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_escort_doorway.pddl
bindings: {r1: robot, p1: {person: p1}, living_room: {waypoint: living_room}, kitchen: {waypoint: kitchen}}
condition: proposed
actions:
  escort: {timeout_s: 200}
events:
  # p1 sets off when the escort begins (the robot is ready beside them).
  - on: {start: escort}
    start_route: {person: p1, waypoints: [door_living, door_kitchen, kitchen], cycle: false, speed: 0.25}
limits: {max_time_s: 300, max_replans: 2}
