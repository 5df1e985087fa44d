// ObstacleLayer: marks laser end points as lethal and clears the cells along each beam.
// Nav2 semantics: marks persist in the layer's own grid until a later beam passes through them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/layer.hpp"

namespace proxnav::costmap {

class ObstacleLayer : public Layer {
 public:
  /// Nav2 parameter names (obstacle_layer and its observation source).
  struct Params {
    double obstacle_max_range = 5.5;   ///< [m] a return farther than this is not marked
    double obstacle_min_range = 0.0;   ///< [m] a return nearer than this is not marked
    double raytrace_max_range = 6.0;   ///< [m] beams clear free space up to this range
    double raytrace_min_range = 0.0;   ///< [m] clearing starts this far from the sensor
    CombineMode combination_method = CombineMode::kMax;
    bool footprint_clearing_enabled = true;  ///< clear the robot's own disc each update
    double robot_radius = 0.22;              ///< [m] footprint disc for footprint clearing
    bool track_unknown_space = false;        ///< own grid starts unknown (255) instead of free
  };

  explicit ObstacleLayer(std::string name);
  ObstacleLayer(std::string name, Params params);

  std::string type() const override { return "obstacle"; }
  void match_size(const Costmap2D& master) override;
  /// Raytraces every scan in input.scans: first clears all beams, then marks all end points
  /// (so one beam never erases another beam's mark of the same update). Adds every cell whose
  /// value changed to `region` (the footprint's cells too when footprint clearing is on), except
  /// cells a static layer below already makes lethal when this layer combines by maximum: the
  /// master cannot change there, so such cells are not marked either (unlike Nav2, the walls of
  /// the map do not reappear in this layer's own grid; the master is the same).
  void update_bounds(const UpdateInput& input, UpdateRegion& region) override;
  void update_costs(Costmap2D& master, const CellWindow& window) override;
  /// Forgets all marks.
  void reset() override;
  const Costmap2D* own_grid() const override { return &grid_; }

  const Params& params() const { return params_; }
  /// The static layer grid whose lethal cells hide this layer's changes, or nullptr (see
  /// update_bounds).
  const Costmap2D* lethal_mask() const;
  void set_params(const Params& p) { params_ = p; }

 private:
  Params params_;
  Costmap2D grid_;
  bool need_full_ = true;
  // Clearing skips tiles that hold no mark: a beam steps over 64x64-cell tiles, inside a marked
  // one over its 8x8-cell tiles, and walks cells only inside a marked 8x8 tile.
  struct MarkTiles {
    int cells = 8;       // tile side [cells]
    int nx = 0, ny = 0;  // tiles across the grid
    std::vector<std::uint16_t> marks;  // per tile: its cells that are not free space
    std::uint16_t& at(int x, int y) { return marks[static_cast<std::size_t>(y / cells) * nx + x / cells]; }
  };
  MarkTiles tiles_[2] = {{8, 0, 0, {}}, {64, 0, 0, {}}};
  void set_cell(int x, int y, std::uint8_t value);
  void recount_tiles();
  // Per marked 64x64 tile, the world box around its marked 8x8 tiles (one cell wider on every
  // side): a beam that meets none of them crosses no mark, and its clearing is skipped.
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<Box> mark_boxes_;
  void collect_mark_boxes();
  // Beam directions relative to the sensor, (cos, sin) of angle_min + i * increment, cached for
  // the scan geometry last seen: each scan then costs one sincos (its yaw), not one per beam.
  std::vector<geometry::Vec2> beam_dirs_;
  double beam_min_ = 0.0, beam_inc_ = 0.0;
  const std::vector<geometry::Vec2>& beam_dirs(const LaserScan& scan);
};

}  // namespace proxnav::costmap
