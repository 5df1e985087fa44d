// Mission outputs (see mission_output.hpp): text files, JSON, CSV and the Cairo-drawn picture.
#include "proxnav/io/mission_output.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "proxnav/common/output_set.hpp"
#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/io/metrics_json.hpp"
#include "proxnav/io/trajectory_csv.hpp"
#include "proxnav/proxemics/social_layer.hpp"

#include "cairo_scratch.hpp"

namespace proxnav::io {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

/// JSON number, or null when not finite (JSON has no inf/nan).
ordered_json num(double v) { return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr); }

struct Rgb {
  double r, g, b;
};

/// Distinct colours for the actions (Tableau 10).
constexpr Rgb kPalette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                            {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                            {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                            {0.09, 0.75, 0.81}};
constexpr Rgb kPeopleColour{0.35, 0.20, 0.55};
constexpr Rgb kAddedWallColour{0.80, 0.00, 0.80};  // magenta, in no action's colour: not on the static map

cairo_status_t append_png(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

/// Index of the first sample with time >= t (samples are in time order).
std::size_t sample_at(const std::vector<metrics::Sample>& s, double t) {
  return static_cast<std::size_t>(
      std::lower_bound(s.begin(), s.end(), t - 1e-9,
                       [](const metrics::Sample& a, double v) { return a.time_s < v; }) -
      s.begin());
}

}  // namespace

std::string mission_plan_text(const mission::MissionResult& result) {
  std::string out;
  for (std::size_t i = 0; i < result.plans.size(); ++i) {
    if (i > 0) out += "; replan " + std::to_string(i) + "\n";
    out += result.plans[i];
    if (!out.empty() && out.back() != '\n') out += "\n";
  }
  if (result.plans.empty()) out = "; no plan: " + result.reason + "\n";
  return out;
}

std::string mission_events_jsonl(const mission::MissionResult& result) {
  std::string out;
  for (const auto& e : result.events) {
    ordered_json j;
    j["time_s"] = num(e.time_s);
    j["source"] = e.source;
    j["kind"] = e.kind;
    j["action"] = e.action;
    j["progress"] = num(e.progress);
    j["text"] = e.text;
    out += json_text(j, -1) + "\n";
  }
  return out;
}

ordered_json mission_metrics_json(const mission::MissionResult& result, const mission::MissionSpec& spec,
                                  std::uint64_t seed) {
  ordered_json j;
  j["mission"] = spec.name;
  j["condition"] = mission::to_string(spec.condition);
  j["seed"] = seed;
  j["success"] = result.success;
  j["cancelled"] = result.cancelled;
  j["reason"] = result.reason;
  j["sim_time_s"] = num(result.sim_time_s);
  j["ticks"] = result.ticks;
  j["plans"] = result.plans.size();
  j["replans"] = result.replans;
  j["actions"] = ordered_json::array();
  for (const auto& a : result.actions) {
    ordered_json r;
    r["label"] = a.label;
    r["plan_index"] = a.plan_index;
    r["start_s"] = num(a.start_s);
    r["end_s"] = num(a.end_s);
    r["outcome"] = a.outcome;
    r["reason"] = a.reason;
    r["person"] = a.person;
    r["profile"] = a.profile;
    j["actions"].push_back(std::move(r));
  }
  j["metrics"] = run_metrics_to_json(result.metrics);
  return j;
}

std::vector<metrics::Mark> marks_from_segments(const mission::MissionResult& result) {
  std::vector<metrics::Mark> marks;
  const auto& s = result.samples;
  std::size_t last_to = 0;
  for (const auto& seg : result.metrics.segments) {
    if (seg.ticks == 0) continue;
    // The segment's samples are [to - ticks, to), its last sample at end_time_s.
    std::size_t to = sample_at(s, seg.end_time_s) + 1;
    to = std::min(to, s.size());
    if (seg.ticks > to) continue;
    const std::size_t from = to - seg.ticks;
    if (!marks.empty() && from > last_to) marks.push_back({last_to, ""});
    marks.push_back({from, seg.label});
    last_to = to;
  }
  if (!marks.empty() && last_to < s.size()) marks.push_back({last_to, ""});
  return marks;
}

std::vector<geometry::Segment> walls_added_during_run(const mission::MissionRunner& runner) {
  // The world starts with the spec's walls, in order, and add_wall only appends: the added ones
  // are the tail. (Comparing every wall with every start wall took minutes for a noisy map's
  // million segments, in the output phase, where Ctrl-C and SIGTERM wait for the outputs.)
  const auto& start_walls = runner.spec().world.walls;
  const auto& walls = runner.world().walls();
  if (walls.size() <= start_walls.size()) return {};
  return {walls.begin() + static_cast<std::ptrdiff_t>(start_walls.size()), walls.end()};
}

std::string render_mission_png(const mission::MissionResult& result, const mission::MissionRunner& runner) {
  const costmap::Costmap2D& map = runner.spec().static_map;
  const int nx = std::max(1, map.size_x()), ny = std::max(1, map.size_y());
  // About 1000 px across the larger side, at least 1 px per cell.
  const double cell_px = std::clamp(std::floor(1000.0 / std::max(nx, ny)), 1.0, 16.0);
  const int map_w = static_cast<int>(nx * cell_px), map_h = static_cast<int>(ny * cell_px);
  const int line_h = 18;
  // Walls an add_wall event put up during the run (a door that closed): not on the static map.
  const std::vector<geometry::Segment> added_walls = walls_added_during_run(runner);
  // The legend's lines, measured first: the canvas is as wide as the longest (a long failure
  // reason was cut at a 640 px canvas).
  std::vector<std::string> action_lines;
  for (std::size_t k = 0; k < result.actions.size(); ++k) {
    const auto& a = result.actions[k];
    char line[512];
    std::snprintf(line, sizeof line, "%zu  %s  %.2f-%.2f s  %s%s", k + 1, a.label.c_str(), a.start_s, a.end_s,
                  a.outcome.c_str(), a.reason.empty() ? "" : ": ");
    action_lines.push_back(line + a.reason);
  }
  const int legend_lines = static_cast<int>(result.actions.size()) + 4 + (added_walls.empty() ? 0 : 1);
  const double text_w = on_scratch_surface([&](cairo_t* m) {
    cairo_set_font_size(m, 13);
    double w = 0;
    for (const auto& l : action_lines) {
      cairo_text_extents_t e;
      cairo_text_extents(m, l.c_str(), &e);
      w = std::max(w, e.x_advance);
    }
    return w;
  });
  const int width = std::min(std::max({map_w, 640, static_cast<int>(std::ceil(40 + text_w + 8))}), 16384);
  const int height = map_h + 10 + legend_lines * line_h;

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);

  // Static map as an image: free white, unknown grey, walls black.
  cairo_surface_t* grid = cairo_image_surface_create(CAIRO_FORMAT_RGB24, nx, ny);
  cairo_surface_flush(grid);
  unsigned char* px = cairo_image_surface_get_data(grid);
  const int stride = cairo_image_surface_get_stride(grid);
  // Zones: the navigation social layer, or the ruler's (proposed profiles) when navigation has none.
  const proxemics::SocialLayer* social = runner.costmap().find_as<proxemics::SocialLayer>();
  if (!social || !social->enabled()) social = runner.ruler().find_as<proxemics::SocialLayer>();
  const costmap::Costmap2D* zones = social ? social->own_grid() : nullptr;
  if (zones && !zones->same_geometry(map)) zones = nullptr;
  for (int y = 0; y < map.size_y(); ++y) {
    for (int x = 0; x < map.size_x(); ++x) {
      const std::uint8_t c = map.cost(x, y);
      double r = 1, g = 1, b = 1;
      if (c == costmap::kNoInformation) {
        r = g = b = 0.75;
      } else if (c >= costmap::kInscribedInflatedObstacle) {
        r = g = b = 0.0;
      } else if (c > 0) {
        r = g = b = 1.0 - 0.6 * c / 252.0;
      }
      if (zones && c < costmap::kInscribedInflatedObstacle) {
        const std::uint8_t z = zones->cost(x, y);
        if (z > 0 && z != costmap::kNoInformation) {
          // Proxemic cost shaded in red; the intimate zone (>= 253) darkest.
          const double a = z >= costmap::kInscribedInflatedObstacle ? 0.75 : 0.15 + 0.45 * z / 252.0;
          r = r * (1 - a) + 0.85 * a;
          g = g * (1 - a) + 0.10 * a;
          b = b * (1 - a) + 0.10 * a;
        }
      }
      // Row 0 of the grid is the bottom of the map: flip so north is up.
      auto* p = reinterpret_cast<std::uint32_t*>(px + (ny - 1 - y) * stride) + x;
      *p = (static_cast<std::uint32_t>(r * 255) << 16) | (static_cast<std::uint32_t>(g * 255) << 8) |
           static_cast<std::uint32_t>(b * 255);
    }
  }
  cairo_surface_mark_dirty(grid);
  cairo_save(cr);
  cairo_scale(cr, cell_px, cell_px);
  cairo_set_source_surface(cr, grid, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(grid);

  const double px_per_m = cell_px / map.resolution();
  auto to_px = [&](double wx, double wy) {
    return std::pair<double, double>{(wx - map.origin_x()) * px_per_m,
                                     map_h - (wy - map.origin_y()) * px_per_m};
  };
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const auto& samples = result.samples;

  for (const auto& w : added_walls) {
    const auto [x0, y0] = to_px(w.a.x(), w.a.y());
    const auto [x1, y1] = to_px(w.b.x(), w.b.y());
    cairo_set_source_rgb(cr, kAddedWallColour.r, kAddedWallColour.g, kAddedWallColour.b);
    cairo_set_line_width(cr, std::max(3.0, 0.1 * px_per_m));
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
  }

  // People's paths (dashed) and final positions.
  std::map<std::string, std::vector<geometry::Pose2D>> people_paths;
  for (const auto& s : samples)
    for (const auto& p : s.people) people_paths[p.id].push_back(p.pose);
  const double dashes[] = {6.0, 4.0};
  for (const auto& [id, path] : people_paths) {
    cairo_set_source_rgb(cr, kPeopleColour.r, kPeopleColour.g, kPeopleColour.b);
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, dashes, 2, 0);
    for (std::size_t i = 0; i < path.size(); ++i) {
      const auto [x, y] = to_px(path[i].x, path[i].y);
      if (i == 0) cairo_move_to(cr, x, y); else cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (const auto& p : runner.world().people()) {
    if (!p.active) continue;
    const auto [x, y] = to_px(p.pose.x, p.pose.y);
    cairo_set_source_rgb(cr, kPeopleColour.r, kPeopleColour.g, kPeopleColour.b);
    cairo_arc(cr, x, y, std::max(3.0, p.radius_m * px_per_m), 0, 2 * M_PI);
    cairo_fill(cr);
    if (p.heading_known) {
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + std::cos(p.pose.yaw) * 0.5 * px_per_m, y - std::sin(p.pose.yaw) * 0.5 * px_per_m);
      cairo_stroke(cr);
    }
    cairo_set_font_size(cr, 12);
    cairo_move_to(cr, x + 6, y - 6);
    cairo_show_text(cr, (p.id + " (" + runner.effective_profile(p.id) + ")").c_str());
  }

  // Robot path: grey outside actions, one colour per action inside.
  auto stroke_robot = [&](std::size_t from, std::size_t to, Rgb c, double w) {
    if (to <= from + 1 || from >= samples.size()) return;
    to = std::min(to, samples.size());
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, w);
    for (std::size_t i = from; i < to; ++i) {
      const auto [x, y] = to_px(samples[i].robot.x, samples[i].robot.y);
      if (i == from) cairo_move_to(cr, x, y); else cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
  };
  stroke_robot(0, samples.size(), {0.6, 0.6, 0.6}, 2.0);
  for (std::size_t k = 0; k < result.actions.size(); ++k) {
    const auto& a = result.actions[k];
    const std::size_t from = sample_at(samples, a.start_s);
    const std::size_t to = sample_at(samples, a.end_s) + 1;
    stroke_robot(from, to, kPalette[k % std::size(kPalette)], 3.0);
  }
  // Markers: a filled disc with the action's number where it started, a ring where it ended.
  cairo_set_font_size(cr, 11);
  for (std::size_t k = 0; k < result.actions.size(); ++k) {
    const auto& a = result.actions[k];
    const Rgb c = kPalette[k % std::size(kPalette)];
    const std::string n = std::to_string(k + 1);
    const auto [sx, sy] = to_px(a.robot_start.x, a.robot_start.y);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_arc(cr, sx, sy, 7, 0, 2 * M_PI);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, sx - 3.5 * n.size(), sy + 4);
    cairo_show_text(cr, n.c_str());
    const auto [ex, ey] = to_px(a.robot_end.x, a.robot_end.y);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.5);
    cairo_arc(cr, ex, ey, 7, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_move_to(cr, ex + 8, ey + 12);
    cairo_show_text(cr, (n + " end").c_str());
  }
  // Robot at the end.
  if (!samples.empty()) {
    const auto& r = samples.back();
    const auto [x, y] = to_px(r.robot.x, r.robot.y);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_set_line_width(cr, 2.0);
    cairo_arc(cr, x, y, std::max(3.0, r.robot_radius * px_per_m), 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x + std::cos(r.robot.yaw) * r.robot_radius * px_per_m * 1.6,
                  y - std::sin(r.robot.yaw) * r.robot_radius * px_per_m * 1.6);
    cairo_stroke(cr);
  }

  // Legend.
  double ly = map_h + 10 + 13;
  cairo_set_font_size(cr, 13);
  cairo_set_source_rgb(cr, 0, 0, 0);
  char head[256];
  std::snprintf(head, sizeof head, "%s  [%s]  %s  t=%.1f s  d_t=%.2f m  d_min=%.2f m",
                runner.spec().name.c_str(), mission::to_string(runner.spec().condition),
                result.success ? "succeeded" : (result.cancelled ? "cancelled" : "FAILED"),
                result.sim_time_s, result.metrics.path_length_m, result.metrics.d_min_m);
  cairo_move_to(cr, 8, ly);
  cairo_show_text(cr, head);
  ly += line_h;
  for (std::size_t k = 0; k < result.actions.size(); ++k) {
    const Rgb c = kPalette[k % std::size(kPalette)];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, 8, ly - 10, 24, 8);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 40, ly);
    cairo_show_text(cr, action_lines[k].c_str());
    ly += line_h;
  }
  if (!added_walls.empty()) {
    cairo_set_source_rgb(cr, kAddedWallColour.r, kAddedWallColour.g, kAddedWallColour.b);
    cairo_rectangle(cr, 8, ly - 10, 24, 8);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, 40, ly);
    cairo_show_text(cr, "walls added during the run (add_wall events)");
    ly += line_h;
  }
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_rectangle(cr, 8, ly - 10, 24, 8);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 40, ly);
  cairo_show_text(cr, "robot between actions;  dashed: people;  disc N: action start, ring: end");
  ly += line_h;
  cairo_set_source_rgb(cr, 0.85, 0.10, 0.10);
  cairo_rectangle(cr, 8, ly - 10, 24, 8);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_move_to(cr, 40, ly);
  cairo_show_text(cr, social && social == runner.costmap().find_as<proxemics::SocialLayer>()
                          ? "social zones at the end (navigation costmap)"
                          : "social zones at the end (ruler map, proposed profiles; not used to navigate)");

  cairo_destroy(cr);
  cairo_surface_flush(surface);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, append_png, &png);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error("mission.png: cannot encode PNG");
  return png;
}

std::vector<std::string> mission_output_names() {
  return {"plan.txt", "events.jsonl", "trajectory.csv", "mission.png", "metrics.json"};
}

std::vector<fs::path> write_mission_outputs(const mission::MissionResult& result,
                                            const mission::MissionRunner& runner, const fs::path& dir,
                                            const MissionOutputOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create directory: " + ec.message());
  // Every file is made in memory and every target checked before the first is written; an
  // earlier run's metrics.json goes first and the new one comes last, and an earlier run's
  // outputs this one does not write (simulate writes no plan.txt) are removed: a metrics.json on
  // disk means the other outputs beside it are its run's.
  std::vector<OutputFile> files;
  if (options.plan) files.emplace_back(dir / "plan.txt", mission_plan_text(result));
  if (options.events) files.emplace_back(dir / "events.jsonl", mission_events_jsonl(result));
  if (options.trajectory) {
    const auto marks = marks_from_segments(result);
    files.emplace_back(dir / "trajectory.csv", trajectory_csv(result.samples, marks));
  }
  if (options.picture) files.emplace_back(dir / "mission.png", render_mission_png(result, runner));
  if (options.metrics) {
    files.emplace_back(dir / "metrics.json",
                       json_text(mission_metrics_json(result, runner.spec(), options.seed)) + "\n");
  }
  return write_output_set(files, dir, mission_output_names());
}

}  // namespace proxnav::io
