#include "proxnav/navigation/clearance_margin.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proxnav/costmap/cost_values.hpp"

namespace proxnav::navigation {

namespace {

/// 1-D dilation of a 0/1 mask: out[k] = 1 where in[j] = 1 for some |j - k| <= cells. The line
/// has n elements, `stride` apart, starting at in / out.
void dilate_line(const std::uint8_t* in, std::uint8_t* out, int n, std::ptrdiff_t stride, int cells) {
  int last = -1 - cells;  // index of the last set element seen from the start
  for (int k = 0; k < n; ++k) {
    if (in[k * stride]) last = k;
    out[k * stride] = k - last <= cells ? 1 : 0;
  }
  last = n + cells;  // from the end
  for (int k = n - 1; k >= 0; --k) {
    if (in[k * stride]) last = k;
    if (last - k <= cells) out[k * stride] = 1;
  }
}

}  // namespace

void grow_blocked(const costmap::Costmap2D& in, int cells, const CostModel& model,
                  std::span<const geometry::Vec2> keep, double keep_radius_m,
                  costmap::Costmap2D& out) {
  out = in;
  if (cells <= 0) return;
  const int nx = in.size_x(), ny = in.size_y();
  const auto& src = in.data();
  // Separable dilation of the blocked mask, rows then columns: a square of side 2 * cells + 1.
  std::vector<std::uint8_t> blocked(src.size()), rows(src.size()), near(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) blocked[i] = model.traversable(src[i]) ? 0 : 1;
  for (int y = 0; y < ny; ++y) dilate_line(&blocked[in.index(0, y)], &rows[in.index(0, y)], nx, 1, cells);
  for (int x = 0; x < nx; ++x) dilate_line(&rows[in.index(x, 0)], &near[in.index(x, 0)], ny, nx, cells);
  const double r2 = keep_radius_m * keep_radius_m;
  auto& dst = out.data();
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t i = in.index(x, y);
      if (!near[i] || blocked[i]) continue;
      const geometry::Vec2 c = in.map_to_world(x, y);
      if (std::any_of(keep.begin(), keep.end(), [&](const geometry::Vec2& k) { return (c - k).squaredNorm() <= r2; }))
        continue;
      dst[i] = costmap::kInscribedInflatedObstacle;
    }
}

}  // namespace proxnav::navigation
