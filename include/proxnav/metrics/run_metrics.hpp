// RunMetrics: the social-navigation measurements of one run (SPEC §7) and of its marked segments.
// Produced by the Recorder; summarised over runs by statistics.hpp, written by io/metrics_json.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace proxnav::metrics {

/// Metrics over a stretch of samples (a whole run or one marked segment).
///
/// Definitions (SPEC §7):
/// - tau_s: end_time_s − start_time_s. path_length_m (d_t): sum of the robot's straight-line
///   displacements between consecutive ticks.
/// - d_min_m: minimum centre-to-centre robot–person distance over every tick (not sub-sampled);
///   clearance_min_m: minimum of distance − robot radius − person radius (may be negative when
///   bodies overlap); both +inf when no person was seen.
/// - Ψ reference ("ruler"): share of the Ψ samples (see RecorderParams::sample_rate_hz) whose
///   ruler cost is in (0, 253) → personal, ≥ 253 → intimate (255 included, as in the reference).
/// - Ψ geometric: nearest person's centre-to-centre distance d: d < r_i → intimate,
///   r_i ≤ d < r_personal → personal (so d exactly r_i is personal, exactly r_personal is neither).
/// - Ψ values are percentages (0..100) of psi_samples; 0 when there are no samples.
/// - stalled_s: total duration of tick intervals whose mean linear speed is below the stall
///   speed (turning in place counts as stalled). heading_change_rad: sum of |Δyaw| per tick,
///   each wrapped to (−π, π].
/// - collisions: contact events (a new contact starts when collision turns on or its object
///   changes), split into walls and people.
struct TrajectoryMetrics {
  double start_time_s = 0.0;  ///< [s]
  double end_time_s = 0.0;    ///< [s]
  double tau_s = 0.0;         ///< τ [s]
  double path_length_m = 0.0; ///< d_t [m]

  double d_min_m = std::numeric_limits<double>::infinity();          ///< centre-to-centre [m]
  double clearance_min_m = std::numeric_limits<double>::infinity();  ///< body-to-body [m]
  std::string closest_person_id;  ///< person at d_min ("" when none)
  double d_min_time_s = 0.0;      ///< when d_min happened [s]

  double psi_personal_percent = 0.0;            ///< reference (ruler) definition [%]
  double psi_intimate_percent = 0.0;            ///< reference (ruler) definition [%]
  double psi_personal_geometric_percent = 0.0;  ///< geometric bands [%]
  double psi_intimate_geometric_percent = 0.0;  ///< geometric bands [%]
  std::size_t psi_samples = 0;                  ///< samples Ψ was computed over
  std::size_t ticks = 0;                        ///< all samples in the stretch

  int wall_collisions = 0;
  int people_collisions = 0;

  double mean_speed_mps = 0.0;      ///< d_t / τ [m/s] (0 when τ = 0)
  double heading_change_rad = 0.0;  ///< cumulative |Δyaw| [rad]
  double stalled_s = 0.0;           ///< time below the stall speed [s]

  int collisions() const { return wall_collisions + people_collisions; }
};

/// A labelled stretch of a run between marks (e.g. one action of a plan).
struct SegmentMetrics : TrajectoryMetrics {
  std::string label;
};

/// Everything measured in one run, with the parameters that define Ψ.
struct RunMetrics : TrajectoryMetrics {
  bool success = false;
  std::string failure_reason;  ///< "" on success
  double intimate_radius_m = 0.4;   ///< r_i used by geometric Ψ [m]
  double personal_radius_m = 1.2;   ///< outer personal radius used by geometric Ψ [m]
  double sample_rate_hz = 0.0;      ///< Ψ sampling rate; 0 = every tick
  double stall_speed_mps = 0.02;    ///< threshold for stalled_s [m/s]
  std::vector<SegmentMetrics> segments;
};

}  // namespace proxnav::metrics
