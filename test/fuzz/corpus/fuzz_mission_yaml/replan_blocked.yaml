# The first plan fails and replanning recovers. A second person, p2, stands right in front of p1,
# so every approach point is occupied and the approach fails at once ("no free candidate"). The
# executor waits 2 s after each failure (limits.replan_delay_s) and replans from the current
# knowledge base; p2 walks to the sofa at t = 3 s, the laser clears her old marks, her zone moves
# with her, and a later approach succeeds; then the robot returns home.
name: replan_blocked
description: the approach side is blocked by a second person; she leaves, replanning recovers
scenario:
  name: house_replan
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-1.0, -3.0, 0.0]
    radius: 0.22
    max_v: 0.3
  waypoints:
    - {id: home, x: -1.0, y: -3.0, r: 0.3}
    - {id: sofa, x: 1.8, y: -6.2, r: 0.3}
  people:
    - {id: p1, pose: [2.5, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing}
    - {id: p2, pose: [1.85, -3.0, 1.5707963], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_replan_blocked.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
events:
  - at: 3.0
    start_route: {person: p2, waypoints: [sofa], cycle: false, speed: 1.0}
limits: {max_time_s: 300, max_replans: 4, replan_delay_s: 2.0}
