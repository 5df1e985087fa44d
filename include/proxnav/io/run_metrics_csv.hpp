// RunMetrics as CSV columns: one run per row (iterations.csv) and back again for statistics.
// The experiment writes its own leading columns (condition, iteration, heading) before these.
#pragma once

#include <string>
#include <vector>

#include "proxnav/io/csv.hpp"
#include "proxnav/metrics/run_metrics.hpp"

namespace proxnav::io {

/// The metric columns, in order: tau_s, d_t_m, d_min_m, clearance_min_m, closest_person_id,
/// psi_personal_percent, psi_intimate_percent, psi_personal_geometric_percent,
/// psi_intimate_geometric_percent, psi_samples, success, failure_reason, wall_collisions,
/// people_collisions, mean_speed_mps, heading_change_rad, stalled_s, ticks, sample_rate_hz,
/// intimate_radius_m, personal_radius_m.
const std::vector<std::string>& run_metrics_csv_columns();

/// Appends the run's values in run_metrics_csv_columns() order (doubles bit-exact); a non-finite
/// number is an empty field (d_min and clearance when no person was seen; until session 24 "inf").
void append_run_metrics(CsvRow& row, const metrics::RunMetrics& run);

/// Reads those columns of one record back (segments are not in the CSV): an empty number is inf
/// for d_min and clearance (no person seen), NaN for the others; LoadError located at the
/// offending field or at the header for a missing column.
metrics::RunMetrics run_metrics_from_csv(const CsvDocument& doc, std::size_t record);

}  // namespace proxnav::io
