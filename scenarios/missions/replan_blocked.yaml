# The first plan fails and replanning recovers. The robot is sent to approach p1, who is still
# out of sight in the kitchen doorway (inactive: not in the map), so the first approach fails at
# once with "person lost: p1". p1 steps into the living room at t = 0.1 s (an event), the
# executor replans from the current knowledge base, and the second approach succeeds; then the
# robot returns home. (The variant where a second person blocks the approach side and then walks
# away does not recover yet: the blocker's old laser marks stay in the costmap; see the README's
# known gaps.)
name: replan_blocked
description: the first approach fails (person not in view), p1 appears, replanning recovers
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
  people:
    - {id: p1, pose: [2.5, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing,
       active: false}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_replan_blocked.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
events:
  - at: 0.1
    set_active: {person: p1, active: true}
limits: {max_time_s: 300, max_replans: 3}
