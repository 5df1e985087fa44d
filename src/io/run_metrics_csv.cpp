// RunMetrics <-> CSV columns.
#include "proxnav/io/run_metrics_csv.hpp"

#include <cmath>
#include <limits>
#include <string_view>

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
  // A non-finite number (d_min with no person seen) is an empty field, as summary.json's null.
  auto num = [&row](double v) -> CsvRow& { return std::isfinite(v) ? row.add(v) : row.empty(); };
  num(r.tau_s);
  num(r.path_length_m);
  num(r.d_min_m);
  num(r.clearance_min_m);
  row.add(r.closest_person_id);
  num(r.psi_personal_percent);
  num(r.psi_intimate_percent);
  num(r.psi_personal_geometric_percent);
  num(r.psi_intimate_geometric_percent);
  row.add(r.psi_samples).add(r.success).add(r.failure_reason).add(r.wall_collisions).add(r.people_collisions);
  num(r.mean_speed_mps);
  num(r.heading_change_rad);
  num(r.stalled_s);
  row.add(r.ticks);
  num(r.sample_rate_hz);
  num(r.intimate_radius_m);
  num(r.personal_radius_m);
}

metrics::RunMetrics run_metrics_from_csv(const CsvDocument& doc, std::size_t k) {
  metrics::RunMetrics r;
  // An empty field has no figure: d_min and clearance with no person seen (RunMetrics' inf),
  // NaN for the others; "inf" and "nan", as written until session 24, read as themselves.
  auto number = [&](std::string_view name, double none = std::numeric_limits<double>::quiet_NaN()) {
    return doc.optional_number(k, name).value_or(none);
  };
  r.tau_s = number("tau_s");
  r.path_length_m = number("d_t_m");
  r.d_min_m = number("d_min_m", std::numeric_limits<double>::infinity());
  r.clearance_min_m = number("clearance_min_m", std::numeric_limits<double>::infinity());
  r.closest_person_id = doc.text(k, "closest_person_id");
  r.psi_personal_percent = number("psi_personal_percent");
  r.psi_intimate_percent = number("psi_intimate_percent");
  r.psi_personal_geometric_percent = number("psi_personal_geometric_percent");
  r.psi_intimate_geometric_percent = number("psi_intimate_geometric_percent");
  r.psi_samples = static_cast<std::size_t>(doc.integer(k, "psi_samples"));
  r.success = doc.boolean(k, "success");
  r.failure_reason = doc.text(k, "failure_reason");
  r.wall_collisions = static_cast<int>(doc.integer(k, "wall_collisions"));
  r.people_collisions = static_cast<int>(doc.integer(k, "people_collisions"));
  r.mean_speed_mps = number("mean_speed_mps");
  r.heading_change_rad = number("heading_change_rad");
  r.stalled_s = number("stalled_s");
  r.ticks = static_cast<std::size_t>(doc.integer(k, "ticks"));
  r.sample_rate_hz = number("sample_rate_hz");
  r.intimate_radius_m = number("intimate_radius_m");
  r.personal_radius_m = number("personal_radius_m");
  return r;
}

}  // namespace proxnav::io
