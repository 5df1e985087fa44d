// MissionRunner: one mission in the headless world. Per tick: events, world step, costmap,
// plan executor with the social actions, navigator, metrics; ends with a MissionResult.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/metrics/run_metrics.hpp"
#include "proxnav/metrics/sample.hpp"
#include "proxnav/mission/mission_spec.hpp"
#include "proxnav/simulation/world.hpp"

namespace proxnav::mission {

/// One line of the mission log (events.jsonl): executor events and mission/world events.
struct LogEvent {
  double time_s = 0.0;
  std::string source;  ///< "executor", "mission" or "world"
  std::string kind;    ///< e.g. "action_started", "event", "collision", "replanning"
  std::string action;  ///< "(approach r1 p1)" when about an action
  double progress = 0.0;
  std::string text;
};

/// How one plan step went (per-action metrics are the RunMetrics segment with the same label).
struct ActionRecord {
  std::string label;     ///< "approach r1 p1"
  int plan_index = 0;    ///< 0 = first plan, 1.. = after replanning
  double start_s = 0.0;
  double end_s = 0.0;
  std::string outcome;   ///< "succeeded", "failed", "cancelled", "running"
  std::string reason;    ///< failure text or success text
  geometry::Pose2D robot_start, robot_end;
  std::string person;    ///< the served person, if any
  std::string profile;   ///< the person's profile while it ran
};

struct MissionResult {
  bool success = false;
  bool cancelled = false;
  std::string reason;                 ///< why it failed or was cancelled ("" on success)
  std::vector<std::string> plans;     ///< every plan executed, popf text
  /// Replans tried, after failures and requested (a new goal); one that found no plan is
  /// counted here and has no entry in `plans`.
  int replans = 0;
  /// The mission cannot run as written: the planner's first plan has a step that no executor
  /// performs or whose arguments the bindings cannot give it (a person bound as a waypoint).
  /// The run ended at t = 0 before the robot moved; the CLI exits 2 (an input error), not 1.
  bool input_error = false;
  metrics::RunMetrics metrics;        ///< whole mission + one segment per action
  std::vector<ActionRecord> actions;
  std::vector<LogEvent> events;
  std::vector<metrics::Sample> samples;
  std::vector<simulation::Collision> collisions;
  double sim_time_s = 0.0;
  std::size_t ticks = 0;
};

/// How a run may use the machine; never changes its results.
struct RunOptions {
  /// A second thread (common::HelperThread) for the social layer's drawing: faster single
  /// runs. Leave it off when runs already occupy every core (experiments, campaigns).
  bool helper_thread = false;
};

class MissionRunner {
 public:
  /// Builds world, costmaps, navigator, executor. Throws std::invalid_argument for a spec that
  /// cannot run: a binding to an unknown entity, a non-finite number in the world (simulation::
  /// validate) or in an event, limit or action timeout (mission::validate); loaders validate first.
  MissionRunner(MissionSpec spec, std::uint64_t seed, RunOptions options = {});
  ~MissionRunner();
  MissionRunner(const MissionRunner&) = delete;
  MissionRunner& operator=(const MissionRunner&) = delete;

  /// Plans and starts executing. False when there is no initial plan (result().reason says why).
  bool start();
  /// Advances one tick (1 / world.rates.sim_hz). False once the mission has ended.
  bool step();
  /// Stops the robot and every running action (each ends with a result); the mission ends
  /// cancelled at the next step() (or at once when not running).
  void cancel(const std::string& why);
  bool finished() const;
  /// start(), then step() until finished or `*stop` becomes true (cancel). `on_tick` is called
  /// after every tick (e.g. a live status line).
  MissionResult run(const std::atomic<bool>* stop = nullptr,
                    const std::function<void(const MissionRunner&)>& on_tick = {});
  /// The result so far (final once finished()).
  MissionResult result() const;

  /// "t=12.3s  approach r1 p1  running 45%  approaching p1 (1.20 m left)".
  std::string status_line() const;
  /// The steps of the plan being executed, in plan order, as "approach r1 p1 living_room"
  /// (ActionRecord::label); empty before start() and when there is no plan.
  std::vector<std::string> plan_steps() const;
  /// The person a PDDL object (a step's argument) is bound to: the mission's binding, else a
  /// person of that id, as the actions find "the first argument bound to a person"; nullopt when
  /// it names no person (the robot, a waypoint, unbound).
  std::optional<std::string> bound_person(const std::string& object) const;
  const MissionSpec& spec() const;
  const simulation::World& world() const;
  const costmap::LayeredCostmap& costmap() const;
  /// The "ruler" social map (proposed profiles, every condition, never used to navigate), at the
  /// navigation resolution and costmap rate, for pictures. Reference-style Ψ does not read this
  /// grid: each sample evaluates the same rules exactly at the robot centre (social_cost_at).
  const costmap::LayeredCostmap& ruler() const;
  /// The profile the social layer draws for a person now ("" when unknown).
  std::string effective_profile(const std::string& person) const;
  /// The path the navigator follows now.
  const navigation::Path& current_path() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace proxnav::mission
