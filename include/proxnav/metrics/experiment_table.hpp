// The approach experiment's table in the paper's Table 1 layout (Markdown), ours beside theirs.
// Pure formatting of ConditionSummary values; the CLI writes the result to table.md.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "proxnav/metrics/statistics.hpp"

namespace proxnav::metrics {

/// A column of the paper's Table 1, cells verbatim as printed (rows τ, d_t, d_min, Ψ personal,
/// Ψ intimate), so the paper's precision (e.g. 0.035) is kept.
struct PaperColumn {
  std::string heading;
  std::array<std::string, 5> cells;
};

/// The paper's two columns (SPEC §8): "paper: ROS2 Navigation" and "paper: proposed".
const std::vector<PaperColumn>& paper_table1();

struct TableOptions {
  bool paper_columns = true;   ///< append the paper's columns
  bool extended_rows = false;  ///< add geometric Ψ, d_min clearance, success (%) and collisions
  bool footnote = true;        ///< a line under the table with runs, radii and Ψ sampling rate
  int decimals = 2;
};

/// "mean (std)" with `decimals` decimals; "n/a" when the mean is not finite; "-0.00" → "0.00".
std::string format_mean_std(const MeanStd& v, int decimals = 2);

/// Markdown table: a header row `| metric | <condition>... | <paper column>... |`, a `|---|` rule,
/// rows τ (s), d_t (m), d_min (m), Ψ personal (%), Ψ intimate (%) (+ extended rows), then the
/// optional footnote. Every line ends with '\n'.
std::string approach_table_markdown(std::span<const ConditionSummary> conditions,
                                    const TableOptions& options = {});

}  // namespace proxnav::metrics
