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
/// radius, 0 beyond. For any input the result stays in that range: the formula's value is
/// clamped to [0, 252] before the cast (a negative k gives 252, a NaN argument 0).
std::uint8_t inflation_cost(double distance_m, double inscribed_radius_m, double inflation_radius_m,
                            double cost_scaling_factor);

/// Largest inflation_radius an InflationLayer accepts [m] (the costmap YAML's limit too).
inline constexpr double kMaxInflationRadius = 100.0;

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
  /// Throws std::invalid_argument ("InflationLayer: " + validate(params)) for unusable params.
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
  /// Changes the parameters; the next update re-inflates the whole map. Throws
  /// std::invalid_argument like the constructor (the parameters then stay as they were).
  void set_params(const Params& p);
  /// Inflation radius in cells at the current resolution (window growth): Nav2's
  /// ceil(inflation_radius / resolution), but at most the grid's diagonal in cells (no cost
  /// farther away falls on the grid, so the costs are the same; the kernel, one entry per
  /// squared cell distance, stays near the grid's own size: 100 m at 1 mm per cell would be
  /// 10^10 entries) and at most 46340 (its square fits an int).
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

/// Why inflation parameters are unusable, or "" when they are usable: inflation_radius a finite
/// number in [0, kMaxInflationRadius] m, cost_scaling_factor and inscribed_radius finite and >= 0
/// (Nav2 refuses a negative value for every double parameter of its inflation layer; a negative
/// factor would make costs grow with distance). E.g. "cost_scaling_factor must be a finite
/// number >= 0 [1/m], got -3".
std::string validate(const InflationLayer::Params& p);

}  // namespace proxnav::costmap
