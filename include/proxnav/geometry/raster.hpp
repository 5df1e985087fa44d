// Grid rasterisation: Bresenham line traversal with a visitor, thick segments, discs and boxes.
// Used by the obstacle layer's ray clearing and by map generation from wall segments.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <type_traits>
#include <utility>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::geometry {

/// The geometry of a grid without its data: size [cells], resolution [m/cell], origin [m] (outer
/// corner of cell (0,0)). Cell (x, y) has its centre at origin + (i + 0.5) * resolution.
struct GridGeometry {
  int size_x = 0;
  int size_y = 0;
  double resolution = 0.05;
  double origin_x = 0.0;
  double origin_y = 0.0;

  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < size_x && y < size_y; }
  Vec2 centre(int x, int y) const {
    return {origin_x + (x + 0.5) * resolution, origin_y + (y + 0.5) * resolution};
  }
};

/// Visits every cell of the Bresenham line from (x0, y0) to (x1, y1), both ends included, in
/// order from the start. `visit(int x, int y)` returns void, or bool (false stops the walk).
/// Cells are not bounds-checked: the visitor decides what to do with cells off the grid.
/// Returns false when the visitor stopped the walk.
template <class Visitor>
bool for_each_cell_on_line(int x0, int y0, int x1, int y1, Visitor&& visit) {
  const int dx = std::abs(x1 - x0);
  const int dy = std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  // Walk along the major axis; the error term decides when to step the minor axis.
  const bool x_major = dx >= dy;
  const int major = x_major ? dx : dy;
  const int minor = x_major ? dy : dx;
  int error = major / 2;
  int x = x0, y = y0;
  for (int i = 0;; ++i) {
    if constexpr (std::is_same_v<std::invoke_result_t<Visitor&, int, int>, bool>) {
      if (!visit(x, y)) return false;
    } else {
      visit(x, y);
    }
    if (i == major) break;
    error += minor;
    if (error >= major) {
      error -= major;
      if (x_major) y += sy; else x += sx;
    }
    if (x_major) x += sx; else y += sy;
  }
  return true;
}

/// Same, for any cell type with int members x and y (e.g. costmap::Cell).
template <class CellT, class Visitor>
  requires requires(const CellT& c) { c.x + c.y; }
bool for_each_cell_on_line(const CellT& a, const CellT& b, Visitor&& visit) {
  return for_each_cell_on_line(a.x, a.y, b.x, b.y, std::forward<Visitor>(visit));
}

/// Visits, in order, every cell the straight segment from `from` to `to` (world metres) passes
/// through (Amanatides & Woo 1987 grid traversal), both end cells included, with the part of the
/// segment inside it: `visit(int x, int y, double t_in, double t_out)`, 0 <= t_in <= t_out <= 1
/// along from -> to. Cells are not bounds-checked. At most `max_cells` cells (guards against
/// non-finite input).
template <class Visitor>
void for_each_cell_span_on_ray(const GridGeometry& g, const Vec2& from, const Vec2& to,
                               Visitor&& visit, int max_cells = 1 << 20) {
  if (!from.allFinite() || !to.allFinite() || g.resolution <= 0) return;
  const double fx = (from.x() - g.origin_x) / g.resolution, fy = (from.y() - g.origin_y) / g.resolution;
  double tx = (to.x() - g.origin_x) / g.resolution, ty = (to.y() - g.origin_y) / g.resolution;
  // Cell indices are ints: a start beyond 1e9 cells visits nothing, and an end beyond is moved
  // back along the ray to 1e9 cells (the first max_cells cells are the same), with the spans'
  // t still measured on the whole segment. A ray to 1e20 m cast floor(1e21) to int (UB).
  constexpr double kMaxCell = 1e9;
  if (!(std::abs(fx) <= kMaxCell && std::abs(fy) <= kMaxCell)) return;
  double t_scale = 1.0;
  for (const auto& [f, t] : {std::pair{fx, tx}, std::pair{fy, ty}}) {
    if (std::abs(t) > kMaxCell) t_scale = std::min(t_scale, ((t > 0 ? kMaxCell : -kMaxCell) - f) / (t - f));
  }
  if (t_scale < 1.0) {
    tx = fx + t_scale * (tx - fx);
    ty = fy + t_scale * (ty - fy);
  }
  int x = static_cast<int>(std::floor(fx)), y = static_cast<int>(std::floor(fy));
  const int ex = static_cast<int>(std::floor(tx)), ey = static_cast<int>(std::floor(ty));
  const double dx = tx - fx, dy = ty - fy;
  const int sx = dx > 0 ? 1 : (dx < 0 ? -1 : 0), sy = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the segment at which the next x / y cell boundary is crossed.
  double t_max_x = sx > 0 ? (std::floor(fx) + 1 - fx) / dx : (sx < 0 ? (fx - std::floor(fx)) / -dx : kInf);
  double t_max_y = sy > 0 ? (std::floor(fy) + 1 - fy) / dy : (sy < 0 ? (fy - std::floor(fy)) / -dy : kInf);
  const double t_dx = sx != 0 ? 1.0 / std::abs(dx) : kInf, t_dy = sy != 0 ? 1.0 / std::abs(dy) : kInf;
  double t_in = 0.0;
  for (int n = 0; n < max_cells; ++n) {
    const bool last = x == ex && y == ey;
    const double t_out = last ? 1.0 : std::min(std::min(t_max_x, t_max_y), 1.0);
    visit(x, y, t_in * t_scale, t_out * t_scale);
    if (last) return;
    t_in = t_out;
    if (t_max_x < t_max_y) {
      if (t_max_x > 1.0) return;
      x += sx;
      t_max_x += t_dx;
    } else {
      if (t_max_y > 1.0) return;
      y += sy;
      t_max_y += t_dy;
    }
  }
}

/// The cells of for_each_cell_span_on_ray without their spans: `visit(int x, int y)`. Unlike the
/// Bresenham line between cell centres it never skips a cell the exact ray crosses, so a beam
/// always clears the cell its own earlier end point marked.
template <class Visitor>
void for_each_cell_on_ray(const GridGeometry& g, const Vec2& from, const Vec2& to, Visitor&& visit,
                          int max_cells = 1 << 20) {
  for_each_cell_span_on_ray(
      g, from, to, [&](int x, int y, double, double) { visit(x, y); }, max_cells);
}

/// Visits (once each) the grid cells of a wall segment of full width `thickness_m` with flat ends
/// (a rectangle): every cell whose centre lies within thickness/2 of the segment's line and
/// projects onto the segment. A wall thinner than a cell also gets its Bresenham cells from end to
/// end, so it is never broken. Only cells on the grid are visited. Wall corners: extend one wall
/// by thickness/2 past the corner.
/// `visit(int x, int y)` returns void.
template <class Visitor>
void rasterise_segment(const GridGeometry& g, const Segment& s, double thickness_m, Visitor&& visit);

/// Visits every grid cell whose centre lies within `radius_m` of `centre` (the cell containing
/// the centre is always visited when it is on the grid).
template <class Visitor>
void rasterise_disc(const GridGeometry& g, const Vec2& centre, double radius_m, Visitor&& visit);

/// Visits every grid cell whose centre lies in the closed box [lo, hi]; along an axis where the
/// box is thinner than a cell (no centre inside), the cell containing the box's middle.
template <class Visitor>
void rasterise_box(const GridGeometry& g, const Vec2& lo, const Vec2& hi, Visitor&& visit);

/// Cell containing a world point, not clamped (may be off the grid). floor((w - origin) / res).
struct CellIndex {
  int x = 0;
  int y = 0;
};
CellIndex cell_of(const GridGeometry& g, const Vec2& p);

/// Squared distance from p to segment s [m^2].
double segment_distance_sq(const Vec2& p, const Segment& s);

/// Inclusive range of cells [lo, hi] whose centres may lie in the world interval [a, b] along one
/// axis, clipped to [0, n). Empty when lo > hi.
struct CellRange {
  int lo = 0;
  int hi = -1;
};
CellRange cells_spanning(double a, double b, double origin, double resolution, int n);

// ---- template implementations ----

/// Visits (once each) the grid cells of a wall segment of full width `thickness_m` with flat ends
/// (a rectangle): every cell whose centre lies within thickness/2 of the segment's line and
/// projects onto the segment. A wall thinner than a cell also gets its Bresenham cells from end to
/// end, so it is never broken. Only cells on the grid are visited. Wall corners: extend one wall
/// by thickness/2 past the corner.
/// `visit(int x, int y)` returns void.
template <class Visitor>
void rasterise_segment(const GridGeometry& g, const Segment& s, double thickness_m, Visitor&& visit) {
  const double h = 0.5 * std::max(0.0, thickness_m);
  const CellRange rx = cells_spanning(std::min(s.a.x(), s.b.x()) - h, std::max(s.a.x(), s.b.x()) + h,
                                      g.origin_x, g.resolution, g.size_x);
  const CellRange ry = cells_spanning(std::min(s.a.y(), s.b.y()) - h, std::max(s.a.y(), s.b.y()) + h,
                                      g.origin_y, g.resolution, g.size_y);
  const Vec2 d = s.b - s.a;
  const double len = d.norm();
  const Vec2 u = len > 0.0 ? Vec2(d / len) : Vec2(1.0, 0.0);
  constexpr double kEps = 1e-9;
  auto in_rect = [&](int x, int y) {
    const Vec2 p = g.centre(x, y) - s.a;
    const double along = p.dot(u);
    const double across = std::abs(u.x() * p.y() - u.y() * p.x());
    return along >= -kEps && along <= len + kEps && across <= h + kEps;
  };
  for (int y = ry.lo; y <= ry.hi; ++y) {
    for (int x = rx.lo; x <= rx.hi; ++x) {
      if (in_rect(x, y)) visit(x, y);
    }
  }
  if (thickness_m >= g.resolution) return;
  const CellIndex a = cell_of(g, s.a), b = cell_of(g, s.b);
  for_each_cell_on_line(a.x, a.y, b.x, b.y, [&](int x, int y) {
    if (g.contains(x, y) && !in_rect(x, y)) visit(x, y);
  });
}

template <class Visitor>
void rasterise_disc(const GridGeometry& g, const Vec2& c, double radius_m, Visitor&& visit) {
  const double r = std::max(0.0, radius_m);
  const CellRange rx = cells_spanning(c.x() - r, c.x() + r, g.origin_x, g.resolution, g.size_x);
  const CellRange ry = cells_spanning(c.y() - r, c.y() + r, g.origin_y, g.resolution, g.size_y);
  const double r2 = r * r + 1e-12;
  const CellIndex own = cell_of(g, c);
  for (int y = ry.lo; y <= ry.hi; ++y) {
    for (int x = rx.lo; x <= rx.hi; ++x) {
      if ((g.centre(x, y) - c).squaredNorm() <= r2 || (x == own.x && y == own.y)) visit(x, y);
    }
  }
  if (g.contains(own.x, own.y) &&
      !(own.x >= rx.lo && own.x <= rx.hi && own.y >= ry.lo && own.y <= ry.hi)) {
    visit(own.x, own.y);
  }
}

template <class Visitor>
void rasterise_box(const GridGeometry& g, const Vec2& lo_in, const Vec2& hi_in, Visitor&& visit) {
  const Vec2 lo(std::min(lo_in.x(), hi_in.x()), std::min(lo_in.y(), hi_in.y()));
  const Vec2 hi(std::max(lo_in.x(), hi_in.x()), std::max(lo_in.y(), hi_in.y()));
  // Cells whose centres lie in [lo, hi] along one axis; a box thinner than a cell along that
  // axis takes the cell containing its middle instead.
  auto axis = [&](double a, double b, double origin, int n) {
    const double res = g.resolution;
    int i0 = static_cast<int>(std::ceil((a - origin) / res - 0.5 - 1e-9));
    int i1 = static_cast<int>(std::floor((b - origin) / res - 0.5 + 1e-9));
    if (i0 > i1) i0 = i1 = static_cast<int>(std::floor((0.5 * (a + b) - origin) / res));
    return CellRange{std::max(0, i0), std::min(n - 1, i1)};
  };
  if (!std::isfinite(lo.x()) || !std::isfinite(lo.y()) || !std::isfinite(hi.x()) || !std::isfinite(hi.y())) return;
  const CellRange rx = axis(std::max(lo.x(), g.origin_x - g.resolution),
                            std::min(hi.x(), g.origin_x + (g.size_x + 1) * g.resolution), g.origin_x, g.size_x);
  const CellRange ry = axis(std::max(lo.y(), g.origin_y - g.resolution),
                            std::min(hi.y(), g.origin_y + (g.size_y + 1) * g.resolution), g.origin_y, g.size_y);
  for (int y = ry.lo; y <= ry.hi; ++y) {
    for (int x = rx.lo; x <= rx.hi; ++x) visit(x, y);
  }
}

}  // namespace proxnav::geometry
