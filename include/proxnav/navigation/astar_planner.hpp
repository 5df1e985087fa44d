// AStarPlanner: cost-aware 8-connected grid A* on a Nav2 costmap (the default global planner).
// Flat arrays and a bucket queue reused between calls; octile heuristic (admissible, consistent).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/global_planner.hpp"
#include "proxnav/navigation/bucket_queue.hpp"
#include "proxnav/navigation/grid_regions.hpp"

namespace proxnav::navigation {

struct AStarParams {
  CostModel cost;            ///< travel-cost model (edges charge the cost of the cell entered)
  long max_iterations = 0;   ///< node expansions before giving up with kTimeout (0 = no limit)
};

/// Edge (a -> neighbour b): step length [m] * cost.per_metre(cost(b)). Diagonal moves may not cut
/// a corner: both orthogonal cells beside the diagonal must be traversable. The start cell itself
/// may be inscribed (the robot escapes from it), only a lethal start is refused. The returned path
/// runs through cell centres, begins at the exact start and ends at the exact goal pose; its cost
/// is the grid cost (sum of edges).
///
/// The search runs on integer edge costs (kUnitsPerStep per free straight step, NavFn-style):
/// sums are exact, so f never decreases and Dial's bucket queue orders the open list in O(1);
/// among equal f the node queued last leaves first, which runs straight down a corridor of
/// equal-cost paths instead of widening it, and resolves every tie the same way. The path is
/// optimal for the rounded edges (within half a unit per edge, 0.5 % of a free step, of the exact
/// optimum); its reported cost is the exact sum of its edges.
///
/// A search that finds no path expands the start's whole region, which behind a person blocking
/// a doorway is most of a house. So once a search has expanded 1/128 of the map's cells (about
/// what labelling the map's regions costs, GridRegions), it labels them; when the goal is not
/// in the start's region, it stops with the answer the exhausted search would have given (no
/// path, last_expansions() the region's size; a timeout when max_iterations would have stopped
/// it first). After a no-path the next call labels before it searches, so the 1 Hz replans
/// while the doorway stays blocked cost a labelling each.
class AStarPlanner : public GlobalPlanner {
 public:
  explicit AStarPlanner(AStarParams params = {}) : params_(params) {}
  std::string name() const override { return "astar"; }
  PlanResult plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                  const geometry::Pose2D& goal) override;

  const AStarParams& params() const { return params_; }
  /// Integer cost units of a straight step through free space (one cell at neutral cost): an
  /// edge costs llround(units * step / resolution * per_metre(c) / neutral_cost).
  static constexpr double kUnitsPerStep = 100.0;
  /// Largest edge in units; very heavy graded costs lower the units per step to stay below it.
  static constexpr double kMaxEdgeUnits = 65536.0;
  /// Nodes expanded by the last call; after a no-path answer, the size of the start's region
  /// (the nodes the exhausted search expands), however the answer was found.
  long last_expansions() const { return last_expansions_; }
  /// Nodes the last call's search really expanded (0 when it was answered before searching).
  long last_searched() const { return last_searched_; }
  /// Whether the last call was answered by the region labelling before any search (after a
  /// no-path): a no-path that searched nothing (a search expands at least its start).
  bool last_answered_before_search() const { return last_no_path_ && last_searched_ == 0; }
  /// Expansions after which a search labels the regions (1/128 of the map's cells, at least 1).
  static long region_check_after(std::size_t cells) { return std::max<long>(1, static_cast<long>(cells / 128)); }

 private:
  AStarParams params_;
  // Search buffers, sized to the map and reused; a node's g and parent are valid when its mark
  // is 2 * epoch (open) or 2 * epoch + 1 (expanded) of the current call.
  struct Node {
    std::uint64_t g = 0;  // integer cost units (kUnitsPerStep per free straight step)
    std::int32_t parent = -1;
    std::uint32_t mark = 0;
  };
  std::vector<Node> node_;
  BucketQueue open_;  // open nodes by f; an improved node is pushed again
  GridRegions regions_;
  std::uint32_t epoch_ = 0;
  long last_expansions_ = 0;
  long last_searched_ = 0;
  bool last_no_path_ = false;  // the previous call found no path: label before searching

  void next_epoch();
};

}  // namespace proxnav::navigation
