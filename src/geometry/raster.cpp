#include "proxnav/geometry/raster.hpp"

#include <algorithm>
#include <cmath>

namespace proxnav::geometry {

namespace {
int clamp_to_int(double v) {
  if (!(v > -1e9)) return -1000000000;  // also catches NaN
  if (v > 1e9) return 1000000000;
  return static_cast<int>(v);
}
}  // namespace

CellIndex cell_of(const GridGeometry& g, const Vec2& p) {
  return {clamp_to_int(std::floor((p.x() - g.origin_x) / g.resolution)),
          clamp_to_int(std::floor((p.y() - g.origin_y) / g.resolution))};
}

double segment_distance_sq(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  double t = 0.0;
  if (len2 > 0.0) t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return (p - (s.a + t * d)).squaredNorm();
}

CellRange cells_spanning(double a, double b, double origin, double resolution, int n) {
  // Centre of cell i is origin + (i + 0.5) res; it lies in [a, b] for i in
  // [ceil((a - origin)/res - 0.5), floor((b - origin)/res - 0.5)]. Widen by one to be safe
  // against rounding; callers test the exact condition per cell.
  if (n <= 0 || !(b >= a)) return {};
  const double lo = std::floor((a - origin) / resolution - 0.5);
  const double hi = std::ceil((b - origin) / resolution - 0.5);
  CellRange r;
  r.lo = static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(n)));
  r.hi = static_cast<int>(std::clamp(hi, -1.0, static_cast<double>(n - 1)));
  return r;
}

}  // namespace proxnav::geometry
