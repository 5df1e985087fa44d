// StaticLayer: the map_server map (walls, furniture) as the bottom layer of the layered costmap.
// Draws the whole map on the first update (or after set_map/reset), then only inside the window.
#pragma once

#include <string>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/layer.hpp"

namespace proxnav::costmap {

class StaticLayer : public Layer {
 public:
  struct Params {
    /// Nav2 `use_maximum`: combine with max instead of true overwrite.
    bool use_maximum = false;
  };

  /// `map` is the static grid. If its geometry differs from the master's, match_size resamples
  /// it onto the master grid (cell centre lookup; cells off the map become kNoInformation).
  StaticLayer(std::string name, Costmap2D map);
  StaticLayer(std::string name, Costmap2D map, Params params);

  std::string type() const override { return "static"; }
  void match_size(const Costmap2D& master) override;
  void update_bounds(const UpdateInput& input, UpdateRegion& region) override;
  void update_costs(Costmap2D& master, const CellWindow& window) override;
  /// Redraws the whole map on the next update.
  void reset() override { need_full_ = true; }
  const Costmap2D* own_grid() const override { return &map_; }

  /// The static grid (in the master's geometry once the layer is added to a LayeredCostmap).
  /// A cell is a static obstacle when map().cost(x, y) == kLethalObstacle.
  const Costmap2D& map() const { return map_; }
  /// Replaces the map (e.g. a new map from map_server); the next update redraws it all.
  void set_map(Costmap2D map);
  const Params& params() const { return params_; }

 private:
  Costmap2D map_;
  Params params_;
  bool need_full_ = true;
};

}  // namespace proxnav::costmap
