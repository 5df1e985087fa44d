#include "proxnav/io/walls_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/geometry/raster.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/simulation/world_spec.hpp"

#include "yaml_text.hpp"

namespace proxnav::io {

namespace {

LoadError error_at(const std::string& file, const YAML::Node& n, const std::string& msg) {
  return LoadError(file, n.Mark().line + 1, n.Mark().column + 1, msg);
}

double number(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) throw error_at(file, n, what + ": expected a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw error_at(file, n, what + ": expected a number, found '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v)) throw error_at(file, n, what + ": expected a finite number");
  return v;
}

std::vector<double> numbers(const std::string& file, const YAML::Node& n, std::size_t count,
                            const std::string& what, const std::string& shape) {
  if (!n.IsSequence() || n.size() != count) throw error_at(file, n, what + ": expected " + shape);
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(number(file, n[i], what));
  return out;
}

/// A wall's or box's four numbers, each within ±kMaxWallCoordinateM (a wall from -1e308 to
/// 1e308 has an infinite length and was never drawn).
std::vector<double> wall_numbers(const std::string& file, const YAML::Node& n, const std::string& what,
                                 const std::string& shape) {
  auto out = numbers(file, n, 4, what, shape);
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::abs(out[i]) > simulation::kMaxWallCoordinateM)
      throw error_at(file, n[i], what + ": expected a coordinate within ±1e9 m of the origin");
  }
  return out;
}

}  // namespace

WallsFile parse_walls(const std::string& text, const std::string& file, bool for_raster) {
  const YAML::Node root = load_yaml_single_document(text, file, "a walls file");
  if (!root.IsMap()) throw error_at(file, root, "expected a mapping with resolution, origin, size, walls");
  WallsFile w;
  bool have_res = false, have_origin = false, have_size = false;
  YAML::Node size_node;
  std::vector<YAML::Node> wall_nodes, box_nodes;  // where each element is, for the raster budget
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    const YAML::Node& v = kv.second;
    if (key == "resolution") {
      w.resolution = number(file, v, "'resolution'");
      if (!(w.resolution >= kMinResolution && w.resolution <= kMaxResolution))
        throw error_at(file, v, "'resolution': expected a number from 0.001 to 100 [m/cell]");
      have_res = true;
    } else if (key == "origin") {
      const auto o = numbers(file, v, 2, "'origin'", "[x, y] in metres");
      w.origin = {o[0], o[1]};
      have_origin = true;
    } else if (key == "size") {
      const auto s = numbers(file, v, 2, "'size'", "[width, height] in metres");
      if (s[0] <= 0.0 || s[1] <= 0.0) throw error_at(file, v, "'size': expected positive [width, height]");
      w.size = {s[0], s[1]};
      have_size = true;
      size_node.reset(v);
    } else if (key == "wall_thickness") {
      w.wall_thickness = number(file, v, "'wall_thickness'");
      if (w.wall_thickness < 0.0) throw error_at(file, v, "'wall_thickness': expected a number >= 0 [m]");
    } else if (key == "walls" || key == "boxes") {
      if (v.IsNull()) continue;
      if (!v.IsSequence()) throw error_at(file, v, "'" + key + "': expected a list");
      if (v.size() > kMaxWallElements) throw error_at(file, v, "'" + key + "': more than 100000 entries");
      for (const auto& e : v) {
        if (key == "walls") {
          const auto s = wall_numbers(file, e, "wall", "[x1, y1, x2, y2] in metres");
          w.walls.push_back({{s[0], s[1]}, {s[2], s[3]}});
          wall_nodes.push_back(e);
        } else {
          const auto b = wall_numbers(file, e, "box", "[xmin, ymin, xmax, ymax] in metres");
          if (b[2] < b[0] || b[3] < b[1]) throw error_at(file, e, "box: expected xmin <= xmax and ymin <= ymax");
          w.boxes.push_back({{b[0], b[1]}, {b[2], b[3]}});
          box_nodes.push_back(e);
        }
      }
    } else {
      throw error_at(file, kv.first,
                     "unknown key '" + key + "' (expected resolution, origin, size, wall_thickness, walls, boxes)");
    }
  }
  if (!have_res) throw LoadError::at_key(file, "resolution", "missing required key [m/cell]");
  if (!have_origin) throw LoadError::at_key(file, "origin", "missing required key [x, y]");
  if (!have_size) throw LoadError::at_key(file, "size", "missing required key [width, height]");
  const double cx = std::round(w.size.x() / w.resolution), cy = std::round(w.size.y() / w.resolution);
  if (cx < 1 || cy < 1 || cx > kMaxMapSide || cy > kMaxMapSide || cx * cy > static_cast<double>(kMaxMapCells)) {
    // In floating point: a cast of 1e308 / 0.05 cells to an integer is undefined (it printed
    // -9223372036854775808).
    auto cells = [](double c) {
      if (!(c < 1e15)) return std::string("over 1e15");
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.0f", c);
      return std::string(buf);
    };
    const bool sides_ok = cx >= 1 && cy >= 1 && cx <= kMaxMapSide && cy <= kMaxMapSide;
    throw error_at(file, size_node,
                   "'size': a map of " + cells(cx) + "x" + cells(cy) + " cells is outside the limits (" +
                       (sides_ok ? cells(cx * cy) + " cells, more than " + std::to_string(kMaxMapCells)
                                 : "1.." + std::to_string(kMaxMapSide) + " per side, " +
                                       std::to_string(kMaxMapCells) + " cells") +
                       ")");
  }
  // Rasterising visits every cell of each element's box on the map: thick or map-wide walls by
  // the hundred took minutes (100 diagonal walls 2000 m thick on a 10^8-cell map: 23 s; 200 did
  // not end in a minute). The element that takes the visits past the budget is named.
  const geometry::GridGeometry g{static_cast<int>(cx), static_cast<int>(cy), w.resolution, w.origin.x(), w.origin.y()};
  double visits = 0.0;
  auto spend = [&](double x0, double y0, double x1, double y1, const YAML::Node& at, const char* what) {
    const auto rx = geometry::cells_spanning(x0, x1, g.origin_x, g.resolution, g.size_x);
    const auto ry = geometry::cells_spanning(y0, y1, g.origin_y, g.resolution, g.size_y);
    if (rx.hi >= rx.lo && ry.hi >= ry.lo) visits += double(rx.hi - rx.lo + 1) * double(ry.hi - ry.lo + 1);
    if (visits > static_cast<double>(kMaxRasterVisits))
      throw error_at(file, at, std::string(what) + ": the walls and boxes up to here cover more than " +
                                   std::to_string(kMaxRasterVisits) +
                                   " cells of the map in all (thick or map-wide ones overlap); use fewer, thinner "
                                   "or smaller ones");
  };
  if (!for_raster) return w;
  const double h = 0.5 * w.wall_thickness;
  for (std::size_t i = 0; i < w.walls.size(); ++i) {
    const auto& sg = w.walls[i];
    spend(std::min(sg.a.x(), sg.b.x()) - h, std::min(sg.a.y(), sg.b.y()) - h, std::max(sg.a.x(), sg.b.x()) + h,
          std::max(sg.a.y(), sg.b.y()) + h, wall_nodes[i], "wall");
  }
  for (std::size_t i = 0; i < w.boxes.size(); ++i)
    spend(w.boxes[i].min.x(), w.boxes[i].min.y(), w.boxes[i].max.x(), w.boxes[i].max.y(), box_nodes[i], "box");
  return w;
}

WallsFile load_walls(const std::filesystem::path& path, bool for_raster) {
  return parse_walls(read_file_limited(path, kMaxTextFileBytes, "walls file"), path.string(), for_raster);
}

std::vector<geometry::Segment> box_edges(const Box& b) {
  const geometry::Vec2 p0 = b.min, p1(b.max.x(), b.min.y()), p2 = b.max, p3(b.min.x(), b.max.y());
  return {{p0, p1}, {p1, p2}, {p2, p3}, {p3, p0}};
}

std::vector<geometry::Segment> all_segments(const WallsFile& w) {
  std::vector<geometry::Segment> out = w.walls;
  for (const Box& b : w.boxes) {
    for (const auto& e : box_edges(b)) out.push_back(e);
  }
  return out;
}

costmap::Costmap2D rasterise_walls(const WallsFile& w) {
  const int nx = static_cast<int>(std::lround(w.size.x() / w.resolution));
  const int ny = static_cast<int>(std::lround(w.size.y() / w.resolution));
  costmap::Costmap2D map(nx, ny, w.resolution, w.origin.x(), w.origin.y(), costmap::kFreeSpace);
  const geometry::GridGeometry g{nx, ny, w.resolution, w.origin.x(), w.origin.y()};
  auto mark = [&](int x, int y) { map.set_cost(x, y, costmap::kLethalObstacle); };
  for (const auto& s : w.walls) geometry::rasterise_segment(g, s, w.wall_thickness, mark);
  for (const auto& b : w.boxes) geometry::rasterise_box(g, b.min, b.max, mark);
  return map;
}

}  // namespace proxnav::io
