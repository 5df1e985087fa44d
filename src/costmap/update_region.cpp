#include "proxnav/costmap/update_region.hpp"

#include <algorithm>

namespace proxnav::costmap {

namespace {

CellWindow box_of(const CellWindow& a, const CellWindow& b) {
  return {std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
          std::max(a.max_y, b.max_y)};
}

bool overlap(const CellWindow& a, const CellWindow& b) {
  return a.min_x < b.max_x && b.min_x < a.max_x && a.min_y < b.max_y && b.min_y < a.max_y;
}

// Overlapping windows must merge (the result is disjoint); others merge when one box is no
// more work than the two windows.
bool should_merge(const CellWindow& a, const CellWindow& b) {
  return overlap(a, b) || box_of(a, b).area() <= a.area() + b.area();
}

}  // namespace

void UpdateRegion::add(const Bounds& b) {
  if (!b.empty()) rects_.push_back(b);
}

void UpdateRegion::add_disc(double x, double y, double r) {
  Bounds b;
  b.expand_disc(x, y, r);
  add(b);
}

void UpdateRegion::add_grid(const Costmap2D& g) {
  Bounds b;
  b.expand(g.origin_x(), g.origin_y());
  b.expand(g.origin_x() + g.size_x_m(), g.origin_y() + g.size_y_m());
  add(b);
}

void UpdateRegion::grow(double m) {
  for (Bounds& b : rects_) {
    b.min_x -= m;
    b.min_y -= m;
    b.max_x += m;
    b.max_y += m;
  }
}

Bounds UpdateRegion::bounding_box() const {
  Bounds out;
  for (const Bounds& b : rects_) out.expand(b);
  return out;
}

std::vector<CellWindow> disjoint_windows(const Costmap2D& map, const UpdateRegion& region) {
  std::vector<CellWindow> out;
  const CellWindow full = map.full_window();
  for (const Bounds& b : region.rects()) {
    CellWindow cur = map.window_for(b);
    if (cur.empty()) continue;
    if (cur == full) return {full};
    // `out` stays pairwise unmergeable: absorb every window the current one should merge with
    // (the grown window may now reach others, so scan again after each merge).
    for (bool merged = true; merged;) {
      merged = false;
      for (std::size_t k = 0; k < out.size(); ++k) {
        if (!should_merge(cur, out[k])) continue;
        cur = box_of(cur, out[k]);
        out.erase(out.begin() + static_cast<long>(k));
        merged = true;
        break;
      }
    }
    out.push_back(cur);
  }
  return out;
}

CellWindow bounding_window(const std::vector<CellWindow>& windows) {
  if (windows.empty()) return {};
  CellWindow out = windows.front();
  for (const CellWindow& w : windows) out = box_of(out, w);
  return out;
}

}  // namespace proxnav::costmap
