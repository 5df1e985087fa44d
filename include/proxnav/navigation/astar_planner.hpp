// AStarPlanner: cost-aware 8-connected grid A* on a Nav2 costmap (the default global planner).
// Flat arrays and a binary heap reused between calls; octile heuristic (admissible).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/global_planner.hpp"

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
class AStarPlanner : public GlobalPlanner {
 public:
  explicit AStarPlanner(AStarParams params = {}) : params_(params) {}
  std::string name() const override { return "astar"; }
  PlanResult plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                  const geometry::Pose2D& goal) override;

  const AStarParams& params() const { return params_; }
  /// Nodes expanded by the last call (for benchmarks).
  long last_expansions() const { return last_expansions_; }

 private:
  AStarParams params_;
  // Search buffers, sized to the map and reused; a node's data is valid when stamp == epoch.
  std::vector<double> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::pair<double, std::int32_t>> heap_;
  std::uint32_t epoch_ = 0;
  long last_expansions_ = 0;
};

}  // namespace proxnav::navigation
