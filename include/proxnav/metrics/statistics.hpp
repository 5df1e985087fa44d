// Experiment statistics: mean and sample standard deviation of per-run metrics per condition.
// Feeds summary.json and the Table 1 layout of the approach experiment (issue 6).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "proxnav/metrics/run_metrics.hpp"

namespace proxnav::metrics {

/// Mean and sample standard deviation (divisor n − 1; std NaN when n = 1: tables print n/a,
/// JSON null) of the finite values.
/// With no finite value both are NaN (JSON null). n = number of finite values used.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
  std::size_t n = 0;
};

/// Mean and sample std of `values`; non-finite values (e.g. d_min = +inf with nobody seen) are
/// skipped and not counted in n.
MeanStd mean_std(std::span<const double> values);

/// One condition of an experiment summarised over its runs. Keys as issue 6's summary.json:
/// Ψ in percent (reference "ruler" definition unless _geometric), success_rate as a fraction
/// (0..1, mean of 0/1 per run), collisions as contact events per run (walls + people).
struct ConditionSummary {
  std::string condition;
  std::size_t runs = 0;
  MeanStd tau;                     ///< [s]
  MeanStd d_t;                     ///< [m]
  MeanStd d_min;                   ///< centre-to-centre [m]
  MeanStd clearance;               ///< body-to-body [m] (d_min minus both radii)
  MeanStd psi_personal;            ///< [%]
  MeanStd psi_intimate;            ///< [%]
  MeanStd psi_personal_geometric;  ///< [%]
  MeanStd psi_intimate_geometric;  ///< [%]
  MeanStd success_rate;            ///< fraction 0..1
  MeanStd collisions;              ///< count per run
  // Ψ definition of the runs (taken from the first run; see radii_consistent).
  double intimate_radius_m = 0.4;
  double personal_radius_m = 1.2;
  double sample_rate_hz = 0.0;
  bool radii_consistent = true;  ///< false if runs disagree on radii or rate
};

/// Student's t quantile t_{0.975, df} (two-sided 95 %): a table for df 1..30, beyond it the
/// Cornish-Fisher expansion around the normal 1.959964 (within 1e-3 of the exact value). NaN
/// for df < 1.
double t_975(std::size_t df);

/// A paired difference a[i] − b[i] (pairs where both are finite): mean, sample std, n, and the
/// 95 % confidence interval of the mean, mean ± t_975(n − 1) · std / √n (NaN when n < 2).
struct PairedDifference {
  MeanStd diff;
  double ci95_low = 0.0, ci95_high = 0.0;
};
PairedDifference paired_difference(std::span<const double> a, std::span<const double> b);

/// Summarises the runs of one condition. Ψ is averaged over the runs that have Ψ samples (a run
/// that ended before its first tick has none: its 0 % would be 0 of 0); NaN when none has.
ConditionSummary summarise(std::string condition, std::span<const RunMetrics> runs);

}  // namespace proxnav::metrics
