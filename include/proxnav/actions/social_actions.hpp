// The social actions as plan-step executors: approach, escort, follow, move / return home.
// Each picks its goal with the pure selectors, switches the person's profile, drives the navigator.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "proxnav/actions/action_context.hpp"
#include "proxnav/actions/goal_selection.hpp"
#include "proxnav/execution/action_executor.hpp"
#include "proxnav/execution/executor_registry.hpp"

namespace proxnav::actions {

struct ApproachActionParams {
  SelectorParams selector;
  std::string profile = "approaching";
  double timeout_s = 120.0;            ///< [s] from start to arrival
  /// Tight: the approach distance is the point of the action (SPEC §8: Walters' 0.54–0.60 m,
  /// issue 6's band 0.55–0.65 m). Under half
  /// a cell (0.025 m at 0.05 m/cell), so the robot stops inside the goal's cell.
  navigation::GoalTolerance tolerance{0.02, 0.15, true};
  double reselect_distance_m = 0.15;   ///< re-select when the person moved this far ...
  double reselect_turn_rad = 0.3;      ///< ... or turned this much
};

struct EscortActionParams {
  EscortParams selector;
  std::string profile = "escorting";
  double timeout_s = 300.0;
  double reselect_period_s = 0.2;      ///< re-evaluated as the person walks (reference 0.5 Hz)
  navigation::GoalTolerance tolerance{0.10, 0.5, false};
  /// Without a destination (reference domain): done when the person has stood still this long
  /// after walking (also at her route's end).
  double stop_time_s = 2.0;
  /// With a destination: the escort fails when the person has come no nearer to it (by 0.1 m)
  /// for this long, e.g. held at a door that closed ("p1 came no nearer kitchen for 30.0 s
  /// (3.05 m left)"); 0 = never (then only timeout_s ends it).
  double stall_s = 30.0;
  double still_speed_mps = 0.05;
  /// [s] time constant of the heading the side and fall-back points are placed by (HeadingFilter;
  /// 0 = the raw heading). A walker's heading is her velocity's direction: where she hovers or is
  /// pushed, it swings, and a side point swings through 180 degrees around her with it, so the
  /// robot cuts across her path and pushes her off it. In the 1000-run safety campaign 1 s took
  /// the escort's doorway stand-offs from 33 to 4 (README section 9).
  double heading_filter_s = 1.0;
};

struct FollowActionParams {
  FollowParams selector;
  std::string profile = "following";
  double timeout_s = 300.0;
  double reselect_period_s = 0.2;
  navigation::GoalTolerance tolerance{0.10, 0.5, false};
  double stop_time_s = 3.0;            ///< done when the person stood still this long after walking
  double still_speed_mps = 0.05;
  double max_duration_s = 0.0;         ///< > 0: done after this long regardless
  /// [s] as for the escort, but off by default. (It was chosen when the safety campaign counted
  /// more follow time-outs with a filter, 40 of 300 with 0.25 s and 64 with 1 s against 16; those
  /// were slow walkers stuck at a door, README section 9, and with them fixed every setting gives
  /// 300 of 300.)
  double heading_filter_s = 0.0;
};

struct MoveActionParams {
  double timeout_s = 300.0;
  navigation::GoalTolerance tolerance{0.15, 0.4, false};
  std::string home_waypoint = "home";  ///< return_home without a waypoint argument goes here
};

struct SocialActionParams {
  ApproachActionParams approach;
  EscortActionParams escort;
  FollowActionParams follow;
  MoveActionParams move;
};

std::unique_ptr<execution::ActionExecutor> make_approach(ActionContext& ctx,
                                                         const ApproachActionParams& p);
std::unique_ptr<execution::ActionExecutor> make_escort(ActionContext& ctx,
                                                       const EscortActionParams& p);
std::unique_ptr<execution::ActionExecutor> make_follow(ActionContext& ctx,
                                                       const FollowActionParams& p);
/// Navigates to the step's destination: its last argument (move ?r ?from ?to, return_home ?r
/// ?from ?h), which must be bound to a waypoint; a return_home whose last argument is its robot
/// (or person) argument, i.e. that names no destination, goes to MoveActionParams::home_waypoint.
/// Escort reads its destination the same way ((escort ?r ?p ?to); the reference's (escort ?r ?id)
/// names none and ends when the person stops).
std::unique_ptr<execution::ActionExecutor> make_move(ActionContext& ctx, const MoveActionParams& p);

/// The kind of entity the executor of `action` (as registered below) needs among a step's
/// arguments: a person for approach, escort and follow, a waypoint for move; nullopt for
/// return_home (it falls back to MoveActionParams::home_waypoint) and for other actions.
std::optional<EntityKind> needed_argument(const std::string& action);

/// Why that executor cannot start `step` with the mission's bindings, "" when it can: "no
/// argument of (approach r1 p1 living_room) is bound to a person (r1: the robot, p1: waypoint
/// home, living_room: waypoint home)"; "the destination of (move r1 home hall), its last argument
/// hall, is bound to no waypoint (…)". A runner checks every plan with it before executing.
std::string unbindable(const ActionContext& ctx, const execution::PlanStep& step);

/// Registers approach, escort, follow, move and return_home for arities 1..4 (the executors find
/// their arguments by what the mission binds them to, so the reference domain's
/// `(approach ?r ?id)` and proxnav's own domain both work).
void register_social_actions(execution::ExecutorRegistry& registry, ActionContext& ctx,
                             const SocialActionParams& params);

}  // namespace proxnav::actions
