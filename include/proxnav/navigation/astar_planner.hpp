// AStarPlanner: cost-aware 8-connected grid A* on a Nav2 costmap (the default global planner).
// Flat arrays and a bucket queue reused between calls; octile heuristic (admissible, consistent).
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/global_planner.hpp"
#include "proxnav/navigation/bucket_queue.hpp"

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
/// optimum); its reported cost is the exact sum of its edges. After a call that found no path, the next call first floods the start's 4-connected
/// traversable region (diagonals add no connectivity, as they need both sides free): when the goal
/// is not in it, the call fails at once with the same result a full search would give, which keeps
/// the 1 Hz replans cheap while a person blocks a doorway. With a helper thread, every search
/// races the same flood on the helper: when the flood finishes first and the goal is not in the
/// region, the search stops and answers what it would have answered after expanding the whole
/// region (the first no-path of a blockage then costs a flood, not a full search). The answer
/// and last_expansions() never depend on which side finishes first.
class AStarPlanner : public GlobalPlanner {
 public:
  explicit AStarPlanner(AStarParams params = {}) : params_(params) {}
  std::string name() const override { return "astar"; }
  void set_helper(common::HelperThread* helper) override { helper_ = helper; }
  PlanResult plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                  const geometry::Pose2D& goal) override;

  const AStarParams& params() const { return params_; }
  /// Integer cost units of a straight step through free space (one cell at neutral cost): an
  /// edge costs llround(units * step / resolution * per_metre(c) / neutral_cost).
  static constexpr double kUnitsPerStep = 100.0;
  /// Largest edge in units; very heavy graded costs lower the units per step to stay below it.
  static constexpr double kMaxEdgeUnits = 65536.0;
  /// Nodes expanded by the last call (for benchmarks); after a fast no-path answer, the size of
  /// the flooded region (the nodes a full search would have expanded).
  long last_expansions() const { return last_expansions_; }
  /// Whether the last call was answered by the region flood run before the search (after a
  /// no-path). A search stopped by the helper's flood does not count: which side finished first
  /// depends on timing, the answer does not.
  bool last_was_flood() const { return last_was_flood_; }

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
  // The region flood has its own marks (it may run on the helper while the search runs).
  std::vector<std::int32_t> flood_;       // FIFO of the region flood (one slot per cell)
  std::vector<std::uint32_t> flood_seen_;  // == flood_epoch_: visited by the current flood
  std::uint32_t flood_epoch_ = 0;
  common::HelperThread* helper_ = nullptr;
  std::uint32_t epoch_ = 0;
  long last_expansions_ = 0;
  bool last_no_path_ = false;  // the previous call found no path: flood before searching
  bool last_was_flood_ = false;

  void next_epoch();
  /// Size of the start's traversable 4-connected region, or 0 when it contains the goal; -1 when
  /// `stop` became true first (checked every few hundred cells; may be null).
  long flood_region_without(const costmap::Costmap2D& map, std::int32_t start, std::int32_t goal,
                            const double* per_m, const std::atomic<bool>* stop);
};

}  // namespace proxnav::navigation
