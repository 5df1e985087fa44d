# The reference system's own domain and problem, unchanged (domains/reference/): PlanSys2-style
# (approach ?r ?id) with an empty condition; objects bound to the house by name.
# Plan: (approach r2d2 person1); the goal (robot_at r2d2 home) already holds symbolically.
name: reference_approach
description: the reference domain's approach problem on the house scenario
scenario: ../house.yaml
domain: ../../domains/reference/social_navigation.pddl
problem: ../../domains/reference/problems/approach.pddl
bindings:
  r2d2: robot
  person1: {person: p1}
  home: {waypoint: home}
  person_wp: {waypoint: door_living}
condition: proposed
limits: {max_time_s: 200, max_replans: 2}
