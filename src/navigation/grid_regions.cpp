#include "proxnav/navigation/grid_regions.hpp"

#include <algorithm>
#include <utility>

namespace proxnav::navigation {

std::int32_t GridRegions::find(std::int32_t r) {
  while (root_[r] != r) {
    root_[r] = root_[root_[r]];  // path halving
    r = root_[r];
  }
  return r;
}

void GridRegions::label(const costmap::Costmap2D& map, const std::array<bool, 256>& traversable) {
  nx_ = map.size_x();
  ny_ = map.size_y();
  x0_.clear();
  x1_.clear();
  root_.clear();
  row_begin_.assign(static_cast<std::size_t>(ny_) + 1, 0);
  const std::uint8_t* cost = map.data().data();
  for (int y = 0; y < ny_; ++y) {
    const auto begin = static_cast<std::int32_t>(x0_.size());
    row_begin_[y] = begin;
    const std::uint8_t* row = cost + static_cast<std::size_t>(y) * nx_;
    for (int x = 0;;) {
      while (x < nx_ && !traversable[row[x]]) ++x;
      if (x == nx_) break;
      const int a = x;
      while (x < nx_ && traversable[row[x]]) ++x;
      root_.push_back(static_cast<std::int32_t>(x0_.size()));
      x0_.push_back(a);
      x1_.push_back(x);
    }
    if (y == 0) continue;
    // Join each run with the runs of the row below that share a column with it; the smaller
    // index becomes the root, so the labelling does not depend on the order of the joins.
    std::int32_t p = row_begin_[y - 1], c = begin;
    const auto pe = begin, ce = static_cast<std::int32_t>(x0_.size());
    while (p < pe && c < ce) {
      if (x0_[p] < x1_[c] && x0_[c] < x1_[p]) {
        const std::int32_t a = find(p), b = find(c);
        if (a != b) root_[std::max(a, b)] = std::min(a, b);
      }
      if (x1_[p] < x1_[c]) {
        ++p;
      } else {
        ++c;
      }
    }
  }
  row_begin_[ny_] = static_cast<std::int32_t>(x0_.size());
  cells_.assign(x0_.size(), 0);
  for (std::int32_t r = 0; r < static_cast<std::int32_t>(x0_.size()); ++r) {
    root_[r] = find(r);
    cells_[root_[r]] += x1_[r] - x0_[r];
  }
}

int GridRegions::run_at(int x, int y) const {
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  // The last run of row y that starts at or before x.
  const auto first = x0_.begin() + row_begin_[y], last = x0_.begin() + row_begin_[y + 1];
  const auto it = std::upper_bound(first, last, x);
  if (it == first) return -1;
  const auto r = static_cast<int>(it - x0_.begin()) - 1;
  return x < x1_[r] ? r : -1;
}

int GridRegions::region_of(int x, int y) const {
  const int r = run_at(x, y);
  return r < 0 ? -1 : root_[r];
}

GridRegions::Reach GridRegions::reach(int sx, int sy, int gx, int gy) const {
  const int goal = region_of(gx, gy);
  const int start = region_of(sx, sy);
  if (start >= 0) return {cells_[start], goal == start};
  // A blocked start: itself, and the regions of its traversable 4-neighbours.
  Reach out{1, sx == gx && sy == gy};
  int seen[4];
  int n = 0;
  for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    const int r = region_of(sx + dx, sy + dy);
    if (r < 0 || std::find(seen, seen + n, r) != seen + n) continue;
    seen[n++] = r;
    out.cells += cells_[r];
    out.contains_goal = out.contains_goal || r == goal;
  }
  return out;
}

}  // namespace proxnav::navigation
