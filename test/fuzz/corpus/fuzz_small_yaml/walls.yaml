# The bundled house, drawn as wall segments (proxnav walls format, all lengths in metres).
# Generate the map_server files with:
#   proxnav map-from-walls scenarios/maps/house_walls.yaml --out scenarios/maps/house.yaml
# Rooms: living room x in [-5, 5], y in [-7, 0] (robot home (-1, -3), standing person (2.5, -3));
# kitchen x in [5, 13], y in [-7, 0] behind a 1.2 m doorway at y in [-3.6, -2.4];
# bedroom x in [-5, 4], bathroom x in [4, 8], study x in [8, 13] above y = 0, each with a 1.0 m door.
resolution: 0.05        # [m/cell] of the generated map (400 x 300 cells)
origin: [-6.0, -8.0]    # [m] lower-left corner of the map
size: [20.0, 15.0]      # [m]
wall_thickness: 0.10    # [m]
walls:                  # [x1, y1, x2, y2]; horizontal outer walls run 0.05 m past the corners
  # outer walls
  - [-5.05, -7.0, 13.05, -7.0]
  - [-5.05, 6.0, 13.05, 6.0]
  - [-5.0, -7.0, -5.0, 6.0]
  - [13.0, -7.0, 13.0, 6.0]
  # living room | kitchen, doorway y in [-3.6, -2.4]
  - [5.0, -7.0, 5.0, -3.6]
  - [5.0, -2.4, 5.0, 0.0]
  # y = 0 wall with doors x in [-3, -2] (bedroom), [5.5, 6.5] (bathroom), [10, 11] (study)
  - [-5.0, 0.0, -3.0, 0.0]
  - [-2.0, 0.0, 5.5, 0.0]
  - [6.5, 0.0, 10.0, 0.0]
  - [11.0, 0.0, 13.0, 0.0]
  # bedroom | bathroom | study
  - [4.0, 0.0, 4.0, 6.0]
  - [8.0, 0.0, 8.0, 6.0]
boxes:                  # furniture [xmin, ymin, xmax, ymax], filled
  - [-4.2, -6.2, -3.0, -5.2]   # living-room table
  - [-4.8, -1.5, -3.2, -0.8]   # sofa
  - [12.3, -6.5, 12.9, -1.0]   # kitchen counter
  - [-4.8, 3.5, -2.8, 5.8]     # bed
