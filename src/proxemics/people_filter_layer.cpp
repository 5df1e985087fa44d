#include "proxnav/proxemics/people_filter_layer.hpp"

#include <algorithm>
#include <cmath>

#include "proxnav/costmap/layered_costmap.hpp"

namespace proxnav::proxemics {

PeopleFilterLayer::PeopleFilterLayer(std::string name, Params params)
    : costmap::Layer(std::move(name)), params_(params) {}

void PeopleFilterLayer::reset() {
  people_.clear();
  last_.clear();
}

void PeopleFilterLayer::update_bounds(const costmap::UpdateInput& input, costmap::UpdateRegion& region) {
  std::swap(last_, people_);
  people_.clear();
  const double r = std::max(0.0, params_.filter_radius);
  for (const auto& p : input.people) {
    people_.push_back(p.pose.position());
    region.add_disc(p.pose.x, p.pose.y, r);
  }
  for (const auto& q : last_) region.add_disc(q.x(), q.y(), r);
}

void PeopleFilterLayer::update_costs(costmap::Costmap2D& master, const costmap::CellWindow& window) {
  // The static sibling (by type, so this layer does not depend on its class): its own grid holds
  // the map, which must never be cleared.
  const costmap::Costmap2D* stat = nullptr;
  if (const auto* lc = parent()) {
    for (const auto& l : lc->layers()) {
      if (l == this) break;  // only layers that ran before this one
      if (l->enabled() && l->type() == "static" && l->own_grid() &&
          l->own_grid()->same_geometry(master)) {
        stat = l->own_grid();
        break;
      }
    }
  }
  const double r = std::max(0.0, params_.filter_radius);
  const double r2 = r * r;
  const double res = master.resolution();
  for (const auto& p : people_) {
    costmap::Bounds b;
    b.expand_disc(p.x(), p.y(), r);
    costmap::CellWindow w = master.window_for(b);
    w.min_x = std::max(w.min_x, window.min_x);
    w.min_y = std::max(w.min_y, window.min_y);
    w.max_x = std::min(w.max_x, window.max_x);
    w.max_y = std::min(w.max_y, window.max_y);
    for (int my = w.min_y; my < w.max_y; ++my) {
      const double dy = master.origin_y() + (my + 0.5) * res - p.y();
      for (int mx = w.min_x; mx < w.max_x; ++mx) {
        const double dx = master.origin_x() + (mx + 0.5) * res - p.x();
        if (dx * dx + dy * dy > r2) continue;
        master.set_cost(mx, my, stat ? stat->cost(mx, my) : costmap::kFreeSpace);
      }
    }
  }
}

}  // namespace proxnav::proxemics
