// SocialLayer (type "social"): the activity-aware proxemic zones of every tracked person.
// Asymmetric Gaussian per person with their activity's profile, cooperation sectors, intimate zone.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/layer.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"

namespace proxnav::proxemics {

class SocialLayer : public costmap::Layer {
 public:
  struct Params {
    double intimate_radius = 0.45;  ///< r_i [m] (reference YAML 0.45; the paper's experiment 0.4)
    double personal_radius = 1.2;   ///< outer radius of cooperation sectors [m]
    double robot_radius = 0.22;     ///< width of the inscribed (253) ring outside r_i [m]
    /// Cost inside r_i: 254 (lethal, default; the ring r_i..r_i+robot_radius is then 253).
    /// 252 reproduces the reference (no ring; planners may pass through).
    int intimate_cost = costmap::kLethalObstacle;
    double amplitude = 254.0;  ///< A of the Gaussian
    double cutoff = 20.0;      ///< cells with g <= cutoff are left untouched
    /// Speed-adaptive front: sigma_front_eff = max(profile sigma_front, speed_gain_s * |v|)
    /// (Kirby 2010: sigma_h = max(2 v, 0.5)). Off by default (the reference had none).
    bool speed_adaptive = false;
    double speed_gain_s = 2.0;  ///< [s]
    costmap::CombineMode combine = costmap::CombineMode::kMax;
    /// Zones stop at walls: a cell gets no cost from a person when the straight line from the
    /// person to the cell's centre crosses a lethal cell of the occluder grid (set_occluders;
    /// costmap::line_of_sight). Off by default: the reference's zones ignore walls.
    bool line_of_sight = false;
  };

  /// Throws std::invalid_argument when validate(params) refuses them (set_params too).
  SocialLayer(std::string name, Params params, ProfileCatalog catalog = ProfileCatalog::builtin());

  std::string type() const override { return "social"; }
  void match_size(const costmap::Costmap2D& master) override;
  /// Throws std::invalid_argument, before it changes anything, for a person whose position or
  /// velocity is not finite, or whose heading is not finite while heading_known is true (a
  /// heading nobody knows is heading_known false: the zone is then circular and the yaw is not
  /// read). The message names the layer and the person: "SocialLayer 'social': person 'p1' has
  /// a non-finite position (nan, 0)". Until session 23 such a person's zone was left out, or its Gaussian part.
  void update_bounds(const costmap::UpdateInput& input, costmap::UpdateRegion& region) override;
  /// Redraws the changed areas into the layer's own grid (update_costs does it when not done).
  void prepare() override;
  /// Draws row bands of the current update beside the helper's prepare() (each band is cleared
  /// and drawn by one thread; a cell's cost does not depend on which).
  void assist() override;
  bool self_contained() const override { return true; }
  void update_costs(costmap::Costmap2D& master, const costmap::CellWindow& window) override;
  void reset() override;
  const costmap::Costmap2D* own_grid() const override { return &grid_; }

  /// The profiles this layer draws with. Changing them takes effect at the next update
  /// (every person whose effective zone changed is redrawn).
  ProfileCatalog& catalog() { return catalog_; }
  const ProfileCatalog& catalog() const { return catalog_; }
  const Params& params() const { return params_; }
  /// Replaces the parameters (validated as by the constructor; refused ones change nothing);
  /// every zone is redrawn at the next update.
  void set_params(const Params& p);

  /// The grid whose lethal cells (kLethalObstacle) hide cells from a person under
  /// `line_of_sight` (build_costmap gives the static map). Used only when it has the layer's
  /// geometry; every zone is redrawn at the next update.
  void set_occluders(std::shared_ptr<const costmap::Costmap2D> occluders);
  const std::shared_ptr<const costmap::Costmap2D>& occluders() const { return occluders_; }

  /// Radius [m] beyond which the zone of `profile` has no cost (cut-off, max_radius, intimate
  /// zone and ring all considered), for a person moving at `speed` [m/s].
  double zone_radius(const ActivityProfile& profile, double speed = 0.0) const;

  /// What one person's zone looks like (everything the drawing depends on).
  struct Footprint {
    double x = 0.0, y = 0.0, yaw = 0.0;
    bool circular = false;
    double sigma_front = 0.0, sigma_side = 0.0, sigma_rear = 0.0;
    double max_radius = 0.0;  ///< <= 0: none
    std::array<CooperationZone, kMaxCooperationZones> zones{};
    std::size_t n_zones = 0;
    double radius = 0.0;       ///< drawing extent [m]
    costmap::CellWindow cells;  ///< cells it may touch
    /// Under line_of_sight: 1 for each cell of `cells` (row-major) the person sees, else
    /// empty (every cell seen). Follows from the position and the occluders, so same_shape
    /// does not compare it.
    std::vector<std::uint8_t> visible;
    bool same_shape(const Footprint& o) const;
  };

 private:
  /// Half-open run [x0, x1) of cells in one row.
  struct Span {
    int x0 = 0;
    int x1 = 0;
  };
  Footprint make_footprint(const costmap::TrackedPerson& p) const;
  /// Radius of the intimate disc, plus the robot's radius when the disc is lethal (the ring).
  double inner_radius() const;
  /// e_cut: a Gaussian cost is drawn where its exponent is below this (g above the cut-off).
  double cutoff_exponent() const;
  /// Merges dirty_ into disjoint per-row spans (rows span_y0_..span_y1_).
  void build_dirty_spans();
  /// Takes row bands until none is left: clears each band's spans, draws every zone into them.
  void draw_bands();
  /// True when zones are clipped to what each person sees (the option and usable occluders).
  bool occluding() const;
  /// Fills f.visible (costmap::line_of_sight from the person to each cell centre of f.cells).
  void compute_visibility(Footprint& f);
  /// Draws `f` into the cells of the dirty spans it touches in rows [y_begin, y_end).
  void draw(const Footprint& f, int y_begin, int y_end);
  /// draw() for kMasked: false (no mask) or true (cells f.visible marks 0 stay untouched).
  template <bool kMasked>
  void draw_zone(const Footprint& f, int y_begin, int y_end);
  void mark_dirty(const costmap::CellWindow& w, costmap::UpdateRegion& region);

  Params params_;
  ProfileCatalog catalog_;
  costmap::Costmap2D grid_;
  std::shared_ptr<const costmap::Costmap2D> occluders_;
  std::vector<Footprint> drawn_;    ///< zones currently in grid_
  std::vector<Footprint> next_;     ///< scratch for the next set (reused, no allocation)
  std::vector<costmap::CellWindow> dirty_;  ///< windows of grid_ to clear and redraw
  std::vector<unsigned char> matched_;     ///< scratch: drawn_[i] is still present
  std::vector<int> match_of_;              ///< scratch: the drawn_ index next_[i] matched, or -1
  std::vector<int> sat_;                   ///< scratch: compute_visibility's occluder counts
  std::vector<Span> spans_;                ///< dirty cells, merged, row by row
  std::vector<int> row_first_;             ///< spans_ of row y: [row_first_[y-y0], ..[y-y0+1])
  std::vector<Span> row_scratch_;          ///< scratch: one row's unmerged spans
  int span_y0_ = 0, span_y1_ = 0;          ///< rows that have spans_ entries [y0, y1)
  /// Row bands of kBandRows rows of [span_y0_, span_y1_), taken in order by whoever draws.
  static constexpr int kBandRows = 8;
  int bands_ = 0;                  ///< set by update_bounds with the spans
  std::atomic<int> next_band_{0};  ///< the next band to take; >= bands_ when all are taken
  bool redraw_all_ = true;
};

/// "" when `p` is valid, else the reason, naming the parameter, its value and what is expected
/// ("SocialLayer: intimate_radius must be a finite number >= 0 and <= 50 m, got nan"). The
/// bounds are the costmap YAML's: radii finite in [0, 50] m, personal_radius above
/// intimate_radius, intimate_cost 1..254, amplitude finite in (0, 254], cutoff finite, >= 0 and
/// below the amplitude, speed_gain_s finite >= 0. Until session 23 the layer took any values,
/// and a NaN or negative one silently removed the disc, the ring or the Gaussian.
std::string validate(const SocialLayer::Params& p);

/// How near a person's centre the layer's map lets the robot's centre come [m]: r_i +
/// robot_radius for a lethal intimate disc (254, with its inscribed ring), r_i for an inscribed
/// one (253), 0 for a passable one (1..252; the reference's 252), where only the bodies limit it.
double forbidden_centre_radius(const SocialLayer::Params& p);

}  // namespace proxnav::proxemics
