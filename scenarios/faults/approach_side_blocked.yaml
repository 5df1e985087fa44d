# Fault: the approach side becomes blocked. p1 stands facing the robot; 2 s into the approach a
# second person, p2, steps in beside the chosen goal (r_i + r_robot in front of p1), so that
# point and the nearer one lie in p2's intimate ring. The approach notices the blocked goal on
# the next costmap update and chooses again within the same action: the farthest frontal point
# (r_i + 2 r_robot) is still free. No failure, no replanning; then the robot returns home.
name: fault_approach_side_blocked
description: a second person steps onto the approach side; the approach falls back to a farther point
scenario:
  name: house_side_blocked
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot: {start: [-1.0, -3.0, 0.0], radius: 0.22, max_v: 0.3}
  waypoints:
    - {id: home, x: -1.0, y: -3.0, r: 0.3}
  people:
    - {id: p1, pose: [2.5, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing}
    - {id: p2, pose: [2.1, -3.55, 1.5707963], radius: 0.25, activity: standing, behaviour: standing, active: false}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_approach_and_return.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
actions:
  approach: {intimate_radius: 0.45, timeout_s: 120}
metrics: {intimate_radius: 0.45}
events:
  - on: {start: approach, delay: 2.0}
    set_active: {person: p2, active: true}
limits: {max_time_s: 300, max_replans: 2}
