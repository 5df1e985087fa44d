// line_of_sight: whether a straight segment crosses an occupied (lethal) cell of a grid.
// The social layer's `line_of_sight` option uses it so that proxemic zones stop at walls.
#pragma once

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::costmap {

/// True when the segment from `from` to `to` [m] passes through no cell of `occupancy` whose
/// cost is kLethalObstacle, not counting the cells that contain `from` and `to` themselves.
/// Every cell the segment touches counts, also one it only grazes at a corner (where the segment
/// passes exactly through a grid corner, both side cells are checked), so a wall one cell thick
/// drawn diagonally does not let a zone through. Cells off the grid never occlude.
bool line_of_sight(const Costmap2D& occupancy, const geometry::Vec2& from, const geometry::Vec2& to);

}  // namespace proxnav::costmap
