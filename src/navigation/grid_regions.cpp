#include "proxnav/navigation/grid_regions.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <utility>

namespace proxnav::navigation {

std::int32_t GridRegions::find(std::int32_t r) {
  while (root_[r] != r) {
    root_[r] = root_[root_[r]];  // path halving
    r = root_[r];
  }
  return r;
}

namespace {

/// Bit i set when byte i of `v` (cell x + i) is traversable: below 253 (inscribed), or 255
/// (unknown) when allowed. Per byte, without carries between bytes: the top bit of
/// (b & 0x7f) + 3 is set when b & 0x7f >= 125, so with b's own top bit, b >= 253.
std::uint64_t traversable_bits(std::uint64_t v, bool allow_unknown) {
  constexpr std::uint64_t kHigh = 0x8080808080808080ull, kLow = 0x7f7f7f7f7f7f7f7full;
  std::uint64_t blocked = v & ((v & kLow) + 0x0303030303030303ull) & kHigh;
  if (allow_unknown) blocked &= ~(v & ((v & kLow) + 0x0101010101010101ull));  // b == 255
  const std::uint64_t free_high = ~blocked & kHigh;
  return ((free_high >> 7) * 0x0102040810204080ull) >> 56;  // gather the 8 top bits
}

}  // namespace

void GridRegions::label(const costmap::Costmap2D& map, const CostModel& model) {
  nx_ = map.size_x();
  ny_ = map.size_y();
  x0_.clear();
  x1_.clear();
  root_.clear();
  row_begin_.assign(static_cast<std::size_t>(ny_) + 1, 0);
  cells_.clear();
  if (nx_ <= 0 || ny_ <= 0) return;
  bits_.assign((static_cast<std::size_t>(nx_) + 63) / 64, 0);
  const std::uint8_t* cost = map.data().data();
  const bool unknown = model.allow_unknown;
  for (int y = 0; y < ny_; ++y) {
    const auto begin = static_cast<std::int32_t>(x0_.size());
    row_begin_[y] = begin;
    const std::uint8_t* row = cost + static_cast<std::size_t>(y) * nx_;
    // The row as a bitset, eight cells per step (byte i of a little-endian load is cell x + i;
    // elsewhere, one cell per step).
    std::fill(bits_.begin(), bits_.end(), 0);
    int x = 0;
    for (; std::endian::native == std::endian::little && x + 8 <= nx_; x += 8) {
      std::uint64_t v;
      std::memcpy(&v, row + x, 8);
      bits_[x >> 6] |= traversable_bits(v, unknown) << (x & 63);
    }
    for (; x < nx_; ++x)
      if (model.traversable(row[x])) bits_[x >> 6] |= std::uint64_t{1} << (x & 63);
    // Its runs: from each set bit to the next clear one. `cur` holds word w's set bits at or
    // after the scan position; bits past the row's end are clear, so every run ends by nx.
    const int words = static_cast<int>(bits_.size());
    int w = 0;
    std::uint64_t cur = bits_[0];
    while (true) {
      while (cur == 0 && ++w < words) cur = bits_[w];
      if (w == words) break;
      const int a = w * 64 + std::countr_zero(cur);
      std::uint64_t rest = ~bits_[w] & (~std::uint64_t{0} << (a & 63));
      while (rest == 0 && ++w < words) rest = ~bits_[w];
      const int e = w == words ? nx_ : w * 64 + std::countr_zero(rest);
      root_.push_back(static_cast<std::int32_t>(x0_.size()));
      x0_.push_back(a);
      x1_.push_back(e);
      if (w == words) break;
      cur = bits_[w] & (~std::uint64_t{0} << (e & 63));  // e lies in word w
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
