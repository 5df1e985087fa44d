#include "proxnav/navigation/planner_factory.hpp"

namespace proxnav::navigation {

std::vector<std::string> planner_names() {
  return {"astar", "ompl_rrtstar", "ompl_informed_rrtstar", "ompl_prmstar", "ompl_bitstar"};
}

std::unique_ptr<GlobalPlanner> make_planner(const PlannerParams& params) {
  if (params.plugin == "astar") return std::make_unique<AStarPlanner>(AStarParams{params.cost, params.max_iterations});
  const std::string prefix = "ompl_";
  if (params.plugin.rfind(prefix, 0) == 0) {
    OmplParams o = params.ompl;
    o.cost = params.cost;
    o.algorithm = params.plugin.substr(prefix.size());
    if (params.max_iterations > 0) o.max_iterations = params.max_iterations;
    if (!OmplPlanner::known_algorithm(o.algorithm)) return nullptr;
    return std::make_unique<OmplPlanner>(o);
  }
  return nullptr;
}

}  // namespace proxnav::navigation
