// Experiments: many mission runs over conditions x iterations, in parallel, bit-identical for any
// number of threads; the paper's protocols (approach with random headings, escort, follow).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "proxnav/mission/mission_runner.hpp"

namespace proxnav::mission {

/// Changes the base spec for one iteration (e.g. sets the person's heading).
using SpecModifier = std::function<void(MissionSpec& spec, int iteration)>;

struct ExperimentPlan {
  std::string name = "experiment";
  MissionSpec base;
  std::vector<Condition> conditions{Condition::kDefault, Condition::kConcentric,
                                    Condition::kProposed};
  int iterations = 100;  ///< at most parameters.size() when parameters is not empty (validate)
  std::uint64_t seed = 1;
  int jobs = 1;                      ///< worker threads; results do not depend on it
  SpecModifier modify;               ///< may be empty; an exception from it fails run_experiment
  /// Per iteration (e.g. heading [rad]), reported in CSV. When not empty it is what `modify` was
  /// made for (approach_protocol's headings): it must hold a value for every iteration.
  std::vector<double> parameters;
  std::string parameter_name = "";   ///< e.g. "heading_rad"
  /// The actions the experiment measures, in order (approach: approach, then return_home;
  /// escort: escort). A run that does not start each of them, after the one before, fails
  /// whatever its mission did (RunMetrics::success false, the reason missing_actions_text's).
  std::vector<std::string> measured_actions;
  bool keep_samples = false;         ///< keep every tick's sample (series plots); else paths only
  int path_stride = 5;               ///< keep every n-th robot pose for path overlays
};

struct RunRecord {
  Condition condition = Condition::kProposed;
  int iteration = 0;
  double parameter = 0.0;
  std::uint64_t seed = 0;            ///< the world's seed for this run
  MissionResult result;              ///< samples stripped unless keep_samples
  std::vector<geometry::Pose2D> robot_path;  ///< every path_stride-th robot pose
};

struct ExperimentResult {
  std::vector<RunRecord> runs;       ///< condition-major: all iterations of conditions[0], ...
  double wall_seconds = 0.0;
  double sim_seconds = 0.0;          ///< simulated time summed over runs
  bool complete = true;              ///< false when stopped early (runs holds the finished ones)
  std::size_t planned_runs = 0;
};

/// True when `label` ("escort r1 p1 kitchen", or a bare action name) is a step of `action`: its
/// first word is the action's name, in any case and with '-' and '_' alike (return-home is
/// return_home), as the executor registry takes them.
bool is_action(const std::string& label, const std::string& action);

/// "" when `steps` (labels, in their order) hold every action of `measured`, each after the one
/// before; else which is missing: "no escort", "no return_home after its approach".
std::string missing_actions_text(const std::vector<std::string>& steps, const std::vector<std::string>& measured);

/// Whom the measured action serves: the first step of `action` among `runner`'s plan_steps()
/// (is_action) and the first of its arguments bound to a person (MissionRunner::bound_person,
/// as its executor finds it). `step` is that step's label; both "" when the plan has no such
/// step, person "" when the step names no person.
struct ServedPerson {
  std::string person;
  std::string step;
};
ServedPerson served_person(const MissionRunner& runner, const std::string& action);

/// "" when `plan` can run, else why not: iterations beyond the plan's parameters
/// ("ExperimentPlan 'approach': iterations 4 exceeds the 3 parameters (heading_rad) the plan was
/// made with, ...": approach_protocol's modifier has a heading for its own iterations only).
std::string validate(const ExperimentPlan& plan);

/// Runs every (condition, iteration), iteration by iteration (every condition of iteration i
/// starts before any of i + 1, so a stopped run still pairs its conditions);
/// `progress(done, total)` is called from worker threads (serialised). `stop` cancels: running
/// missions are cancelled, unstarted ones skipped.
/// Throws std::invalid_argument before any run when validate(plan) refuses it. An exception in
/// a run (the modifier, the mission, `progress`) stops the experiment: no further run starts,
/// those in flight finish, and the exception of the first failing run in the order runs are
/// handed out is rethrown here, the same for any `jobs` (until session 23 it ended the process
/// through std::terminate when jobs > 1).
ExperimentResult run_experiment(const ExperimentPlan& plan,
                                const std::function<void(std::size_t, std::size_t)>& progress = {},
                                const std::atomic<bool>* stop = nullptr);

/// The seed of iteration i's world (independent of the condition, so every condition sees the
/// same world randomness).
std::uint64_t iteration_seed(std::uint64_t seed, int iteration);

/// n headings uniform in (-pi, pi], drawn from `seed` (SPEC §8: a random heading per iteration).
std::vector<double> draw_headings(std::uint64_t seed, int n);

/// The approach protocol (SPEC §8): every iteration turns `person` to the next drawn heading.
/// The plan's parameters are the `iterations` headings; its modifier throws
/// std::invalid_argument for an iteration beyond them (run_experiment refuses such a plan first).
ExperimentPlan approach_protocol(MissionSpec base, const std::string& person, int iterations,
                                 std::uint64_t seed);

/// Where the robot is relative to a person at one sample.
struct RelativeSample {
  double time_s = 0.0;
  double distance_m = 0.0;           ///< centre to centre
  double bearing_rad = 0.0;          ///< robot direction in the person's frame (0 = ahead)
  enum class Zone { kFront, kBeside, kBehind } zone = Zone::kBehind;
  bool in_region = false;            ///< the person is inside the named region (e.g. doorway)
  bool operator==(const RelativeSample&) const = default;
};
const char* to_string(RelativeSample::Zone z);

/// Zone by bearing: |b| < 45° front, 45..135° beside, > 135° behind.
RelativeSample::Zone zone_of(double bearing_rad);

/// The robot-person series of one run (samples between `from_s` and `to_s`), with `region`
/// (a polygon; empty = none) marking the samples where the person is inside it.
std::vector<RelativeSample> relative_series(const MissionResult& r, const std::string& person,
                                            const std::vector<geometry::Vec2>& region,
                                            double from_s = 0.0, double to_s = 1e300);

struct RelativeSummary {
  double beside_s = 0.0, behind_s = 0.0, front_s = 0.0;            ///< outside the region
  double region_beside_s = 0.0, region_behind_s = 0.0, region_front_s = 0.0;
  double mean_distance_m = 0.0;
  /// Shares (0..1); NaN when no time was spent where they are taken (a doorway box the person
  /// never entered: no figure, rather than 0 % behind).
  double beside_share_open = std::numeric_limits<double>::quiet_NaN();    ///< beside_s / (time outside the region)
  double behind_share_open = std::numeric_limits<double>::quiet_NaN();    ///< behind_s / (time outside the region)
  double behind_share_region = std::numeric_limits<double>::quiet_NaN();  ///< region_behind_s / (time inside the region)
};
/// Zone times: each sample after the first counts its tick interval (dt_s, the one ending at it)
/// in its zone, so they add up to (n − 1) dt, the series' τ; mean distance over all n samples.
RelativeSummary summarise_relative(const std::vector<RelativeSample>& series, double dt_s);

}  // namespace proxnav::mission
