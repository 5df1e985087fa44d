// Recorder: collects one Sample per tick and marks between them, and computes RunMetrics.
// The mission runner owns one per run; the pure functions below do the arithmetic.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "proxnav/metrics/run_metrics.hpp"
#include "proxnav/metrics/sample.hpp"

namespace proxnav::metrics {

/// Parameters of the measurements (SPEC §7, §8 defaults).
struct RecorderParams {
  double intimate_radius = 0.4;  ///< r_i [m]
  double personal_radius = 1.2;  ///< outer radius of the personal band [m]
  /// Ψ sampling rate [Hz]: 0 = every tick; 1.0 = like the reference (first tick of each second).
  double sample_rate_hz = 0.0;
  double stall_speed = 0.02;     ///< [m/s] below this a tick interval counts as stalled
  bool keep_samples = true;      ///< false: samples() stays empty after finish (saves memory)
};

/// A labelled boundary: the segment `label` starts before sample `first_sample`.
struct Mark {
  std::size_t first_sample = 0;  ///< index of the first sample that belongs to the segment
  std::string label;             ///< "" = closes the previous segment without opening one
};

/// Which samples Ψ uses: every one when rate_hz <= 0, else the first sample at or after each
/// multiple of 1/rate_hz seconds after the first sample's time (1e-9 s slack for rounding).
std::vector<bool> select_psi_samples(std::span<const Sample> samples, double rate_hz);

/// Metrics over samples [from, to). Tick intervals (k−1, k) count for k in [max(from, 1), to),
/// so consecutive stretches partition time, path and samples exactly; start_time is the time of
/// sample from−1 (the moment the mark was made) or of sample 0.
TrajectoryMetrics compute_trajectory_metrics(std::span<const Sample> samples,
                                             const std::vector<bool>& psi_selected,
                                             std::size_t from, std::size_t to,
                                             const RecorderParams& params);

/// Whole-run metrics plus one SegmentMetrics per labelled mark (a segment ends at the next mark
/// or at the end). Marks must be in non-decreasing first_sample order.
RunMetrics compute_run_metrics(std::span<const Sample> samples, std::span<const Mark> marks,
                               const RecorderParams& params, bool success,
                               std::string failure_reason);

class Recorder {
 public:
  explicit Recorder(RecorderParams params = {});

  /// Records one tick. Times should be non-decreasing.
  void add(Sample sample);
  /// Starts a segment `label` after the latest sample (closing the open one, if any).
  void mark(std::string label);
  /// Closes the open segment after the latest sample; later samples belong to no segment.
  void end_segment();
  /// Computes the run's metrics. The recorder keeps its samples (unless keep_samples is false).
  RunMetrics finish(bool success, std::string failure_reason = {});

  const std::vector<Sample>& samples() const { return samples_; }
  const std::vector<Mark>& marks() const { return marks_; }
  const RecorderParams& params() const { return params_; }

 private:
  RecorderParams params_;
  std::vector<Sample> samples_;
  std::vector<Mark> marks_;
};

}  // namespace proxnav::metrics
