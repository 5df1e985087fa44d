# The approach experiment (SPEC §8, paper Table 1): house map, robot home (-1, -3) facing +x,
# p1 standing at (2.5, -3), 3.5 m away. The robot approaches p1, then returns home. The
# experiment turns p1 to a random heading each iteration (`proxnav experiment approach`).
# r_i = 0.4 m everywhere (social layer, approach selector, metrics), personal 1.2 m, 0.3 m/s.
#
# The paper's protocol: p1 is in the `approaching` profile for the whole iteration. In the
# reference implementation the approach action switched the person's profile and never restored
# it, so over the paper's 100 consecutive iterations the person stayed `approaching`, also while
# the robot returned home. proxnav restores profiles when actions end; this file reproduces the
# paper's conditions by giving p1 that activity explicitly. approach_restore.yaml is the same
# experiment with p1 `standing` (restored after the approach), proxnav's own semantics.
name: experiment_approach
description: approach a standing person, then return home (paper Table 1)
scenario:
  name: house_approach
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-1.0, -3.0, 0.0]
    radius: 0.22
    max_v: 0.3
  rates: {sim: 20, costmap: 5, planner: 1, controller: 20}
  waypoints:
    - {id: home,        x: -1.0, y: -3.0, r: 0.3}
    - {id: living_room, x: -1.0, y: -3.0, r: 0.3}   # the robot's start: where it meets p1
  people:
    - id: p1
      pose: [2.5, -3.0, 3.14159265]   # heading replaced per iteration
      radius: 0.25
      activity: approaching   # as in the reference after its first approach (never restored)
      behaviour: standing
  costmap:
    social_layer: {intimate_radius: 0.4}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/experiment_approach.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: living_room}}
condition: proposed
actions:
  approach: {intimate_radius: 0.4}
metrics: {intimate_radius: 0.4, personal_radius: 1.2}
limits: {max_time_s: 300}
