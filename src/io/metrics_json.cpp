// metrics.json and summary.json writers.
#include "proxnav/io/metrics_json.hpp"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "proxnav/common/atomic_file.hpp"
#include "proxnav/io/json_text.hpp"

namespace proxnav::io {
namespace {

using Json = nlohmann::ordered_json;

Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

void put_trajectory(Json& j, const metrics::TrajectoryMetrics& m) {
  j["start_time_s"] = num(m.start_time_s);
  j["end_time_s"] = num(m.end_time_s);
  j["tau_s"] = num(m.tau_s);
  j["d_t_m"] = num(m.path_length_m);
  j["d_min_m"] = num(m.d_min_m);
  j["clearance_min_m"] = num(m.clearance_min_m);
  j["closest_person_id"] = m.closest_person_id;
  j["d_min_time_s"] = m.closest_person_id.empty() ? Json(nullptr) : num(m.d_min_time_s);
  j["psi_personal_percent"] = num(m.psi_personal_percent);
  j["psi_intimate_percent"] = num(m.psi_intimate_percent);
  j["psi_personal_geometric_percent"] = num(m.psi_personal_geometric_percent);
  j["psi_intimate_geometric_percent"] = num(m.psi_intimate_geometric_percent);
  j["psi_samples"] = m.psi_samples;
  j["collisions"] = Json{{"walls", m.wall_collisions},
                         {"people", m.people_collisions},
                         {"total", m.collisions()}};
  j["mean_speed_mps"] = num(m.mean_speed_mps);
  j["heading_change_rad"] = num(m.heading_change_rad);
  j["stalled_s"] = num(m.stalled_s);
  j["ticks"] = m.ticks;
}

Json mean_std(const metrics::MeanStd& v) { return Json{{"mean", num(v.mean)}, {"std", num(v.std)}}; }

}  // namespace

nlohmann::ordered_json run_metrics_to_json(const metrics::RunMetrics& run) {
  Json j;
  j["success"] = run.success;
  j["failure_reason"] = run.failure_reason;
  put_trajectory(j, run);
  j["psi"] = Json{{"sample_rate_hz", num(run.sample_rate_hz)},
                  {"intimate_radius_m", num(run.intimate_radius_m)},
                  {"personal_radius_m", num(run.personal_radius_m)},
                  {"ruler", "personal: ruler cost in (0, 253); intimate: >= 253"},
                  {"geometric", "intimate: d < r_i; personal: r_i <= d < personal radius; "
                                "d centre-to-centre"}};
  j["stall_speed_mps"] = num(run.stall_speed_mps);
  Json segs = Json::array();
  for (const metrics::SegmentMetrics& s : run.segments) {
    Json js;
    js["label"] = s.label;
    put_trajectory(js, s);
    segs.push_back(std::move(js));
  }
  j["segments"] = std::move(segs);
  return j;
}

std::string run_metrics_json_text(const metrics::RunMetrics& run) {
  return json_text(run_metrics_to_json(run)) + "\n";
}

void write_run_metrics_json(const std::filesystem::path& path, const metrics::RunMetrics& run) {
  write_file_atomic(path, run_metrics_json_text(run));
}

nlohmann::ordered_json summary_to_json(std::span<const metrics::ConditionSummary> conditions,
                                       const SummaryInfo& info) {
  Json j;
  j["iterations"] = info.iterations;
  j["seed"] = info.seed;
  j["wall_seconds"] = num(info.wall_seconds);
  if (!conditions.empty()) {
    j["psi_sample_rate_hz"] = num(conditions.front().sample_rate_hz);
    j["intimate_radius_m"] = num(conditions.front().intimate_radius_m);
    j["personal_radius_m"] = num(conditions.front().personal_radius_m);
  }
  for (const metrics::ConditionSummary& c : conditions) {
    if (j.contains(c.condition)) {
      throw std::invalid_argument("summary.json: condition name '" + c.condition +
                                  "' is used twice or clashes with a top-level key");
    }
    Json o;
    o["runs"] = c.runs;
    o["tau"] = mean_std(c.tau);
    o["d_t"] = mean_std(c.d_t);
    o["d_min"] = mean_std(c.d_min);
    o["clearance"] = mean_std(c.clearance);
    o["psi_personal"] = mean_std(c.psi_personal);
    o["psi_intimate"] = mean_std(c.psi_intimate);
    o["psi_personal_geometric"] = mean_std(c.psi_personal_geometric);
    o["psi_intimate_geometric"] = mean_std(c.psi_intimate_geometric);
    o["success_rate"] = mean_std(c.success_rate);
    o["collisions"] = mean_std(c.collisions);
    j[c.condition] = std::move(o);
  }
  return j;
}

std::string summary_json_text(std::span<const metrics::ConditionSummary> conditions,
                              const SummaryInfo& info) {
  return json_text(summary_to_json(conditions, info)) + "\n";
}

void write_summary_json(const std::filesystem::path& path,
                        std::span<const metrics::ConditionSummary> conditions,
                        const SummaryInfo& info) {
  write_file_atomic(path, summary_json_text(conditions, info));
}

}  // namespace proxnav::io
