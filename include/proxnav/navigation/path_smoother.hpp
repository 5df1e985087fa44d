// PathSmoother: cost-bounded smoothing of a grid path (shortcuts, resampling, gentle relaxation).
// It never moves the path onto higher-cost or blocked cells and never raises the path's cost.
#pragma once

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/path.hpp"

namespace proxnav::navigation {

struct SmootherParams {
  bool shortcut = true;            ///< line-of-sight shortcutting on the grid
  double resample_step_m = 0.0;    ///< spacing of the output [m]; 0 = the map resolution
  int relax_iterations = 20;       ///< gradient-smoothing sweeps (0 = none)
  double w_data = 0.2;             ///< pull toward the input point
  double w_smooth = 0.3;           ///< pull toward the neighbours' midpoint
};

/// Steps (each keeps the guarantees below):
///  1. shortcut: from each vertex, jump to the farthest later vertex whose straight segment is
///     unblocked, has a max cell cost <= the max of the path it replaces, and a line-integral cost
///     <= that path's cost;
///  2. resample at resample_step_m;
///  3. relax: x_i += w_data (orig_i - x_i) + w_smooth (x_{i-1} + x_{i+1} - 2 x_i); a move is kept
///     only when both adjacent segments stay unblocked, their max cost does not exceed the max
///     cost of the segments they replace, and their cost does not grow.
/// Result: the max cell cost touched and the line-integral cost (cost_model.hpp) never exceed the
/// input's. Start and goal positions and the goal yaw are kept exactly; other yaws follow the direction of
/// travel.
Path smooth_path(const costmap::Costmap2D& map, const Path& path, const CostModel& model,
                 const SmootherParams& params = {});

}  // namespace proxnav::navigation
