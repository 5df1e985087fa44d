// Grid traversal of a segment (Amanatides & Woo 1987), clipped to the grid first.
#include "proxnav/costmap/line_of_sight.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "proxnav/costmap/cost_values.hpp"

namespace proxnav::costmap {

bool line_of_sight(const Costmap2D& occupancy, const geometry::Vec2& from, const geometry::Vec2& to) {
  const double res = occupancy.resolution();
  const int nx = occupancy.size_x(), ny = occupancy.size_y();
  if (!(res > 0.0) || nx <= 0 || ny <= 0) return true;
  // Grid coordinates: cell (i, j) is [i, i+1) x [j, j+1).
  const double ax = (from.x() - occupancy.origin_x()) / res, ay = (from.y() - occupancy.origin_y()) / res;
  const double bx = (to.x() - occupancy.origin_x()) / res, by = (to.y() - occupancy.origin_y()) / res;
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return true;
  const double dx = bx - ax, dy = by - ay;

  // Clip the segment to the grid's rectangle (Liang-Barsky): off the grid nothing occludes.
  double t0 = 0.0, t1 = 1.0;
  auto clip = [&](double p, double q) {  // the part where p t <= q
    if (p == 0.0) return q >= 0.0;
    const double r = q / p;
    if (p < 0.0) {
      if (r > t1) return false;
      t0 = std::max(t0, r);
    } else {
      if (r < t0) return false;
      t1 = std::min(t1, r);
    }
    return true;
  };
  if (!clip(-dx, ax) || !clip(dx, nx - ax) || !clip(-dy, ay) || !clip(dy, ny - ay)) return true;

  // The end cells themselves never count (the person's own cell and the queried cell).
  auto cell_of = [](double g) {
    return g < -1e9 ? std::numeric_limits<long>::min() : g > 1e9 ? std::numeric_limits<long>::max()
                                                                : static_cast<long>(std::floor(g));
  };
  const long fx = cell_of(ax), fy = cell_of(ay), tx = cell_of(bx), ty = cell_of(by);
  auto in_grid = [](double g, int n) { return std::clamp(static_cast<long>(std::floor(g)), 0L, long{n} - 1); };
  long cx = in_grid(ax + t0 * dx, nx), cy = in_grid(ay + t0 * dy, ny);
  const long ex = in_grid(ax + t1 * dx, nx), ey = in_grid(ay + t1 * dy, ny);

  const long step_x = ex > cx ? 1 : ex < cx ? -1 : 0, step_y = ey > cy ? 1 : ey < cy ? -1 : 0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Segment parameter t (0 at `from`, 1 at `to`) where it crosses cell cx's / cy's far edge.
  double t_next_x = step_x > 0 ? (cx + 1 - ax) / dx : step_x < 0 ? (cx - ax) / dx : kInf;
  double t_next_y = step_y > 0 ? (cy + 1 - ay) / dy : step_y < 0 ? (cy - ay) / dy : kInf;
  const double t_step_x = step_x != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_step_y = step_y != 0 ? 1.0 / std::abs(dy) : kInf;

  // The walk runs on raw indices; the end cells are skipped by index (-1: off the grid).
  const std::uint8_t* data = occupancy.data().data();
  const auto index_of = [nx, ny](long x, long y) {
    return x < 0 || y < 0 || x >= nx || y >= ny ? -1L : y * nx + x;
  };
  const long skip_a = index_of(fx, fy), skip_b = index_of(tx, ty);
  const auto blocked = [&](long i) { return i != skip_a && i != skip_b && data[i] == kLethalObstacle; };
  long idx = cy * nx + cx;
  const long end = ey * nx + ex, di = step_x, dj = step_y * nx;
  if (blocked(idx)) return false;
  // Each step moves one cell towards (ex, ey) along an axis that has not reached it yet, so the
  // walk ends there after |ex - cx| + |ey - cy| cell moves whatever the rounding.
  long left_x = std::abs(ex - cx), left_y = std::abs(ey - cy);
  while (idx != end) {
    if (left_x != 0 && (left_y == 0 || t_next_x < t_next_y)) {
      idx += di;
      --left_x;
      t_next_x += t_step_x;
    } else if (left_y != 0 && (left_x == 0 || t_next_y < t_next_x)) {
      idx += dj;
      --left_y;
      t_next_y += t_step_y;
    } else {
      // Exactly through a grid corner: both cells beside it are touched.
      if (blocked(idx + di) || blocked(idx + dj)) return false;
      idx += di + dj;
      --left_x;
      --left_y;
      t_next_x += t_step_x;
      t_next_y += t_step_y;
    }
    if (blocked(idx)) return false;
  }
  return true;
}

}  // namespace proxnav::costmap
