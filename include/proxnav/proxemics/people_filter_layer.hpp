// PeopleFilterLayer (type "people_filter"): removes obstacle marks of tracked people from the master.
// Runs after the obstacle layer, before inflation, so people are not inflated like walls.
#pragma once

#include <string>
#include <vector>

#include "proxnav/costmap/layer.hpp"

namespace proxnav::proxemics {

/// Within filter_radius of each person, every master cell is restored to the static layer's value
/// (the first enabled sibling of type "static"), or to free space when there is none. A wall next
/// to a person therefore stays; only what the obstacle layer added disappears.
class PeopleFilterLayer : public costmap::Layer {
 public:
  struct Params {
    double filter_radius = 0.45;  ///< [m], around each person's centre
  };

  PeopleFilterLayer(std::string name, Params params);

  std::string type() const override { return "people_filter"; }
  void update_bounds(const costmap::UpdateInput& input, costmap::UpdateRegion& region) override;
  void update_costs(costmap::Costmap2D& master, const costmap::CellWindow& window) override;
  void reset() override;
  const Params& params() const { return params_; }

 private:
  Params params_;
  std::vector<geometry::Vec2> people_;  ///< positions of this update
  std::vector<geometry::Vec2> last_;    ///< positions of the previous update
};

}  // namespace proxnav::proxemics
