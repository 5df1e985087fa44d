// InflationLayer: Nav2 inflation of lethal cells with the exact Euclidean distance transform.
// Incremental: only the update window is recomputed, and the result equals a full recomputation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "proxnav/costmap/layer.hpp"

namespace proxnav::costmap {

/// Nav2's cost for a cell at `distance_m` from the nearest lethal cell:
/// 254 at 0, 253 for d <= inscribed, (uint8)(252 * exp(-k (d - inscribed))) for d <= inflation
/// radius, 0 beyond.
std::uint8_t inflation_cost(double distance_m, double inscribed_radius_m, double inflation_radius_m,
                            double cost_scaling_factor);

class InflationLayer : public Layer {
 public:
  /// Nav2 parameter names; inscribed_radius is the robot radius (Nav2 takes it from the footprint).
  struct Params {
    double inflation_radius = 0.55;    ///< [m]
    double cost_scaling_factor = 3.0;  ///< [1/m]
    double inscribed_radius = 0.22;    ///< [m]
    bool inflate_unknown = false;      ///< inflation costs may overwrite unknown master cells
    bool inflate_around_unknown = false;  ///< unknown master cells are sources like lethal ones
  };

  explicit InflationLayer(std::string name);
  InflationLayer(std::string name, Params params);

  std::string type() const override { return "inflation"; }
  void match_size(const Costmap2D& master) override;
  /// Grows the incoming window (the lower layers' changes) by the inflation radius; the whole
  /// map after construction, match_size, reset or set_params.
  void update_bounds(const UpdateInput& input, UpdateRegion& region) override;
  /// Reads the lethal cells the lower layers left in `master` inside `window` (clipped to the
  /// grid), recomputes the inflation inside `window` only (sources from window + radius) and
  /// writes it with max.
  void update_costs(Costmap2D& master, const CellWindow& window) override;
  void reset() override { need_full_ = true; }
  /// Inflation costs alone (0 where nothing is inflated).
  const Costmap2D* own_grid() const override { return &grid_; }

  const Params& params() const { return params_; }
  /// Changes the parameters; the next update re-inflates the whole map.
  void set_params(const Params& p);
  /// Inflation radius in cells at the current resolution (window growth).
  int cell_inflation_radius() const { return cell_radius_; }

 private:
  void rebuild_table();

  Params params_;
  Costmap2D grid_;
  std::vector<std::uint8_t> sources_;      ///< 1 where the lower layers left a source (lethal)
  std::vector<std::uint8_t> cost_by_sq_;   ///< cost indexed by squared distance in cells
  std::vector<int> col_dist_;              ///< scratch: vertical distance to nearest source
  std::vector<int> sq_dist_;               ///< scratch: squared distance in cells
  std::vector<int> env_v_;                 ///< scratch: lower envelope (Felzenszwalb) positions
  std::vector<double> env_z_;              ///< scratch: lower envelope boundaries
  std::vector<int> row_f_;                 ///< scratch: one row of squared column distances
  int cell_radius_ = 0;
  int max_sq_ = 0;  ///< largest squared cell distance that still gets a cost
  /// Exact distance transform of the sources into grid_ over window w (reads sources_).
  void recompute(const Costmap2D& master, const CellWindow& w);
  bool need_full_ = true;
};

}  // namespace proxnav::costmap
