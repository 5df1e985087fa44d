#include "proxnav/navigation/clearance_margin.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "proxnav/costmap/cost_values.hpp"

namespace proxnav::navigation {

void grow_blocked(const costmap::Costmap2D& in, int cells, bool allow_unknown,
                  std::span<const geometry::Vec2> keep, double keep_radius_m,
                  costmap::Costmap2D& out) {
  out = in;
  if (cells <= 0) return;
  const int nx = in.size_x(), ny = in.size_y();
  const auto& src = in.data();
  auto blocked = [&](std::uint8_t c) {
    return c == costmap::kNoInformation ? !allow_unknown : c >= costmap::kInscribedInflatedObstacle;
  };
  // Separable dilation of the blocked mask: rows, then columns (a square of side 2*cells + 1).
  std::vector<std::uint8_t> rows(src.size(), 0);
  for (int y = 0; y < ny; ++y) {
    int last = -1 - cells;  // x of the last blocked cell seen from the left
    for (int x = 0; x < nx; ++x) {
      if (blocked(src[in.index(x, y)])) last = x;
      if (x - last <= cells) rows[in.index(x, y)] = 1;
    }
    last = nx + cells;  // from the right
    for (int x = nx - 1; x >= 0; --x) {
      if (blocked(src[in.index(x, y)])) last = x;
      if (last - x <= cells) rows[in.index(x, y)] = 1;
    }
  }
  const double r2 = keep_radius_m * keep_radius_m;
  auto& dst = out.data();
  std::vector<std::uint8_t> near(static_cast<std::size_t>(ny));
  for (int x = 0; x < nx; ++x) {
    std::fill(near.begin(), near.end(), std::uint8_t{0});
    int last = -1 - cells;
    for (int y = 0; y < ny; ++y) {
      if (rows[in.index(x, y)]) last = y;
      if (y - last <= cells) near[static_cast<std::size_t>(y)] = 1;
    }
    last = ny + cells;
    for (int y = ny - 1; y >= 0; --y) {
      if (rows[in.index(x, y)]) last = y;
      if (last - y <= cells) near[static_cast<std::size_t>(y)] = 1;
    }
    for (int y = 0; y < ny; ++y) {
      const std::size_t i = in.index(x, y);
      if (!near[static_cast<std::size_t>(y)] || blocked(src[i])) continue;
      const geometry::Vec2 c = in.map_to_world(x, y);
      if (std::any_of(keep.begin(), keep.end(), [&](const geometry::Vec2& k) { return (c - k).squaredNorm() <= r2; }))
        continue;
      dst[i] = costmap::kInscribedInflatedObstacle;
    }
  }
}

}  // namespace proxnav::navigation
