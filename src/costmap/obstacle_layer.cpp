#include "proxnav/costmap/obstacle_layer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/geometry/raster.hpp"

namespace proxnav::costmap {

namespace {
geometry::GridGeometry geometry_of(const Costmap2D& m) {
  return {m.size_x(), m.size_y(), m.resolution(), m.origin_x(), m.origin_y()};
}
}  // namespace

ObstacleLayer::ObstacleLayer(std::string name) : ObstacleLayer(std::move(name), Params{}) {}

ObstacleLayer::ObstacleLayer(std::string name, Params params)
    : Layer(std::move(name)), params_(params) {}

void ObstacleLayer::match_size(const Costmap2D& master) {
  grid_ = Costmap2D(master.size_x(), master.size_y(), master.resolution(), master.origin_x(),
                    master.origin_y(), params_.track_unknown_space ? kNoInformation : kFreeSpace);
  need_full_ = true;
  recount_tiles();
}

void ObstacleLayer::reset() {
  grid_.reset(grid_.default_value());
  need_full_ = true;
  recount_tiles();
}

void ObstacleLayer::recount_tiles() {
  for (MarkTiles& t : tiles_) {
    t.nx = (grid_.size_x() + t.cells - 1) / t.cells;
    t.ny = (grid_.size_y() + t.cells - 1) / t.cells;
    t.marks.assign(static_cast<std::size_t>(t.nx) * t.ny, 0);
    for (int y = 0; y < grid_.size_y(); ++y)
      for (int x = 0; x < grid_.size_x(); ++x)
        if (grid_.cost(x, y) != kFreeSpace) ++t.at(x, y);
  }
}

void ObstacleLayer::set_cell(int x, int y, std::uint8_t value) {
  const std::uint8_t old = grid_.cost(x, y);
  if ((old == kFreeSpace) != (value == kFreeSpace)) {
    for (MarkTiles& t : tiles_) {
      std::uint16_t& n = t.at(x, y);
      n = value == kFreeSpace ? n - 1 : n + 1;
    }
  }
  grid_.set_cost(x, y, value);
}

void ObstacleLayer::collect_mark_boxes() {
  mark_boxes_.clear();
  const MarkTiles& fine = tiles_[0];
  const MarkTiles& coarse = tiles_[1];
  const int per = coarse.cells / fine.cells;  // fine tiles along a coarse tile's side
  const double res = grid_.resolution(), side = fine.cells * res;
  for (int ty = 0; ty < coarse.ny; ++ty) {
    for (int tx = 0; tx < coarse.nx; ++tx) {
      if (coarse.marks[static_cast<std::size_t>(ty) * coarse.nx + tx] == 0) continue;
      int x0 = fine.nx, y0 = fine.ny, x1 = -1, y1 = -1;
      for (int fy = ty * per; fy < std::min(fine.ny, (ty + 1) * per); ++fy) {
        for (int fx = tx * per; fx < std::min(fine.nx, (tx + 1) * per); ++fx) {
          if (fine.marks[static_cast<std::size_t>(fy) * fine.nx + fx] == 0) continue;
          x0 = std::min(x0, fx);
          y0 = std::min(y0, fy);
          x1 = std::max(x1, fx);
          y1 = std::max(y1, fy);
        }
      }
      if (x1 < 0) continue;
      mark_boxes_.push_back({grid_.origin_x() + x0 * side - res, grid_.origin_y() + y0 * side - res,
                             grid_.origin_x() + (x1 + 1) * side + res,
                             grid_.origin_y() + (y1 + 1) * side + res});
    }
  }
}

void ObstacleLayer::update_bounds(const UpdateInput& input, UpdateRegion& region) {
  if (grid_.size_x() == 0) return;
  if (need_full_) {
    region.add_grid(grid_);
    need_full_ = false;
  }
  const geometry::GridGeometry g = geometry_of(grid_);
  const double half_cell = 0.5 * grid_.resolution();
  const Costmap2D* mask = lethal_mask();
  auto touch_cell = [&](int x, int y) {
    // A cell the map below already makes lethal stays lethal in the master whatever this layer
    // holds there (max combination): the change needs no redraw.
    if (mask && mask->cost(x, y) == kLethalObstacle) return;
    const geometry::Vec2 c = g.centre(x, y);
    region.add_disc(c.x(), c.y(), half_cell * 0.999);
  };

  auto clear_cell = [&](int x, int y) {
    if (!grid_.contains(x, y) || grid_.cost(x, y) == kFreeSpace) return;
    set_cell(x, y, kFreeSpace);
    touch_cell(x, y);
  };
  // The part p..q of a beam through the marked tiles of level `level`, down to cells.
  auto clear_through = [&](auto& self, int level, const geometry::Vec2& p, const geometry::Vec2& q) -> void {
    const MarkTiles& t = tiles_[level];
    const geometry::GridGeometry gt{t.nx, t.ny, grid_.resolution() * t.cells, grid_.origin_x(), grid_.origin_y()};
    const geometry::Vec2 d = q - p;
    geometry::for_each_cell_span_on_ray(gt, p, q, [&](int tx, int ty, double t0, double t1) {
      if (tx < 0 || ty < 0 || tx >= t.nx || ty >= t.ny ||
          t.marks[static_cast<std::size_t>(ty) * t.nx + tx] == 0)
        return;
      if (level == 0) {
        geometry::for_each_cell_on_ray(g, p + t0 * d, p + t1 * d, clear_cell);
      } else {
        self(self, level - 1, p + t0 * d, p + t1 * d);
      }
    });
  };

  // Clearing only lowers the marks until the returns below are added, so the boxes taken now
  // hold every mark a beam can meet. The box is a cell wider than the tiles, far beyond the
  // rounding of the traversal, so a skipped beam is one whose traversal would find no tile.
  collect_mark_boxes();
  auto meets_a_mark_box = [&](const geometry::Vec2& a, const geometry::Vec2& b) {
    const geometry::Vec2 d = b - a;
    for (const Box& box : mark_boxes_) {
      // Liang-Barsky: the parameter interval of a + t d, t in [0, 1], inside the box.
      double t0 = 0.0, t1 = 1.0;
      bool inside = true;
      for (int k = 0; k < 2 && inside; ++k) {
        const double lo = k == 0 ? box.x0 : box.y0, hi = k == 0 ? box.x1 : box.y1;
        if (d[k] == 0.0) {
          inside = a[k] >= lo && a[k] <= hi;
          continue;
        }
        double u = (lo - a[k]) / d[k], v = (hi - a[k]) / d[k];
        if (u > v) std::swap(u, v);
        t0 = std::max(t0, u);
        t1 = std::min(t1, v);
        inside = t0 <= t1;
      }
      if (inside) return true;
    }
    return false;
  };

  struct Mark {
    int x, y;
  };
  std::vector<Mark> marks;
  for (const LaserScan& scan : input.scans) {
    const geometry::Pose2D& s = scan.sensor;
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.yaw)) continue;
    const std::vector<geometry::Vec2>& rel = beam_dirs(scan);
    const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      const double r = scan.ranges[i];
      if (std::isnan(r) || r < scan.range_min) continue;  // invalid reading
      const bool hit = std::isfinite(r) && r < scan.range_max;
      const geometry::Vec2 dir(cy * rel[i].x() - sy * rel[i].y(), sy * rel[i].x() + cy * rel[i].y());
      // Clearing: from raytrace_min_range to min(range, raytrace_max_range).
      const double clear_to = std::min(hit ? r : scan.range_max, params_.raytrace_max_range);
      if (clear_to > params_.raytrace_min_range) {
        // Exact ray traversal from the sensor's true position: every cell the beam crosses is
        // cleared, including one marked by the same beam earlier (Bresenham between cell centres
        // can miss it and leave a ghost obstacle behind a person who walked away).
        const geometry::Vec2 a = s.position() + params_.raytrace_min_range * dir;
        const geometry::Vec2 b = s.position() + clear_to * dir;
        // Only cells whose value changes grow the update window: re-clearing free space (most
        // of every scan) leaves the master as it is, so the layers above need not redraw it.
        // Tiles without a mark hold only free cells, which clearing leaves as they are: step
        // over them, and walk the beam cell by cell only through marked 8x8 tiles.
        if (meets_a_mark_box(a, b)) clear_through(clear_through, 1, a, b);
      }
      if (hit && r < params_.obstacle_max_range && r >= params_.obstacle_min_range) {
        const geometry::CellIndex m = geometry::cell_of(g, s.position() + r * dir);
        if (grid_.contains(m.x, m.y)) marks.push_back({m.x, m.y});
      }
    }
  }
  for (const Mark& m : marks) {
    if (grid_.cost(m.x, m.y) == kLethalObstacle) continue;  // unchanged: no redraw needed
    // A return on a cell the static map below already makes lethal adds nothing to the master
    // (max combination): not marking it keeps the walls out of this grid, so clearing finds
    // most tiles empty and steps over them.
    if (mask && mask->cost(m.x, m.y) == kLethalObstacle) continue;
    set_cell(m.x, m.y, kLethalObstacle);
    touch_cell(m.x, m.y);
  }
  if (params_.footprint_clearing_enabled && std::isfinite(input.robot.x) &&
      std::isfinite(input.robot.y)) {
    const geometry::Vec2 p = input.robot.position();
    geometry::rasterise_disc(g, p, params_.robot_radius, [&](int x, int y) {
      if (grid_.cost(x, y) == kFreeSpace) return;
      set_cell(x, y, kFreeSpace);
      touch_cell(x, y);
    });
  }
}

const Costmap2D* ObstacleLayer::lethal_mask() const {
  if (params_.combination_method != CombineMode::kMax &&
      params_.combination_method != CombineMode::kMaxWithoutUnknownOverwrite)
    return nullptr;
  const LayeredCostmap* lc = parent();
  if (!lc) return nullptr;
  // Only when a single static layer alone writes before this one: then its lethal cells are
  // lethal in the master when this layer combines.
  const Costmap2D* mask = nullptr;
  for (const auto& l : lc->layers()) {
    if (l == this) break;
    if (!l->enabled()) continue;
    if (mask || l->type() != "static" || !l->own_grid() || !l->own_grid()->same_geometry(grid_))
      return nullptr;
    mask = l->own_grid();
  }
  return mask;
}

const std::vector<geometry::Vec2>& ObstacleLayer::beam_dirs(const LaserScan& scan) {
  if (beam_dirs_.size() != scan.ranges.size() || beam_min_ != scan.angle_min ||
      beam_inc_ != scan.angle_increment) {
    beam_dirs_.resize(scan.ranges.size());
    for (std::size_t i = 0; i < beam_dirs_.size(); ++i) {
      const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
      beam_dirs_[i] = geometry::Vec2(std::cos(a), std::sin(a));
    }
    beam_min_ = scan.angle_min;
    beam_inc_ = scan.angle_increment;
  }
  return beam_dirs_;
}

void ObstacleLayer::update_costs(Costmap2D& master, const CellWindow& window) {
  if (!grid_.same_geometry(master)) return;
  combine(master, grid_, window, params_.combination_method);
}

}  // namespace proxnav::costmap
