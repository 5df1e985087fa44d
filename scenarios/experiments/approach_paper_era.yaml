# The approach experiment as the paper's own code measured it (a reconstruction, not our protocol).
# Everything is approach.yaml's, plus the three places where the reference's code of the paper's
# time (WAF 2020: social_navigation_plugins, social_navigation_exp_tools) differs from SPEC §3/§7:
#  1. Zone size. Its asymmetric Gaussian used the var_* parameters directly as sigma in metres;
#     the halving (sigma = var/2, SPEC §3) came later. So the zones are twice as wide, clipped,
#     like the reference's 32-gon, at personal_z_radius 1.2 m. Both navigation (proposed) and the
#     ruler use them.
#  2. The ruler under `default`. Its ruler was the social layer's own map; under "ROS2
#     Navigation" that layer only measured. We assume it never received the approach action's
#     switch to `approaching` and drew p1 with its fall-back `default` block (var 0.9/0.9/1.2),
#     which has no cooperation zone. This is an assumption: the reference ships no configuration
#     for that condition.
#  3. The intimate disc. It drew it as 252 (SPEC §3), with no inscribed ring: passable for
#     planners and below its intimate threshold of 253, so a robot whose body reaches into r_i
#     (centre within r_i + r_robot) counts as personal, not intimate. The motion guard then keeps
#     the robot's centre only 0.47 m from p1 (the bodies), and the approach never picks the
#     point at r_i, inside that: it stands at r_i + r_robot.
# Run: proxnav experiment approach --mission scenarios/experiments/approach_paper_era.yaml
name: experiment_approach_paper_era
description: the approach experiment measured as the paper-era reference code did (reconstruction)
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
    social_layer: {intimate_radius: 0.4, intimate_cost: 252}   # 3. the reference's passable disc
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/experiment_approach.pddl
bindings: {r1: robot, p1: {person: p1}, home: {waypoint: home}, living_room: {waypoint: living_room}}
condition: proposed
actions:
  approach: {intimate_radius: 0.4}
profiles:        # sigma = var of the reference YAML (approaching) and code fall-back (default)
  approaching: {sigma_front: 0.8, sigma_side: 1.0, sigma_rear: 1.0, max_radius: 1.2}
  default: {sigma_front: 0.9, sigma_side: 0.9, sigma_rear: 1.2, max_radius: 1.2}
metrics:
  intimate_radius: 0.4
  personal_radius: 1.2
  ruler_profiles: {default: default}   # under `default` the ruler draws p1 without the switch
limits: {max_time_s: 300}
