#include "proxnav/io/experiment_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>

#include "proxnav/common/output_set.hpp"
#include "proxnav/io/csv.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav/io/metrics_json.hpp"
#include "proxnav/io/plot.hpp"
#include "proxnav/io/run_metrics_csv.hpp"
#include "proxnav/metrics/experiment_table.hpp"
#include "proxnav/metrics/paper_claims.hpp"

namespace proxnav::io {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using mission::Condition;
using mission::ExperimentResult;
using mission::RelativeSample;

namespace {

Json num(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }


std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
/// A share (0..1) in percent; "none: no time there" when it has no figure (NaN).
std::string share_text(double v) { return std::isfinite(v) ? fmt("%.0f%%", 100 * v) : "none: no time there"; }

/// Colour of a condition: its position in the canonical list default, concentric, proposed, so
/// a condition has the same colour in every picture whatever subset ran.
Rgb condition_colour(Condition c) {
  switch (c) {
    case Condition::kDefault: return palette_colour(1);
    case Condition::kConcentric: return palette_colour(2);
    case Condition::kProposed: return palette_colour(0);
  }
  return palette_colour(7);
}

double sim_per_wall(const ExperimentResult& r) {
  return r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0;
}

Json condition_names(const std::vector<Condition>& conditions) {
  Json a = Json::array();
  for (Condition c : conditions) a.push_back(mission::to_string(c));
  return a;
}

/// The world window around some points, with a margin, clamped to the map.
std::array<double, 4> view_around(const costmap::Costmap2D& map, const std::vector<geometry::Vec2>& pts,
                                  double margin_m) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& p : pts) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    x0 = std::min(x0, p.x());
    y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x());
    y1 = std::max(y1, p.y());
  }
  const double mx0 = map.origin_x(), my0 = map.origin_y();
  const double mx1 = mx0 + map.size_x() * map.resolution(), my1 = my0 + map.size_y() * map.resolution();
  if (!(x0 <= x1)) return {mx0, my0, mx1, my1};
  x0 -= margin_m;
  x1 += margin_m;
  y0 -= margin_m;
  y1 += margin_m;
  // At least 0.35 as tall as wide, so a straight walk still shows the rooms around it.
  const double grow = 0.35 * (x1 - x0) - (y1 - y0);
  if (grow > 0) {
    y0 -= grow / 2;
    y1 += grow / 2;
  }
  return {std::max(mx0, x0), std::max(my0, y0), std::min(mx1, x1), std::min(my1, y1)};
}

/// Pixels per cell so the view is about `target_px` wide (1..8).
int scale_for(const costmap::Costmap2D& map, const std::array<double, 4>& view, double target_px) {
  const double cells = (view[2] - view[0]) / map.resolution();
  return std::clamp(static_cast<int>(std::floor(target_px / std::max(1.0, cells))), 1, 8);
}

/// One experiment's output files, made in memory, then written as one result (write_all).
struct OutputFiles {
  std::vector<OutputFile> files;
  void text(const fs::path& path, std::string bytes) { files.emplace_back(path, std::move(bytes)); }
  void image(const fs::path& path, const RgbImage& img) { files.emplace_back(path, encode_png(img)); }

  /// write_output_set: every target checked before the first is written; then an earlier run's
  /// summary.json (the last file) goes, so a run that fails half way leaves no summary vouching
  /// for a mix of files, and every file named in `owned` that this run does not write (say
  /// paths_default.png of a run with more conditions). The files follow in order; the last,
  /// summary.json, means on disk that the others were written.
  std::vector<fs::path> write_all(const fs::path& dir, const std::vector<std::string>& owned) const {
    return write_output_set(files, dir, owned);
  }
};

/// [{"id", "claim", "held" (true | false | null), "measured"}, ...]
Json claims_json(const std::vector<metrics::Claim>& claims) {
  Json out = Json::array();
  for (const auto& c : claims) {
    out.push_back({{"id", c.id},
                   {"claim", c.claim},
                   {"held", c.held ? Json(*c.held) : Json(nullptr)},
                   {"measured", c.measured}});
  }
  return out;
}

/// The robot's start on a paths picture: its disc and heading, dark grey.
MapMarker robot_start_marker(const simulation::RobotSpec& robot) {
  MapMarker m;
  m.position = robot.start.position();
  m.radius_m = robot.radius_m;
  m.heading_rad = robot.start.yaw;
  m.label = "robot start";
  m.colour = {60, 60, 60};
  return m;
}

std::string incomplete_note(const ExperimentResult& r) {
  if (r.complete) return "";
  return "INCOMPLETE: stopped after " + std::to_string(r.runs.size()) + " of " +
         std::to_string(r.planned_runs) + " runs.";
}

}  // namespace

// ---------------------------------------------------------------- approach

std::vector<metrics::ConditionSummary> summarise_conditions(const ExperimentResult& result,
                                                            const std::vector<Condition>& conditions) {
  std::vector<metrics::ConditionSummary> out;
  for (Condition c : conditions) {
    std::vector<metrics::RunMetrics> runs;
    for (const auto& r : result.runs)
      if (r.condition == c) runs.push_back(r.result.metrics);
    out.push_back(metrics::summarise(mission::to_string(c), runs));
  }
  return out;
}

std::vector<metrics::Claim> approach_claims(const ExperimentResult& result,
                                            std::span<const metrics::ConditionSummary> summaries) {
  // Ψ personal by iteration, NaN where a condition has no run of that iteration.
  auto by_iteration = [&](Condition c) {
    std::vector<double> v;
    for (const auto& r : result.runs) {
      if (r.condition != c || r.iteration < 0) continue;
      const auto i = static_cast<std::size_t>(r.iteration);
      if (v.size() <= i) v.resize(i + 1, std::numeric_limits<double>::quiet_NaN());
      v[i] = r.result.metrics.psi_personal_percent;
    }
    return v;
  };
  const metrics::PairedDifference drop =
      metrics::paired_difference(by_iteration(Condition::kDefault), by_iteration(Condition::kProposed));
  return metrics::approach_claims(summaries, {}, &drop);
}

std::string iterations_csv(const ExperimentResult& result, const std::string& parameter_name) {
  std::vector<std::string> header{"condition", "iteration", parameter_name, "seed"};
  for (const auto& c : run_metrics_csv_columns()) header.push_back(c);
  CsvWriter w(header);
  for (const auto& r : result.runs) {
    CsvRow row;
    row.add(mission::to_string(r.condition)).add(r.iteration);
    if (std::isfinite(r.parameter)) row.add(r.parameter);
    else row.empty();
    row.add(r.seed);
    append_run_metrics(row, r.result.metrics);
    w.add_row(row);
  }
  return w.text();
}

std::vector<std::pair<std::string, std::vector<metrics::RunMetrics>>> read_iterations_csv(
    const fs::path& path) {
  const CsvDocument doc = read_csv(path);
  doc.column("condition");  // LoadError at the header when missing
  std::vector<std::pair<std::string, std::vector<metrics::RunMetrics>>> out;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const std::string& c = doc.text(i, "condition");
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == c; });
    if (it == out.end()) {
      out.emplace_back(c, std::vector<metrics::RunMetrics>{});
      it = std::prev(out.end());
    }
    it->second.push_back(run_metrics_from_csv(doc, i));
  }
  return out;
}

Json approach_summary_json(std::span<const metrics::ConditionSummary> summaries,
                           const ExperimentResult& result, const ExperimentInfo& info) {
  SummaryInfo si;
  si.iterations = static_cast<std::size_t>(std::max(0, info.iterations));
  si.seed = info.seed;
  si.wall_seconds = result.wall_seconds;
  const Json base = summary_to_json(summaries, si);
  Json j;
  for (auto it = base.begin(); it != base.end(); ++it) {
    j[it.key()] = it.value();
    if (it.key() == "wall_seconds") {
      j["sim_seconds"] = num(result.sim_seconds);
      j["sim_per_wall"] = num(sim_per_wall(result));
      j["complete"] = result.complete;
      j["planned_runs"] = result.planned_runs;
      j["finished_runs"] = result.runs.size();
      j["experiment"] = info.name;
      j["conditions"] = condition_names(info.conditions);
      j["person"] = info.person;  // the one turned and measured: whom the approach serves
      // The ruler's instrument, when a condition's differs (metrics.ruler_profiles).
      Json rp = Json::object();
      for (const auto& [condition, profile] : info.ruler_profiles) rp[mission::to_string(condition)] = profile;
      if (!rp.empty()) j["ruler_profiles"] = rp;
    }
  }
  j["claims"] = claims_json(approach_claims(result, summaries));
  return j;
}

std::string approach_table_text(std::span<const metrics::ConditionSummary> summaries,
                                const ExperimentResult& result, const ExperimentInfo& info) {
  metrics::TableOptions opt;
  opt.extended_rows = true;
  std::string out = "# Approach experiment (paper Table 1)\n\n";
  if (!result.complete) out += "**" + incomplete_note(result) + "**\n\n";
  out += metrics::approach_table_markdown(summaries, opt);
  out += "\nConditions: default = \"ROS2 Navigation\" (no people filter, no social layer: people are "
         "obstacles seen by the laser); concentric = social layer with every person drawn as "
         "concentric circles; proposed = people filter + activity-aware social layer. ";
  if (!summaries.empty()) {
    const auto& c = summaries.front();
    out += "r_i " + fmt("%g", c.intimate_radius_m) + " m, personal " + fmt("%g", c.personal_radius_m) +
           " m, Ψ sampled " + (c.sample_rate_hz > 0 ? fmt("%g Hz", c.sample_rate_hz) : std::string("every tick")) +
           "" + (c.radii_consistent ? "" : " (runs disagree on radii or rate!)") + ". ";
  }
  for (const auto& [condition, profile] : info.ruler_profiles) {
    out += std::string("The Ψ ruler under ") + mission::to_string(condition) + " draws every person with the `" +
           profile + "` profile (metrics.ruler_profiles), not the profile the social layer draws. ";
  }
  out += std::to_string(info.iterations) + " iterations per condition, seed " + std::to_string(info.seed) +
         ", person heading random per iteration (the same sequence in every condition). τ is simulated "
         "time (the paper's is wall-clock in Gazebo). Wall " + fmt("%.2f s", result.wall_seconds) +
         ", " + fmt("%.0f", result.sim_seconds) + " simulated s (" + fmt("%.0f", sim_per_wall(result)) +
         "× real time).\n";
  out += "\n" + metrics::claims_markdown(approach_claims(result, summaries));
  return out;
}

const std::vector<MetricPlot>& approach_metric_plots() {
  static const std::vector<MetricPlot> kPlots = {
      {"tau", "τ [s]", [](const metrics::RunMetrics& m) { return m.tau_s; }},
      {"d_t", "d_t, path length [m]", [](const metrics::RunMetrics& m) { return m.path_length_m; }},
      {"d_min", "d_min, centre to centre [m]", [](const metrics::RunMetrics& m) { return m.d_min_m; }},
      {"clearance", "d_min clearance, body to body [m]",
       [](const metrics::RunMetrics& m) { return m.clearance_min_m; }},
      {"psi_personal", "Ψ personal, ruler [%]",
       [](const metrics::RunMetrics& m) { return m.psi_personal_percent; }},
      {"psi_intimate", "Ψ intimate, ruler [%]",
       [](const metrics::RunMetrics& m) { return m.psi_intimate_percent; }},
      {"psi_personal_geometric", "Ψ personal, geometric [%]",
       [](const metrics::RunMetrics& m) { return m.psi_personal_geometric_percent; }},
      {"psi_intimate_geometric", "Ψ intimate, geometric [%]",
       [](const metrics::RunMetrics& m) { return m.psi_intimate_geometric_percent; }},
  };
  return kPlots;
}

std::optional<RgbImage> psi_by_heading_plot(const ExperimentResult& result, const mission::MissionSpec& base,
                                            const ExperimentInfo& info) {
  if (info.parameter_name != "heading_rad") return std::nullopt;
  const auto person = std::find_if(base.world.people.begin(), base.world.people.end(),
                                   [&](const auto& p) { return p.id == info.person; });
  if (person == base.world.people.end()) return std::nullopt;
  const geometry::Vec2 to_robot = base.world.robot.start.position() - person->pose.position();
  const double bearing = std::atan2(to_robot.y(), to_robot.x());
  std::vector<LineSeries> series;
  double radius = 6.0;  // earlier conditions drawn larger, so dots at the same place stay visible
  for (Condition c : info.conditions) {
    LineSeries s;
    s.label = mission::to_string(c);
    s.colour = condition_colour(c);
    s.connect = false;
    s.marker_radius_px = radius;
    radius = std::max(2.5, radius - 1.5);
    for (const auto& r : result.runs) {
      if (r.condition != c) continue;
      s.x.push_back(geometry::angle_diff(r.parameter, bearing) * 180.0 / geometry::kPi);
      s.y.push_back(r.result.metrics.psi_personal_percent);
    }
    series.push_back(std::move(s));
  }
  PlotFrame f;
  f.title = info.name + ": Ψ personal (ruler) by " + info.person + "'s heading" +
            (result.complete ? "" : " (incomplete)");
  f.x_label =
      info.person + "'s heading relative to the robot's start [deg]: 0 = facing it, ±180 = facing away";
  f.y_label = "Ψ personal, ruler [%]";
  f.x_min = -180.0;
  f.x_max = 180.0;
  f.y_min = 0.0;
  double top = 0.0;  // headroom above the dots for the legend
  for (const auto& s : series)
    for (double v : s.y)
      if (std::isfinite(v)) top = std::max(top, v);
  f.y_max = std::max(1.0, 1.3 * top);
  return line_plot(f, series);
}

std::vector<std::string> experiment_output_names() {
  std::vector<std::string> names{"summary.json", "iterations.csv", "table.md", "psi_by_heading.png",
                                 "series.csv", "distance.png", "paths.png"};
  for (const auto& mp : approach_metric_plots()) names.push_back("dist_" + mp.key + ".png");
  for (Condition c : {Condition::kDefault, Condition::kConcentric, Condition::kProposed})
    names.push_back(std::string("paths_") + mission::to_string(c) + ".png");
  return names;
}

void check_experiment_targets(const fs::path& dir) {
  for (const auto& name : experiment_output_names()) {
    if (exists_not_regular(dir / name))
      throw std::runtime_error((dir / name).string() + ": cannot write: it exists and is not a regular file");
  }
}

std::vector<fs::path> write_approach_outputs(const ExperimentResult& result,
                                             const mission::MissionSpec& base,
                                             const ExperimentInfo& info, const fs::path& dir) {
  fs::create_directories(dir);
  OutputFiles out;
  const auto summaries = summarise_conditions(result, info.conditions);
  out.text(dir / "iterations.csv", iterations_csv(result, info.parameter_name));
  out.text(dir / "table.md", approach_table_text(summaries, result, info));

  const std::string suffix = result.complete ? "" : " (incomplete)";
  for (const auto& mp : approach_metric_plots()) {
    std::vector<Group> groups;
    for (Condition c : info.conditions) {
      Group g;
      g.label = mission::to_string(c);
      g.colour = condition_colour(c);
      std::size_t n = 0, ok = 0;
      for (const auto& r : result.runs) {
        if (r.condition != c) continue;
        g.values.push_back(mp.value(r.result.metrics));
        ++n;
        ok += r.result.success ? 1 : 0;
      }
      if (ok < n) g.label += " (" + std::to_string(ok) + "/" + std::to_string(n) + " succeeded)";
      groups.push_back(std::move(g));
    }
    PlotFrame f;
    f.title = info.name + ": " + mp.label + " per condition" + suffix;
    f.y_label = mp.label;
    f.legend = false;
    out.image(dir / ("dist_" + mp.key + ".png"), group_plot(f, groups));
  }
  if (const auto img = psi_by_heading_plot(result, base, info)) {
    out.image(dir / "psi_by_heading.png", *img);
  }

  // Path overlays: one picture per condition, all in the same view.
  std::vector<geometry::Vec2> pts{base.world.robot.start.position()};
  for (const auto& p : base.world.people) pts.push_back(p.pose.position());
  for (const auto& r : result.runs)
    for (const auto& q : r.robot_path) pts.push_back(q.position());
  const auto view = view_around(base.static_map, pts, 1.0);
  const int scale = scale_for(base.static_map, view, 900.0);
  for (Condition c : info.conditions) {
    MapOverlay o;
    o.view = view;
    o.scale = scale;
    std::size_t n = 0;
    for (const auto& r : result.runs) {
      if (r.condition != c) continue;
      MapPath p;
      p.colour = condition_colour(c);
      p.alpha = 0.35;
      for (const auto& q : r.robot_path) p.points.push_back(q.position());
      o.paths.push_back(std::move(p));
      ++n;
    }
    for (const auto& p : base.world.people) {
      MapMarker m;
      m.position = p.pose.position();
      m.radius_m = p.radius_m;
      m.label = p.id + (info.parameter_name == "heading_rad" ? " (heading random)" : "");
      m.colour = {90, 90, 90};
      o.markers.push_back(m);
    }
    o.markers.push_back(robot_start_marker(base.world.robot));
    o.title = info.name + ", " + mission::to_string(c) + ": " + std::to_string(n) + " robot paths" + suffix;
    o.legend.push_back({std::string(mission::to_string(c)) + " robot paths", condition_colour(c)});
    out.image(dir / (std::string("paths_") + mission::to_string(c) + ".png"), map_overlay(base.static_map, o));
  }
  out.text(dir / "summary.json", json_text(approach_summary_json(summaries, result, info)) + "\n");
  return out.write_all(dir, experiment_output_names());
}

// ---------------------------------------------------------------- escort / follow

std::vector<AccompanyRun> accompany_runs(const ExperimentResult& result, const AccompanyConfig& config,
                                         double dt_s) {
  std::vector<AccompanyRun> out;
  for (const auto& r : result.runs) {
    AccompanyRun a;
    a.condition = r.condition;
    a.iteration = r.iteration;
    for (const auto& act : r.result.actions) {
      if (mission::is_action(act.label, config.action)) {
        a.started = true;
        a.window_start_s = act.start_s;
        a.window_end_s = act.end_s;
        break;
      }
    }
    // A run that never started the action (its plan failed, say) is a failure of the action,
    // with no series, not a measure of the whole run.
    a.success = r.result.success && a.started;
    a.tau_s = a.window_end_s - a.window_start_s;
    if (a.started) {
      a.series = mission::relative_series(r.result, config.person, config.doorway, a.window_start_s,
                                          a.window_end_s);
    }
    for (auto& q : a.series) q.time_s -= a.window_start_s;
    a.summary = mission::summarise_relative(a.series, dt_s);
    out.push_back(std::move(a));
  }
  return out;
}

std::string series_csv(const std::vector<AccompanyRun>& runs) {
  CsvWriter w({"condition", "iteration", "time_s", "distance_m", "bearing_rad", "zone", "in_doorway"});
  for (const auto& a : runs) {
    for (const auto& q : a.series) {
      CsvRow row;
      row.add(mission::to_string(a.condition)).add(a.iteration).add(q.time_s).add(q.distance_m)
          .add(q.bearing_rad).add(mission::to_string(q.zone)).add(q.in_region);
      w.add_row(row);
    }
  }
  return w.text();
}

AccompanyMeans accompany_means(const std::vector<AccompanyRun>& runs, Condition condition) {
  // Zone times are averaged over the runs; the shares are the pooled times' ratios (the
  // condition's behind time in the doorway over its doorway time), so a run that never entered
  // the doorway adds nothing instead of leaving the condition without a figure; the mean
  // distance over the runs that have one.
  static constexpr double mission::RelativeSummary::* kTimes[] = {
      &mission::RelativeSummary::beside_s,        &mission::RelativeSummary::behind_s,
      &mission::RelativeSummary::front_s,         &mission::RelativeSummary::region_beside_s,
      &mission::RelativeSummary::region_behind_s, &mission::RelativeSummary::region_front_s};
  AccompanyMeans m;
  for (auto f : kTimes) m.summary.*f = 0.0;
  double tau = 0.0, distance = 0.0;
  std::size_t with_distance = 0, started = 0;
  std::vector<const AccompanyRun*> distinct;
  auto same = [](const AccompanyRun& a, const AccompanyRun& b) {
    return a.success == b.success && a.window_start_s == b.window_start_s && a.window_end_s == b.window_end_s &&
           a.series == b.series;
  };
  for (const auto& a : runs) {
    if (a.condition != condition) continue;
    ++m.runs;
    if (std::none_of(distinct.begin(), distinct.end(), [&](const AccompanyRun* d) { return same(*d, a); }))
      distinct.push_back(&a);
    m.successes += a.success ? 1 : 0;
    if (a.started) {
      tau += a.tau_s;
      ++started;
    }
    for (auto f : kTimes) m.summary.*f += a.summary.*f;
    if (std::isfinite(a.summary.mean_distance_m)) {  // NaN: an empty series
      distance += a.summary.mean_distance_m;
      ++with_distance;
    }
  }
  m.distinct_runs = distinct.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double k = m.runs > 0 ? 1.0 / static_cast<double>(m.runs) : nan;
  m.success_rate = static_cast<double>(m.successes) * k;
  m.started = started;
  m.tau_s = started > 0 ? tau / static_cast<double>(started) : nan;
  for (auto f : kTimes) m.summary.*f *= k;
  auto& s = m.summary;
  const double open = s.beside_s + s.behind_s + s.front_s;
  const double inside = s.region_beside_s + s.region_behind_s + s.region_front_s;
  s.beside_share_open = open > 0 ? s.beside_s / open : nan;
  s.behind_share_open = open > 0 ? s.behind_s / open : nan;
  s.behind_share_region = inside > 0 ? s.region_behind_s / inside : nan;
  s.mean_distance_m = with_distance > 0 ? distance / static_cast<double>(with_distance) : nan;
  return m;
}

std::vector<metrics::Claim> accompany_claims(const std::vector<AccompanyRun>& runs, const ExperimentInfo& info) {
  if (info.name != "escort") return {};
  std::vector<metrics::EscortFigures> figures;
  for (Condition c : info.conditions) {
    const AccompanyMeans m = accompany_means(runs, c);
    figures.push_back({mission::to_string(c), m.runs, m.summary.beside_share_open, m.summary.behind_share_open,
                       m.summary.behind_share_region, m.summary.mean_distance_m});
  }
  return metrics::escort_claims(figures);
}

Json accompany_summary_json(const std::vector<AccompanyRun>& runs, const ExperimentResult& result,
                            const ExperimentInfo& info, const AccompanyConfig& config) {
  Json j;
  j["experiment"] = info.name;
  j["conditions"] = condition_names(info.conditions);
  j["iterations"] = info.iterations;
  j["seed"] = info.seed;
  j["wall_seconds"] = num(result.wall_seconds);
  j["sim_seconds"] = num(result.sim_seconds);
  j["sim_per_wall"] = num(sim_per_wall(result));
  j["complete"] = result.complete;
  j["planned_runs"] = result.planned_runs;
  j["finished_runs"] = result.runs.size();
  j["person"] = config.person;
  j["action"] = config.action;
  Json door = Json::array();
  for (const auto& p : config.doorway) door.push_back(Json::array({p.x(), p.y()}));
  j["doorway"] = door;
  j["zones"] = "bearing of the robot in the person's frame: |b| < 45 deg front, 45..135 deg beside, > 135 deg behind; "
               "\"doorway\" = the person inside the doorway polygon; values are means over the runs";
  for (Condition c : info.conditions) {
    const AccompanyMeans m = accompany_means(runs, c);
    const auto& s = m.summary;
    Json o;
    o["runs"] = m.runs;
    o["distinct_runs"] = m.distinct_runs;
    o["success_rate"] = num(m.success_rate);
    o["tau_s"] = num(m.tau_s);
    o["open"] = {{"beside_s", num(s.beside_s)}, {"behind_s", num(s.behind_s)}, {"front_s", num(s.front_s)}};
    o["doorway"] = {{"beside_s", num(s.region_beside_s)},
                    {"behind_s", num(s.region_behind_s)},
                    {"front_s", num(s.region_front_s)}};
    o["beside_share_open"] = num(s.beside_share_open);
    o["behind_share_open"] = num(s.behind_share_open);
    o["behind_share_doorway"] = num(s.behind_share_region);
    o["mean_distance_m"] = num(s.mean_distance_m);
    j[mission::to_string(c)] = std::move(o);
  }
  if (const auto claims = accompany_claims(runs, info); !claims.empty()) j["claims"] = claims_json(claims);
  return j;
}

namespace {

std::vector<std::pair<double, double>> doorway_intervals(const AccompanyRun& a, double dt_s) {
  std::vector<std::pair<double, double>> out;
  for (const auto& q : a.series) {
    if (!q.in_region) continue;
    if (!out.empty() && q.time_s - out.back().second <= 1.5 * dt_s) {
      out.back().second = q.time_s;
    } else {
      out.emplace_back(q.time_s, q.time_s);
    }
  }
  return out;
}

Rgb tint(Rgb c, double k) {
  return {static_cast<std::uint8_t>(255 - (255 - c[0]) * k), static_cast<std::uint8_t>(255 - (255 - c[1]) * k),
          static_cast<std::uint8_t>(255 - (255 - c[2]) * k)};
}

}  // namespace

std::vector<fs::path> write_accompany_outputs(const ExperimentResult& result,
                                              const mission::MissionSpec& base,
                                              const ExperimentInfo& info,
                                              const AccompanyConfig& config, const fs::path& dir) {
  fs::create_directories(dir);
  OutputFiles out;
  const double dt = 1.0 / std::max(1e-9, base.world.rates.sim_hz);
  const auto runs = accompany_runs(result, config, dt);
  out.text(dir / "series.csv", series_csv(runs));
  const std::string suffix = result.complete ? "" : " (incomplete)";

  // distance.png: one line per run; the doorway intervals of each condition shaded (conditions
  // whose intervals agree within two ticks share one shade).
  std::vector<LineSeries> lines;
  std::vector<XShade> shades;
  std::vector<std::vector<std::pair<double, double>>> shade_intervals;
  std::vector<std::string> shade_names;
  std::map<Condition, bool> labelled;
  auto same = [dt](const std::vector<std::pair<double, double>>& a, const std::vector<std::pair<double, double>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::abs(a[i].first - b[i].first) > 2 * dt || std::abs(a[i].second - b[i].second) > 2 * dt) return false;
    return true;
  };
  for (const auto& a : runs) {
    LineSeries s;
    if (!labelled[a.condition]) s.label = mission::to_string(a.condition);
    s.colour = condition_colour(a.condition);
    for (const auto& q : a.series) {
      s.x.push_back(q.time_s);
      s.y.push_back(q.distance_m);
    }
    lines.push_back(std::move(s));
    const auto iv = doorway_intervals(a, dt);
    if (!iv.empty() && !labelled[a.condition]) {
      std::size_t k = 0;
      while (k < shade_intervals.size() && !same(shade_intervals[k], iv)) ++k;
      if (k == shade_intervals.size()) {
        shade_intervals.push_back(iv);
        shade_names.push_back(mission::to_string(a.condition));
        XShade sh;
        sh.colour = tint(condition_colour(a.condition), 0.3);
        sh.alpha = 0.6;
        sh.intervals = iv;
        shades.push_back(std::move(sh));
      } else {
        shade_names[k] += std::string(", ") + mission::to_string(a.condition);
        shades[k].colour = {190, 190, 190};
      }
    }
    labelled[a.condition] = true;
  }
  for (std::size_t k = 0; k < shades.size(); ++k)
    shades[k].label = config.person + " in doorway (" + shade_names[k] + ")";
  PlotFrame f;
  f.title = info.name + ": robot–" + config.person + " distance over time" + suffix;
  f.x_label = "time since " + config.action + " started [s]";
  f.y_label = "distance, centre to centre [m]";
  f.y_min = 0.0;
  out.image(dir / "distance.png", line_plot(f, lines, shades));

  // paths.png: robot paths per condition, the person's path, the doorway.
  MapOverlay o;
  std::vector<geometry::Vec2> pts{base.world.robot.start.position()};
  std::map<Condition, bool> in_legend;
  bool person_path = false;
  std::vector<MapPath> person_paths;  // drawn over the robot paths
  for (const auto& r : result.runs) {
    MapPath rp, pp;
    rp.colour = condition_colour(r.condition);
    rp.alpha = 0.8;
    rp.width_px = 2.5;
    pp.colour = tint(condition_colour(r.condition), 0.55);
    pp.colour = {static_cast<std::uint8_t>(pp.colour[0] * 0.5), static_cast<std::uint8_t>(pp.colour[1] * 0.5),
                 static_cast<std::uint8_t>(pp.colour[2] * 0.5)};
    pp.alpha = 0.9;
    pp.width_px = 1.5;
    pp.dashed = true;
    for (const auto& s : r.result.samples) {
      rp.points.push_back(s.robot.position());
      for (const auto& p : s.people)
        if (p.id == config.person) pp.points.push_back(p.pose.position());
    }
    if (rp.points.empty())
      for (const auto& q : r.robot_path) rp.points.push_back(q.position());
    pts.insert(pts.end(), rp.points.begin(), rp.points.end());
    pts.insert(pts.end(), pp.points.begin(), pp.points.end());
    o.paths.push_back(std::move(rp));
    if (!pp.points.empty()) {
      person_paths.push_back(std::move(pp));
      person_path = true;
    }
    if (!in_legend[r.condition]) {
      o.legend.push_back({std::string("robot, ") + mission::to_string(r.condition), condition_colour(r.condition)});
      in_legend[r.condition] = true;
    }
  }
  o.paths.insert(o.paths.end(), person_paths.begin(), person_paths.end());
  if (person_path) o.legend.push_back({config.person + "'s path (dashed, dark shade of the condition's colour)", {70, 70, 70}});
  for (const auto& p : base.world.people) {
    MapMarker m;
    m.position = p.pose.position();
    m.radius_m = p.radius_m;
    m.heading_rad = p.pose.yaw;
    m.label = p.id + " start";
    m.colour = {90, 90, 90};
    o.markers.push_back(m);
    pts.push_back(m.position);
  }
  o.markers.push_back(robot_start_marker(base.world.robot));
  o.regions.push_back(config.doorway);
  o.view = view_around(base.static_map, pts, 1.0);
  o.scale = scale_for(base.static_map, *o.view, 1000.0);
  o.title = info.name + ": robot paths per condition, " + config.person + "'s path dashed, doorway box" + suffix;
  out.image(dir / "paths.png", map_overlay(base.static_map, o));
  out.text(dir / "summary.json", json_text(accompany_summary_json(runs, result, info, config)) + "\n");
  return out.write_all(dir, experiment_output_names());
}

std::string accompany_summary_text(const std::vector<AccompanyRun>& runs, const ExperimentInfo& info) {
  std::string out;
  for (Condition c : info.conditions) {
    const AccompanyMeans m = accompany_means(runs, c);
    const auto& s = m.summary;
    out += std::string(mission::to_string(c)) + ": " + std::to_string(m.runs) + " run(s)";
    if (m.runs > 1 && m.distinct_runs == 1) {
      out += " (all identical)";
    } else if (m.runs > 1) {
      out += " (" + std::to_string(m.distinct_runs) + " distinct)";
    }
    out += ", success " + std::to_string(m.successes) + "/" + std::to_string(m.runs);
    if (m.runs == 0) {
      out += "\n";
      continue;
    }
    // No figure rather than nan: an action that never started, a person never in its window.
    out += ", " + info.name + " τ " +
           (std::isfinite(m.tau_s) ? fmt("%.2f s", m.tau_s) : "n/a (the " + info.name + " never started)") +
           ", mean distance " +
           (std::isfinite(s.mean_distance_m) ? fmt("%.2f m", s.mean_distance_m)
                                             : "n/a (no sample of " + info.person + " in its window)") +
           "\n";
    out += "  open space: beside " + fmt("%.1f s", s.beside_s) + ", behind " + fmt("%.1f s", s.behind_s) +
           ", front " + fmt("%.1f s", s.front_s) + "  (beside share " +
           share_text(s.beside_share_open) + ")\n";
    out += "  doorway:    beside " + fmt("%.1f s", s.region_beside_s) + ", behind " +
           fmt("%.1f s", s.region_behind_s) + ", front " + fmt("%.1f s", s.region_front_s) +
           "  (behind share " + share_text(s.behind_share_region) + ")\n";
  }
  if (const auto claims = accompany_claims(runs, info); !claims.empty()) {
    out += "\n" + metrics::claims_markdown(claims);
  }
  return out;
}

}  // namespace proxnav::io
