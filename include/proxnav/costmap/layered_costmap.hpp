// LayeredCostmap: the master grid and the ordered layers that write into it.
// Each update collects every layer's changed areas, then resets and redraws each disjoint window.
#pragma once

#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "proxnav/common/helper_thread.hpp"
#include "proxnav/costmap/layer.hpp"

namespace proxnav::costmap {

class LayeredCostmap {
 public:
  /// `geometry` gives the master's size, resolution, origin and default value.
  explicit LayeredCostmap(Costmap2D geometry);

  /// Appends a layer (order = call order); calls on_initialize and match_size.
  Layer& add_layer(std::unique_ptr<Layer> layer);
  /// Runs both passes of every enabled layer. The first call (and the call after reset())
  /// covers the whole map.
  void update(const UpdateInput& input);
  /// With a helper thread, update() runs the first self-contained layer's update_bounds first
  /// (cheap, here) and offers its prepare (the social layer's drawing) to the helper while this
  /// thread runs the other layers; its rectangles still join the region at its place in the
  /// order, so the master is the same. When this thread reaches that layer, it shares the
  /// drawing (assist) or, if the helper has not begun, withdraws the task and draws it all
  /// itself: a helper without a core never holds the update up.
  /// nullptr: everything on the calling thread. The helper must outlive its use here.
  void set_helper(common::HelperThread* helper) { helper_ = helper; }
  /// Resets every layer and forces the next update to redraw the whole map.
  void reset();

  const Costmap2D& master() const { return master_; }
  /// Bounding box of the windows (cells) written by the last update.
  const CellWindow& last_window() const { return last_window_; }
  /// The disjoint windows written by the last update, in the order they were drawn.
  const std::vector<CellWindow>& last_windows() const { return last_windows_; }
  /// The layers in order, as `const Layer*` (a const costmap hands out no layer to change).
  class ConstLayers {
   public:
    using Base = std::vector<std::unique_ptr<Layer>>::const_iterator;
    class iterator {
     public:
      explicit iterator(Base it) : it_(it) {}
      const Layer* operator*() const { return it_->get(); }
      iterator& operator++() {
        ++it_;
        return *this;
      }
      bool operator==(const iterator& o) const { return it_ == o.it_; }

     private:
      Base it_;
    };
    explicit ConstLayers(const std::vector<std::unique_ptr<Layer>>& v) : v_(v) {}
    iterator begin() const { return iterator(v_.begin()); }
    iterator end() const { return iterator(v_.end()); }
    std::size_t size() const { return v_.size(); }

   private:
    const std::vector<std::unique_ptr<Layer>>& v_;
  };
  ConstLayers layers() const { return ConstLayers(layers_); }
  /// Layer by name, or nullptr.
  Layer* find(std::string_view name) { return const_cast<Layer*>(std::as_const(*this).find(name)); }
  const Layer* find(std::string_view name) const;
  /// First layer of dynamic type T (by name when given), or nullptr.
  template <class T>
  T* find_as(std::string_view name = {}) {
    return const_cast<T*>(std::as_const(*this).template find_as<T>(name));
  }
  template <class T>
  const T* find_as(std::string_view name = {}) const {
    for (const auto& l : layers_) {
      if (!name.empty() && l->name() != name) continue;
      if (const auto* t = dynamic_cast<const T*>(l.get())) return t;
    }
    return nullptr;
  }

 private:
  Costmap2D master_;
  std::vector<std::unique_ptr<Layer>> layers_;
  UpdateRegion region_;
  std::vector<CellWindow> last_windows_;
  CellWindow last_window_;
  bool full_update_pending_ = true;
  common::HelperThread* helper_ = nullptr;
  UpdateRegion side_region_;  // the helper's layer's rectangles of this update
};

}  // namespace proxnav::costmap
