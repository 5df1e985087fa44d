// GlobalPlanner: the interface of every global planner (grid A*, OMPL adapter) on a costmap.
// A planner turns (costmap, start, goal) into a path or a failure with a reason.
#pragma once

#include <string>
#include <string_view>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/path.hpp"

namespace proxnav::navigation {

enum class PlanFailure {
  kNone,
  kNoPath,        ///< start and goal are not connected through traversable cells
  kStartBlocked,  ///< the start cell is lethal (or, for sampling planners, inscribed)
  kGoalBlocked,   ///< the goal cell is lethal, inscribed or (allow_unknown false) unknown
  kStartOffMap,
  kGoalOffMap,
  kTimeout,       ///< iteration or time budget spent without a path
};

std::string_view to_string(PlanFailure f);

struct PlanResult {
  bool ok = false;
  Path path;                           ///< start pose first, goal pose (with goal yaw) last
  double cost = 0.0;                   ///< path cost under the planner's CostModel (when ok)
  PlanFailure reason = PlanFailure::kNone;
  std::string text;                    ///< human-readable detail of a failure

  static PlanResult failure(PlanFailure r, std::string t) {
    PlanResult p;
    p.reason = r;
    p.text = std::move(t);
    return p;
  }
};

class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  /// Plugin name ("astar", "ompl_rrtstar", ...).
  virtual std::string name() const = 0;
  /// Plans from start to goal on the costmap. Never throws for planning failures.
  virtual PlanResult plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                          const geometry::Pose2D& goal) = 0;
};

}  // namespace proxnav::navigation
