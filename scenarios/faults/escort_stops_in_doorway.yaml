# Fault: the escorted person stops in the doorway. As in missions/escort_doorway.yaml, p1 walks
# through the 1.2 m doorway at x = 5 towards the kitchen with the robot beside her; at 14 s, in
# the doorway, she stops (set_behaviour standing) and stays. The escort keeps its fall-back
# place behind her (no room beside her in the door) and waits; she never reaches the kitchen, so
# the first escort ends with its time limit (timeout_s 40: "timeout after 40.0 s"). Its at-start
# effects are undone, so each replan escorts her again; those end once she has come no nearer the
# kitchen for stall_s (30 s), and after max_replans the mission fails with that chain of reasons.
# No collision; the robot stops.
name: fault_escort_stops_in_doorway
description: the escorted person stops in the doorway; the escort waits behind her and times out
scenario:
  name: house_escort_stops
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot: {start: [1.0, -3.0, 0.0], radius: 0.22, max_v: 0.3}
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
  escort: {timeout_s: 40}
events:
  - on: {start: escort}
    start_route: {person: p1, waypoints: [door_living, door_kitchen, kitchen], cycle: false, speed: 0.25}
  - at: 14.0
    set_behaviour: {person: p1, behaviour: standing}
limits: {max_time_s: 300, max_replans: 2}
