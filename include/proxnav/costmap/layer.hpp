// Layer: one plugin of the layered costmap (static, obstacle, people filter, inflation, social).
// Nav2's two-pass contract: add the changed areas (world metres), then write costs inside a window.
#pragma once

#include <string>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/costmap/observations.hpp"
#include "proxnav/costmap/update_region.hpp"

namespace proxnav::costmap {

class LayeredCostmap;

class Layer {
 public:
  explicit Layer(std::string name) : name_(std::move(name)) {}
  virtual ~Layer() = default;
  Layer(const Layer&) = delete;
  Layer& operator=(const Layer&) = delete;

  const std::string& name() const { return name_; }
  /// The layer's kind as used in configs ("static", "obstacle", "inflation", ...).
  virtual std::string type() const = 0;
  bool enabled() const { return enabled_; }
  void set_enabled(bool e) { enabled_ = e; }

  /// Called once when added to a LayeredCostmap (lets a layer find its siblings).
  virtual void on_initialize(const LayeredCostmap& parent) { parent_ = &parent; }
  /// Called when the master grid gets its geometry (and whenever it changes).
  virtual void match_size(const Costmap2D& /*master*/) {}
  /// Pass 1: add rectangles [m] to `region` covering every cell this layer will change, including
  /// where it drew last time (so nothing it drew earlier goes stale). Each changed area may be its
  /// own rectangle (Nav2 grows one box; proxnav keeps them apart, see UpdateRegion).
  virtual void update_bounds(const UpdateInput& input, UpdateRegion& region) = 0;
  /// Between the passes: work on the layer's own state only (never the master), e.g. drawing
  /// into its own grid. Called once per update, after every layer's update_bounds.
  virtual void prepare() {}
  /// True when update_bounds and prepare read only the input and write only this layer's own
  /// state (they add to the region they are given): the LayeredCostmap may then call
  /// update_bounds before the other layers' and run prepare on a helper thread beside them.
  virtual bool self_contained() const { return false; }
  /// Called on the owner's thread once the helper has begun prepare() (it may still run): a
  /// self-contained layer may take part of prepare's work here (its own state only).
  /// The layer's state once both have returned is the same with or without this call.
  virtual void assist() {}
  /// Pass 2: write this layer's costs into `master`, touching cells inside `window` only. Called
  /// once per disjoint window of the update, every layer in order for one window before the next.
  virtual void update_costs(Costmap2D& master, const CellWindow& window) = 0;
  /// Forgets dynamic state; the next update redraws everything the layer owns.
  virtual void reset() {}
  /// The layer's own grid, when it keeps one (used to render a single layer).
  virtual const Costmap2D* own_grid() const { return nullptr; }

 protected:
  const LayeredCostmap* parent() const { return parent_; }

 private:
  std::string name_;
  bool enabled_ = true;
  const LayeredCostmap* parent_ = nullptr;
};

}  // namespace proxnav::costmap
