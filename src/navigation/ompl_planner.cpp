// The only translation unit that includes OMPL (slow to compile; keep it small).
#include "proxnav/navigation/ompl_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace proxnav::navigation {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

geometry::Vec2 xy(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

/// Exact grid check of a straight motion (every touched cell must be traversable).
class GridMotionValidator : public ob::MotionValidator {
 public:
  GridMotionValidator(const ob::SpaceInformationPtr& si, const costmap::Costmap2D& map,
                      const CostModel& model)
      : ob::MotionValidator(si), map_(map), table_(model) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = !segment_cost(map_, xy(s1), xy(s2), table_).blocked;
    if (ok) ++valid_; else ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // Walk at half a cell to the last valid point.
    const auto a = xy(s1), b = xy(s2);
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * map_.resolution()))));
    double t_ok = 0.0;
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      if (segment_cost(map_, a, a + t * (b - a), table_).blocked) break;
      t_ok = t;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t_ok, last_valid.first);
    last_valid.second = t_ok;
    return false;
  }

 private:
  const costmap::Costmap2D& map_;
  const CostTable table_;
};

/// Path cost = line integral of per_metre / neutral_cost: the length weighted by the graded
/// cost, in metres of free space. Dividing by neutral_cost changes no path's rank, and makes
/// every path cost at least its length, which OMPL's path-length informed sampler assumes (its
/// ellipse has the cost as its transverse diameter). Before, a neutral_cost of 50 (NavFn's
/// default) made that ellipse 50 times too wide, and BIT*'s sampler looped inside OMPL, past the
/// time limit and deaf to Ctrl-C, for ever; 1, the default, gives the same costs as before.
class CostmapObjective : public ob::OptimizationObjective {
 public:
  CostmapObjective(const ob::SpaceInformationPtr& si, const costmap::Costmap2D& map,
                   const CostModel& model, const geometry::Vec2& goal)
      : ob::OptimizationObjective(si), map_(map), scale_(1.0 / model.neutral_cost), table_(model), goal_(goal) {
    description_ = "costmap line integral";
    setCostToGoHeuristic([this](const ob::State* s, const ob::Goal*) { return ob::Cost((xy(s) - goal_).norm()); });
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const auto sc = segment_cost(map_, xy(s1), xy(s2), table_);
    // Blocked motions are rejected by the validator; price them high in case a planner asks.
    return ob::Cost(sc.blocked ? 1e9 : sc.cost * scale_);
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost((xy(s1) - xy(s2)).norm());
  }
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    return std::make_shared<ob::PathLengthDirectInfSampler>(pdef, max_calls);
  }

 private:
  const costmap::Costmap2D& map_;
  const double scale_;
  const CostTable table_;
  geometry::Vec2 goal_;
};

}  // namespace

bool OmplPlanner::known_algorithm(const std::string& name) {
  return name == "rrtstar" || name == "informed_rrtstar" || name == "prmstar" || name == "bitstar";
}

OmplPlanner::OmplPlanner(OmplParams params) : params_(std::move(params)) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
}

OmplPlanner::~OmplPlanner() = default;

PlanResult OmplPlanner::plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                             const geometry::Pose2D& goal) {
  const CostModel& model = params_.cost;
  const auto sc = map.world_to_map(start.x, start.y);
  if (!sc) return PlanResult::failure(PlanFailure::kStartOffMap, "start is off the map");
  const auto gc = map.world_to_map(goal.x, goal.y);
  if (!gc) return PlanResult::failure(PlanFailure::kGoalOffMap, "goal is off the map");
  if (!model.traversable(map.cost(sc->x, sc->y)))
    return PlanResult::failure(PlanFailure::kStartBlocked,
                               "start cell has cost " + std::to_string(map.cost(sc->x, sc->y)));
  if (!model.traversable(map.cost(gc->x, gc->y)))
    return PlanResult::failure(PlanFailure::kGoalBlocked,
                               "goal cell has cost " + std::to_string(map.cost(gc->x, gc->y)));
  if (!known_algorithm(params_.algorithm))
    return PlanResult::failure(PlanFailure::kNoPath, "unknown OMPL algorithm " + params_.algorithm);

  ompl::RNG::setSeed(params_.seed == 0 ? 1 : params_.seed);
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.origin_x());
  bounds.setLow(1, map.origin_y());
  bounds.setHigh(0, map.origin_x() + map.size_x_m());
  bounds.setHigh(1, map.origin_y() + map.size_y_m());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map, &model](const ob::State* s) {
    const auto p = xy(s);
    const auto c = map.cost_at(p.x(), p.y());
    return c && model.traversable(*c);
  });
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si, map, model));
  si->setStateValidityCheckingResolution(0.5 * map.resolution() / space->getMaximumExtent());
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  s[0] = start.x;
  s[1] = start.y;
  g[0] = goal.x;
  g[1] = goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g, 0.5 * map.resolution());
  auto objective = std::make_shared<CostmapObjective>(si, map, model, goal.position());
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner;
  if (params_.algorithm == "rrtstar") {
    auto p = std::make_shared<og::RRTstar>(si);
    if (params_.range_m > 0.0) p->setRange(params_.range_m);
    planner = p;
  } else if (params_.algorithm == "informed_rrtstar") {
    auto p = std::make_shared<og::InformedRRTstar>(si);
    if (params_.range_m > 0.0) p->setRange(params_.range_m);
    planner = p;
  } else if (params_.algorithm == "prmstar") {
    planner = std::make_shared<og::PRMstar>(si);
  } else {
    auto p = std::make_shared<og::BITstar>(si);
    p->setPruning(false);
    planner = p;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Time and iteration budget; once fired it stays fired (OMPL requires that). Atomics: PRM*
  // evaluates the condition from its own solution-checking thread too.
  const auto t0 = std::chrono::steady_clock::now();
  const double limit = params_.time_limit_s;
  const long max_it = params_.max_iterations;
  auto fired = std::make_shared<std::atomic<bool>>(false);
  auto count = std::make_shared<std::atomic<long>>(0);
  ob::PlannerTerminationCondition ptc([=] {
    if (fired->load(std::memory_order_relaxed)) return true;
    const long n = count->fetch_add(1, std::memory_order_relaxed) + 1;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el >= limit || (max_it > 0 && n > max_it)) fired->store(true, std::memory_order_relaxed);
    return fired->load(std::memory_order_relaxed);
  });
  planner->solve(ptc);
  if (!pdef->hasExactSolution())
    return PlanResult::failure(PlanFailure::kTimeout,
                               "OMPL " + params_.algorithm + " found no path within the budget");

  auto& sol = *pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathGeometric path(sol);
  if (params_.shortcut) {
    og::PathSimplifier simplifier(si, pdef->getGoal(), objective);
    simplifier.shortcutPath(path);
  }
  // Vertices (exact start and goal at the ends), resampled at about one cell for the follower.
  std::vector<geometry::Vec2> pts;
  pts.push_back(start.position());
  for (std::size_t i = 1; i + 1 < path.getStateCount(); ++i) pts.push_back(xy(path.getState(i)));
  pts.push_back(goal.position());
  PlanResult r;
  r.path.poses.push_back(start);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const geometry::Vec2 d = pts[i] - pts[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / map.resolution() - 1e-9)));
    for (int k = 1; k <= n; ++k) {
      const geometry::Vec2 q = pts[i - 1] + d * (static_cast<double>(k) / n);
      r.path.poses.push_back({q.x(), q.y(), 0.0});
    }
  }
  r.path.poses.back() = goal;
  for (std::size_t i = 0; i + 1 < r.path.poses.size(); ++i)
    r.path.poses[i].yaw = std::atan2(r.path.poses[i + 1].y - r.path.poses[i].y,
                                     r.path.poses[i + 1].x - r.path.poses[i].x);
  const auto check = path_cost(map, r.path, model);
  if (check.blocked)
    return PlanResult::failure(PlanFailure::kNoPath, "OMPL path failed the grid check");
  r.ok = true;
  r.cost = check.cost;
  return r;
}

}  // namespace proxnav::navigation
