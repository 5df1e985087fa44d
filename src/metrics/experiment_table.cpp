// Table 1 layout of the approach experiment (paper, SPEC §8) in Markdown.
#include "proxnav/metrics/experiment_table.hpp"

#include <cmath>
#include <cstdio>
#include <functional>

namespace proxnav::metrics {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) {
    s.erase(0, 1);  // "-0.00" → "0.00"
  }
  return s;
}

std::string rate_text(double hz) {
  if (hz <= 0.0) return "every tick";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g Hz", hz);
  return buf;
}

std::string metres(double m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g m", m);
  return buf;
}

struct Row {
  const char* name;
  std::function<MeanStd(const ConditionSummary&)> value;
  double scale = 1.0;  // e.g. success fraction → percent
};

MeanStd scaled(MeanStd v, double k) {
  v.mean *= k;
  v.std *= k;
  return v;
}

}  // namespace

const std::vector<PaperColumn>& paper_table1() {
  static const std::vector<PaperColumn> kColumns = {
      {"paper: ROS2 Navigation",
       {"89.4 (22.02)", "7.06 (1.37)", "0.68 (0.1)", "39.86 (10.03)", "0 (0)"}},
      {"paper: proposed", {"89.28 (17.64)", "7.71 (1.67)", "0.57 (0.035)", "7.83 (5.33)", "0 (0)"}},
  };
  return kColumns;
}

std::string format_mean_std(const MeanStd& v, int decimals) {
  if (!std::isfinite(v.mean)) return "n/a";
  const std::string sd = std::isfinite(v.std) ? fixed(v.std, decimals) : "n/a";
  return fixed(v.mean, decimals) + " (" + sd + ")";
}

std::string approach_table_markdown(std::span<const ConditionSummary> conditions,
                                    const TableOptions& options) {
  const std::vector<Row> main_rows = {
      {"τ (s)", [](const ConditionSummary& c) { return c.tau; }},
      {"d_t (m)", [](const ConditionSummary& c) { return c.d_t; }},
      {"d_min (m)", [](const ConditionSummary& c) { return c.d_min; }},
      {"Ψ personal (%)", [](const ConditionSummary& c) { return c.psi_personal; }},
      {"Ψ intimate (%)", [](const ConditionSummary& c) { return c.psi_intimate; }},
  };
  const std::vector<Row> extra_rows = {
      {"Ψ personal, geometric (%)",
       [](const ConditionSummary& c) { return c.psi_personal_geometric; }},
      {"Ψ intimate, geometric (%)",
       [](const ConditionSummary& c) { return c.psi_intimate_geometric; }},
      {"d_min clearance (m)", [](const ConditionSummary& c) { return c.clearance; }},
      {"success (%)", [](const ConditionSummary& c) { return c.success_rate; }, 100.0},
      {"collisions", [](const ConditionSummary& c) { return c.collisions; }},
  };
  const std::vector<PaperColumn> no_paper;
  const std::vector<PaperColumn>& paper = options.paper_columns ? paper_table1() : no_paper;

  std::string out = "| metric |";
  auto cell = [&out](const std::string& text) { out.append(" ").append(text).append(" |"); };
  for (const ConditionSummary& c : conditions) cell(c.condition);
  for (const PaperColumn& p : paper) cell(p.heading);
  out += "\n|---|";
  for (std::size_t i = 0; i < conditions.size() + paper.size(); ++i) out += "---|";
  out += "\n";

  auto emit = [&](const Row& row, bool paper_row, std::size_t row_index) {
    out.append("| ").append(row.name).append(" |");
    for (const ConditionSummary& c : conditions) {
      cell(format_mean_std(scaled(row.value(c), row.scale), options.decimals));
    }
    for (const PaperColumn& p : paper) cell(paper_row ? p.cells[row_index] : std::string("–"));
    out += "\n";
  };
  for (std::size_t i = 0; i < main_rows.size(); ++i) emit(main_rows[i], true, i);
  if (options.extended_rows) {
    for (std::size_t i = 0; i < extra_rows.size(); ++i) emit(extra_rows[i], false, i);
  }

  if (options.footnote && !conditions.empty()) {
    const ConditionSummary& c = conditions.front();
    out += "\nMean (sample std, n − 1) over all runs, failed ones included:";
    for (std::size_t i = 0; i < conditions.size(); ++i) {
      out += (i == 0 ? " " : ", ") + conditions[i].condition + " " +
             std::to_string(conditions[i].runs);
    }
    out += ". Ψ: reference \"ruler\" cost definition, sampled " + rate_text(c.sample_rate_hz) +
           "; geometric bands r_i " + metres(c.intimate_radius_m) + ", personal " +
           metres(c.personal_radius_m) + ". d_min centre-to-centre.\n";
  }
  return out;
}

}  // namespace proxnav::metrics
