// RunMetrics <-> CSV columns.
#include "proxnav/io/run_metrics_csv.hpp"

namespace proxnav::io {

const std::vector<std::string>& run_metrics_csv_columns() {
  static const std::vector<std::string> kColumns = {
      "tau_s",
      "d_t_m",
      "d_min_m",
      "clearance_min_m",
      "closest_person_id",
      "psi_personal_percent",
      "psi_intimate_percent",
      "psi_personal_geometric_percent",
      "psi_intimate_geometric_percent",
      "psi_samples",
      "success",
      "failure_reason",
      "wall_collisions",
      "people_collisions",
      "mean_speed_mps",
      "heading_change_rad",
      "stalled_s",
      "ticks",
      "sample_rate_hz",
      "intimate_radius_m",
      "personal_radius_m"};
  return kColumns;
}

void append_run_metrics(CsvRow& row, const metrics::RunMetrics& r) {
  row.add(r.tau_s).add(r.path_length_m).add(r.d_min_m).add(r.clearance_min_m)
      .add(r.closest_person_id).add(r.psi_personal_percent).add(r.psi_intimate_percent)
      .add(r.psi_personal_geometric_percent).add(r.psi_intimate_geometric_percent)
      .add(r.psi_samples).add(r.success).add(r.failure_reason).add(r.wall_collisions)
      .add(r.people_collisions).add(r.mean_speed_mps).add(r.heading_change_rad).add(r.stalled_s)
      .add(r.ticks).add(r.sample_rate_hz).add(r.intimate_radius_m).add(r.personal_radius_m);
}

metrics::RunMetrics run_metrics_from_csv(const CsvDocument& doc, std::size_t k) {
  metrics::RunMetrics r;
  r.tau_s = doc.number(k, "tau_s");
  r.path_length_m = doc.number(k, "d_t_m");
  r.d_min_m = doc.number(k, "d_min_m");
  r.clearance_min_m = doc.number(k, "clearance_min_m");
  r.closest_person_id = doc.text(k, "closest_person_id");
  r.psi_personal_percent = doc.number(k, "psi_personal_percent");
  r.psi_intimate_percent = doc.number(k, "psi_intimate_percent");
  r.psi_personal_geometric_percent = doc.number(k, "psi_personal_geometric_percent");
  r.psi_intimate_geometric_percent = doc.number(k, "psi_intimate_geometric_percent");
  r.psi_samples = static_cast<std::size_t>(doc.integer(k, "psi_samples"));
  r.success = doc.boolean(k, "success");
  r.failure_reason = doc.text(k, "failure_reason");
  r.wall_collisions = static_cast<int>(doc.integer(k, "wall_collisions"));
  r.people_collisions = static_cast<int>(doc.integer(k, "people_collisions"));
  r.mean_speed_mps = doc.number(k, "mean_speed_mps");
  r.heading_change_rad = doc.number(k, "heading_change_rad");
  r.stalled_s = doc.number(k, "stalled_s");
  r.ticks = static_cast<std::size_t>(doc.integer(k, "ticks"));
  r.sample_rate_hz = doc.number(k, "sample_rate_hz");
  r.intimate_radius_m = doc.number(k, "intimate_radius_m");
  r.personal_radius_m = doc.number(k, "personal_radius_m");
  return r;
}

}  // namespace proxnav::io
