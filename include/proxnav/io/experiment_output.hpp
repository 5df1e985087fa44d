// Experiment outputs (issue 6): iterations.csv, summary.json, table.md and distribution / path
// PNGs of the approach experiment; series.csv, summary.json, distance.png, paths.png of escort/follow.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "proxnav/io/image.hpp"
#include "proxnav/metrics/paper_claims.hpp"
#include "proxnav/metrics/statistics.hpp"
#include "proxnav/mission/experiment.hpp"

namespace proxnav::io {

/// What was asked for (the result holds what was done).
struct ExperimentInfo {
  std::string name = "approach";                 ///< experiment name ("approach", "escort", ...)
  std::vector<mission::Condition> conditions;    ///< in the order of the plan
  int iterations = 0;                            ///< per condition, as requested
  std::uint64_t seed = 0;
  std::string parameter_name = "heading_rad";    ///< iterations.csv column of RunRecord::parameter
  std::string person = "p1";                     ///< whose heading the parameter is (approach)
  std::string mission_file;                      ///< for the notes ("" = not shown)
  /// Conditions whose Ψ ruler draws every person with a fixed profile (MissionSpec::ruler_profiles),
  /// stated in the table's notes: the instrument differs from the effective-profile ruler.
  std::map<mission::Condition, std::string> ruler_profiles;
};

// ---------------------------------------------------------------- approach (Table 1) outputs

/// One ConditionSummary per condition of `conditions` (in that order), over the runs of `result`
/// with that condition (metrics::summarise).
std::vector<metrics::ConditionSummary> summarise_conditions(
    const mission::ExperimentResult& result, const std::vector<mission::Condition>& conditions);

/// The paper's approach claims (metrics::approach_claims) judged on `summaries`, with the Ψ
/// personal drop also paired by iteration (default's and proposed's runs of the same iteration
/// saw the same heading) for its 95 % confidence interval.
std::vector<metrics::Claim> approach_claims(const mission::ExperimentResult& result,
                                            std::span<const metrics::ConditionSummary> summaries);

/// iterations.csv: header `condition, iteration, <parameter_name>, seed` followed by
/// io::run_metrics_csv_columns() (tau_s, d_t_m, d_min_m, clearance_min_m, ..., success,
/// failure_reason, wall_collisions, people_collisions, ...); one row per run in result order
/// (condition-major). Doubles bit-exact, so the file reads back to the same statistics.
std::string iterations_csv(const mission::ExperimentResult& result,
                           const std::string& parameter_name = "heading_rad");

/// Reads iterations.csv back: the runs per condition (in order of first appearance), for
/// recomputing the summary. Throws LoadError (file:line:col) on a malformed file.
std::vector<std::pair<std::string, std::vector<metrics::RunMetrics>>> read_iterations_csv(
    const std::filesystem::path& path);

/// summary.json: io::summary_to_json (per condition {"runs", "tau", "d_t", "d_min",
/// "psi_personal", "psi_intimate", "psi_personal_geometric", "psi_intimate_geometric",
/// "success_rate", "collisions"} each {"mean", "std"}; top-level iterations, seed, wall_seconds,
/// psi_sample_rate_hz, intimate_radius_m, personal_radius_m) plus "experiment", "conditions"
/// (names), "planned_runs", "finished_runs", "complete", "sim_seconds", "sim_per_wall", and
/// "claims": metrics::approach_claims as [{"id", "claim", "held" (true | false | null), "measured"}].
nlohmann::ordered_json approach_summary_json(std::span<const metrics::ConditionSummary> summaries,
                                             const mission::ExperimentResult& result,
                                             const ExperimentInfo& info);

/// table.md: a heading, metrics::approach_table_markdown (paper columns, extended rows, footnote),
/// then a note on the conditions, the radii and the Ψ rate (and "INCOMPLETE" when stopped), then
/// metrics::claims_markdown (the paper's claims, each judged on this run).
std::string approach_table_text(std::span<const metrics::ConditionSummary> summaries,
                                const mission::ExperimentResult& result,
                                const ExperimentInfo& info);

/// Metrics drawn as dist_<key>.png: key, axis label, value of one run.
struct MetricPlot {
  std::string key;    ///< "tau", "d_t", "d_min", ...
  std::string label;  ///< "τ [s]"
  double (*value)(const metrics::RunMetrics&);
};
const std::vector<MetricPlot>& approach_metric_plots();

/// The approach runs' Ψ personal (ruler) against the person's heading, relative to her bearing
/// to the robot's start (0° = she faces the robot's home, ±180° = she faces away): one dot per
/// run, a colour per condition. Shows which headings make the robot walk through her zone.
/// Returns no picture (nullopt) unless the parameter is a heading and `info.person` is in `base`.
std::optional<RgbImage> psi_by_heading_plot(const mission::ExperimentResult& result,
                                            const mission::MissionSpec& base, const ExperimentInfo& info);

/// Every file name an experiment (approach, escort or follow) writes into its directory. Each
/// writer removes those it does not write this time, so a directory never mixes two runs.
std::vector<std::string> experiment_output_names();
/// Throws std::runtime_error ("D/summary.json: cannot write: it exists and is not a regular
/// file") when one of experiment_output_names() in `dir` is a directory, a symlink, a device:
/// checked before the runs, so they are not run for nothing.
void check_experiment_targets(const std::filesystem::path& dir);

/// Writes iterations.csv, summary.json, table.md, dist_<metric>.png for every approach_metric_plots()
/// entry, psi_by_heading.png (when psi_by_heading_plot draws one) and paths_<condition>.png
/// (every robot path of the condition over `base`'s static map, the people at their start
/// marked) into `dir` (created), every file atomically, all targets checked before the first is
/// written; summary.json comes last, and an earlier run's summary.json and the
/// experiment_output_names() this run does not write (other conditions' paths, an escort's
/// series.csv) are removed first.
/// Returns the paths written, in that order.
std::vector<std::filesystem::path> write_approach_outputs(const mission::ExperimentResult& result,
                                                          const mission::MissionSpec& base,
                                                          const ExperimentInfo& info,
                                                          const std::filesystem::path& dir);

// ---------------------------------------------------------------- escort / follow outputs

/// How the robot-person relation of an escort or follow run is measured.
struct AccompanyConfig {
  std::string person = "p1";
  std::string action = "escort";  ///< the series covers this action's run (first one; mission::is_action)
  /// Where "in the doorway" is (the person inside it); default: the house doorway
  /// x in [4.3, 5.7], y in [-3.6, -2.4].
  std::vector<geometry::Vec2> doorway{{4.3, -3.6}, {5.7, -3.6}, {5.7, -2.4}, {4.3, -2.4}};
};

/// The series of one run: samples of the action's window, time measured from its start.
struct AccompanyRun {
  mission::Condition condition = mission::Condition::kProposed;
  int iteration = 0;
  /// The action started. A run where it never did (its plan failed, a mission without it) is a
  /// failure of the action: success false, an empty window and no series.
  bool started = false;
  bool success = false;        ///< the mission succeeded and the action started
  double window_start_s = 0.0; ///< sim time the action started (0 when it never did)
  double window_end_s = 0.0;
  double tau_s = 0.0;          ///< the action's duration (window length) [s]
  std::vector<mission::RelativeSample> series;  ///< time_s since window_start_s
  mission::RelativeSummary summary;
};

/// Series and summaries of every run (the runs must have kept their samples). `dt_s` = one tick.
std::vector<AccompanyRun> accompany_runs(const mission::ExperimentResult& result,
                                         const AccompanyConfig& config, double dt_s);

/// The means over the runs of one condition (the JSON summary and the text report share them).
struct AccompanyMeans {
  std::size_t runs = 0;       ///< runs of the condition
  std::size_t successes = 0;  ///< of which the mission succeeded and the action started
  std::size_t started = 0;    ///< of which the action started
  /// Runs that differ from each other (same outcome, window and series count once): 1 of N when
  /// nothing the seed draws reaches the robot and the measured person (a scripted walk).
  std::size_t distinct_runs = 0;
  /// Means over the runs (NaN when there are none): success rate, the action's duration (over
  /// the runs where it started; NaN when it started in none), and each field of the runs'
  /// summaries.
  double success_rate = 0.0, tau_s = 0.0;
  mission::RelativeSummary summary;
};
AccompanyMeans accompany_means(const std::vector<AccompanyRun>& runs, mission::Condition condition);

/// The paper's escort claims (metrics::escort_claims) judged on these runs when the experiment
/// is "escort"; none for other experiments (follow: the paper claims nothing).
std::vector<metrics::Claim> accompany_claims(const std::vector<AccompanyRun>& runs, const ExperimentInfo& info);

/// series.csv: condition, iteration, time_s (since the action started), distance_m, bearing_rad,
/// zone (front | beside | behind), in_doorway (true | false); one row per sample.
std::string series_csv(const std::vector<AccompanyRun>& runs);

/// summary.json of escort/follow: top-level experiment, conditions, iterations, seed,
/// wall_seconds, sim_seconds, sim_per_wall, complete, person, action, doorway polygon, zones
/// (the bearing rule), then per condition the mean over its runs of: runs, distinct_runs (the count, not a mean), success_rate, tau_s,
/// open {beside_s, behind_s, front_s}, doorway {beside_s, behind_s, front_s}, beside_share_open,
/// behind_share_open, behind_share_doorway, mean_distance_m; for escort also "claims"
/// (accompany_claims, as in the approach summary).
nlohmann::ordered_json accompany_summary_json(const std::vector<AccompanyRun>& runs,
                                              const mission::ExperimentResult& result,
                                              const ExperimentInfo& info,
                                              const AccompanyConfig& config);

/// Writes series.csv, summary.json, distance.png (distance over time, one line per condition
/// and iteration, the doorway intervals shaded) and paths.png (robot paths per condition and the
/// person's path over the map, doorway outlined) into `dir`, as write_approach_outputs writes
/// (targets checked first, the earlier summary.json removed, summary.json last). Returns the
/// paths written.
std::vector<std::filesystem::path> write_accompany_outputs(const mission::ExperimentResult& result,
                                                           const mission::MissionSpec& base,
                                                           const ExperimentInfo& info,
                                                           const AccompanyConfig& config,
                                                           const std::filesystem::path& dir);

/// The human summary of an escort/follow experiment (one block per condition), then for escort
/// the claims (metrics::claims_markdown).
std::string accompany_summary_text(const std::vector<AccompanyRun>& runs,
                                   const ExperimentInfo& info);

}  // namespace proxnav::io
