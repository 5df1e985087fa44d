// OmplPlanner: sampling-based global planner (OMPL RRT*, Informed RRT*, PRM*, BIT*) on the costmap.
// The second planner behind GlobalPlanner; OMPL itself is confined to ompl_planner.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/global_planner.hpp"

namespace proxnav::navigation {

struct OmplParams {
  CostModel cost;
  /// "rrtstar" | "informed_rrtstar" | "prmstar" | "bitstar" (BIT* runs with pruning off: OMPL 1.5
  /// crashes now and then with pruning on).
  std::string algorithm = "rrtstar";
  double time_limit_s = 0.1;     ///< wall-clock budget per plan [s] (> 0)
  long max_iterations = 0;       ///< planner iterations (termination checks) per plan; 0 = time only
  std::uint32_t seed = 1;        ///< passed to ompl::RNG::setSeed before each plan (see below)
  double range_m = 0.0;          ///< RRT* steering range [m]; 0 = OMPL's default
  bool shortcut = true;          ///< PathSimplifier::shortcutPath under the cost objective
};

/// R^2 over the map bounds. States are valid on traversable cells; motions are checked exactly on
/// the grid (every touched cell, segment_cost) so no path can cut an inscribed corner. Objective:
/// the line integral of CostModel::per_metre (length + cost integral), motion heuristic
/// neutral_cost * distance (admissible), same cost-to-go heuristic; informed samplers use the
/// path-length ellipse (valid because cost >= neutral_cost * length for neutral_cost >= 1).
/// The result (resampled at the map resolution) is re-checked on the grid and its cost evaluated
/// with path_cost.
///
/// Determinism caveat: OMPL's seed is process-global (ompl::RNG::setSeed seeds the generator of
/// seeds for every RNG created afterwards, in every thread). Each plan() re-seeds it and builds a
/// fresh planner, so with max_iterations set and time_limit_s large, one thread's results repeat
/// for a seed; with a time limit the result depends on machine speed. OMPL's console output is
/// switched off process-wide (algorithms never print).
class OmplPlanner : public GlobalPlanner {
 public:
  explicit OmplPlanner(OmplParams params = {});
  ~OmplPlanner() override;
  std::string name() const override { return "ompl_" + params_.algorithm; }
  PlanResult plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                  const geometry::Pose2D& goal) override;
  const OmplParams& params() const { return params_; }

  /// True for the algorithm names accepted in OmplParams::algorithm.
  static bool known_algorithm(const std::string& name);

 private:
  OmplParams params_;
};

}  // namespace proxnav::navigation
