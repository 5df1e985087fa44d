#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "proxnav/io/metrics_json.hpp"
#include "proxnav/metrics/recorder.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;
using nlohmann::ordered_json;

namespace {
metrics::RunMetrics sample_run() {
  metrics::RecorderParams p;
  p.sample_rate_hz = 1.0;
  metrics::Recorder rec(p);
  rec.mark("approach");
  for (int k = 0; k <= 20; ++k) {
    metrics::Sample s;
    s.time_s = 0.05 * k;
    s.robot = {0.015 * k, 0.0, 0.0};
    s.people = {metrics::PersonSample{"person", {1.0, 0.0, 3.14}, 0.25}};
    s.ruler_cost = k >= 20 ? 100 : 0;
    rec.add(s);
  }
  return rec.finish(true);
}
}  // namespace

TEST(MetricsJson, RunKeysUnitsAndValues) {
  const metrics::RunMetrics run = sample_run();
  const ordered_json j = run_metrics_to_json(run);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> expected_keys = {
      "success", "failure_reason", "start_time_s", "end_time_s", "tau_s", "d_t_m", "d_min_m",
      "clearance_min_m", "closest_person_id", "d_min_time_s", "psi_personal_percent",
      "psi_intimate_percent", "psi_personal_geometric_percent", "psi_intimate_geometric_percent",
      "psi_samples", "collisions", "mean_speed_mps", "heading_change_rad", "stalled_s", "ticks",
      "psi", "stall_speed_mps", "segments"};
  EXPECT_EQ(keys, expected_keys);
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["failure_reason"], "");
  EXPECT_DOUBLE_EQ(j["tau_s"].get<double>(), 1.0);
  EXPECT_NEAR(j["d_t_m"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(j["d_min_m"].get<double>(), 0.7, 1e-12);
  EXPECT_NEAR(j["clearance_min_m"].get<double>(), 0.7 - 0.47, 1e-12);
  EXPECT_EQ(j["closest_person_id"], "person");
  EXPECT_EQ(j["psi_samples"], 2);  // t = 0 and t = 1 s at 1 Hz
  EXPECT_DOUBLE_EQ(j["psi_personal_percent"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(j["psi_personal_geometric_percent"].get<double>(), 100.0);  // 1.0, 0.7
  EXPECT_EQ(j["collisions"], (ordered_json{{"walls", 0}, {"people", 0}, {"total", 0}}));
  EXPECT_EQ(j["ticks"], 21);
  EXPECT_DOUBLE_EQ(j["psi"]["sample_rate_hz"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["psi"]["intimate_radius_m"].get<double>(), 0.4);
  EXPECT_DOUBLE_EQ(j["psi"]["personal_radius_m"].get<double>(), 1.2);
  ASSERT_EQ(j["segments"].size(), 1u);
  EXPECT_EQ(j["segments"][0]["label"], "approach");
  EXPECT_EQ(j["segments"][0]["ticks"], 21);
}

TEST(MetricsJson, NonFiniteBecomesNull) {
  metrics::RunMetrics run;  // nobody seen: d_min = +inf
  run.failure_reason = "no path";
  const ordered_json j = run_metrics_to_json(run);
  EXPECT_TRUE(j["d_min_m"].is_null());
  EXPECT_TRUE(j["clearance_min_m"].is_null());
  EXPECT_TRUE(j["d_min_time_s"].is_null());
  EXPECT_EQ(j["failure_reason"], "no path");
  const std::string text = run_metrics_json_text(run);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text.find("\"d_min_m\": null"), std::string::npos);
}

TEST(MetricsJson, WriteRunAtomically) {
  proxnav::testing::TempDir dir;
  write_run_metrics_json(dir / "metrics.json", sample_run());
  const auto j = nlohmann::json::parse(proxnav::testing::read_text(dir / "metrics.json"));
  EXPECT_EQ(j["closest_person_id"], "person");
}

TEST(SummaryJson, KeysAsIssue6) {
  metrics::ConditionSummary d;
  d.condition = "default";
  d.runs = 2;
  d.tau = {90.0, 10.0, 2};
  d.d_min = {0.68, 0.1, 2};
  d.clearance = {0.21, 0.1, 2};
  d.psi_personal = {39.86, 10.03, 2};
  d.success_rate = {1.0, 0.0, 2};
  d.sample_rate_hz = 1.0;
  metrics::ConditionSummary p = d;
  p.condition = "proposed";
  p.psi_personal = {7.83, 5.33, 2};
  p.d_t = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(), 0};
  const std::vector<metrics::ConditionSummary> cs = {d, p};
  const ordered_json j = summary_to_json(cs, SummaryInfo{100, 42, 12.5});

  std::vector<std::string> top;
  for (const auto& [k, v] : j.items()) top.push_back(k);
  EXPECT_EQ(top, (std::vector<std::string>{"iterations", "seed", "wall_seconds",
                                           "psi_sample_rate_hz", "intimate_radius_m",
                                           "personal_radius_m", "default", "proposed"}));
  EXPECT_EQ(j["iterations"], 100);
  EXPECT_EQ(j["seed"], 42);
  EXPECT_DOUBLE_EQ(j["wall_seconds"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(j["psi_sample_rate_hz"].get<double>(), 1.0);

  std::vector<std::string> keys;
  for (const auto& [k, v] : j["default"].items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"runs", "tau", "d_t", "d_min", "clearance", "psi_personal",
                                            "psi_intimate", "psi_personal_geometric",
                                            "psi_intimate_geometric", "success_rate",
                                            "collisions"}));
  for (const auto& k : keys) {
    if (k == "runs") continue;
    ASSERT_TRUE(j["default"][k].is_object()) << k;
    EXPECT_EQ(j["default"][k].size(), 2u) << k;
    EXPECT_TRUE(j["default"][k].contains("mean") && j["default"][k].contains("std")) << k;
  }
  EXPECT_EQ(j["default"]["runs"], 2);
  EXPECT_DOUBLE_EQ(j["default"]["tau"]["mean"].get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(j["default"]["clearance"]["mean"].get<double>(), 0.21);
  EXPECT_DOUBLE_EQ(j["proposed"]["psi_personal"]["std"].get<double>(), 5.33);
  EXPECT_TRUE(j["proposed"]["d_t"]["mean"].is_null());

  proxnav::testing::TempDir dir;
  write_summary_json(dir / "summary.json", cs, SummaryInfo{100, 42, 12.5});
  EXPECT_EQ(proxnav::testing::read_text(dir / "summary.json"), j.dump(2) + "\n");

  std::vector<metrics::ConditionSummary> clash = {d, d};
  EXPECT_THROW(summary_to_json(clash, {}), std::invalid_argument);
}
