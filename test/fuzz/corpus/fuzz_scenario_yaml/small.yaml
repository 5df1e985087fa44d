# A small scenario for the loader tests: a 10 x 6 m room.
name: small
walls:
  - [0, 0, 10, 0]
  - [10, 0, 10, 6]
boxes: [[4, 2, 5, 3]]
robot:
  start: [1, 1, 0.5]
  max_v: 0.4
laser: {beams: 180, range_max: 5}
rates: {costmap: 10}
waypoints:
  - {id: a, x: 1, y: 5, r: 0.3}
  - {id: b, x: 9, y: 5}
regions:
  - {id: bath, box: [8, 4, 10, 6], activity: bathroom, heading_known: false}
  - {id: nook, polygon: [[0, 3], [2, 3], [1, 4]], activity: cooking}
people:
  - {id: p1, pose: [3, 1, 3.14159], activity: standing}
  - id: w1
    pose: [1, 5]
    type: child
    behaviour: walking
    route: [b, a]
    cycle: false
    speed: 0.8
  - {id: r1, pose: [6, 1, 0], type: elder, behaviour: rotating, heading: 1.5, rate: 0.3}
  - id: s1
    pose: [7, 1]
    behaviour: scripted
    script: [[0, 7, 1, 0], [10, 7, 3, 1.57]]
