// Costmap2D: a row-major grid of Nav2 cost values with its world geometry.
// Cell (mx, my) has its centre at origin + (m + 0.5) * resolution; world lookups are
// bounds-checked (cost_at), cell accessors take contains() as a precondition.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::costmap {

/// Integer cell index.
struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell&) const = default;
};

/// Half-open cell window [min_x, max_x) x [min_y, max_y); empty when min >= max.
struct CellWindow {
  int min_x = 0;
  int min_y = 0;
  int max_x = 0;
  int max_y = 0;
  bool empty() const { return min_x >= max_x || min_y >= max_y; }
  long area() const { return empty() ? 0 : static_cast<long>(max_x - min_x) * (max_y - min_y); }
  bool operator==(const CellWindow&) const = default;
};

/// Axis-aligned world rectangle [m] that layers grow in updateBounds. Starts empty.
struct Bounds {
  double min_x = 1e300;
  double min_y = 1e300;
  double max_x = -1e300;
  double max_y = -1e300;
  /// Also empty when a coordinate is NaN (it covers no cell).
  bool empty() const { return !(min_x <= max_x) || !(min_y <= max_y); }
  void expand(double x, double y);
  void expand(const Bounds& other);
  /// Grows to include the square of half-width r around (x, y).
  void expand_disc(double x, double y, double r);
};

/// Why a grid geometry is unusable, or "" when it is usable: sizes >= 0 [cells], resolution a
/// finite number > 0 [m/cell], origin finite [m]. E.g. "resolution must be a finite number > 0
/// m/cell, got 0".
std::string validate_geometry(int size_x, int size_y, double resolution, double origin_x, double origin_y);

class Costmap2D {
 public:
  /// An empty grid (0 x 0 cells at 0.05 m/cell).
  Costmap2D() = default;
  /// size in cells, resolution [m/cell], origin [m] = world position of cell (0,0)'s outer corner.
  /// Throws std::invalid_argument ("Costmap2D: " + validate_geometry(...)) for an unusable
  /// geometry, before allocating.
  Costmap2D(int size_x, int size_y, double resolution, double origin_x, double origin_y,
            std::uint8_t default_value = kFreeSpace);

  int size_x() const { return size_x_; }
  int size_y() const { return size_y_; }
  double resolution() const { return resolution_; }
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  std::uint8_t default_value() const { return default_value_; }
  double size_x_m() const { return size_x_ * resolution_; }
  double size_y_m() const { return size_y_ * resolution_; }

  bool contains(int mx, int my) const { return mx >= 0 && my >= 0 && mx < size_x_ && my < size_y_; }
  std::size_t index(int mx, int my) const { return static_cast<std::size_t>(my) * size_x_ + mx; }

  /// Cost of a cell; precondition contains(mx, my).
  std::uint8_t cost(int mx, int my) const { return data_[index(mx, my)]; }
  void set_cost(int mx, int my, std::uint8_t c) { data_[index(mx, my)] = c; }
  /// Cost at a world point, or nullopt off the map.
  std::optional<std::uint8_t> cost_at(double wx, double wy) const;

  /// World [m] to cell; nullopt when the point is off the map (or not finite).
  std::optional<Cell> world_to_map(double wx, double wy) const;
  /// World to cell, clamped to the grid (for window computations); a NaN coordinate gives 0.
  Cell world_to_map_clamped(double wx, double wy) const;
  /// World position of a cell's centre [m].
  geometry::Vec2 map_to_world(int mx, int my) const;
  /// Cell window covering a world rectangle, clipped to the grid (empty for an empty or NaN
  /// rectangle).
  CellWindow window_for(const Bounds& b) const;
  CellWindow full_window() const { return {0, 0, size_x_, size_y_}; }
  /// The part of a window that lies on the grid (empty when none does).
  CellWindow clip(const CellWindow& w) const;

  /// Sets every cell to v.
  void reset(std::uint8_t v);
  /// Sets the cells of a window to v; the window is clipped to the grid first (clip(w)), so cells
  /// off the grid are ignored.
  void reset(const CellWindow& w, std::uint8_t v);
  /// Same size, resolution and origin.
  bool same_geometry(const Costmap2D& o) const;

  std::vector<std::uint8_t>& data() { return data_; }
  const std::vector<std::uint8_t>& data() const { return data_; }

 private:
  int size_x_ = 0;
  int size_y_ = 0;
  double resolution_ = 0.05;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::uint8_t default_value_ = kFreeSpace;
  std::vector<std::uint8_t> data_;
};

}  // namespace proxnav::costmap
