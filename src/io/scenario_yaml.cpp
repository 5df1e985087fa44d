// Scenario YAML loader (see scenario_yaml.hpp; format in the README).
#include "proxnav/io/scenario_yaml.hpp"

#include "yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/geometry/ray_cast.hpp"
#include "proxnav/io/costmap_config_yaml.hpp"
#include "proxnav/io/csv.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/pedsim_xml.hpp"
#include "proxnav/io/walls_yaml.hpp"

#include "yaml_text.hpp"

namespace proxnav::io {

namespace fs = std::filesystem;
using geometry::Segment;
using geometry::Vec2;
namespace sim = proxnav::simulation;

void WallsMapExtent::grow(double x, double y) {
  if (empty()) {
    x0_ = x1_ = x;
    y0_ = y1_ = y;
    return;
  }
  x0_ = std::min(x0_, x);
  y0_ = std::min(y0_, y);
  x1_ = std::max(x1_, x);
  y1_ = std::max(y1_, y);
}

std::optional<WallsMapGrid> WallsMapExtent::grid(double resolution_m, double margin_m) const {
  if (empty() || !(resolution_m > 0.0)) return std::nullopt;
  const double x0 = x0_ - margin_m, y0 = y0_ - margin_m, x1 = x1_ + margin_m, y1 = y1_ + margin_m;
  const double nx = std::ceil((x1 - x0) / resolution_m), ny = std::ceil((y1 - y0) / resolution_m);
  if (!(nx <= kMaxMapSide && ny <= kMaxMapSide && nx * ny <= static_cast<double>(kMaxMapCells))) return std::nullopt;
  WallsMapGrid g;
  // One more cell than the span so a wall on the far edge is inside.
  g.size_x = static_cast<int>(nx) + 1;
  g.size_y = static_cast<int>(ny) + 1;
  // The origin snapped to the resolution, so maps of the same walls line up cell for cell.
  g.origin_x = std::floor(x0 / resolution_m) * resolution_m;
  g.origin_y = std::floor(y0 / resolution_m) * resolution_m;
  return g;
}

bool WallsMapExtent::fits() const { return empty() || grid().has_value(); }

std::string WallsMapExtent::span_error() const {
  if (fits()) return "";
  std::ostringstream msg;
  msg << "the scenario span " << x1_ - x0_ << " x " << y1_ - y0_
      << " m: more than the map size limit (its walls are rasterised at " << kWallsMapResolution << " m/cell with a "
      << kWallsMapMargin << " m margin, at most " << kMaxMapSide << " cells a side and " << kMaxMapCells
      << " in all: " << kMaxMapSide * kWallsMapResolution - 2.0 * kWallsMapMargin << " m a side at most)";
  return msg.str();
}

std::vector<Segment> segments_from_occupied_cells(const costmap::Costmap2D& map,
                                                  std::uint8_t threshold) {
  struct CellBox {
    int x0, x1, y0, y1;  // cells [x0, x1) x [y0, y1)
  };
  std::vector<CellBox> done, open;  // open: boxes ending at the previous row
  for (int y = 0; y <= map.size_y(); ++y) {
    std::vector<CellBox> row;
    if (y < map.size_y()) {
      for (int x = 0; x < map.size_x();) {
        if (map.cost(x, y) < threshold) {
          ++x;
          continue;
        }
        const int x0 = x;
        while (x < map.size_x() && map.cost(x, y) >= threshold) ++x;
        row.push_back({x0, x, y, y + 1});
      }
    }
    std::vector<CellBox> next;
    std::size_t j = 0;  // both lists are sorted by x0
    for (CellBox& r : row) {
      while (j < open.size() && open[j].x0 < r.x0) done.push_back(open[j++]);
      if (j < open.size() && open[j].x0 == r.x0 && open[j].x1 == r.x1) {
        CellBox b = open[j++];
        b.y1 = y + 1;
        next.push_back(b);
      } else {
        next.push_back(r);
      }
    }
    while (j < open.size()) done.push_back(open[j++]);
    open = std::move(next);
  }
  std::vector<Segment> out;
  out.reserve(done.size() * 4);
  const double res = map.resolution();
  for (const CellBox& b : done) {
    const auto e = box_edges(Box{{map.origin_x() + b.x0 * res, map.origin_y() + b.y0 * res},
                                 {map.origin_x() + b.x1 * res, map.origin_y() + b.y1 * res}});
    out.insert(out.end(), e.begin(), e.end());
  }
  return out;
}

namespace {

using Reader = YamlReader;

void read_box(const Reader& r, const YAML::Node& n, const std::string& path,
              std::vector<Segment>& walls) {
  const auto v = r.wall_numbers(n, path);
  if (v[2] <= v[0] || v[3] <= v[1]) r.fail(n, path, "expected [xmin, ymin, xmax, ymax] with min < max");
  const auto e = box_edges(Box{{v[0], v[1]}, {v[2], v[3]}});
  walls.insert(walls.end(), e.begin(), e.end());
}

void read_segments(const Reader& r, const YAML::Node& n, const std::string& path,
                   std::vector<Segment>& walls) {
  r.sequence(n, path, kMaxScenarioWalls);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto v = r.wall_numbers(n[i], Reader::index(path, i));
    walls.push_back({{v[0], v[1]}, {v[2], v[3]}});
  }
}

void read_boxes(const Reader& r, const YAML::Node& n, const std::string& path,
                std::vector<Segment>& walls) {
  r.sequence(n, path, kMaxScenarioWalls / 4);
  for (std::size_t i = 0; i < n.size(); ++i) read_box(r, n[i], Reader::index(path, i), walls);
}

void read_walls_file(const Reader& r, const YAML::Node& n, const std::string& path, Scenario& s) {
  const fs::path p = r.existing_file(n, path);
  const auto segments = all_segments(load_walls(p, /*for_raster=*/false));
  s.world.walls.insert(s.world.walls.end(), segments.begin(), segments.end());
  s.walls_file = p;
}

void read_walls(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (n.IsScalar()) return read_walls_file(r, n, "walls", s);
  if (n.IsSequence()) return read_segments(r, n, "walls", s.world.walls);
  r.only_keys(n, "walls", {"file", "segments", "boxes"});
  if (n["file"]) read_walls_file(r, n["file"], "walls.file", s);
  if (n["segments"]) read_segments(r, n["segments"], "walls.segments", s.world.walls);
  if (n["boxes"]) read_boxes(r, n["boxes"], "walls.boxes", s.world.walls);
}

/// Records that `at`, given by node `n` (key `path`), must lie on the map (check_on_map).
void add_place(const Reader& r, const YAML::Node& n, const geometry::Pose2D& at, const std::string& path,
               std::vector<Scenario::PlaceMention>& places) {
  const auto [line, col] = Reader::where(n);
  places.push_back({at.x, at.y, line, col, r.key(path)});
}

void read_robot(const Reader& r, const YAML::Node& n, sim::RobotSpec& robot,
                std::vector<Scenario::PlaceMention>& places) {
  r.only_keys(n, "robot", {"start", "radius", "max_v", "max_reverse", "max_w", "acc_v", "acc_w"});
  if (n["start"]) {
    robot.start = r.pose(n["start"], "robot.start");
    robot.start_given = true;
    add_place(r, n["start"], robot.start, "robot.start", places);
    places.back().robot_start = true;
  }
  if (n["radius"]) robot.radius_m = r.body_radius(n["radius"], "robot.radius");
  if (n["max_v"]) robot.max_v_mps = r.positive(n["max_v"], "robot.max_v");
  if (n["max_reverse"]) robot.max_reverse_mps = r.non_negative(n["max_reverse"], "robot.max_reverse");
  if (n["max_w"]) robot.max_w_radps = r.positive(n["max_w"], "robot.max_w");
  if (n["acc_v"]) robot.max_acc_v_mps2 = r.positive(n["acc_v"], "robot.acc_v");
  if (n["acc_w"]) robot.max_acc_w_radps2 = r.positive(n["acc_w"], "robot.acc_w");
}

void read_laser(const Reader& r, const YAML::Node& n, sim::LaserSpec& l) {
  r.only_keys(n, "laser", {"beams", "range_min", "range_max", "angle_min", "fov"});
  if (n["beams"]) l.beams = static_cast<int>(r.integer(n["beams"], "laser.beams", 1, 100000));
  if (n["range_min"]) l.range_min_m = r.non_negative(n["range_min"], "laser.range_min");
  if (n["range_max"]) l.range_max_m = r.positive(n["range_max"], "laser.range_max");
  if (n["angle_min"]) l.angle_min_rad = r.number(n["angle_min"], "laser.angle_min");
  if (n["fov"]) l.fov_rad = r.positive(n["fov"], "laser.fov");
  if (l.range_min_m >= l.range_max_m) r.fail(n, "laser", "range_min must be below range_max");
  if (l.fov_rad > 2.0 * geometry::kPi + 1e-9) r.fail(n["fov"], "laser.fov", "at most 2 pi");
}

void read_rates(const Reader& r, const YAML::Node& n, sim::Rates& q, std::optional<double>& planner_hz) {
  r.only_keys(n, "rates", {"sim", "costmap", "planner", "controller"});
  auto rate = [&](const char* key, double& out) {
    if (!n[key]) return;
    out = r.positive(n[key], std::string("rates.") + key);
    if (out > 10000.0) r.fail(n[key], std::string("rates.") + key, "at most 10000 Hz");
  };
  rate("sim", q.sim_hz);
  // A tick of 1000 s (sim 0.001 Hz) overran the time limit by minutes and teleported the robot.
  if (n["sim"] && q.sim_hz < 1.0) r.fail(n["sim"], "rates.sim", "expected 1 to 10000 Hz (a tick is at most 1 s)");
  rate("costmap", q.costmap_hz);
  rate("controller", q.controller_hz);
  if (n["planner"]) {
    double hz = 0.0;
    rate("planner", hz);
    planner_hz = hz;
  }
}

void read_social_force(const Reader& r, const YAML::Node& n, sim::SocialForceParams& p) {
  r.only_keys(n, "social_force",
              {"relaxation_time", "speed_mean", "speed_std", "speed_min", "speed_max", "lambda",
               "gamma", "n", "n_prime", "social_factor", "obstacle_factor", "obstacle_sigma",
               "desired_factor", "interaction_range", "step", "keep_robot_out"});
  auto pos = [&](const char* key, double& out) {
    if (n[key]) out = r.positive(n[key], std::string("social_force.") + key);
  };
  auto nonneg = [&](const char* key, double& out) {
    if (n[key]) out = r.non_negative(n[key], std::string("social_force.") + key);
  };
  pos("relaxation_time", p.relaxation_time_s);
  auto speed = [&](const char* key, double& out) {
    if (n[key]) out = r.person_speed(n[key], std::string("social_force.") + key);
  };
  speed("speed_mean", p.speed_mean_mps);
  nonneg("speed_std", p.speed_std_mps);
  speed("speed_min", p.speed_min_mps);
  speed("speed_max", p.speed_max_mps);
  nonneg("lambda", p.lambda);
  pos("gamma", p.gamma);
  nonneg("n", p.n);
  nonneg("n_prime", p.n_prime);
  nonneg("social_factor", p.social_factor);
  nonneg("obstacle_factor", p.obstacle_factor);
  pos("obstacle_sigma", p.obstacle_sigma_m);
  nonneg("desired_factor", p.desired_factor);
  nonneg("interaction_range", p.interaction_range_m);
  if (n["step"]) {
    p.step_s = r.number(n["step"], "social_force.step");
    if (!(p.step_s >= sim::kMinSocialForceStepS))
      r.fail(n["step"], "social_force.step", "expected a step >= 0.001 s (at most 50 substeps per 0.05 s tick)");
  }
  nonneg("keep_robot_out", p.keep_robot_out_m);
  p.keep_robot_out_given = static_cast<bool>(n["keep_robot_out"]);
  if (p.speed_max_mps < p.speed_min_mps) r.fail(n, "social_force", "speed_max must be >= speed_min");
}

void read_waypoints(const Reader& r, const YAML::Node& n, std::vector<sim::Waypoint>& out,
                    std::vector<Scenario::PlaceMention>& places) {
  r.sequence(n, "waypoints", kMaxScenarioWaypoints);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = Reader::index("waypoints", i);
    const YAML::Node w = n[i];
    r.only_keys(w, path, {"id", "x", "y", "r"});
    for (const char* k : {"id", "x", "y"})
      if (!w[k]) r.fail(w, path, std::string("missing key '") + k + "'");
    sim::Waypoint wp;
    wp.id = r.text(w["id"], path + ".id");
    if (!ids.insert(wp.id).second) r.fail(w["id"], path + ".id", "duplicate waypoint id '" + wp.id + "'");
    wp.x = r.number(w["x"], path + ".x");
    wp.y = r.number(w["y"], path + ".y");
    if (w["r"]) wp.radius_m = r.positive(w["r"], path + ".r");
    add_place(r, w, {wp.x, wp.y, 0.0}, path, places);
    out.push_back(wp);
  }
}

void read_regions(const Reader& r, const YAML::Node& n, std::vector<sim::Region>& out,
                  std::vector<Scenario::ActivityMention>& mentions) {
  r.sequence(n, "regions", kMaxScenarioWaypoints);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = Reader::index("regions", i);
    const YAML::Node g = n[i];
    r.only_keys(g, path, {"id", "box", "polygon", "activity", "heading_known"});
    if (!g["id"]) r.fail(g, path, "missing key 'id'");
    sim::Region reg;
    reg.id = r.text(g["id"], path + ".id");
    if (!ids.insert(reg.id).second) r.fail(g["id"], path + ".id", "duplicate region id '" + reg.id + "'");
    if (g["box"].IsDefined() == g["polygon"].IsDefined())
      r.fail(g, path, "give exactly one of 'box' or 'polygon'");
    if (g["box"]) {
      const auto v = r.numbers(g["box"], path + ".box", 4, 4);
      if (v[2] <= v[0] || v[3] <= v[1])
        r.fail(g["box"], path + ".box", "expected [xmin, ymin, xmax, ymax] with min < max");
      reg.polygon = sim::box_polygon(v[0], v[1], v[2], v[3]);
    } else {
      const YAML::Node p = g["polygon"];
      r.sequence(p, path + ".polygon", kMaxScenarioListItems);
      if (p.size() < 3) r.fail(p, path + ".polygon", "expected at least 3 corners");
      for (std::size_t k = 0; k < p.size(); ++k) {
        const auto v = r.numbers(p[k], Reader::index(path + ".polygon", k), 2, 2);
        reg.polygon.emplace_back(v[0], v[1]);
      }
    }
    if (g["activity"]) {
      reg.activity = r.text(g["activity"], path + ".activity");
      const auto [line, col] = Reader::where(g["activity"]);
      mentions.push_back({reg.activity, line, col, r.key(path + ".activity")});
    }
    if (g["heading_known"]) reg.heading_known = r.boolean(g["heading_known"], path + ".heading_known");
    out.push_back(std::move(reg));
  }
}

sim::PersonType person_type(const Reader& r, const YAML::Node& n, const std::string& path) {
  const std::string t = r.text(n, path);
  if (t == "adult") return sim::PersonType::kAdult;
  if (t == "child") return sim::PersonType::kChild;
  if (t == "elder") return sim::PersonType::kElder;
  r.fail(n, path, "expected adult, child or elder, got '" + t + "'");
}

void read_people(const Reader& r, const YAML::Node& n, const std::set<std::string>& waypoint_ids,
                 std::vector<sim::PersonSpec>& out, std::vector<Scenario::ActivityMention>& mentions,
                 std::vector<Scenario::PlaceMention>& places) {
  r.sequence(n, "people", kMaxScenarioPeople);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = Reader::index("people", i);
    const YAML::Node p = n[i];
    r.only_keys(p, path, {"id", "pose", "radius", "type", "activity", "heading_known", "active",
                          "behaviour", "heading", "rate", "route", "cycle", "speed", "script"});
    for (const char* k : {"id", "pose"})
      if (!p[k]) r.fail(p, path, std::string("missing key '") + k + "'");
    sim::PersonSpec s;
    s.id = r.text(p["id"], path + ".id");
    if (!ids.insert(s.id).second) r.fail(p["id"], path + ".id", "duplicate person id '" + s.id + "'");
    s.pose = r.pose(p["pose"], path + ".pose");
    if (p["radius"]) s.radius_m = r.body_radius(p["radius"], path + ".radius");
    if (p["type"]) s.type = person_type(r, p["type"], path + ".type");
    if (p["activity"]) {
      s.activity = r.text(p["activity"], path + ".activity");
      const auto [line, col] = Reader::where(p["activity"]);
      mentions.push_back({s.activity, line, col, r.key(path + ".activity")});
    }
    if (p["heading_known"]) s.heading_known = r.boolean(p["heading_known"], path + ".heading_known");
    if (p["active"]) s.active = r.boolean(p["active"], path + ".active");

    std::string kind = "standing";
    if (p["behaviour"]) kind = r.text(p["behaviour"], path + ".behaviour");
    // Keys that belong to one behaviour only; anything else given is a mistake worth reporting.
    std::vector<std::string_view> own;
    sim::Behaviour& b = s.behaviour;
    if (kind == "standing") {
      b.kind = sim::BehaviourKind::kStanding;
    } else if (kind == "rotating") {
      b.kind = sim::BehaviourKind::kRotating;
      own = {"heading", "rate"};
      if (!p["heading"]) r.fail(p, path, "a rotating person needs 'heading' [rad]");
      b.target_yaw = geometry::normalize_angle(r.number(p["heading"], path + ".heading"));
      if (p["rate"]) b.rate_radps = r.positive(p["rate"], path + ".rate");
    } else if (kind == "walking") {
      b.kind = sim::BehaviourKind::kWalking;
      own = {"route", "cycle", "speed"};
      if (!p["route"]) r.fail(p, path, "a walking person needs 'route' (waypoint ids)");
      const YAML::Node route = p["route"];
      r.sequence(route, path + ".route", kMaxScenarioListItems);
      if (route.size() == 0) r.fail(route, path + ".route", "expected at least one waypoint id");
      for (std::size_t k = 0; k < route.size(); ++k) {
        const std::string rp = Reader::index(path + ".route", k);
        const std::string id = r.text(route[k], rp);
        if (!waypoint_ids.count(id)) r.fail(route[k], rp, "unknown waypoint '" + id + "'");
        b.route.waypoints.push_back(id);
      }
      if (p["cycle"]) b.route.cycle = r.boolean(p["cycle"], path + ".cycle");
      if (p["speed"]) b.speed_mps = r.person_speed(p["speed"], path + ".speed");
    } else if (kind == "scripted") {
      b.kind = sim::BehaviourKind::kScripted;
      own = {"script"};
      if (!p["script"]) r.fail(p, path, "a scripted person needs 'script' ([t, x, y, yaw] rows)");
      const YAML::Node sc = p["script"];
      r.sequence(sc, path + ".script", kMaxScenarioListItems);
      if (sc.size() == 0) r.fail(sc, path + ".script", "expected at least one [t, x, y, yaw] row");
      for (std::size_t k = 0; k < sc.size(); ++k) {
        const std::string sp = Reader::index(path + ".script", k);
        const auto v = r.numbers(sc[k], sp, 3, 4);
        if (k > 0 && v[0] < b.script.back().t_s) r.fail(sc[k], sp, "times must not decrease");
        b.script.push_back({v[0], {v[1], v[2], v.size() > 3 ? geometry::normalize_angle(v[3]) : 0.0}});
      }
    } else {
      r.fail(p["behaviour"], path + ".behaviour",
             "expected standing, rotating, walking or scripted, got '" + kind + "'");
    }
    for (const char* k : {"heading", "rate", "route", "cycle", "speed", "script"}) {
      if (p[k] && std::find(own.begin(), own.end(), std::string_view(k)) == own.end())
        r.fail(p[k], path + "." + k, "not used by behaviour '" + kind + "'");
    }
    if (s.active) {  // an inactive person may wait off the map until set_pose brings her in
      const bool scripted = b.kind == sim::BehaviourKind::kScripted;
      add_place(r, scripted ? p["script"][0] : p["pose"], sim::first_pose(s), path + (scripted ? ".script[0]" : ".pose"),
                places);
    }
    out.push_back(std::move(s));
  }
}

}  // namespace

void check_activities(const Scenario& scenario, const proxemics::ProfileCatalog& catalog) {
  for (const auto& m : scenario.activity_mentions) {
    if (catalog.contains(m.activity)) continue;
    throw LoadError(scenario.source.string(), m.line, m.column,
                    m.key_path + ": unknown activity '" + m.activity + "' (profiles: " + join(catalog.names()) + ")");
  }
}

std::vector<std::pair<fs::path, std::string>> scenario_inputs(const Scenario& scenario) {
  std::vector<std::pair<fs::path, std::string>> inputs;
  const std::string of = scenario.source.empty() ? std::string() : " " + scenario.source.filename().string() + " reads";
  if (!scenario.source.empty()) inputs.emplace_back(scenario.source, "the scenario file");
  if (scenario.walls_file) inputs.emplace_back(*scenario.walls_file, "the walls file" + of);
  if (scenario.map_yaml) inputs.emplace_back(*scenario.map_yaml, "the map YAML" + of);
  if (scenario.map_image) inputs.emplace_back(*scenario.map_image, "the map image" + of);
  return inputs;
}

std::string off_map_text(double x, double y, const costmap::Costmap2D& map) {
  if (map.world_to_map(x, y)) return {};
  auto num = [](double v) { return format_double(v == 0.0 ? 0.0 : v); };  // -0 as 0
  // The edges to the nanometre: origin + cells x resolution printed 4.050000000000001 for 4.05.
  auto edge = [&](double v) { return num(std::abs(v) < 1e6 ? std::round(v * 1e9) / 1e9 : v); };
  return "(" + num(x) + ", " + num(y) + ") is off the map, which covers x " + edge(map.origin_x()) + ".." +
         edge(map.origin_x() + map.size_x_m()) + ", y " + edge(map.origin_y()) + ".." +
         edge(map.origin_y() + map.size_y_m()) + " m";
}

void check_on_map(const Scenario& scenario, const costmap::Costmap2D& map) {
  for (const auto& m : scenario.place_mentions) {
    const std::string off = off_map_text(m.x, m.y, map);
    if (off.empty()) continue;
    std::string msg = m.key_path + ": " + off;
    if (scenario.map_yaml) msg += " (" + scenario.map_yaml->string() + ")";
    throw LoadError(scenario.source.string(), m.line, m.column, msg);
  }
}

std::string robot_start_blocked_text(const sim::WorldSpec& world, const costmap::Costmap2D* map_or_null) {
  const Vec2 c = world.robot.start.position();
  const double r = world.robot.radius_m;
  auto f3 = [](double v) {
    char b[48];
    std::snprintf(b, sizeof b, "%.3f", v == 0.0 ? 0.0 : v);
    return std::string(b);
  };
  const std::string robot = "puts the robot (radius " + format_double(r) + " m) ";
  // A lethal cell whose square the disc overlaps (closest point nearer than r); the nearest one.
  const costmap::Costmap2D empty;
  const costmap::Costmap2D& map = map_or_null ? *map_or_null : empty;
  const double res = map.resolution();
  const costmap::CellWindow w = map.window_for({c.x() - r, c.y() - r, c.x() + r, c.y() + r});
  double best = r;
  std::optional<costmap::Cell> hit;
  for (int y = w.min_y; y < w.max_y; ++y) {
    for (int x = w.min_x; x < w.max_x; ++x) {
      if (map.cost(x, y) != costmap::kLethalObstacle) continue;
      const double x0 = map.origin_x() + x * res, y0 = map.origin_y() + y * res;
      const double dx = std::max({x0 - c.x(), 0.0, c.x() - (x0 + res)});
      const double dy = std::max({y0 - c.y(), 0.0, c.y() - (y0 + res)});
      const double d = std::hypot(dx, dy);
      if (d < best) {
        best = d;
        hit = costmap::Cell{x, y};
      }
    }
  }
  if (hit) {
    const Vec2 m = map.map_to_world(hit->x, hit->y);
    return robot + "on an occupied map cell at (" + f3(m.x()) + ", " + f3(m.y()) + ")";
  }
  // The simulation's contacts: a wall segment nearer than r (the nearest), a person's disc.
  const Segment* wall = nullptr;
  best = r;
  for (const Segment& seg : world.walls) {
    const double d = geometry::point_segment_distance(c, seg);
    if (d < best) {
      best = d;
      wall = &seg;
    }
  }
  if (wall) {
    return robot + "on the wall segment (" + format_double(wall->a.x()) + ", " + format_double(wall->a.y()) + ")..(" +
           format_double(wall->b.x()) + ", " + format_double(wall->b.y()) + "), " + f3(best) + " m from its centre";
  }
  for (const sim::PersonSpec& p : world.people) {
    if (!p.active) continue;
    const geometry::Pose2D& at = sim::first_pose(p);
    const double d = (c - at.position()).norm();
    if (d < r + p.radius_m) {
      return robot + "on person " + p.id + " (radius " + format_double(p.radius_m) + " m at (" + format_double(at.x) +
             ", " + format_double(at.y) + ")), " + f3(d) + " m centre to centre";
    }
  }
  return "";
}

void check_robot_start(const Scenario& scenario, const costmap::Costmap2D* map) {
  for (const auto& m : scenario.place_mentions) {
    if (!m.robot_start) continue;
    const std::string blocked = robot_start_blocked_text(scenario.world, map);
    if (blocked.empty()) return;
    auto num = [](double v) { return format_double(v == 0.0 ? 0.0 : v); };
    throw LoadError(scenario.source.string(), m.line, m.column,
                    m.key_path + ": (" + num(m.x) + ", " + num(m.y) + ") " + blocked);
  }
}

void read_scenario_map(Scenario& s) {
  if (!s.map_yaml) return;
  LoadedMap loaded = load_map_server_file(*s.map_yaml);
  s.static_map = std::move(loaded.map);
  s.map_image = loaded.meta.image;
  if (s.world.walls.empty()) {
    const costmap::Costmap2D& m = *s.static_map;
    const double far = std::max({std::abs(m.origin_x()), std::abs(m.origin_y()), std::abs(m.origin_x() + m.size_x_m()),
                                 std::abs(m.origin_y() + m.size_y_m())});
    if (far > simulation::kMaxWallCoordinateM)  // the walls derived from it would be refused unlocated
      throw LoadError(s.map_yaml->string(), 0, 0,
                      "the map reaches " + format_double(far) + " m from the origin; the walls derived from it must "
                      "lie within ±1e9 m (give the scenario a walls file, or move the map's origin)");
    s.world.walls = segments_from_occupied_cells(*s.static_map);
    // Held to the limit a walls list is (every tick checks the robot against every segment).
    if (s.world.walls.size() > kMaxScenarioWalls)
      throw LoadError(s.map_yaml->string(), 0, 0,
                      "the map's occupied and unknown cells make " + std::to_string(s.world.walls.size()) +
                          " wall segments, more than " + std::to_string(kMaxScenarioWalls) +
                          " (give the scenario a walls file, or a map with fewer separate occupied areas)");
  }
  check_on_map(s, *s.static_map);
  check_robot_start(s, &*s.static_map);
}

namespace {
/// Without a map: the map a run rasterises from the walls must cover the walls, the robot start,
/// the waypoints and the people (rasterise_walls). The element that takes it past the size limit
/// is named, in the order the run's map grows.
void check_walls_map_extent(const Reader& r, const YAML::Node& root, const sim::WorldSpec& w) {
  WallsMapExtent extent;
  auto check = [&](const YAML::Node& n, const std::string& path, const std::string& what) {
    if (!extent.fits()) r.fail(n, path, what + " " + extent.span_error() + "; a scenario with a map: has no such limit");
  };
  for (const auto& seg : w.walls) {
    extent.grow(seg.a.x(), seg.a.y());
    extent.grow(seg.b.x(), seg.b.y());
  }
  const char* walls_key = root["walls"] ? "walls" : "boxes";
  if (root[walls_key]) check(root[walls_key], walls_key, "these walls make");
  extent.grow(w.robot.start.x, w.robot.start.y);
  if (root["robot"] && root["robot"]["start"]) check(root["robot"]["start"], "robot.start", "this robot start makes");
  for (std::size_t k = 0; k < w.people.size(); ++k) {
    extent.grow(w.people[k].pose.x, w.people[k].pose.y);
    check(root["people"][k]["pose"], Reader::index("people", k) + ".pose", "this person makes");
  }
  for (std::size_t k = 0; k < w.waypoints.size(); ++k) {
    extent.grow(w.waypoints[k].x, w.waypoints[k].y);
    check(root["waypoints"][k], Reader::index("waypoints", k), "this waypoint makes");
  }
}
}  // namespace

Scenario parse_scenario_yaml(const std::string& text, const std::string& file,
                             const fs::path& base_dir, const std::string& key_root) {
  Reader r{file, base_dir, key_root};
  r.set_text(text);
  const YAML::Node root = load_yaml_single_document(text, file, "a scenario file");
  if (!root.IsMap()) r.fail(root, "", "a scenario is a mapping (name, map, walls, robot, people, ...)");
  r.only_keys(root, "", {"name", "description", "map", "walls", "boxes", "robot", "laser", "rates",
                         "social_force", "waypoints", "regions", "people", "costmap"});
  Scenario s;
  s.source = file;
  s.name = root["name"] ? r.text(root["name"], "name") : fs::path(file).stem().string();
  if (root["description"] && !root["description"].IsScalar())
    r.fail(root["description"], "description", "expected a string");
  if (root["map"]) s.map_yaml = r.existing_file(root["map"], "map");
  if (root["walls"]) read_walls(r, root["walls"], s);
  if (root["boxes"]) read_boxes(r, root["boxes"], "boxes", s.world.walls);
  if (s.world.walls.size() > kMaxScenarioWalls) r.fail(root, "walls", "too many wall segments");
  if (root["robot"]) read_robot(r, root["robot"], s.world.robot, s.place_mentions);
  if (root["laser"]) read_laser(r, root["laser"], s.world.laser);
  if (root["rates"]) read_rates(r, root["rates"], s.world.rates, s.planner_hz);
  if (root["social_force"]) read_social_force(r, root["social_force"], s.world.social_force);
  if (root["waypoints"]) read_waypoints(r, root["waypoints"], s.world.waypoints, s.place_mentions);
  if (root["regions"]) read_regions(r, root["regions"], s.world.regions, s.activity_mentions);
  std::set<std::string> waypoint_ids;
  for (const auto& w : s.world.waypoints) waypoint_ids.insert(w.id);
  if (root["people"]) read_people(r, root["people"], waypoint_ids, s.world.people, s.activity_mentions, s.place_mentions);
  if (!s.map_yaml) check_walls_map_extent(r, root, s.world);
  // The layers' robot-size parameters follow the robot (a radius of 0.35 m kept the social
  // layer's 0.22 m ring, and the approach stalled short of its goal).
  if (root["costmap"]) s.costmap = parse_costmap_config(root["costmap"], file, r.key("costmap"), s.world.robot.radius_m);
  if (const std::string err = simulation::validate(s.world); !err.empty())
    throw LoadError(file, 0, 0, "invalid scenario: " + err);
  return s;
}

Scenario load_scenario(const fs::path& path, std::uint64_t seed) {
  const std::string text = read_file_limited(path, kMaxTextFileBytes);
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".xml") return parse_pedsim_xml(text, path.string(), seed);
  Scenario s = parse_scenario_yaml(text, path.string(), path.parent_path());
  s.source = path;
  read_scenario_map(s);
  return s;
}

}  // namespace proxnav::io
