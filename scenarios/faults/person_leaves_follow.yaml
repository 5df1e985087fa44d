# Fault: a person leaves the map while being followed. As in missions/follow_walker.yaml, p1
# walks off and the robot follows; 5 s after the follow starts she leaves the map (set_active
# false: invisible to the laser and the costmap). The follow fails at once with "person lost: p1";
# every replanned follow fails the same way when it starts, and after limits.max_replans the
# mission fails with that chain of reasons. The robot stops.
name: fault_person_leaves_follow
description: the followed person leaves the map; the follow fails "person lost", bounded replans, failure
scenario:
  name: house_person_leaves
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot: {start: [-1.6, -3.0, 0.0], radius: 0.22, max_v: 0.3}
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
  - on: {start: follow, delay: 5.0}
    set_active: {person: p1, active: false}
limits: {max_time_s: 300, max_replans: 2}
