#include "proxnav/navigation/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace proxnav::navigation {

CostTable::CostTable(const CostModel& model) {
  for (int c = 0; c < 256; ++c) {
    const auto v = static_cast<std::uint8_t>(c);
    per_metre[static_cast<std::size_t>(c)] = model.per_metre(v);
    traversable[static_cast<std::size_t>(c)] = model.traversable(v);
  }
}

namespace {

// The cost of each touched cell: a CostModel computes it, TableCosts looks it up (same interface).
struct TableCosts {
  const CostTable& table;
  bool traversable(std::uint8_t c) const { return table.traversable[c]; }
  double per_metre(std::uint8_t c) const { return table.per_metre[c]; }
};

template <class Costs>
void add_cell(SegmentCost& out, const costmap::Costmap2D& map, int mx, int my, double len_m,
              const Costs& model) {
  if (!map.contains(mx, my)) {
    out.blocked = true;
    out.max_cost = costmap::kNoInformation;
    return;
  }
  const std::uint8_t c = map.cost(mx, my);
  out.max_cost = std::max(out.max_cost, c);
  if (!model.traversable(c)) out.blocked = true;
  else out.cost += len_m * model.per_metre(c);
}

template <class Costs>
SegmentCost traverse(const costmap::Costmap2D& map, const geometry::Vec2& a, const geometry::Vec2& b,
                     const Costs& model) {
  SegmentCost out;
  const double res = map.resolution();
  // Continuous grid coordinates (cell units).
  const double rax = (a.x() - map.origin_x()) / res, ray = (a.y() - map.origin_y()) / res;
  const double rbx = (b.x() - map.origin_x()) / res, rby = (b.y() - map.origin_y()) / res;
  // A point exactly on a cell boundary belongs to the cell the segment moves into (start) or
  // comes from (end): nudge both ends inward by a negligible fraction.
  constexpr double kNudge = 1e-9;
  const double ax = rax + kNudge * (rbx - rax), ay = ray + kNudge * (rby - ray);
  const double bx = rbx - kNudge * (rbx - rax), by = rby - kNudge * (rby - ray);
  int mx = static_cast<int>(std::floor(ax)), my = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx)), ey = static_cast<int>(std::floor(by));
  const double dx = rbx - rax, dy = rby - ray;
  const double length_m = (b - a).norm();
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
  const int step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double t_delta_x = step_x != 0 ? 1.0 / std::abs(dx) : kInf;
  const double t_delta_y = step_y != 0 ? 1.0 / std::abs(dy) : kInf;
  // Boundary crossings use the exact segment; only the cell indices come from the nudged ends.
  double t_max_x = step_x > 0 ? (mx + 1 - rax) * t_delta_x : (step_x < 0 ? (rax - mx) * t_delta_x : kInf);
  double t_max_y = step_y > 0 ? (my + 1 - ray) * t_delta_y : (step_y < 0 ? (ray - my) * t_delta_y : kInf);
  double t = 0.0;
  // At most |ex-mx| + |ey-my| + 1 cells; the bound guards against rounding loops.
  const int max_cells = std::abs(ex - mx) + std::abs(ey - my) + 2;
  constexpr double kCornerEps = 1e-9;
  for (int n = 0; n < max_cells; ++n) {
    const double t_next = std::min({t_max_x, t_max_y, 1.0});
    add_cell(out, map, mx, my, (t_next - t) * length_m, model);
    if (t_next >= 1.0 || (mx == ex && my == ey)) break;
    t = t_next;
    // Passing exactly through a corner touches the two side cells at a single point only:
    // step diagonally without charging them.
    if (std::abs(t_max_x - t_max_y) < kCornerEps) {
      // ... but a blocked side cell still blocks the corner (as A* forbids corner cutting).
      for (const auto& [sx, sy] : {std::pair{mx + step_x, my}, std::pair{mx, my + step_y}}) {
        if (!map.contains(sx, sy) || !model.traversable(map.cost(sx, sy))) out.blocked = true;
      }
      mx += step_x;
      my += step_y;
      t_max_x += t_delta_x;
      t_max_y += t_delta_y;
    } else if (t_max_x < t_max_y) {
      mx += step_x;
      t_max_x += t_delta_x;
    } else {
      my += step_y;
      t_max_y += t_delta_y;
    }
  }
  return out;
}

}  // namespace

SegmentCost segment_cost(const costmap::Costmap2D& map, const geometry::Vec2& a,
                         const geometry::Vec2& b, const CostModel& model) {
  return traverse(map, a, b, model);
}

SegmentCost segment_cost(const costmap::Costmap2D& map, const geometry::Vec2& a,
                         const geometry::Vec2& b, const CostTable& table) {
  return traverse(map, a, b, TableCosts{table});
}

SegmentCost path_cost(const costmap::Costmap2D& map, const Path& path, const CostModel& model) {
  SegmentCost out;
  if (path.poses.size() == 1) {
    const auto c = map.world_to_map(path.poses[0].x, path.poses[0].y);
    if (!c) return {true, costmap::kNoInformation, 0.0};
    add_cell(out, map, c->x, c->y, 0.0, model);
    return out;
  }
  for (std::size_t i = 1; i < path.poses.size(); ++i) {
    const auto s = segment_cost(map, path.poses[i - 1].position(), path.poses[i].position(), model);
    out.blocked = out.blocked || s.blocked;
    out.max_cost = std::max(out.max_cost, s.max_cost);
    out.cost += s.cost;
  }
  return out;
}

}  // namespace proxnav::navigation
