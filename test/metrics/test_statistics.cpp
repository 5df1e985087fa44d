#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "proxnav/metrics/experiment_table.hpp"
#include "proxnav/metrics/statistics.hpp"

using namespace proxnav::metrics;

TEST(MeanStd, SampleStdWithNMinusOne) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};  // squared deviations sum to 32
  const MeanStd r = mean_std(v);
  EXPECT_DOUBLE_EQ(r.mean, 5.0);
  EXPECT_DOUBLE_EQ(r.std, std::sqrt(32.0 / 7.0));
  EXPECT_EQ(r.n, 8u);
}

TEST(PairedDifference, StudentIntervalOfTheMeanDifference) {
  // t quantiles: the table's ends and the expansion beyond it (exact: 2.0423, 1.9842, 1.9623).
  EXPECT_DOUBLE_EQ(t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(t_975(30), 2.042);
  EXPECT_NEAR(t_975(30), 2.0423, 1e-3);
  EXPECT_NEAR(t_975(99), 1.9842, 1e-3);
  EXPECT_NEAR(t_975(999), 1.9623, 1e-3);
  EXPECT_TRUE(std::isnan(t_975(0)));
  // Differences 3, 5, 4, 8 (the NaN pair is skipped): mean 5, std sqrt(14 / 3), t_975(3) 3.182.
  const std::vector<double> a = {10, 12, 9, NAN, 11};
  const std::vector<double> b = {7, 7, 5, 1, 3};
  const PairedDifference d = paired_difference(a, b);
  EXPECT_EQ(d.diff.n, 4u);
  EXPECT_DOUBLE_EQ(d.diff.mean, 5.0);
  EXPECT_DOUBLE_EQ(d.diff.std, std::sqrt(14.0 / 3.0));
  const double half = 3.182 * std::sqrt(14.0 / 3.0) / 2.0;
  EXPECT_DOUBLE_EQ(d.ci95_low, 5.0 - half);
  EXPECT_DOUBLE_EQ(d.ci95_high, 5.0 + half);
  // Unequal lengths pair the common prefix; one pair has no interval.
  const PairedDifference one = paired_difference(std::vector<double>{2.0}, std::vector<double>{1.0, 9.0});
  EXPECT_EQ(one.diff.n, 1u);
  EXPECT_DOUBLE_EQ(one.diff.mean, 1.0);
  EXPECT_TRUE(std::isnan(one.ci95_low));
}

TEST(MeanStd, SingleValueHasNoSampleStd) {
  // The sample std (n - 1) of one value is undefined: NaN, printed n/a, not a measured 0.
  const std::vector<double> v = {0.57};
  const MeanStd r = mean_std(v);
  EXPECT_DOUBLE_EQ(r.mean, 0.57);
  EXPECT_TRUE(std::isnan(r.std));
  EXPECT_EQ(r.n, 1u);
  EXPECT_EQ(format_mean_std(r, 2), "0.57 (n/a)");
}

TEST(MeanStd, EmptyIsNanAndNonFiniteSkipped) {
  const MeanStd e = mean_std(std::vector<double>{});
  EXPECT_TRUE(std::isnan(e.mean));
  EXPECT_TRUE(std::isnan(e.std));
  EXPECT_EQ(e.n, 0u);
  const double inf = std::numeric_limits<double>::infinity();
  const MeanStd r = mean_std(std::vector<double>{1.0, inf, 3.0});
  EXPECT_DOUBLE_EQ(r.mean, 2.0);
  EXPECT_DOUBLE_EQ(r.std, std::sqrt(2.0));
  EXPECT_EQ(r.n, 2u);
}

namespace {
RunMetrics run(double tau, double dt, double dmin, double psi_p, double psi_i, bool ok,
               int walls, int people) {
  RunMetrics m;
  m.tau_s = tau;
  m.path_length_m = dt;
  m.d_min_m = dmin;
  m.clearance_min_m = dmin - 0.47;
  m.psi_personal_percent = psi_p;
  m.psi_intimate_percent = psi_i;
  m.psi_personal_geometric_percent = psi_p / 2;
  m.psi_intimate_geometric_percent = psi_i / 2;
  m.psi_samples = 100;
  m.success = ok;
  m.wall_collisions = walls;
  m.people_collisions = people;
  m.sample_rate_hz = 1.0;
  return m;
}
}  // namespace

TEST(Summarise, SyntheticRuns) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<RunMetrics> runs = {run(80, 7, 0.6, 10, 0, true, 0, 0),
                                        run(90, 8, 0.7, 20, 0, true, 0, 0),
                                        run(100, 9, inf, 30, 3, false, 1, 2)};
  const ConditionSummary s = summarise("default", runs);
  EXPECT_EQ(s.condition, "default");
  EXPECT_EQ(s.runs, 3u);
  EXPECT_DOUBLE_EQ(s.tau.mean, 90.0);
  EXPECT_DOUBLE_EQ(s.tau.std, 10.0);
  EXPECT_DOUBLE_EQ(s.d_t.mean, 8.0);
  EXPECT_DOUBLE_EQ(s.d_t.std, 1.0);
  EXPECT_DOUBLE_EQ(s.d_min.mean, 0.65);  // the run that never saw anyone is skipped
  EXPECT_EQ(s.d_min.n, 2u);
  EXPECT_NEAR(s.d_min.std, std::sqrt(0.005), 1e-15);
  EXPECT_DOUBLE_EQ(s.psi_personal.mean, 20.0);
  EXPECT_DOUBLE_EQ(s.psi_personal.std, 10.0);
  EXPECT_DOUBLE_EQ(s.psi_intimate.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.psi_intimate.std, std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(s.psi_personal_geometric.mean, 10.0);
  EXPECT_DOUBLE_EQ(s.psi_intimate_geometric.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.success_rate.mean, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.success_rate.std, std::sqrt(1.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.collisions.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.collisions.std, std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(s.sample_rate_hz, 1.0);
  EXPECT_TRUE(s.radii_consistent);
}

TEST(Summarise, NoRunsAndInconsistentRadii) {
  const ConditionSummary e = summarise("none", std::vector<RunMetrics>{});
  EXPECT_EQ(e.runs, 0u);
  EXPECT_TRUE(std::isnan(e.tau.mean));
  std::vector<RunMetrics> runs = {run(1, 1, 1, 0, 0, true, 0, 0), run(1, 1, 1, 0, 0, true, 0, 0)};
  runs[1].intimate_radius_m = 0.5;
  EXPECT_FALSE(summarise("x", runs).radii_consistent);
}

// A run without Ψ samples (its plan failed: it ended before the first tick) has no Ψ share: its
// 0 % would be 0 of 0. Ψ's means leave it out; with no run sampled they have no figure.
TEST(Summarise, RunsWithoutPsiSamplesHaveNoPsiShare) {
  std::vector<RunMetrics> runs = {run(80, 7, 0.6, 10, 2, true, 0, 0), run(0, 0, 0.6, 0, 0, false, 0, 0)};
  runs[1].psi_samples = 0;
  const ConditionSummary s = summarise("default", runs);
  EXPECT_DOUBLE_EQ(s.psi_personal.mean, 10.0);
  EXPECT_EQ(s.psi_personal.n, 1u);
  EXPECT_DOUBLE_EQ(s.psi_intimate_geometric.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.tau.mean, 40.0);  // the other metrics keep every run
  runs[0].psi_samples = 0;
  EXPECT_TRUE(std::isnan(summarise("default", runs).psi_intimate.mean));
}

TEST(ExperimentTable, FormatMeanStd) {
  EXPECT_EQ(format_mean_std({89.4, 22.02, 100}), "89.40 (22.02)");
  EXPECT_EQ(format_mean_std({-0.001, 0.0, 2}), "0.00 (0.00)");
  EXPECT_EQ(format_mean_std({0.625, 0.0351, 2}), "0.62 (0.04)");  // printf rounding of binary values
  EXPECT_EQ(format_mean_std({std::nan(""), std::nan(""), 0}), "n/a");
  EXPECT_EQ(format_mean_std({1.0, 0.5, 2}, 1), "1.0 (0.5)");
}

namespace {
ConditionSummary summary(const char* name, double base) {
  ConditionSummary c;
  c.condition = name;
  c.runs = 2;
  c.tau = {base, 1.5, 2};
  c.d_t = {base / 10, 0.25, 2};
  c.d_min = {0.625, 0.125, 2};
  c.clearance = {0.155, 0.125, 2};
  c.psi_personal = {base / 2, 5.0, 2};
  c.psi_intimate = {0.0, 0.0, 2};
  c.psi_personal_geometric = {12.5, 2.5, 2};
  c.psi_intimate_geometric = {0.0, 0.0, 2};
  c.success_rate = {1.0, 0.0, 2};
  c.collisions = {0.0, 0.0, 2};
  c.sample_rate_hz = 1.0;
  return c;
}
}  // namespace

TEST(ExperimentTable, PaperLayoutWithPaperColumns) {
  const std::vector<ConditionSummary> cs = {summary("default", 80), summary("proposed", 70)};
  const std::string expected =
      "| metric | default | proposed | paper: ROS2 Navigation | paper: proposed |\n"
      "|---|---|---|---|---|\n"
      "| τ (s) | 80.00 (1.50) | 70.00 (1.50) | 89.4 (22.02) | 89.28 (17.64) |\n"
      "| d_t (m) | 8.00 (0.25) | 7.00 (0.25) | 7.06 (1.37) | 7.71 (1.67) |\n"
      "| d_min (m) | 0.62 (0.12) | 0.62 (0.12) | 0.68 (0.1) | 0.57 (0.035) |\n"
      "| Ψ personal (%) | 40.00 (5.00) | 35.00 (5.00) | 39.86 (10.03) | 7.83 (5.33) |\n"
      "| Ψ intimate (%) | 0.00 (0.00) | 0.00 (0.00) | 0 (0) | 0 (0) |\n"
      "\n"
      "Mean (sample std, n − 1) over all runs, failed ones included: default 2, proposed 2. Ψ: reference \"ruler\" cost "
      "definition, sampled 1 Hz; geometric bands r_i 0.4 m, personal 1.2 m. d_min "
      "centre-to-centre.\n";
  EXPECT_EQ(approach_table_markdown(cs), expected);
}

TEST(ExperimentTable, ExtendedRowsWithoutPaperOrFootnote) {
  const std::vector<ConditionSummary> cs = {summary("concentric", 60)};
  TableOptions o;
  o.paper_columns = false;
  o.extended_rows = true;
  o.footnote = false;
  const std::string expected =
      "| metric | concentric |\n"
      "|---|---|\n"
      "| τ (s) | 60.00 (1.50) |\n"
      "| d_t (m) | 6.00 (0.25) |\n"
      "| d_min (m) | 0.62 (0.12) |\n"
      "| Ψ personal (%) | 30.00 (5.00) |\n"
      "| Ψ intimate (%) | 0.00 (0.00) |\n"
      "| Ψ personal, geometric (%) | 12.50 (2.50) |\n"
      "| Ψ intimate, geometric (%) | 0.00 (0.00) |\n"
      "| d_min clearance (m) | 0.15 (0.12) |\n"
      "| success (%) | 100.00 (0.00) |\n"
      "| collisions | 0.00 (0.00) |\n";
  EXPECT_EQ(approach_table_markdown(cs, o), expected);
}

TEST(ExperimentTable, PaperNumbersVerbatim) {
  const auto& p = paper_table1();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].heading, "paper: ROS2 Navigation");
  EXPECT_EQ(p[1].cells[2], "0.57 (0.035)");
  EXPECT_EQ(p[0].cells[3], "39.86 (10.03)");
}
