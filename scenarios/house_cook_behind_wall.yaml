# Line of sight: p1 cooks in the kitchen 1 m behind the living room's wall, facing +y, so her
# wide side lobe (sigma_side 1.5 m) reaches 3.4 m west, through the wall into the living room.
# With `line_of_sight: true` (below) the zone ends at the wall; remove that line to see the
# reference's behaviour, where the robot detours around a zone it is not in. Run:
#   proxnav simulate scenarios/house_cook_behind_wall.yaml --goal 4.3 -3.0
name: house_cook_behind_wall
map: maps/house.yaml
walls: maps/house_walls.yaml
robot:
  start: [3.0, -6.4, 0.0]           # living room, 2 m west of the wall; the goal is the doorway
  radius: 0.22
  max_v: 0.3
rates: {sim: 20, costmap: 5, planner: 1, controller: 20}
people:
  - {id: p1, pose: [6.0, -5.5, 1.5707963], radius: 0.25, activity: cooking, behaviour: standing}
costmap:
  social_layer: {line_of_sight: true}
