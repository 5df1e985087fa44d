// GridRegions: the 4-connected regions of a costmap's traversable cells, labelled by row runs.
// A whole house map in tens of microseconds: how A* knows early that a goal cannot be reached.
#pragma once

#include <cstdint>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/navigation/cost_model.hpp"

namespace proxnav::navigation {

/// Each row's maximal runs of traversable cells, joined with the overlapping runs of the row
/// below (union-find). Two traversable cells share a region exactly when a path of traversable
/// 4-neighbours joins them; for A*'s moves (8-connected, a diagonal only with both cells beside it
/// traversable) the regions are the same. Buffers are kept between calls.
class GridRegions {
 public:
  /// Labels the cells the model finds traversable (CostModel::traversable: below inscribed, and
  /// unknown when allow_unknown). Rows are read eight cells per step.
  void label(const costmap::Costmap2D& map, const CostModel& model);

  /// What a flood from (sx, sy) through traversable 4-neighbours reaches: its cells (the start
  /// counts itself even when it is not traversable, as a planner's inscribed start does) and
  /// whether the cell (gx, gy) is among them. Cells must be on the labelled map.
  struct Reach {
    long cells = 0;
    bool contains_goal = false;
  };
  Reach reach(int sx, int sy, int gx, int gy) const;

  /// Region of a traversable cell, -1 for a blocked one (ids are stable until the next label()).
  int region_of(int x, int y) const;
  /// Cells of a region.
  long cells(int region) const { return cells_[static_cast<std::size_t>(region)]; }
  /// Runs of the last labelling (for benchmarks).
  std::size_t runs() const { return x0_.size(); }

 private:
  int nx_ = 0, ny_ = 0;
  // Run r covers x0_[r] <= x < x1_[r] of its row; the rows' runs are row_begin_[y] ..
  // row_begin_[y + 1]. root_[r] is the run's region (a run index); cells_ is indexed by region.
  std::vector<std::int32_t> x0_, x1_, row_begin_, root_;
  std::vector<long> cells_;
  std::vector<std::uint64_t> bits_;  // one row's traversable cells, bit x

  std::int32_t find(std::int32_t r);
  int run_at(int x, int y) const;
};

}  // namespace proxnav::navigation
