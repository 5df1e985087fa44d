// Test-only layers for the costmap tests: a PaintLayer whose grid the test changes directly.
// It reports the changed cells as its bounds, like a real layer would.
#pragma once

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/layer.hpp"

namespace proxnav::costmap::testing_layers {

/// Adds a small square around every cell where `now` differs from `before` (same geometry).
inline void add_changed_cells(const Costmap2D& before, const Costmap2D& now, UpdateRegion& region) {
  for (int y = 0; y < now.size_y(); ++y)
    for (int x = 0; x < now.size_x(); ++x)
      if (now.cost(x, y) != before.cost(x, y)) {
        const auto c = now.map_to_world(x, y);
        region.add_disc(c.x(), c.y(), 0.49 * now.resolution());
      }
}

class PaintLayer : public Layer {
 public:
  PaintLayer(std::string name, Costmap2D grid, CombineMode mode = CombineMode::kMax)
      : Layer(std::move(name)), grid_(std::move(grid)), mode_(mode) {}
  std::string type() const override { return "paint"; }
  /// Replaces the grid; the cells that differ become the next update's bounds.
  void paint(const Costmap2D& g) {
    add_changed_cells(grid_, g, dirty_);
    grid_ = g;
  }
  void update_bounds(const UpdateInput&, UpdateRegion& r) override {
    for (const Bounds& b : dirty_.rects()) r.add(b);
    dirty_.clear();
  }
  void update_costs(Costmap2D& master, const CellWindow& w) override { combine(master, grid_, w, mode_); }
  const Costmap2D* own_grid() const override { return &grid_; }

 private:
  Costmap2D grid_;
  CombineMode mode_;
  UpdateRegion dirty_;
};

}  // namespace proxnav::costmap::testing_layers
