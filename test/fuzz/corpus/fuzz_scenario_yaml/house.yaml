# The bundled house scenario (paper Table 1 set-up): robot home at (-1, -3) facing +x, one person
# standing at (2.5, -3), 3.5 m away, facing the robot. Rooms and doors: scenarios/maps/house_walls.yaml.
name: house
map: maps/house.yaml              # map_server map for the costmap's static layer
walls: maps/house_walls.yaml      # the same house as segments, for the laser and collisions
robot:
  start: [-1.0, -3.0, 0.0]        # x [m], y [m], yaw [rad]
  radius: 0.22                    # [m]
  max_v: 0.3                      # [m/s] (paper)
  max_w: 1.8                      # [rad/s]
  acc_v: 2.5                      # [m/s^2]
  acc_w: 3.2                      # [rad/s^2]
laser: {beams: 360, range_min: 0.05, range_max: 6.0}
rates: {sim: 20, costmap: 5, planner: 1, controller: 20}   # [Hz]
waypoints:                        # r: arrival radius [m]
  - {id: home,          x: -1.0, y: -3.0, r: 0.3}
  - {id: living,        x:  1.0, y: -5.0, r: 0.4}
  - {id: door_living,   x:  4.3, y: -3.0, r: 0.3}
  - {id: door_kitchen,  x:  5.7, y: -3.0, r: 0.3}
  - {id: kitchen,       x:  9.0, y: -3.0, r: 0.4}
  - {id: door_bath_out, x:  6.0, y: -0.6, r: 0.3}
  - {id: door_bath_in,  x:  6.0, y:  0.6, r: 0.3}
  - {id: bathroom,      x:  6.0, y:  3.0, r: 0.4}
  - {id: door_bed_out,  x: -2.5, y: -0.6, r: 0.3}
  - {id: door_bed_in,   x: -2.5, y:  0.6, r: 0.3}
  - {id: bedroom,       x:  0.0, y:  3.0, r: 0.4}
  - {id: door_study_out, x: 10.5, y: -0.6, r: 0.3}
  - {id: door_study_in,  x: 10.5, y:  0.6, r: 0.3}
  - {id: study,         x: 10.5, y:  3.0, r: 0.4}
regions:
  # Anyone in the bathroom gets the "bathroom" profile with an unknown heading (SPEC §3).
  - {id: bathroom, box: [4.0, 0.0, 8.0, 6.0], activity: bathroom, heading_known: false}
people:
  - id: p1
    pose: [2.5, -3.0, 3.14159265]   # facing the robot
    radius: 0.25
    type: adult
    activity: standing
    behaviour: standing
# costmap: omitted, so the default layered costmap is used (static, obstacle, people filter,
# inflation, social; see the README's costmap section for the keys).
