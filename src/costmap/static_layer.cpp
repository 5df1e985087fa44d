#include "proxnav/costmap/static_layer.hpp"

namespace proxnav::costmap {

StaticLayer::StaticLayer(std::string name, Costmap2D map) : StaticLayer(std::move(name), std::move(map), Params{}) {}

StaticLayer::StaticLayer(std::string name, Costmap2D map, Params params)
    : Layer(std::move(name)), map_(std::move(map)), params_(params) {}

void StaticLayer::match_size(const Costmap2D& master) {
  need_full_ = true;
  if (map_.same_geometry(master)) return;
  // Resample by cell centre: each master cell takes the static cell under its centre.
  Costmap2D resampled(master.size_x(), master.size_y(), master.resolution(), master.origin_x(),
                      master.origin_y(), kNoInformation);
  for (int y = 0; y < master.size_y(); ++y) {
    for (int x = 0; x < master.size_x(); ++x) {
      const geometry::Vec2 c = master.map_to_world(x, y);
      if (auto v = map_.cost_at(c.x(), c.y())) resampled.set_cost(x, y, *v);
    }
  }
  map_ = std::move(resampled);
}

void StaticLayer::set_map(Costmap2D map) {
  const Costmap2D geometry_of_master = map_;  // keep the master geometry we were matched to
  map_ = std::move(map);
  if (geometry_of_master.size_x() > 0 && !map_.same_geometry(geometry_of_master)) {
    match_size(geometry_of_master);
  }
  need_full_ = true;
}

void StaticLayer::update_bounds(const UpdateInput& /*input*/, UpdateRegion& region) {
  if (need_full_) region.add_grid(map_);
}

void StaticLayer::update_costs(Costmap2D& master, const CellWindow& window) {
  need_full_ = false;
  if (!map_.same_geometry(master)) return;  // match_size was not called: nothing sensible to draw
  combine(master, map_, window, params_.use_maximum ? CombineMode::kMax : CombineMode::kTrueOverwrite);
}

}  // namespace proxnav::costmap
