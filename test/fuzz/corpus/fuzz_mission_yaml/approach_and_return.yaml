# Approach the standing person p1 at (2.5, -3) from home (-1, -3), then return home (the paper's
# approach experiment as one mission, SPEC §8). p1 faces the robot; the approach selector picks
# the first free point on p1's heading ray (r_i, r_i + r_robot, r_i + 2 r_robot).
name: approach_and_return
description: approach p1 standing in the living room, then return home
scenario: ../house.yaml                 # robot home (-1, -3), p1 standing at (2.5, -3)
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_approach_and_return.pddl
bindings:
  r1: robot
  p1: {person: p1}
  home: {waypoint: home}
  living_room: {waypoint: home}         # the robot meets p1 from where it starts
condition: proposed
actions:
  approach: {intimate_radius: 0.45, cost_threshold: 20, timeout_s: 120}
  move: {timeout_s: 120}
metrics: {intimate_radius: 0.45, personal_radius: 1.2, sample_rate_hz: 0}
limits: {max_time_s: 300, max_replans: 2}
