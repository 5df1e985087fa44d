// Planner factory: creates a global planner by plugin name from one parameter struct.
// The config names the planner ("astar", "ompl_rrtstar", ...); no plugin loader.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "proxnav/navigation/astar_planner.hpp"
#include "proxnav/navigation/global_planner.hpp"
#include "proxnav/navigation/ompl_planner.hpp"

namespace proxnav::navigation {

struct PlannerParams {
  std::string plugin = "astar";  ///< one of planner_names()
  CostModel cost;                ///< shared by every planner (and the smoother)
  long max_iterations = 0;       ///< A* expansions / OMPL iterations; 0 = unlimited
  OmplParams ompl;               ///< OMPL settings (its cost and algorithm are set from above)
};

/// "astar", "ompl_rrtstar", "ompl_informed_rrtstar", "ompl_prmstar", "ompl_bitstar".
std::vector<std::string> planner_names();

/// The planner for params.plugin, or nullptr for an unknown name.
std::unique_ptr<GlobalPlanner> make_planner(const PlannerParams& params);

}  // namespace proxnav::navigation
