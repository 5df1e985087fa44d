// A costmap's cells as CSV (mx, my, x_m, y_m, cost), for checking cell costs outside C++: the
// numbers behind a `proxnav render` picture (`--costs FILE.csv`).
#pragma once

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/io/csv.hpp"

namespace proxnav::io {

/// One row per cell, row by row from the origin (my = 0 first, mx rising within a row): the cell
/// indices, its centre [m, to the nanometre] and its cost (Nav2 values: 0 free, 1..252 graded, 253 inscribed, 254
/// lethal, 255 unknown).
CsvWriter costmap_csv(const costmap::Costmap2D& grid);

}  // namespace proxnav::io
