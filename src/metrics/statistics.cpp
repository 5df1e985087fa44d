// Mean / sample-std summaries of runs (issue 6).
#include "proxnav/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace proxnav::metrics {

MeanStd mean_std(std::span<const double> values) {
  MeanStd r;
  double sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    ++r.n;
  }
  if (r.n == 0) {
    r.mean = r.std = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  r.mean = sum / static_cast<double>(r.n);
  if (r.n == 1) {
    r.std = std::numeric_limits<double>::quiet_NaN();  // a sample std needs two values
    return r;
  }
  // Two-pass: sum of squared deviations from the mean (stable for values far from 0).
  double ss = 0.0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ss += (v - r.mean) * (v - r.mean);
  }
  r.std = std::sqrt(ss / static_cast<double>(r.n - 1));
  return r;
}

double t_975(std::size_t df) {
  static constexpr double kTable[30] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                        2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                        2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return std::numeric_limits<double>::quiet_NaN();
  if (df <= 30) return kTable[df - 1];
  const double z = 1.959963984540054, n = static_cast<double>(df);
  const double z3 = z * z * z, z5 = z3 * z * z;
  return z + (z3 + z) / (4.0 * n) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * n * n);
}

PairedDifference paired_difference(std::span<const double> a, std::span<const double> b) {
  std::vector<double> d;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) d.push_back(a[i] - b[i]);
  }
  PairedDifference r;
  r.diff = mean_std(d);
  if (r.diff.n < 2) {
    r.ci95_low = r.ci95_high = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const double half = t_975(r.diff.n - 1) * r.diff.std / std::sqrt(static_cast<double>(r.diff.n));
  r.ci95_low = r.diff.mean - half;
  r.ci95_high = r.diff.mean + half;
  return r;
}

namespace {
template <class F>
MeanStd over(std::span<const RunMetrics> runs, F field) {
  std::vector<double> v;
  v.reserve(runs.size());
  for (const RunMetrics& r : runs) v.push_back(field(r));
  return mean_std(v);
}
}  // namespace

ConditionSummary summarise(std::string condition, std::span<const RunMetrics> runs) {
  ConditionSummary s;
  s.condition = std::move(condition);
  s.runs = runs.size();
  s.tau = over(runs, [](const RunMetrics& r) { return r.tau_s; });
  s.d_t = over(runs, [](const RunMetrics& r) { return r.path_length_m; });
  s.d_min = over(runs, [](const RunMetrics& r) { return r.d_min_m; });
  s.clearance = over(runs, [](const RunMetrics& r) { return r.clearance_min_m; });
  // A run without Ψ samples (it ended before its first tick) has no share: 0 of 0 is not 0 %.
  auto psi = [](double RunMetrics::*field) {
    return [field](const RunMetrics& r) {
      return r.psi_samples > 0 ? r.*field : std::numeric_limits<double>::quiet_NaN();
    };
  };
  s.psi_personal = over(runs, psi(&RunMetrics::psi_personal_percent));
  s.psi_intimate = over(runs, psi(&RunMetrics::psi_intimate_percent));
  s.psi_personal_geometric = over(runs, psi(&RunMetrics::psi_personal_geometric_percent));
  s.psi_intimate_geometric = over(runs, psi(&RunMetrics::psi_intimate_geometric_percent));
  s.success_rate = over(runs, [](const RunMetrics& r) { return r.success ? 1.0 : 0.0; });
  s.collisions =
      over(runs, [](const RunMetrics& r) { return static_cast<double>(r.collisions()); });
  if (!runs.empty()) {
    s.intimate_radius_m = runs.front().intimate_radius_m;
    s.personal_radius_m = runs.front().personal_radius_m;
    s.sample_rate_hz = runs.front().sample_rate_hz;
    for (const RunMetrics& r : runs) {
      if (r.intimate_radius_m != s.intimate_radius_m ||
          r.personal_radius_m != s.personal_radius_m || r.sample_rate_hz != s.sample_rate_hz) {
        s.radii_consistent = false;
      }
    }
  }
  return s;
}

}  // namespace proxnav::metrics
