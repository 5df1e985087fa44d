// JSON for metrics: one run's metrics.json and an experiment's summary.json (issue 6 layout).
// Keys carry their units (tau_s, d_min_m, ..._percent); non-finite numbers are written as null.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "proxnav/metrics/run_metrics.hpp"
#include "proxnav/metrics/statistics.hpp"

namespace proxnav::io {

/// One run as JSON, keys in this order:
/// {"success", "failure_reason", <metric keys>, "psi": {"sample_rate_hz", "intimate_radius_m",
///  "personal_radius_m", "ruler", "geometric"} (the Ψ definition, with the two rules as text),
///  "stall_speed_mps", "segments": [{"label", <metric keys>}]}, where <metric keys> are
/// "start_time_s", "end_time_s", "tau_s", "d_t_m", "d_min_m", "clearance_min_m",
/// "closest_person_id", "d_min_time_s", "psi_personal_percent", "psi_intimate_percent",
/// "psi_personal_geometric_percent", "psi_intimate_geometric_percent", "psi_samples",
/// "collisions": {"walls", "people", "total"}, "mean_speed_mps", "heading_change_rad",
/// "stalled_s", "ticks". Sample rate 0 means every tick.
nlohmann::ordered_json run_metrics_to_json(const metrics::RunMetrics& run);
/// run_metrics_to_json(run).dump(2) plus a final newline.
std::string run_metrics_json_text(const metrics::RunMetrics& run);
/// Writes run_metrics_json_text() atomically.
void write_run_metrics_json(const std::filesystem::path& path, const metrics::RunMetrics& run);

/// Top-level facts of an experiment run.
struct SummaryInfo {
  std::size_t iterations = 0;
  std::uint64_t seed = 0;
  double wall_seconds = 0.0;
};

/// summary.json: {"iterations", "seed", "wall_seconds", "psi_sample_rate_hz",
/// "intimate_radius_m", "personal_radius_m", <condition>: {"runs", "tau", "d_t", "d_min",
/// "psi_personal", "psi_intimate", "psi_personal_geometric", "psi_intimate_geometric",
/// "success_rate", "collisions"}, ...}; each metric is {"mean": x, "std": y}. The Ψ definition
/// numbers come from the first condition. Conditions are objects, everything else is a number.
nlohmann::ordered_json summary_to_json(std::span<const metrics::ConditionSummary> conditions,
                                       const SummaryInfo& info);
std::string summary_json_text(std::span<const metrics::ConditionSummary> conditions,
                              const SummaryInfo& info);
void write_summary_json(const std::filesystem::path& path,
                        std::span<const metrics::ConditionSummary> conditions,
                        const SummaryInfo& info);

}  // namespace proxnav::io
