#include "proxnav/costmap/layered_costmap.hpp"

#include <utility>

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
  Layer* side = nullptr;  // the layer whose prepare() is offered to the helper
  if (helper_ != nullptr) {
    for (const auto& l : layers_) {
      if (l->enabled() && l->self_contained()) {
        side = l.get();
        break;
      }
    }
  }
  auto side_task = [&] { side->prepare(); };
  // Joins the helper on every way out (an exception in this thread included).
  struct Join {
    common::HelperThread* helper = nullptr;
    Layer* side = nullptr;
    // Completes the side layer's drawing: shared with the helper when it has begun, all here
    // when it has not (the task is withdrawn). No-op once done.
    void finish() {
      if (helper == nullptr) return;
      common::HelperThread* h = std::exchange(helper, nullptr);
      if (h->try_cancel()) {
        side->prepare();
      } else {
        side->assist();
        h->wait();
      }
    }
    ~Join() {  // only reached while unwinding: the normal path finishes explicitly
      if (helper == nullptr) return;
      try {
        if (!helper->try_cancel()) helper->wait();
      } catch (...) {
      }
    }
  } join;
  if (side != nullptr) {
    // A self-contained layer's bounds depend on the input only, so they can come first; they
    // are cheap. Its prepare() (the drawing) then runs on the helper beside the other layers.
    side_region_.clear();
    side->update_bounds(input, side_region_);
    helper_->start(side_task);
    join.helper = helper_;
    join.side = side;
  }
  for (const auto& l : layers_) {
    if (!l->enabled()) continue;
    if (l.get() == side) {
      region_.append(side_region_);  // in its place in the layer order, as without a helper
    } else {
      l->update_bounds(input, region_);
    }
  }
  for (const auto& l : layers_) {
    if (l->enabled() && l.get() != side) l->prepare();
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
      if (!l->enabled()) continue;
      if (l.get() == side) join.finish();  // its drawing is done before it writes the master
      l->update_costs(master_, w);
    }
  }
  join.finish();  // when no window reached the layer, its own grid is still drawn
}

void LayeredCostmap::reset() {
  for (const auto& l : layers_) l->reset();
  master_.reset(master_.default_value());
  full_update_pending_ = true;
}

const Layer* LayeredCostmap::find(std::string_view name) const {
  for (const auto& l : layers_) {
    if (l->name() == name) return l.get();
  }
  return nullptr;
}

}  // namespace proxnav::costmap
