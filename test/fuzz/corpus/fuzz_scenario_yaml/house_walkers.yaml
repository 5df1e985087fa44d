# The house with two walking people (PedSim social force) and no standing person: one walks
# between the living room and the kitchen through the 1.2 m doorway, the other between the
# living room and the bedroom. Used by the world benchmark and the escort experiments.
name: house_walkers
map: maps/house.yaml
walls: maps/house_walls.yaml
robot:
  start: [-1.0, -3.0, 0.0]
waypoints:
  - {id: home,         x: -1.0, y: -3.0, r: 0.3}
  - {id: living,       x:  1.0, y: -5.0, r: 0.4}
  - {id: door_living,  x:  4.3, y: -3.0, r: 0.3}
  - {id: door_kitchen, x:  5.7, y: -3.0, r: 0.3}
  - {id: kitchen,      x:  9.0, y: -3.0, r: 0.4}
  - {id: door_bed_out, x: -2.5, y: -0.6, r: 0.3}
  - {id: door_bed_in,  x: -2.5, y:  0.6, r: 0.3}
  - {id: bedroom,      x:  0.0, y:  3.0, r: 0.4}
regions:
  - {id: bathroom, box: [4.0, 0.0, 8.0, 6.0], activity: bathroom, heading_known: false}
people:
  - id: w1
    pose: [1.0, -5.0, 0.0]
    activity: standing
    behaviour: walking
    route: [living, door_living, door_kitchen, kitchen, door_kitchen, door_living]
    cycle: true
    speed: 0.9                      # [m/s]; omit to draw from N(1.34, 0.26)
  - id: w2
    pose: [0.0, 3.0, -1.5708]
    activity: standing
    behaviour: walking
    route: [bedroom, door_bed_in, door_bed_out, living, door_bed_out, door_bed_in]
    cycle: true
