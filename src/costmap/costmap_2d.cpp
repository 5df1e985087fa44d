#include "proxnav/costmap/costmap_2d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "number_text.hpp"

namespace proxnav::costmap {

namespace {
// A cell coordinate (floor of grid units) clipped to [0, hi] before the cast: far rectangles
// give +-inf or values past int's range, whose conversion would be undefined; NaN gives 0.
int clip_cell(double v, int hi) {
  if (!(v > 0.0)) return 0;
  return v >= hi ? hi : static_cast<int>(v);
}
}  // namespace

std::string validate_geometry(int size_x, int size_y, double resolution, double origin_x, double origin_y) {
  using detail::number_text;
  if (size_x < 0) return "size_x must be >= 0 cells, got " + std::to_string(size_x);
  if (size_y < 0) return "size_y must be >= 0 cells, got " + std::to_string(size_y);
  // !(r > 0) also refuses NaN; a negative resolution would mirror the map.
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    return "resolution must be a finite number > 0 m/cell, got " + number_text(resolution);
  if (!std::isfinite(origin_x)) return "origin_x must be a finite number [m], got " + number_text(origin_x);
  if (!std::isfinite(origin_y)) return "origin_y must be a finite number [m], got " + number_text(origin_y);
  return "";
}

void Bounds::expand(double x, double y) {
  min_x = std::min(min_x, x);
  min_y = std::min(min_y, y);
  max_x = std::max(max_x, x);
  max_y = std::max(max_y, y);
}

void Bounds::expand(const Bounds& o) {
  if (o.empty()) return;
  expand(o.min_x, o.min_y);
  expand(o.max_x, o.max_y);
}

void Bounds::expand_disc(double x, double y, double r) {
  expand(x - r, y - r);
  expand(x + r, y + r);
}

Costmap2D::Costmap2D(int size_x, int size_y, double resolution, double origin_x, double origin_y,
                     std::uint8_t default_value)
    : size_x_(size_x),
      size_y_(size_y),
      resolution_(resolution),
      origin_x_(origin_x),
      origin_y_(origin_y),
      default_value_(default_value) {
  if (const std::string why = validate_geometry(size_x, size_y, resolution, origin_x, origin_y); !why.empty())
    throw std::invalid_argument("Costmap2D: " + why);
  data_.assign(static_cast<std::size_t>(size_x_) * static_cast<std::size_t>(size_y_), default_value);
}

std::optional<std::uint8_t> Costmap2D::cost_at(double wx, double wy) const {
  const auto c = world_to_map(wx, wy);
  if (!c) return std::nullopt;
  return cost(c->x, c->y);
}

std::optional<Cell> Costmap2D::world_to_map(double wx, double wy) const {
  if (!std::isfinite(wx) || !std::isfinite(wy)) return std::nullopt;
  const double fx = std::floor((wx - origin_x_) / resolution_);
  const double fy = std::floor((wy - origin_y_) / resolution_);
  // Written so that NaN fails too (the geometry is finite, so it cannot arise here; the cast
  // below is only reached for a value inside the grid).
  if (!(fx >= 0 && fy >= 0 && fx < size_x_ && fy < size_y_)) return std::nullopt;
  return Cell{static_cast<int>(fx), static_cast<int>(fy)};
}

Cell Costmap2D::world_to_map_clamped(double wx, double wy) const {
  const double fx = std::floor((wx - origin_x_) / resolution_);
  const double fy = std::floor((wy - origin_y_) / resolution_);
  return {clip_cell(fx, std::max(0, size_x_ - 1)), clip_cell(fy, std::max(0, size_y_ - 1))};
}

geometry::Vec2 Costmap2D::map_to_world(int mx, int my) const {
  return {origin_x_ + (mx + 0.5) * resolution_, origin_y_ + (my + 0.5) * resolution_};
}

CellWindow Costmap2D::window_for(const Bounds& b) const {
  if (b.empty() || size_x_ == 0 || size_y_ == 0) return {};
  const double x0 = std::floor((b.min_x - origin_x_) / resolution_);
  const double y0 = std::floor((b.min_y - origin_y_) / resolution_);
  const double x1 = std::floor((b.max_x - origin_x_) / resolution_) + 1;
  const double y1 = std::floor((b.max_y - origin_y_) / resolution_) + 1;
  return {clip_cell(x0, size_x_), clip_cell(y0, size_y_), clip_cell(x1, size_x_), clip_cell(y1, size_y_)};
}

CellWindow Costmap2D::clip(const CellWindow& w) const {
  const CellWindow c{std::max(0, w.min_x), std::max(0, w.min_y), std::min(size_x_, w.max_x),
                     std::min(size_y_, w.max_y)};
  return c.empty() ? CellWindow{} : c;
}

void Costmap2D::reset(std::uint8_t v) { std::fill(data_.begin(), data_.end(), v); }

void Costmap2D::reset(const CellWindow& window, std::uint8_t v) {
  const CellWindow w = clip(window);
  for (int y = w.min_y; y < w.max_y; ++y) {
    auto* row = data_.data() + index(0, y);
    std::fill(row + w.min_x, row + w.max_x, v);
  }
}

bool Costmap2D::same_geometry(const Costmap2D& o) const {
  return size_x_ == o.size_x_ && size_y_ == o.size_y_ && resolution_ == o.resolution_ &&
         origin_x_ == o.origin_x_ && origin_y_ == o.origin_y_;
}

}  // namespace proxnav::costmap
