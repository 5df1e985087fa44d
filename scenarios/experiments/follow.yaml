# The follow experiment (issue 6, not measured by the paper): p1 starts in the living room west
# of the doorway (x = 5, y in [-3.6, -2.4]) and walks through it to the kitchen at 0.2 m/s
# (scripted, setting off after 3 s); the robot starts 1 m behind p1 and follows until p1 stops
# at the end of the route.
name: experiment_follow
description: follow a walking person through the doorway into the kitchen
scenario:
  name: house_follow
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-0.5, -3.0, 0.0]
    radius: 0.22
    max_v: 0.3
  rates: {sim: 20, costmap: 5, planner: 1, controller: 20}
  waypoints:
    - {id: start,        x: -0.5, y: -3.0, r: 0.3}   # the robot's start
    - {id: door_living,  x:  4.3, y: -3.0, r: 0.3}
    - {id: door_kitchen, x:  5.7, y: -3.0, r: 0.3}
    - {id: kitchen,      x: 10.0, y: -3.0, r: 0.4}
  people:
    - id: p1
      pose: [0.5, -3.0, 0.0]          # 1 m ahead of the robot, facing the doorway
      radius: 0.25
      activity: standing
      # Scripted walk ([t s, x m, y m, yaw rad], world time): waits 3 s, then 0.2 m/s along
      # y = -3 through the doorway to the kitchen. A scripted person does not dodge the robot
      # (a social-force walker is pushed off its line by a robot at its side).
      behaviour: scripted
      script:
        - [0.0,  0.5, -3.0, 0.0]
        - [3.0,  0.5, -3.0, 0.0]
        - [22.0, 4.3, -3.0, 0.0]
        - [29.0, 5.7, -3.0, 0.0]
        - [50.5, 10.0, -3.0, 0.0]
  costmap:
    social_layer: {intimate_radius: 0.4}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/experiment_follow.pddl
bindings: {r1: robot, p1: {person: p1}, living_room: {waypoint: start}}
condition: proposed
actions:
  follow: {intimate_radius: 0.4}
metrics: {intimate_radius: 0.4, personal_radius: 1.2}
limits: {max_time_s: 200}
