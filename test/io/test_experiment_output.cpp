#include <gtest/gtest.h>

#include <limits>

#include <nlohmann/json.hpp>

#include <cmath>

#include "proxnav/io/experiment_output.hpp"
#include "proxnav/io/image.hpp"
#include "proxnav/io/plot.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;
using mission::Condition;
namespace pt = proxnav::testing;

namespace {

metrics::RunMetrics run(double tau, double d_t, double d_min, double psi_p, double psi_i, double geo_p,
                        double geo_i, bool success, int walls) {
  metrics::RunMetrics m;
  m.tau_s = tau;
  m.end_time_s = tau;
  m.path_length_m = d_t;
  m.d_min_m = d_min;
  m.clearance_min_m = d_min - 0.5;
  m.closest_person_id = "p1";
  m.psi_personal_percent = psi_p;
  m.psi_intimate_percent = psi_i;
  m.psi_personal_geometric_percent = geo_p;
  m.psi_intimate_geometric_percent = geo_i;
  m.psi_samples = 200;
  m.ticks = 200;
  m.success = success;
  m.failure_reason = success ? "" : "approach p1: timed out";
  m.wall_collisions = walls;
  m.mean_speed_mps = d_t / tau;
  return m;
}

mission::RunRecord record(Condition c, int it, double heading, const metrics::RunMetrics& m) {
  mission::RunRecord r;
  r.condition = c;
  r.iteration = it;
  r.parameter = heading;
  r.seed = 100 + static_cast<std::uint64_t>(it);
  r.result.metrics = m;
  r.result.success = m.success;
  r.result.sim_time_s = m.tau_s;
  r.robot_path = {{-1, -3, 0}, {0, -3, 0}, {1.5, -3, 0}};
  return r;
}

/// Two conditions x two iterations with hand-checkable statistics.
mission::ExperimentResult synthetic() {
  mission::ExperimentResult r;
  r.runs.push_back(record(Condition::kDefault, 0, 0.5, run(10, 3, 0.5, 40, 0, 30, 0, true, 0)));
  r.runs.push_back(record(Condition::kDefault, 1, -1.25, run(12, 5, 0.75, 20, 0, 10, 0, false, 2)));
  r.runs.push_back(record(Condition::kProposed, 0, 0.5, run(11, 4, 0.625, 5, 0, 4, 0, true, 0)));
  r.runs.push_back(record(Condition::kProposed, 1, -1.25, run(11, 4, 0.625, 15, 0, 8, 0, true, 0)));
  r.wall_seconds = 2.0;
  r.sim_seconds = 44.0;
  r.planned_runs = 4;
  return r;
}

ExperimentInfo info() {
  ExperimentInfo i;
  i.name = "approach";
  i.conditions = {Condition::kDefault, Condition::kProposed};
  i.iterations = 2;
  i.seed = 7;
  return i;
}

mission::MissionSpec small_base() {
  mission::MissionSpec m;
  m.static_map = costmap::Costmap2D(120, 80, 0.05, -2.0, -5.0, 0);
  m.world.robot.start = {-1, -3, 0};
  simulation::PersonSpec p;
  p.id = "p1";
  p.pose = {2.5, -3, 3.14};
  m.world.people.push_back(p);
  return m;
}

}  // namespace

TEST(ExperimentOutput, SummaryJsonStatistics) {
  const auto res = synthetic();
  const auto sums = summarise_conditions(res, info().conditions);
  ASSERT_EQ(sums.size(), 2u);
  const auto j = approach_summary_json(sums, res, info());
  EXPECT_EQ(j["iterations"], 2);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["wall_seconds"], 2.0);
  EXPECT_EQ(j["sim_seconds"], 44.0);
  EXPECT_EQ(j["sim_per_wall"], 22.0);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["conditions"], nlohmann::json::parse(R"(["default", "proposed"])"));
  EXPECT_EQ(j["intimate_radius_m"], 0.4);
  EXPECT_EQ(j["personal_radius_m"], 1.2);
  EXPECT_EQ(j["psi_sample_rate_hz"], 0.0);
  EXPECT_FALSE(j.contains("ruler_profiles"));
  auto with_ruler = info();
  with_ruler.ruler_profiles[proxnav::mission::Condition::kDefault] = "default";
  EXPECT_EQ(approach_summary_json(sums, res, with_ruler)["ruler_profiles"],
            nlohmann::json::parse(R"({"default": "default"})"));
  const auto& d = j["default"];
  EXPECT_EQ(d["runs"], 2);
  EXPECT_DOUBLE_EQ(d["tau"]["mean"].get<double>(), 11.0);
  EXPECT_DOUBLE_EQ(d["tau"]["std"].get<double>(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(d["d_t"]["mean"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(d["d_min"]["mean"].get<double>(), 0.625);
  EXPECT_DOUBLE_EQ(d["d_min"]["std"].get<double>(), std::sqrt(0.03125));
  EXPECT_DOUBLE_EQ(d["psi_personal"]["mean"].get<double>(), 30.0);
  EXPECT_DOUBLE_EQ(d["psi_personal"]["std"].get<double>(), std::sqrt(200.0));
  EXPECT_DOUBLE_EQ(d["psi_intimate"]["mean"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(d["psi_personal_geometric"]["mean"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(d["success_rate"]["mean"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(d["success_rate"]["std"].get<double>(), std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(d["collisions"]["mean"].get<double>(), 1.0);
  const auto& p = j["proposed"];
  EXPECT_DOUBLE_EQ(p["tau"]["std"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(p["psi_personal"]["mean"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(p["success_rate"]["mean"].get<double>(), 1.0);
  // The paper's claims, judged on these runs (a 20-point drop, equal d_min, a failed run).
  const auto& claims = j["claims"];
  ASSERT_EQ(claims.size(), 8u);
  EXPECT_EQ(claims[0]["id"], "psi_personal_drop");
  EXPECT_EQ(claims[0]["held"], false);
  // Paired by iteration: differences 40 - 5 = 35 and 20 - 15 = 5, mean 20, std 21.21, n 2, so
  // the interval is 20 ± 12.706 · 21.21 / √2.
  EXPECT_EQ(claims[0]["measured"],
            "20.00 points (30.00 % → 10.00 %); paired by iteration: 95 % CI -170.59 to 210.59 points (n = 2); "
            "paper 32.03 (39.86 → 7.83 %)");
  EXPECT_EQ(claims[1]["id"], "d_min_closer");
  EXPECT_EQ(claims[1]["held"], false);
  EXPECT_EQ(claims[3]["id"], "psi_intimate_proposed_zero");
  EXPECT_EQ(claims[3]["held"], true);
  EXPECT_EQ(claims[6]["measured"], "default 50 %, proposed 100 %");
  EXPECT_EQ(claims[6]["held"], false);
  // Every metric holds exactly {"mean", "std"}.
  for (const char* k : {"tau", "d_t", "d_min", "psi_personal", "psi_intimate", "psi_personal_geometric",
                        "psi_intimate_geometric", "success_rate", "collisions"}) {
    ASSERT_TRUE(p.contains(k)) << k;
    EXPECT_EQ(p[k].size(), 2u) << k;
  }
}

TEST(ExperimentOutput, IncompleteIsMarked) {
  auto res = synthetic();
  res.runs.pop_back();
  res.complete = false;
  const auto sums = summarise_conditions(res, info().conditions);
  const auto j = approach_summary_json(sums, res, info());
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["finished_runs"], 3);
  EXPECT_EQ(j["planned_runs"], 4);
  EXPECT_EQ(j["proposed"]["runs"], 1);
  EXPECT_NE(approach_table_text(sums, res, info()).find("INCOMPLETE: stopped after 3 of 4 runs."),
            std::string::npos);
}

TEST(ExperimentOutput, TableLayout) {
  const auto res = synthetic();
  const auto sums = summarise_conditions(res, info().conditions);
  const std::string t = approach_table_text(sums, res, info());
  const std::string expected_head =
      "# Approach experiment (paper Table 1)\n\n"
      "| metric | default | proposed | paper: ROS2 Navigation | paper: proposed |\n"
      "|---|---|---|---|---|\n"
      "| τ (s) | 11.00 (1.41) | 11.00 (0.00) | 89.4 (22.02) | 89.28 (17.64) |\n"
      "| d_t (m) | 4.00 (1.41) | 4.00 (0.00) | 7.06 (1.37) | 7.71 (1.67) |\n"
      "| d_min (m) | 0.62 (0.18) | 0.62 (0.00) | 0.68 (0.1) | 0.57 (0.035) |\n"
      "| Ψ personal (%) | 30.00 (14.14) | 10.00 (7.07) | 39.86 (10.03) | 7.83 (5.33) |\n"
      "| Ψ intimate (%) | 0.00 (0.00) | 0.00 (0.00) | 0 (0) | 0 (0) |\n"
      "| Ψ personal, geometric (%) | 20.00 (14.14) | 6.00 (2.83) | – | – |\n"
      "| Ψ intimate, geometric (%) | 0.00 (0.00) | 0.00 (0.00) | – | – |\n"
      "| d_min clearance (m) | 0.12 (0.18) | 0.12 (0.00) | – | – |\n"
      "| success (%) | 50.00 (70.71) | 100.00 (0.00) | – | – |\n"
      "| collisions | 1.00 (1.41) | 0.00 (0.00) | – | – |\n";
  ASSERT_GE(t.size(), expected_head.size());
  EXPECT_EQ(t.substr(0, expected_head.size()), expected_head);
  EXPECT_NE(t.find("default = \"ROS2 Navigation\""), std::string::npos);
  EXPECT_NE(t.find("r_i 0.4 m, personal 1.2 m, Ψ sampled every tick"), std::string::npos);
  EXPECT_NE(t.find("2 iterations per condition, seed 7"), std::string::npos);
  EXPECT_EQ(t.find("INCOMPLETE"), std::string::npos);
  EXPECT_EQ(t.find("The Ψ ruler under"), std::string::npos);
  EXPECT_NE(t.find("× real time).\n\n## The paper's claims, checked\n\n- **NO** — Ψ personal (ruler) drops by at "
                   "least 25 points from default to proposed: 20.00 points"),
            std::string::npos);
  // A fixed ruler profile (metrics.ruler_profiles) changes the instrument: the notes say so.
  auto with_ruler = info();
  with_ruler.ruler_profiles[proxnav::mission::Condition::kDefault] = "default";
  EXPECT_NE(approach_table_text(sums, res, with_ruler)
                .find("The Ψ ruler under default draws every person with the `default` profile"),
            std::string::npos);
}

TEST(ExperimentOutput, IterationsCsvHeaderRowAndRoundTrip) {
  pt::TempDir tmp;
  const auto res = synthetic();
  const std::string csv = iterations_csv(res);
  const std::string header =
      "condition,iteration,heading_rad,seed,tau_s,d_t_m,d_min_m,clearance_min_m,closest_person_id,"
      "psi_personal_percent,psi_intimate_percent,psi_personal_geometric_percent,"
      "psi_intimate_geometric_percent,psi_samples,success,failure_reason,wall_collisions,"
      "people_collisions,mean_speed_mps,heading_change_rad,stalled_s,ticks,sample_rate_hz,"
      "intimate_radius_m,personal_radius_m\n";
  ASSERT_EQ(csv.substr(0, header.size()), header);
  const std::string row2 = csv.substr(header.size()).substr(csv.substr(header.size()).find('\n') + 1);
  EXPECT_EQ(row2.substr(0, row2.find('\n')),
            "default,1,-1.25,101,12,5,0.75,0.25,p1,20,0,10,0,200,false,approach p1: timed out,2,0,"
            "0.4166666666666667,0,0,200,0,0.4,1.2");
  // Read back: the same statistics.
  pt::write_text(tmp / "iterations.csv", csv);
  const auto back = read_iterations_csv(tmp / "iterations.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].first, "default");
  ASSERT_EQ(back[0].second.size(), 2u);
  const auto s = metrics::summarise("default", back[0].second);
  const auto direct = summarise_conditions(res, info().conditions)[0];
  EXPECT_EQ(s.tau.mean, direct.tau.mean);
  EXPECT_EQ(s.d_min.std, direct.d_min.std);
  EXPECT_EQ(s.success_rate.mean, direct.success_rate.mean);
  EXPECT_EQ(s.collisions.std, direct.collisions.std);
}

// A run that saw no person (d_min and clearance inf in RunMetrics) writes empty fields, as
// summary.json's null and the table's n/a; so does any non-finite number. Read back, they are
// inf again (no person seen) and NaN. Until session 24 the CSV read "inf".
TEST(ExperimentOutput, IterationsCsvWritesNonFiniteNumbersAsEmptyFields) {
  pt::TempDir tmp;
  mission::ExperimentResult res;
  const double inf = std::numeric_limits<double>::infinity();
  auto m = run(0.15, 0, inf, 0, 0, 0, 0, false, 0);
  m.clearance_min_m = inf;
  m.closest_person_id = "";
  m.failure_reason = "person lost: p1";
  m.mean_speed_mps = std::numeric_limits<double>::quiet_NaN();
  res.runs.push_back(record(Condition::kProposed, 0, 0.5, m));
  const std::string csv = iterations_csv(res);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row, "proposed,0,0.5,100,0.15,0,,,,0,0,0,0,200,false,person lost: p1,0,0,,0,0,200,0,0.4,1.2\n");
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  pt::write_text(tmp / "iterations.csv", csv);
  const auto back = read_iterations_csv(tmp / "iterations.csv");
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].second.size(), 1u);
  EXPECT_EQ(back[0].second[0].d_min_m, inf);
  EXPECT_EQ(back[0].second[0].clearance_min_m, inf);
  EXPECT_TRUE(std::isnan(back[0].second[0].mean_speed_mps));
  EXPECT_EQ(back[0].second[0].tau_s, 0.15);
  // An older file's "inf" still reads as inf.
  std::string old = csv;
  old.replace(old.find(",,,,"), 4, ",inf,inf,,");
  pt::write_text(tmp / "old.csv", old);
  EXPECT_EQ(read_iterations_csv(tmp / "old.csv")[0].second[0].d_min_m, inf);
}

TEST(ExperimentOutput, ApproachFilesWritten) {
  pt::TempDir tmp;
  const auto written = write_approach_outputs(synthetic(), small_base(), info(), tmp.path() / "out");
  // 3 text files, 8 distributions, Ψ by heading, 2 path pictures.
  ASSERT_EQ(written.size(), 3u + approach_metric_plots().size() + 1u + 2u);
  EXPECT_EQ(written[2 + approach_metric_plots().size()].filename(), "psi_by_heading.png");
  EXPECT_EQ(written[0].filename(), "iterations.csv");
  EXPECT_EQ(written[1].filename(), "table.md");
  EXPECT_EQ(written.back().filename(), "summary.json");  // last: it vouches for the others
  EXPECT_EQ(png_size(tmp.path() / "out" / "dist_d_min.png"), (std::array<int, 2>{1000, 600}));
  EXPECT_GT(png_size(tmp.path() / "out" / "paths_proposed.png")[0], 0);
  EXPECT_GT(png_size(tmp.path() / "out" / "paths_default.png")[0], 0);
  const auto j = nlohmann::json::parse(pt::read_text(tmp.path() / "out" / "summary.json"));
  EXPECT_EQ(j["default"]["runs"], 2);
}

namespace {

/// A run where p1 walks +x along y = 0 at 1 m/s from x = 0; the robot 0.7 m to its right
/// (beside) for t < 2 and 0.8 m behind after. The doorway is x in [2.25, 3.75]. The escort action
/// runs from t = 0.5 to t = 3.5; samples every 0.5 s from 0 to 4.
mission::ExperimentResult walking_run() {
  mission::RunRecord r;
  r.condition = Condition::kProposed;
  r.result.success = true;
  for (int i = 0; i <= 8; ++i) {
    metrics::Sample s;
    s.time_s = 0.5 * i;
    const double px = s.time_s;
    s.people.push_back({"p1", {px, 0.0, 0.0}, 0.25});
    s.robot = s.time_s < 2.0 ? geometry::Pose2D{px, -0.7, 0.0} : geometry::Pose2D{px - 0.8, 0.0, 0.0};
    r.result.samples.push_back(s);
  }
  mission::ActionRecord a;
  a.label = "escort r1 p1 start kitchen";
  a.start_s = 0.5;
  a.end_s = 3.5;
  r.result.actions.push_back(a);
  mission::ExperimentResult res;
  res.runs.push_back(r);
  res.planned_runs = 1;
  res.wall_seconds = 0.5;
  res.sim_seconds = 4.0;
  return res;
}

}  // namespace

TEST(ExperimentOutput, AccompanySeriesAndSummary) {
  AccompanyConfig cfg;
  cfg.doorway = {{2.25, -1}, {3.75, -1}, {3.75, 1}, {2.25, 1}};
  const auto res = walking_run();
  const auto runs = accompany_runs(res, cfg, 0.5);
  ASSERT_EQ(runs.size(), 1u);
  // Window t = 0.5 .. 3.5: 7 samples, times 0 .. 3 since the escort started.
  ASSERT_EQ(runs[0].series.size(), 7u);
  EXPECT_DOUBLE_EQ(runs[0].tau_s, 3.0);
  const std::string csv = series_csv(runs);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "condition,iteration,time_s,distance_m,bearing_rad,zone,in_doorway");
  // Second row: t = 0.5 since start (sim 1.0): beside, distance 0.7, bearing -pi/2.
  const std::string rest = csv.substr(csv.find('\n') + 1);
  const std::string row2 = rest.substr(rest.find('\n') + 1);
  EXPECT_EQ(row2.substr(0, row2.find('\n')), "proposed,0,0.5,0.7,-1.5707963267948966,beside,false");
  // Beside at sim 0.5 (the window's start: no tick before it), 1.0, 1.5 (open); behind at 2.0
  // (open), 2.5, 3.0, 3.5 (doorway: p1 x 2.5..3.5). The zone times add up to τ = 3 s.
  const auto& s = runs[0].summary;
  EXPECT_DOUBLE_EQ(s.beside_s, 1.0);
  EXPECT_DOUBLE_EQ(s.behind_s, 0.5);
  EXPECT_DOUBLE_EQ(s.region_behind_s, 1.5);
  EXPECT_DOUBLE_EQ(s.beside_s + s.behind_s + s.front_s + s.region_beside_s + s.region_behind_s + s.region_front_s,
                   runs[0].tau_s);
  EXPECT_DOUBLE_EQ(s.beside_share_open, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.behind_share_region, 1.0);
  EXPECT_DOUBLE_EQ(s.behind_share_open, 1.0 / 3.0);

  ExperimentInfo in;
  in.name = "escort";
  in.conditions = {Condition::kProposed, Condition::kConcentric};
  in.iterations = 1;
  in.seed = 3;
  const auto j = accompany_summary_json(runs, res, in, cfg);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["sim_per_wall"], 8.0);
  EXPECT_EQ(j["proposed"]["runs"], 1);
  EXPECT_EQ(j["proposed"]["success_rate"], 1.0);
  EXPECT_EQ(j["proposed"]["tau_s"], 3.0);
  EXPECT_EQ(j["proposed"]["open"]["beside_s"], 1.0);
  EXPECT_EQ(j["proposed"]["doorway"]["behind_s"], 1.5);
  EXPECT_DOUBLE_EQ(j["proposed"]["beside_share_open"].get<double>(), 2.0 / 3.0);
  EXPECT_EQ(j["proposed"]["behind_share_doorway"], 1.0);
  EXPECT_DOUBLE_EQ(j["proposed"]["mean_distance_m"].get<double>(), (3 * 0.7 + 4 * 0.8) / 7.0);
  EXPECT_DOUBLE_EQ(j["proposed"]["behind_share_open"].get<double>(), 1.0 / 3.0);
  EXPECT_EQ(j["concentric"]["runs"], 0);
  EXPECT_TRUE(j["concentric"]["tau_s"].is_null());
  // The escort claims: proposed's two judged, concentric's not (it has no run).
  ASSERT_EQ(j["claims"].size(), 4u);
  EXPECT_EQ(j["claims"][0]["held"], true);
  EXPECT_EQ(j["claims"][1]["held"], true);
  EXPECT_TRUE(j["claims"][2]["held"].is_null());
  EXPECT_TRUE(j["claims"][3]["held"].is_null());

  // Shares pool the runs' times: a second run that never entered the doorway (no share of its
  // own) adds nothing there and half its open time to the open-space shares.
  auto two = runs;
  two.push_back(runs[0]);
  auto& dry = two.back().summary;
  dry.region_behind_s = dry.region_beside_s = dry.region_front_s = 0.0;
  dry.behind_share_region = std::numeric_limits<double>::quiet_NaN();
  dry.beside_s = 3.0;
  dry.behind_s = 0.0;
  const auto pooled = accompany_means(two, Condition::kProposed);
  EXPECT_EQ(pooled.runs, 2u);
  EXPECT_EQ(j["proposed"]["distinct_runs"], 1);
  EXPECT_DOUBLE_EQ(pooled.summary.behind_share_region, 1.0);
  EXPECT_DOUBLE_EQ(pooled.summary.region_behind_s, 0.75);
  EXPECT_DOUBLE_EQ(pooled.summary.beside_share_open, (1.0 + 3.0) / (1.5 + 3.0));
  EXPECT_DOUBLE_EQ(pooled.summary.mean_distance_m, runs[0].summary.mean_distance_m);

  pt::TempDir tmp;
  auto base = small_base();
  base.static_map = costmap::Costmap2D(120, 60, 0.05, -1.0, -1.5, 0);
  const auto written = write_accompany_outputs(res, base, in, cfg, tmp.path());
  ASSERT_EQ(written.size(), 4u);
  EXPECT_EQ(written.back().filename(), "summary.json");
  EXPECT_EQ(png_size(tmp / "distance.png"), (std::array<int, 2>{1000, 600}));
  EXPECT_GT(png_size(tmp / "paths.png")[0], 0);
}

// A run whose action never started (its plan failed) is a failure of the action with no series:
// not the whole run measured as if it were the action.
TEST(ExperimentOutput, ARunThatNeverStartedTheActionIsItsFailure) {
  auto res = walking_run();
  res.runs[0].result.actions.clear();
  const auto runs = accompany_runs(res, AccompanyConfig{}, 0.5);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_FALSE(runs[0].started);
  EXPECT_FALSE(runs[0].success);
  EXPECT_TRUE(runs[0].series.empty());
  EXPECT_EQ(runs[0].tau_s, 0.0);
  const auto m = accompany_means(runs, Condition::kProposed);
  EXPECT_EQ(m.runs, 1u);
  EXPECT_EQ(m.started, 0u);
  EXPECT_EQ(m.successes, 0u);
  EXPECT_TRUE(std::isnan(m.tau_s));  // no duration of an action that never ran
  EXPECT_EQ(m.summary.beside_s, 0.0);
  EXPECT_TRUE(std::isnan(m.summary.beside_share_open));
  // The report has no figure for them, and never prints nan.
  ExperimentInfo in;
  in.name = "escort";
  in.conditions = {Condition::kProposed};
  in.person = "p1";
  const std::string text = accompany_summary_text(runs, in);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "proposed: 1 run(s), success 0/1, escort τ n/a (the escort never started), mean distance n/a (no sample "
            "of p1 in its window)");
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

TEST(ExperimentOutput, AccompanyMeansAndTextReport) {
  // Three runs: two proposed (one failed), one concentric; the means are per condition.
  auto run = [](Condition c, bool ok, double tau, double beside, double behind, double rbehind, double dist) {
    AccompanyRun a;
    a.condition = c;
    a.started = true;
    a.success = ok;
    a.tau_s = tau;
    a.summary.beside_s = beside;
    a.summary.behind_s = behind;
    a.summary.region_behind_s = rbehind;
    a.summary.mean_distance_m = dist;
    a.summary.beside_share_open = beside / (beside + behind);
    a.summary.behind_share_open = behind / (beside + behind);
    a.summary.behind_share_region = 1.0;
    return a;
  };
  const std::vector<AccompanyRun> runs{run(Condition::kProposed, true, 40.0, 30.0, 10.0, 6.0, 0.75),
                                       run(Condition::kConcentric, true, 44.0, 0.0, 42.0, 7.0, 1.0),
                                       run(Condition::kProposed, false, 50.0, 20.0, 20.0, 8.0, 0.85)};
  const auto p = accompany_means(runs, Condition::kProposed);
  EXPECT_EQ(p.runs, 2u);
  EXPECT_EQ(p.successes, 1u);
  EXPECT_DOUBLE_EQ(p.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(p.tau_s, 45.0);
  EXPECT_DOUBLE_EQ(p.summary.beside_s, 25.0);
  EXPECT_DOUBLE_EQ(p.summary.behind_s, 15.0);
  EXPECT_DOUBLE_EQ(p.summary.region_behind_s, 7.0);
  EXPECT_DOUBLE_EQ(p.summary.mean_distance_m, 0.8);
  EXPECT_DOUBLE_EQ(p.summary.beside_share_open, (30.0 + 20.0) / (40.0 + 40.0));  // pooled times
  EXPECT_EQ(p.distinct_runs, 2u);  // one succeeded, one failed
  const auto none = accompany_means(runs, Condition::kDefault);
  EXPECT_EQ(none.runs, 0u);
  EXPECT_EQ(none.distinct_runs, 0u);
  EXPECT_TRUE(std::isnan(none.tau_s));

  ExperimentInfo in;
  in.name = "escort";
  in.conditions = {Condition::kProposed, Condition::kConcentric, Condition::kDefault};
  EXPECT_EQ(accompany_summary_text(runs, in),
            "proposed: 2 run(s) (2 distinct), success 1/2, escort τ 45.00 s, mean distance 0.80 m\n"
            "  open space: beside 25.0 s, behind 15.0 s, front 0.0 s  (beside share 62%)\n"
            "  doorway:    beside 0.0 s, behind 7.0 s, front 0.0 s  (behind share 100%)\n"
            "concentric: 1 run(s), success 1/1, escort τ 44.00 s, mean distance 1.00 m\n"
            "  open space: beside 0.0 s, behind 42.0 s, front 0.0 s  (beside share 0%)\n"
            "  doorway:    beside 0.0 s, behind 7.0 s, front 0.0 s  (behind share 100%)\n"
            "default: 0 run(s), success 0/0\n"
            "\n"
            "## The paper's claims, checked\n\n"
            "- **yes** — proposed walks beside the person most of the open-space time: 62 % beside\n"
            "- **yes** — proposed drops behind in the doorway (most of the doorway time): 100 % behind\n"
            "- **yes** — concentric stays behind (most of the open-space time): 100 % behind\n"
            "- **yes** — concentric stays farther away than proposed (mean distance): 1.00 m vs 0.80 m\n");
  // Runs that repeat each other (a scripted person: nothing drawn from the seed) are said to.
  std::vector<AccompanyRun> repeated{runs[1], runs[1], runs[1]};
  for (auto& a : repeated) a.series = {{0.0, 1.0, 3.1, mission::RelativeSample::Zone::kBehind, false}};
  EXPECT_EQ(accompany_means(repeated, Condition::kConcentric).distinct_runs, 1u);
  EXPECT_EQ(accompany_summary_text(repeated, in).substr(0, 81),
            "proposed: 0 run(s), success 0/0\n"
            "concentric: 3 run(s) (all identical), success 3/3");
  repeated[2].series[0].distance_m = 1.0 + 1e-12;  // one sample a picometre off: a run of its own
  EXPECT_EQ(accompany_means(repeated, Condition::kConcentric).distinct_runs, 2u);
  // Follow: the paper claims nothing, so no claims.
  in.name = "follow";
  EXPECT_TRUE(accompany_claims(runs, in).empty());
  EXPECT_EQ(accompany_summary_text(runs, in).find("claims"), std::string::npos);
}

TEST(ExperimentOutput, PsiByHeadingDotsAtTheRelativeHeading) {
  // p1 at (2.5, -3), the robot's start at (-1, -3): her bearing to it is 180 deg. Headings 0.5 and
  // -1.25 rad are -151.35 and +108.38 deg relative to it. y from 0 to 1.3 x the largest Ψ (40 %).
  const auto img = psi_by_heading_plot(synthetic(), small_base(), info());
  ASSERT_TRUE(img.has_value());
  EXPECT_EQ(img->width, 1000);
  EXPECT_EQ(img->height, 600);
  // Plot area x 86..976 for -180..180 deg, y 536..52 for 0..52 %.
  auto px = [](double deg) { return static_cast<int>(std::lround(86 + (deg + 180.0) / 360.0 * 890.0)); };
  auto py = [](double psi) { return static_cast<int>(std::lround(536 - psi / 52.0 * 484.0)); };
  auto near = [](Rgb a, Rgb b) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(int(a[k]) - int(b[k])) > 2) return false;
    return true;
  };
  auto over_white = [](Rgb c) {
    Rgb o;
    for (int k = 0; k < 3; ++k) o[k] = static_cast<std::uint8_t>(std::lround(0.7 * c[k] + 0.3 * 255));
    return o;
  };
  const Rgb proposed = over_white(palette_colour(0)), default_colour = over_white(palette_colour(1));
  // proposed (Ψ 15 % at +108.38 deg, 5 % at -151.35 deg), default (20 % at +108.38, 40 % at -151.35).
  EXPECT_TRUE(near(img->at(px(108.38), py(15.0)), proposed));
  EXPECT_TRUE(near(img->at(px(-151.35), py(5.0)), proposed));
  // (20 % and 40 % lie on grid lines: look 3 px below the centre, inside the 6 px dot.)
  EXPECT_TRUE(near(img->at(px(108.38), py(20.0) + 3), default_colour));
  EXPECT_TRUE(near(img->at(px(-151.35), py(40.0) + 3), default_colour));
  EXPECT_EQ(img->at(px(60.0), py(15.0)), (Rgb{255, 255, 255}));
  // Not a heading experiment, or the person is not in the mission: no picture.
  auto other = info();
  other.parameter_name = "parameter";
  EXPECT_FALSE(psi_by_heading_plot(synthetic(), small_base(), other).has_value());
  other = info();
  other.person = "p9";
  EXPECT_FALSE(psi_by_heading_plot(synthetic(), small_base(), other).has_value());
}
