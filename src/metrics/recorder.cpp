// Recorder and the per-run metric arithmetic (SPEC §7).
#include "proxnav/metrics/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/geometry/angles.hpp"

namespace proxnav::metrics {
namespace {

constexpr double kSelectSlack = 1e-9;  // [s] or bins: 20 ticks of 0.05 s may sum to 0.999...

bool is_person(const Sample& s, const std::string& id) {
  return std::any_of(s.people.begin(), s.people.end(),
                     [&](const PersonSample& p) { return p.id == id; });
}

double percent(std::size_t count, std::size_t total) {
  return total == 0 ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(total);
}

}  // namespace

std::vector<bool> select_psi_samples(std::span<const Sample> samples, double rate_hz) {
  std::vector<bool> selected(samples.size(), rate_hz <= 0.0);
  if (rate_hz <= 0.0 || samples.empty()) return selected;
  const double t0 = samples.front().time_s;
  double last_bin = -1.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double bin = std::floor((samples[k].time_s - t0) * rate_hz + kSelectSlack);
    if (bin > last_bin) {
      selected[k] = true;
      last_bin = bin;
    }
  }
  return selected;
}

TrajectoryMetrics compute_trajectory_metrics(std::span<const Sample> samples,
                                             const std::vector<bool>& psi_selected,
                                             std::size_t from, std::size_t to,
                                             const RecorderParams& params) {
  TrajectoryMetrics m;
  to = std::min(to, samples.size());
  from = std::min(from, to);
  if (samples.empty()) return m;
  m.start_time_s = samples[from == 0 ? 0 : from - 1].time_s;
  m.end_time_s = to == 0 ? samples[0].time_s : samples[to - 1].time_s;
  if (to == from) m.end_time_s = m.start_time_s;
  m.tau_s = m.end_time_s - m.start_time_s;
  m.ticks = to - from;

  // Tick intervals ending inside the stretch.
  for (std::size_t k = std::max<std::size_t>(from, 1); k < to; ++k) {
    const Sample& a = samples[k - 1];
    const Sample& b = samples[k];
    const double step = geometry::distance(a.robot, b.robot);
    const double dt = b.time_s - a.time_s;
    m.path_length_m += step;
    m.heading_change_rad += std::abs(geometry::angle_diff(b.robot.yaw, a.robot.yaw));
    if (dt > 0.0 && step / dt < params.stall_speed) m.stalled_s += dt;
  }
  m.mean_speed_mps = m.tau_s > 0.0 ? m.path_length_m / m.tau_s : 0.0;

  // Per-sample quantities.
  std::size_t n_psi = 0, ruler_personal = 0, ruler_intimate = 0, geo_personal = 0,
              geo_intimate = 0;
  for (std::size_t k = from; k < to; ++k) {
    const Sample& s = samples[k];
    double nearest = std::numeric_limits<double>::infinity();
    for (const PersonSample& p : s.people) {
      const double d = geometry::distance(s.robot, p.pose);
      nearest = std::min(nearest, d);
      if (d < m.d_min_m) {
        m.d_min_m = d;
        m.closest_person_id = p.id;
        m.d_min_time_s = s.time_s;
      }
      m.clearance_min_m = std::min(m.clearance_min_m, d - s.robot_radius - p.radius);
    }
    if (k < psi_selected.size() && psi_selected[k]) {
      ++n_psi;
      if (s.ruler_cost >= costmap::kInscribedInflatedObstacle) {
        ++ruler_intimate;
      } else if (s.ruler_cost > costmap::kFreeSpace) {
        ++ruler_personal;
      }
      if (nearest < params.intimate_radius) {
        ++geo_intimate;
      } else if (nearest < params.personal_radius) {
        ++geo_personal;
      }
    }
    if (s.collision) {
      const bool new_contact = k == 0 || !samples[k - 1].collision ||
                               samples[k - 1].collision_with != s.collision_with;
      if (new_contact) {
        if (is_person(s, s.collision_with)) {
          ++m.people_collisions;
        } else {
          ++m.wall_collisions;
        }
      }
    }
  }
  m.psi_samples = n_psi;
  m.psi_personal_percent = percent(ruler_personal, n_psi);
  m.psi_intimate_percent = percent(ruler_intimate, n_psi);
  m.psi_personal_geometric_percent = percent(geo_personal, n_psi);
  m.psi_intimate_geometric_percent = percent(geo_intimate, n_psi);
  return m;
}

RunMetrics compute_run_metrics(std::span<const Sample> samples, std::span<const Mark> marks,
                               const RecorderParams& params, bool success,
                               std::string failure_reason) {
  const std::vector<bool> selected = select_psi_samples(samples, params.sample_rate_hz);
  RunMetrics run;
  static_cast<TrajectoryMetrics&>(run) =
      compute_trajectory_metrics(samples, selected, 0, samples.size(), params);
  run.success = success;
  run.failure_reason = std::move(failure_reason);
  run.intimate_radius_m = params.intimate_radius;
  run.personal_radius_m = params.personal_radius;
  run.sample_rate_hz = params.sample_rate_hz > 0.0 ? params.sample_rate_hz : 0.0;
  run.stall_speed_mps = params.stall_speed;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    if (marks[i].label.empty()) continue;
    const std::size_t end = i + 1 < marks.size() ? marks[i + 1].first_sample : samples.size();
    SegmentMetrics seg;
    static_cast<TrajectoryMetrics&>(seg) =
        compute_trajectory_metrics(samples, selected, marks[i].first_sample, end, params);
    seg.label = marks[i].label;
    run.segments.push_back(std::move(seg));
  }
  return run;
}

Recorder::Recorder(RecorderParams params) : params_(params) {}

void Recorder::add(Sample sample) { samples_.push_back(std::move(sample)); }

void Recorder::mark(std::string label) {
  // A mark with an empty label would mean "close"; keep a visible label instead.
  if (label.empty()) label = "segment";
  marks_.push_back(Mark{samples_.size(), std::move(label)});
}

void Recorder::end_segment() {
  if (!marks_.empty() && !marks_.back().label.empty()) marks_.push_back(Mark{samples_.size(), {}});
}

RunMetrics Recorder::finish(bool success, std::string failure_reason) {
  RunMetrics run =
      compute_run_metrics(samples_, marks_, params_, success, std::move(failure_reason));
  if (!params_.keep_samples) {
    samples_.clear();
    samples_.shrink_to_fit();
  }
  return run;
}

}  // namespace proxnav::metrics
