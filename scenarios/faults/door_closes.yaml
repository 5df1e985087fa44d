# Fault: the goal becomes unreachable. p1 waits in the kitchen; 4 s into the approach the
# living-room/kitchen door closes (add_wall across the 1.2 m doorway at x = 5). The laser sees
# the new wall, the navigator's replans find no path and the approach fails ("navigation failed:
# no_path ..."); each replanned approach finds every frontal point unreachable ("no free
# candidate: ... unreachable"); after limits.max_replans the mission fails with the chain of
# reasons. The robot stops where it is.
name: fault_door_closes
description: the kitchen door closes during the approach; bounded replans, then failure with the reasons
scenario:
  name: house_door_closes
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot: {start: [-1.0, -3.0, 0.0], radius: 0.22, max_v: 0.3}
  waypoints:
    - {id: home, x: -1.0, y: -3.0, r: 0.3}
  people:
    - {id: p1, pose: [8.0, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_approach_and_return.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
actions:
  approach: {intimate_radius: 0.45, timeout_s: 120}
metrics: {intimate_radius: 0.45}
events:
  - at: 4.0
    add_wall: [5.0, -3.6, 5.0, -2.4]
limits: {max_time_s: 300, max_replans: 2}
