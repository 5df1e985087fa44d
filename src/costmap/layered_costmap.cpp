#include "proxnav/costmap/layered_costmap.hpp"

namespace proxnav::costmap {

LayeredCostmap::LayeredCostmap(Costmap2D geometry) : master_(std::move(geometry)) {}

Layer& LayeredCostmap::add_layer(std::unique_ptr<Layer> layer) {
  layers_.push_back(std::move(layer));
  Layer& l = *layers_.back();
  l.on_initialize(*this);
  l.match_size(master_);
  full_update_pending_ = true;
  return l;
}

void LayeredCostmap::update(const UpdateInput& input) {
  region_.clear();
  for (const auto& l : layers_) {
    if (l->enabled()) l->update_bounds(input, region_);
  }
  if (full_update_pending_) {
    last_windows_.assign(1, master_.full_window());
    full_update_pending_ = false;
  } else {
    last_windows_ = disjoint_windows(master_, region_);
  }
  last_window_ = bounding_window(last_windows_);
  for (const CellWindow& w : last_windows_) {
    if (w.empty()) continue;
    master_.reset(w, master_.default_value());
    for (const auto& l : layers_) {
      if (l->enabled()) l->update_costs(master_, w);
    }
  }
}

void LayeredCostmap::reset() {
  for (const auto& l : layers_) l->reset();
  master_.reset(master_.default_value());
  full_update_pending_ = true;
}

Layer* LayeredCostmap::find(std::string_view name) const {
  for (const auto& l : layers_) {
    if (l->name() == name) return l.get();
  }
  return nullptr;
}

}  // namespace proxnav::costmap
