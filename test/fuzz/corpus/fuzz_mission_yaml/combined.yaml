# Approach p1 in the living room, escort p1 to the kitchen, return home. Once in the kitchen p1
# starts cooking: the event switches p1's activity, so after the escorting profile is popped the
# social layer draws the wide-sided cooking zone and the way home keeps clear of it.
name: combined
description: approach, escort to the kitchen, return home; p1 starts cooking in the kitchen
scenario:
  name: house_combined
  map: ../maps/house.yaml
  walls: ../maps/house_walls.yaml
  robot:
    start: [-1.0, -3.0, 0.0]            # home
    radius: 0.22
    max_v: 0.3
  waypoints:
    - {id: home,         x: -1.0, y: -3.0, r: 0.3}
    - {id: door_living,  x:  4.3, y: -3.0, r: 0.3}
    - {id: door_kitchen, x:  5.7, y: -3.0, r: 0.3}
    - {id: kitchen,      x:  8.0, y: -3.0, r: 0.5}
  people:
    - {id: p1, pose: [2.5, -3.0, 3.14159265], radius: 0.25, activity: standing, behaviour: standing}
domain: ../../domains/social_nav.pddl
problem: ../../domains/problems/mission_combined.pddl
bindings:
  r1: robot
  p1: {person: p1}
  home: {waypoint: home}
  living_room: {waypoint: home}         # the robot meets p1 from where it starts
  kitchen: {waypoint: kitchen}
condition: proposed
actions:
  approach: {timeout_s: 120}
  escort: {timeout_s: 250}
  move: {timeout_s: 200}
events:
  - on: {start: escort}
    start_route: {person: p1, waypoints: [door_living, door_kitchen, kitchen], cycle: false, speed: 0.25}
  - on: {end: escort, delay: 1.0}
    set_activity: {person: p1, activity: cooking}
limits: {max_time_s: 500, max_replans: 2}
