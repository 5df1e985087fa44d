# Follow p1, who walks across the living room at 0.25 m/s and stops by the window. The robot
# starts 1.1 m behind p1; following ends when p1 has stood still for 3 s.
name: follow_walker
description: follow a slow walker across the living room until they stop
scenario:
  name: house_follow
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-1.6, -3.0, 0.0]
    radius: 0.22
    max_v: 0.3
  waypoints:
    - {id: living_room, x: -0.5, y: -3.0, r: 0.3}
    - {id: middle,      x:  2.0, y: -3.0, r: 0.3}
    - {id: window,      x:  2.5, y: -5.5, r: 0.3}
  people:
    - {id: p1, pose: [-0.5, -3.0, 0.0], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_follow_walker.pddl
bindings: {r1: robot, p1: {person: p1}, living_room: {waypoint: living_room}}
condition: proposed
actions:
  follow: {stop_time_s: 3.0, timeout_s: 200}
events:
  - on: {start: follow}
    start_route: {person: p1, waypoints: [middle, window], cycle: false, speed: 0.25}
limits: {max_time_s: 300, max_replans: 2}
