// Navigator: NavigateToPose semantics on a costmap (plan, smooth, follow, replan, fail with reason).
// The mission runner ticks it with (time, pose, velocity, costmap) and applies the returned twist.
#pragma once

#include <cstdint>
#include <vector>

#include <memory>
#include <string>
#include <string_view>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/global_planner.hpp"
#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/motion_guard.hpp"
#include "proxnav/navigation/path.hpp"
#include "proxnav/navigation/path_smoother.hpp"
#include "proxnav/navigation/planner_factory.hpp"
#include "proxnav/navigation/regulated_pure_pursuit.hpp"

namespace proxnav::navigation {

/// Goal tolerance. Nav2's SimpleGoalChecker ships 0.25 m / 0.25 rad; we default tighter (0.1 m,
/// 0.2 rad) because approach goals sit at proxemic distances where 0.25 m is a large fraction.
struct GoalTolerance {
  double xy_m = 0.1;      ///< xy_goal_tolerance [m]
  double yaw_rad = 0.2;   ///< yaw_goal_tolerance [rad]
  bool check_yaw = true;  ///< false: succeed on position alone
};

struct NavigatorParams {
  PlannerParams planner;
  bool smooth_path = true;
  SmootherParams smoother;
  RppParams controller;
  GoalTolerance tolerance;
  double replan_period_s = 1.0;   ///< replan at 1 Hz (Nav2's default BT RateController)
  /// Progress checker (Nav2 SimpleProgressChecker): stuck when the robot stays within
  /// required_movement_radius_m of where it was for movement_time_allowance_s.
  double required_movement_radius_m = 0.5;
  double movement_time_allowance_s = 10.0;
  double goal_timeout_s = 300.0;  ///< per goal from set_goal [s]; 0 = none
  /// Consecutive failed plans (at the replan rate) tolerated before the goal fails; while
  /// waiting the robot keeps following a still-clear old path, or stops.
  int max_planning_failures = 3;
  /// Recovery (Nav2 runs recoveries from its behaviour tree; this is the one proxnav needs):
  /// when the motion guard has held the robot this long without a break (`report_guard`; a hold
  /// that goes on starts another recovery after as long again), the robot backs up
  /// `recovery_backup_m` straight back at `recovery_backup_speed` (the guard still checks it;
  /// given up after twice the time it needs), and the rest of the goal is planned on a costmap
  /// whose blocked region is grown by `recovery_margin_cells` (grow_blocked; fewer cells, down
  /// to none, where that closes the way). Why: cell-centre inflation admits paths whose body
  /// comes within half a cell of a wall square, where the guard, checking the exact squares,
  /// stops the robot; replanning on the same costmap gives the same path, and a robot touching
  /// the jamb cannot drive onto a path one cell aside without backing off first.
  /// recovery_after_s 0 = never.
  double recovery_after_s = 2.0;
  int recovery_margin_cells = 2;
  double recovery_backup_m = 0.25;
  double recovery_backup_speed = 0.1;
  /// The collision monitor the mission runner applies to every command (walls from the static
  /// map, people's keep-out discs); see MotionGuard.
  MotionGuardParams guard;
};

enum class NavStatus { kIdle, kRunning, kSucceeded, kFailed, kCanceled };
enum class FailureReason { kNone, kNoPath, kStuck, kTimeout, kCollision, kGoalBlocked };

std::string_view to_string(NavStatus s);
std::string_view to_string(FailureReason r);

struct NavCommand {
  geometry::Twist2D twist;             ///< command for this tick (zero unless running)
  NavStatus status = NavStatus::kIdle;
  FailureReason reason = FailureReason::kNone;
  std::string text;                    ///< detail of a failure (planner's text, ...)
};

class Navigator {
 public:
  /// Builds the planner named in params.planner.plugin; throws std::invalid_argument for an unknown
  /// name (the YAML loader validates names first).
  explicit Navigator(NavigatorParams params = {});
  /// Uses a caller-supplied planner (tests, benchmarks).
  Navigator(NavigatorParams params, std::unique_ptr<GlobalPlanner> planner);

  /// Starts a new goal (resets timeout, progress checker, collision flag; plans on the next tick).
  void set_goal(const geometry::Pose2D& goal);
  void set_goal(const geometry::Pose2D& goal, const GoalTolerance& tolerance);
  /// Moves the goal of the running task (escort/follow): replans on the next tick, keeps the
  /// timeout clock and progress checker. Starts a goal when idle or finished.
  void update_goal(const geometry::Pose2D& goal);
  /// Stops the goal; tick() then returns kCanceled with a zero twist.
  void cancel();
  /// The caller (simulation) reports a collision; the goal fails with kCollision.
  void report_collision();
  /// The caller reports, after each tick, whether the motion guard held back that tick's command
  /// (stopped its forward motion). Held for `recovery_after_s` in a row starts the recovery.
  void report_guard(bool held);

  /// One control step at time_s [s] with the robot's pose and measured twist.
  NavCommand tick(double time_s, const geometry::Pose2D& pose, const geometry::Twist2D& velocity,
                  const costmap::Costmap2D& costmap) {
    return tick(time_s, pose, velocity, costmap, 0);
  }
  /// The same, with a revision number of the costmap's content (changes whenever any cell may
  /// have changed; 0 = unknown): while it stays, the path's per-segment blocked checks are
  /// reused instead of recomputed every tick.
  NavCommand tick(double time_s, const geometry::Pose2D& pose, const geometry::Twist2D& velocity,
                  const costmap::Costmap2D& costmap, std::uint64_t costmap_revision);

  NavStatus status() const { return status_; }
  const geometry::Pose2D& goal() const { return goal_; }
  /// The path being followed (smoothed), empty before the first plan.
  const Path& path() const { return path_; }
  /// Number of plans computed for the current goal (successful or not).
  int plan_count() const { return plan_count_; }
  /// True while the current goal is planned with the recovery margin.
  bool recovering() const { return recovering_; }
  /// Recoveries started since construction (each hold of recovery_after_s starts one).
  int recoveries() const { return recoveries_; }
  const NavigatorParams& params() const { return params_; }
  const GlobalPlanner& planner() const { return *planner_; }

 private:
  NavCommand finish(NavStatus s, FailureReason r, std::string text);
  bool path_blocked_ahead(const costmap::Costmap2D& map, const geometry::Pose2D& pose,
                          std::uint64_t revision);
  void set_path(Path p);

  NavigatorParams params_;
  CostTable cost_table_{params_.planner.cost};  // for the per-segment blocked checks
  std::unique_ptr<GlobalPlanner> planner_;
  RegulatedPurePursuit controller_;
  NavStatus status_ = NavStatus::kIdle;
  geometry::Pose2D goal_;
  GoalTolerance tolerance_;
  Path path_;
  // Blocked state of each path segment (-1 not checked yet) for costmap revision blocked_rev_.
  std::vector<std::int8_t> segment_blocked_;
  std::uint64_t blocked_rev_ = 0;
  bool need_plan_ = false;
  bool goal_started_ = false;     ///< the first tick after set_goal has not happened yet
  bool collision_ = false;
  bool xy_reached_ = false;       ///< latched: position tolerance met, rotating to yaw
  double goal_start_s_ = 0.0;
  double last_plan_s_ = 0.0;
  double last_tick_s_ = 0.0;
  bool have_last_tick_ = false;
  geometry::Pose2D progress_pose_;
  double progress_time_s_ = 0.0;
  int planning_failures_ = 0;
  int plan_count_ = 0;
  double held_since_s_ = -1.0;    ///< first tick of the guard's current hold (-1: not held)
  bool recovering_ = false;
  int recoveries_ = 0;
  bool backing_up_ = false;
  geometry::Pose2D backup_from_;
  double backup_until_s_ = 0.0;
  costmap::Costmap2D margin_map_;  ///< the costmap with the recovery margin (rebuilt per plan)
  NavCommand last_;
};

}  // namespace proxnav::navigation
