// UpdateRegion: the world rectangles one costmap update must redraw, one per changed area.
// Layers add rectangles in pass 1; the LayeredCostmap redraws them as disjoint cell windows.
#pragma once

#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"

namespace proxnav::costmap {

/// Nav2 grows a single bounding rectangle per update, so two people at opposite ends of the map
/// make every layer redraw everything between them. An UpdateRegion keeps each changed area as its
/// own rectangle; `disjoint_windows` merges only the rectangles that overlap or that are cheaper
/// to redraw together.
class UpdateRegion {
 public:
  /// Adds a rectangle [m] (an empty one is ignored).
  void add(const Bounds& b);
  /// Adds the square of half-width r [m] around (x, y).
  void add_disc(double x, double y, double r);
  /// Adds the whole extent of a grid.
  void add_grid(const Costmap2D& grid);
  /// Adds every rectangle of `other`, in its order.
  void append(const UpdateRegion& other) { rects_.insert(rects_.end(), other.rects_.begin(), other.rects_.end()); }
  /// Grows every rectangle added so far by m [m] on each side (the inflation layer's pass 1).
  void grow(double m);
  bool empty() const { return rects_.empty(); }
  const std::vector<Bounds>& rects() const { return rects_; }
  /// The single rectangle Nav2 would use: the bounding box of all of them.
  Bounds bounding_box() const;
  void clear() { rects_.clear(); }

 private:
  std::vector<Bounds> rects_;
};

/// Pairwise disjoint cell windows that cover every rectangle of `region` clipped to `map`.
/// Two windows are merged into their bounding box when they overlap, or when the box has no more
/// cells than the two together. Deterministic: the same rectangles in the same order give the
/// same windows. A rectangle covering the whole grid gives the single full window.
std::vector<CellWindow> disjoint_windows(const Costmap2D& map, const UpdateRegion& region);

/// Bounding box of cell windows (empty for none).
CellWindow bounding_window(const std::vector<CellWindow>& windows);

}  // namespace proxnav::costmap
