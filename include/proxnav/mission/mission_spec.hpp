// MissionSpec: everything a mission run needs, as plain data (world, costmap, profiles,
// navigation, PDDL task, object bindings, navigation condition, timed events, limits).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "proxnav/actions/action_context.hpp"
#include "proxnav/actions/social_actions.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/metrics/recorder.hpp"
#include "proxnav/navigation/navigator.hpp"
#include "proxnav/pddl/model.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::mission {

/// How people are treated by navigation (SPEC §8, issue 5).
enum class Condition {
  kProposed,    ///< people filter + activity-aware social layer (the paper's method)
  kDefault,     ///< "ROS2 Navigation": no people filter, no social layer; people are obstacles
  kConcentric,  ///< social layer, but every person drawn with the circular `concentric` profile
};
const char* to_string(Condition c);
std::optional<Condition> condition_from_string(const std::string& s);

/// A PDDL object bound to a world entity (robot, person id, waypoint id).
struct Binding {
  actions::EntityKind kind = actions::EntityKind::kPerson;
  std::string entity;
};

/// When a mission event fires.
struct Trigger {
  enum class Kind { kTime, kActionStart, kActionEnd } kind = Kind::kTime;
  double time_s = 0.0;  ///< kTime: simulated time [s]
  std::string action;   ///< kActionStart/kActionEnd: action name ("escort"); first match fires
  double delay_s = 0.0; ///< fire this long after the action event
};

/// Something that happens to the world or the mission during the run.
struct MissionEvent {
  enum class Kind {
    kSetActivity,    ///< person's own activity = activity
    kStartRoute,     ///< person walks route (speed optional)
    kSetBehaviour,   ///< person's behaviour = behaviour (standing, rotating, scripted, ...)
    kSetPose,        ///< teleport person to pose
    kSetActive,      ///< person enters (true) or leaves (false) the map
    kSetProfileParam,///< profile.param = value in the navigation and ruler catalogs
    kNewGoal,        ///< add goal (PDDL literal text) to the knowledge base's goal and replan
    kAddWall,        ///< a wall segment appears (e.g. a door closes)
  } kind = Kind::kSetActivity;
  Trigger trigger;
  std::string person;
  std::string activity;
  simulation::Route route;
  std::optional<double> speed_mps;
  simulation::Behaviour behaviour;
  geometry::Pose2D pose;
  bool active = true;
  std::string profile;
  std::string param;  ///< sigma_front | sigma_side | sigma_rear | max_radius
  double value = 0.0;
  std::string goal;   ///< e.g. "(approached p2)"
  geometry::Segment wall{geometry::Vec2::Zero(), geometry::Vec2::Zero()};
  std::string description() const;
};

/// The longest simulated time a mission may ask for: one day. Every tick's sample is kept for the
/// metrics and the trajectory (about 30 kB of memory per simulated second with one person), so an
/// unbounded limit on a mission that never ends would grow until memory runs out.
inline constexpr double kMaxMissionTime = 86400.0;  ///< [s]

struct MissionLimits {
  double max_time_s = 600.0;         ///< simulated time limit of the whole mission [s], <= kMaxMissionTime
  int max_replans = 3;
  double at_start_timeout_s = 5.0;
  double planner_timeout_s = 5.0;    ///< per planning call [s]
  double replan_delay_s = 0.0;       ///< wait after a failure before replanning [s] (0: at once)
  /// Undo the at-start effects of a step that failed or was cancelled (false: keep, PlanSys2).
  bool revert_unfinished_steps = true;
};

struct MissionSpec {
  std::string name = "mission";
  simulation::WorldSpec world;
  costmap::Costmap2D static_map;          ///< the static layer's map (walls rasterised if none)
  proxemics::CostmapConfig costmap = proxemics::CostmapConfig::defaults();
  proxemics::ProfileCatalog profiles = proxemics::ProfileCatalog::builtin();
  navigation::NavigatorParams navigation;
  actions::SocialActionParams actions;
  metrics::RecorderParams metrics;
  Condition condition = Condition::kProposed;
  /// The Ψ ruler's instrument per condition: under a listed condition the ruler draws every
  /// person with this profile instead of the one the social layer draws for them (their activity
  /// or an action's switch). Empty: the ruler follows the effective profile (SPEC §7). Used to
  /// reconstruct how a reference measured a condition, e.g. {default: "default"}.
  std::map<Condition, std::string> ruler_profiles;

  /// The PDDL task. Without a domain, `goto_goal` must be set (the `simulate` command).
  std::shared_ptr<const pddl::Domain> domain;
  std::shared_ptr<const pddl::Problem> problem;
  std::optional<geometry::Pose2D> goto_goal;

  std::map<std::string, Binding> bindings;  ///< PDDL object name -> entity
  /// PDDL object name -> where the mission file binds it ("m.yaml:11:7"), for messages.
  std::map<std::string, std::string> binding_sources;
  std::vector<MissionEvent> events;
  MissionLimits limits;
  /// The files the spec was read from, each with what it is ("the map image s.yaml reads"), so
  /// a command's outputs can be checked against them. Empty for a spec built in code.
  std::vector<std::pair<std::filesystem::path, std::string>> inputs;
};

/// Checks what the world's own validation does not: finite event triggers and values (times,
/// delays, poses, walls, speeds, headings, profile values), finite non-negative limits (max_time_s
/// in (0, kMaxMissionTime]) and finite action timeouts. Returns "" when valid, else what is wrong, e.g.
/// "event 2 (set_pose p1 (nan, -3.000, 0.000)): pose is not finite".
std::string validate(const MissionSpec& spec);

}  // namespace proxnav::mission
