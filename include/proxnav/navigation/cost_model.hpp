// CostModel: how costmap values turn into path cost, shared by every planner and the smoother.
// Travel cost of a motion = distance [m] * (neutral_cost + cost_factor * cost / 252) (Smac 2D style).
#pragma once

#include <array>
#include <cstdint>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/path.hpp"

namespace proxnav::navigation {

/// Cost model of the planners. The defaults follow Nav2's Smac 2D planner (cost_travel_multiplier
/// 2.0 with a unit neutral cost): a cell of cost 252 costs three times a free cell per metre.
struct CostModel {
  double neutral_cost = 1.0;  ///< cost per metre of free space (> 0)
  /// Weight of the graded cost (>= 0). Default: Nav2 NavFn's weighting (COST_NEUTRAL 50,
  /// COST_FACTOR 0.8: a cell costs 50 + 0.8 c, i.e. 1 + 4.032 c / 252 relative to free space),
  /// the planner of the reference implementation (Nav2 0.3 / Eloquent). Smac 2D uses 2.0.
  double cost_factor = 0.8 * 252.0 / 50.0;
  bool allow_unknown = false; ///< when true, 255 cells are traversable and cost like 252

  /// True when a robot centre may be on a cell of cost c (lethal and inscribed are blocked).
  bool traversable(std::uint8_t c) const {
    if (c == costmap::kNoInformation) return allow_unknown;
    return c < costmap::kInscribedInflatedObstacle;
  }
  /// Cost per metre [1/m] of crossing a traversable cell of cost c.
  double per_metre(std::uint8_t c) const {
    const double g = c == costmap::kNoInformation ? costmap::kMaxNonObstacle : c;
    return neutral_cost + cost_factor * g / static_cast<double>(costmap::kMaxNonObstacle);
  }
};

/// What a straight segment crosses on the grid (every cell it touches, exact grid traversal).
struct SegmentCost {
  bool blocked = false;        ///< touches a non-traversable cell or leaves the map
  std::uint8_t max_cost = 0;   ///< highest cost of a touched cell (255 if off map)
  double cost = 0.0;           ///< line integral of per_metre along the segment (valid if !blocked)
};

/// A CostModel evaluated once per cost value, for callers that cost many segments (the
/// smoother, OMPL's motion checks): the same arithmetic, so the same bits, without a division
/// per cell.
struct CostTable {
  explicit CostTable(const CostModel& model);
  std::array<double, 256> per_metre{};   ///< CostModel::per_metre(c)
  std::array<bool, 256> traversable{};   ///< CostModel::traversable(c)
};

/// Exact traversal (Amanatides-Woo) of the cells touched by the segment a-b [m].
SegmentCost segment_cost(const costmap::Costmap2D& map, const geometry::Vec2& a,
                         const geometry::Vec2& b, const CostModel& model);
/// The same with a precomputed table: identical results.
SegmentCost segment_cost(const costmap::Costmap2D& map, const geometry::Vec2& a,
                         const geometry::Vec2& b, const CostTable& table);

/// Same summary for a whole polyline path (segments' costs added, max and blocked combined).
SegmentCost path_cost(const costmap::Costmap2D& map, const Path& path, const CostModel& model);

}  // namespace proxnav::navigation
