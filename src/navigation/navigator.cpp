#include "proxnav/navigation/navigator.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "proxnav/geometry/angles.hpp"
#include "proxnav/navigation/clearance_margin.hpp"

namespace proxnav::navigation {

std::string_view to_string(NavStatus s) {
  switch (s) {
    case NavStatus::kIdle: return "idle";
    case NavStatus::kRunning: return "running";
    case NavStatus::kSucceeded: return "succeeded";
    case NavStatus::kFailed: return "failed";
    case NavStatus::kCanceled: return "canceled";
  }
  return "unknown";
}

std::string_view to_string(FailureReason r) {
  switch (r) {
    case FailureReason::kNone: return "none";
    case FailureReason::kNoPath: return "no_path";
    case FailureReason::kStuck: return "stuck";
    case FailureReason::kTimeout: return "timeout";
    case FailureReason::kCollision: return "collision";
    case FailureReason::kGoalBlocked: return "goal_blocked";
  }
  return "unknown";
}

namespace {
/// A parameter in a message: "0.05", "10", "1e+300" (std::to_string wrote 0.050000, or 300 digits).
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::unique_ptr<GlobalPlanner> planner_or_throw(const PlannerParams& p) {
  auto planner = make_planner(p);
  if (!planner) throw std::invalid_argument("unknown planner plugin '" + p.plugin + "'");
  return planner;
}
}  // namespace

Navigator::Navigator(NavigatorParams params)
    : Navigator(params, planner_or_throw(params.planner)) {}

Navigator::Navigator(NavigatorParams params, std::unique_ptr<GlobalPlanner> planner)
    : params_(std::move(params)), planner_(std::move(planner)), controller_(params_.controller),
      tolerance_(params_.tolerance) {
  if (!planner_) throw std::invalid_argument("Navigator needs a planner");
}

void Navigator::set_goal(const geometry::Pose2D& goal) { set_goal(goal, params_.tolerance); }

void Navigator::set_goal(const geometry::Pose2D& goal, const GoalTolerance& tolerance) {
  goal_ = goal;
  tolerance_ = tolerance;
  status_ = NavStatus::kRunning;
  set_path({});
  need_plan_ = true;
  goal_started_ = true;
  collision_ = false;
  xy_reached_ = false;
  planning_failures_ = 0;
  plan_count_ = 0;
  held_since_s_ = -1.0;
  recovering_ = false;
  backing_up_ = false;
  last_ = {};
}

void Navigator::update_goal(const geometry::Pose2D& goal) {
  if (status_ != NavStatus::kRunning) {
    set_goal(goal, tolerance_);
    return;
  }
  goal_ = goal;
  need_plan_ = true;
  xy_reached_ = false;
}

void Navigator::cancel() {
  if (status_ == NavStatus::kRunning || status_ == NavStatus::kIdle) {
    status_ = NavStatus::kCanceled;
    last_ = {{}, NavStatus::kCanceled, FailureReason::kNone, "canceled"};
  }
}

void Navigator::report_collision() { collision_ = true; }

void Navigator::report_guard(bool held) {
  if (!held || status_ != NavStatus::kRunning) {
    held_since_s_ = -1.0;
  } else if (held_since_s_ < 0.0) {
    held_since_s_ = last_tick_s_;
  }
}

NavCommand Navigator::finish(NavStatus s, FailureReason r, std::string text) {
  status_ = s;
  last_ = {{}, s, r, std::move(text)};
  return last_;
}

void Navigator::set_path(Path p) {
  path_ = std::move(p);
  blocked_rev_ = 0;  // the per-segment checks belong to the old path
}

bool Navigator::path_blocked_ahead(const costmap::Costmap2D& map, const geometry::Pose2D& pose,
                                   std::uint64_t revision) {
  if (path_.poses.size() < 2) return false;
  if (revision == 0 || revision != blocked_rev_) {
    segment_blocked_.assign(path_.poses.size(), -1);
    blocked_rev_ = revision;
  }
  const std::size_t from = RegulatedPurePursuit::closest_index(path_, pose);
  // Segments right at the robot are skipped: the robot may sit on an inscribed cell it is
  // escaping from, and that must not trigger a replan every tick.
  const double skip = 1.5 * map.resolution();
  for (std::size_t i = from + 1; i < path_.poses.size(); ++i) {
    const auto& a = path_.poses[i - 1];
    if (geometry::distance(a, pose) < skip) continue;
    std::int8_t& known = segment_blocked_[i];
    if (known < 0) known = segment_cost(map, a.position(), path_.poses[i].position(), cost_table_).blocked ? 1 : 0;
    if (known) return true;
  }
  return false;
}

NavCommand Navigator::tick(double time_s, const geometry::Pose2D& pose,
                           const geometry::Twist2D& velocity, const costmap::Costmap2D& costmap,
                           std::uint64_t costmap_revision) {
  if (status_ == NavStatus::kIdle) return {};
  if (status_ != NavStatus::kRunning) return last_;
  const double dt = have_last_tick_ ? std::max(0.0, time_s - last_tick_s_) : 0.0;
  last_tick_s_ = time_s;
  have_last_tick_ = true;
  if (goal_started_) {
    goal_started_ = false;
    goal_start_s_ = time_s;
    progress_pose_ = pose;
    progress_time_s_ = time_s;
    last_plan_s_ = time_s;
  }

  if (collision_) return finish(NavStatus::kFailed, FailureReason::kCollision, "collision reported");
  if (params_.goal_timeout_s > 0.0 && time_s - goal_start_s_ >= params_.goal_timeout_s)
    return finish(NavStatus::kFailed, FailureReason::kTimeout,
                  "goal not reached within " + std::to_string(params_.goal_timeout_s) + " s");

  // Progress checker.
  if (geometry::distance(pose, progress_pose_) > params_.required_movement_radius_m) {
    progress_pose_ = pose;
    progress_time_s_ = time_s;
  } else if (time_s - progress_time_s_ > params_.movement_time_allowance_s) {
    return finish(NavStatus::kFailed, FailureReason::kStuck,
                  "moved less than " + short_number(params_.required_movement_radius_m) + " m in " +
                      short_number(params_.movement_time_allowance_s) + " s");
  }

  // Goal checker (stateful like Nav2's: once the position is reached, only rotate).
  if (!xy_reached_ && geometry::distance(pose, goal_) <= tolerance_.xy_m) xy_reached_ = true;
  if (xy_reached_) {
    const double yaw_err = geometry::angle_diff(goal_.yaw, pose.yaw);
    if (!tolerance_.check_yaw || std::abs(yaw_err) <= tolerance_.yaw_rad)
      return finish(NavStatus::kSucceeded, FailureReason::kNone, "goal reached");
    progress_time_s_ = time_s;  // turning in place is progress
    return {controller_.rotate(yaw_err, velocity, dt), NavStatus::kRunning, FailureReason::kNone, {}};
  }

  // Recovery: the guard has held the robot too long; back up, then plan with a margin.
  if (params_.recovery_after_s > 0.0 && held_since_s_ >= 0.0 &&
      time_s - held_since_s_ >= params_.recovery_after_s - 1e-9) {
    held_since_s_ = -1.0;  // a hold that goes on after this recovery starts the next one
    recovering_ = params_.recovery_margin_cells > 0;
    ++recoveries_;
    need_plan_ = true;
    if (params_.recovery_backup_m > 0.0 && params_.recovery_backup_speed > 0.0) {
      backing_up_ = true;
      backup_from_ = pose;
      backup_until_s_ = time_s + 2.0 * params_.recovery_backup_m / params_.recovery_backup_speed;
    }
  }
  if (backing_up_) {
    if (geometry::distance(pose, backup_from_) < params_.recovery_backup_m && time_s < backup_until_s_)
      return {{-params_.recovery_backup_speed, 0.0}, NavStatus::kRunning, FailureReason::kNone, "backing up"};
    backing_up_ = false;
  }

  // Planning: on a new goal, at the replan rate, or when the path ahead became blocked.
  const bool blocked = path_blocked_ahead(costmap, pose, costmap_revision);
  if (need_plan_ || blocked || time_s - last_plan_s_ >= params_.replan_period_s) {
    need_plan_ = false;
    last_plan_s_ = time_s;
    ++plan_count_;
    // In recovery: the widest margin (recovery_margin_cells down to 1) that leaves a way, else
    // none. The start's and the goal's neighbourhoods keep their costs: the robot beside the
    // jamb steps out, an approach point on a keep-out ring stays reachable.
    const costmap::Costmap2D* plan_map = &costmap;
    PlanResult r;
    const geometry::Vec2 ends[] = {pose.position(), goal_.position()};
    for (int m = recovering_ ? params_.recovery_margin_cells : 0; m >= 1; --m) {
      grow_blocked(costmap, m, params_.planner.cost, ends,
                   (m + 1) * costmap.resolution(), margin_map_);
      r = planner_->plan(margin_map_, pose, goal_);
      if (r.ok) {
        plan_map = &margin_map_;
        break;
      }
    }
    if (plan_map == &costmap) r = planner_->plan(costmap, pose, goal_);
    if (r.ok) {
      planning_failures_ = 0;
      set_path(params_.smooth_path ? smooth_path(*plan_map, r.path, params_.planner.cost, params_.smoother)
                                   : std::move(r.path));
    } else {
      ++planning_failures_;
      if (planning_failures_ >= params_.max_planning_failures) {
        const FailureReason reason = r.reason == PlanFailure::kGoalBlocked ? FailureReason::kGoalBlocked
                                                                          : FailureReason::kNoPath;
        return finish(NavStatus::kFailed, reason,
                      std::string(to_string(r.reason)) + ": " + r.text);
      }
      if (blocked) set_path({});  // keep a still-clear old path, drop a blocked one
    }
  }
  if (path_.empty()) return {{}, NavStatus::kRunning, FailureReason::kNone, "waiting for a path"};
  return {controller_.compute(pose, velocity, path_, &costmap, dt), NavStatus::kRunning,
          FailureReason::kNone, {}};
}

}  // namespace proxnav::navigation
