// ClearanceMargin: a costmap whose blocked region is grown by a few cells, for recovery plans.
// Cell-centre inflation lets a path pass within half a cell of a wall square; this adds margin.
#pragma once

#include <span>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/cost_model.hpp"

namespace proxnav::navigation {

/// Writes into `out` a copy of `in` in which every cell within `cells` cells (Chebyshev
/// distance, i.e. the 8-neighbourhood for 1) of a cell `model` does not let a robot centre on
/// (inscribed, lethal; unknown unless allow_unknown) and not such itself becomes 253, so none is
/// planned there. Cells within `keep_radius_m` of a point of `keep` keep their cost: a start
/// next to a wall can step out, a goal on the edge of a keep-out ring (an approach point at
/// r_i + r_robot) stays reachable. `cells` <= 0 copies.
void grow_blocked(const costmap::Costmap2D& in, int cells, const CostModel& model,
                  std::span<const geometry::Vec2> keep, double keep_radius_m,
                  costmap::Costmap2D& out);

}  // namespace proxnav::navigation
