# Fault: an action exceeds its time limit. The approach may take at most 5 s (actions.approach
# .timeout_s), far less than the 3.5 m drive at 0.3 m/s needs. It fails with "timeout after
# 5.0 s"; the mission replans once (limits.max_replans: 1), the second approach times out too,
# and the mission fails with both reasons. The robot stops.
name: fault_action_timeout
description: the approach exceeds its time limit; one replan, then failure with the reasons
scenario: ../house.yaml
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_approach_and_return.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: home}}
condition: proposed
actions:
  approach: {intimate_radius: 0.45, timeout_s: 5}
metrics: {intimate_radius: 0.45}
limits: {max_time_s: 300, max_replans: 1}
