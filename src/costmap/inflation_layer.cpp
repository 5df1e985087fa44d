#include "proxnav/costmap/inflation_layer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "number_text.hpp"

namespace proxnav::costmap {

namespace {
// Distances are compared with a small tolerance so that e.g. 11 cells * 0.05 m counts as 0.55 m.
constexpr double kDistanceEps = 1e-9;
// Largest cell radius: its square (the kernel's index) fits an int.
constexpr int kMaxCellRadius = 46340;
}  // namespace

std::string validate(const InflationLayer::Params& p) {
  using detail::number_text;
  if (!std::isfinite(p.inflation_radius) || p.inflation_radius < 0.0 || p.inflation_radius > kMaxInflationRadius)
    return "inflation_radius must be a finite number in [0, " + number_text(kMaxInflationRadius) + "] m, got " +
           number_text(p.inflation_radius);
  if (!std::isfinite(p.cost_scaling_factor) || p.cost_scaling_factor < 0.0)
    return "cost_scaling_factor must be a finite number >= 0 [1/m], got " + number_text(p.cost_scaling_factor);
  if (!std::isfinite(p.inscribed_radius) || p.inscribed_radius < 0.0)
    return "inscribed_radius must be a finite number >= 0 m, got " + number_text(p.inscribed_radius);
  return "";
}

std::uint8_t inflation_cost(double d, double inscribed, double inflation_radius, double k) {
  if (d <= 0.0) return kLethalObstacle;
  if (d > inflation_radius + kDistanceEps) return kFreeSpace;
  if (d <= inscribed + kDistanceEps) return kInscribedInflatedObstacle;
  // Nav2 InflationLayer::computeCost: truncation of (INSCRIBED - 1) * exp(-k (d - inscribed)).
  const double cost = (kInscribedInflatedObstacle - 1) * std::exp(-1.0 * k * (d - inscribed));
  // Into [0, 252] before the cast (a float-to-int conversion out of range is undefined): a
  // negative k makes the value exceed 252, a NaN argument makes it NaN (-> 0).
  if (!(cost > 0.0)) return kFreeSpace;
  return cost >= kMaxNonObstacle ? kMaxNonObstacle : static_cast<std::uint8_t>(cost);
}

InflationLayer::InflationLayer(std::string name) : InflationLayer(std::move(name), Params{}) {}

InflationLayer::InflationLayer(std::string name, Params params)
    : Layer(std::move(name)), params_(params) {
  if (const std::string why = validate(params_); !why.empty()) throw std::invalid_argument("InflationLayer: " + why);
}

void InflationLayer::set_params(const Params& p) {
  if (const std::string why = validate(p); !why.empty()) throw std::invalid_argument("InflationLayer: " + why);
  params_ = p;
  rebuild_table();
  need_full_ = true;
}

void InflationLayer::match_size(const Costmap2D& master) {
  grid_ = Costmap2D(master.size_x(), master.size_y(), master.resolution(), master.origin_x(),
                    master.origin_y(), kFreeSpace);
  sources_.assign(grid_.data().size(), 0);
  col_dist_.assign(grid_.data().size(), 0);
  sq_dist_.assign(static_cast<std::size_t>(std::max(grid_.size_x(), grid_.size_y())) + 1, 0);
  env_v_.assign(sq_dist_.size(), 0);
  env_z_.assign(sq_dist_.size() + 1, 0.0);
  row_f_.assign(sq_dist_.size(), 0);
  rebuild_table();
  need_full_ = true;
}

void InflationLayer::rebuild_table() {
  const double res = grid_.size_x() > 0 ? grid_.resolution() : 0.05;
  const double r = params_.inflation_radius;  // validated: finite, in [0, kMaxInflationRadius]
  // Nav2 cellDistance: ceil(world / resolution), bounded in double before the cast. Beyond the
  // grid's diagonal no cost falls on the grid, so the kernel stops there (same costs).
  double cells = std::ceil(r / res - kDistanceEps);
  if (grid_.size_x() > 0) cells = std::min(cells, std::ceil(std::hypot(grid_.size_x(), grid_.size_y())));
  cell_radius_ = static_cast<int>(std::clamp(cells, 0.0, static_cast<double>(kMaxCellRadius)));
  cost_by_sq_.assign(static_cast<std::size_t>(cell_radius_) * cell_radius_ + 1, 0);
  max_sq_ = 0;
  for (int s = 0; s <= cell_radius_ * cell_radius_; ++s) {
    const double d = std::sqrt(static_cast<double>(s)) * res;
    cost_by_sq_[s] = inflation_cost(d, params_.inscribed_radius, r, params_.cost_scaling_factor);
    if (d <= r + kDistanceEps) max_sq_ = s;
  }
}

void InflationLayer::update_bounds(const UpdateInput& /*input*/, UpdateRegion& region) {
  if (grid_.size_x() == 0) return;
  if (need_full_) {
    region.add_grid(grid_);
    return;
  }
  // Every changed area below grows by the inflation radius (one extra cell covers cells whose
  // centres lie just outside a rectangle). Disjoint windows then never share a source within R
  // of each other's cells, so each window's cached distances stay exact (update_costs).
  region.grow((cell_radius_ + 1) * grid_.resolution());
}

void InflationLayer::update_costs(Costmap2D& master, const CellWindow& window) {
  if (!grid_.same_geometry(master)) return;
  const CellWindow w = master.clip(window);  // the loops below index the grid unchecked
  if (w.empty()) return;
  const bool full = need_full_;
  if (w == master.full_window()) need_full_ = false;
  const int nx = master.size_x();
  const auto& m = master.data();
  const bool around_unknown = params_.inflate_around_unknown;
  const int R = cell_radius_;

  // 1. Sources inside the window come from the master as the lower layers left it; outside the
  //    window the lower layers did not change, so the remembered sources are still right. Keep
  //    the bounding box of the sources that changed: only cells within R of them can change.
  int cx0 = nx, cy0 = master.size_y(), cx1 = -1, cy1 = -1;
  const auto source_of = [around_unknown](std::uint8_t v) -> std::uint8_t {
    return (v == kLethalObstacle || (around_unknown && v == kNoInformation)) ? 1 : 0;
  };
  // Bounds in locals: a store through uint8_t* may alias `w`, which would stop vectorisation.
  const int wx0 = w.min_x, wx1 = w.max_x, wy0 = w.min_y, wy1 = w.max_y;
  for (int y = wy0; y < wy1; ++y) {
    const std::size_t row = master.index(0, y);
    const std::uint8_t* mr = m.data() + row;
    const std::uint8_t* sr = sources_.data() + row;
    // Most rows hold no changed source: find that with a branch-free (vectorised) pass first.
    std::uint8_t any = 0;
    for (int x = wx0; x < wx1; ++x) any |= static_cast<std::uint8_t>(sr[x] ^ source_of(mr[x]));
    if (!any) continue;
    for (int x = wx0; x < wx1; ++x) {
      const std::uint8_t src = source_of(mr[x]);
      if (sources_[row + x] != src) {
        sources_[row + x] = src;
        cx0 = std::min(cx0, x);
        cx1 = std::max(cx1, x);
        cy0 = std::min(cy0, y);
        cy1 = std::max(cy1, y);
      }
    }
  }
  // 2. Recompute the distance transform (into the layer's own grid) only around changed sources;
  //    elsewhere in the window the cached costs are still exact.
  CellWindow r = w;
  if (!full) {
    r = {std::max(w.min_x, cx0 - R), std::max(w.min_y, cy0 - R), std::min(w.max_x, cx1 + 1 + R),
         std::min(w.max_y, cy1 + 1 + R)};
  }
  if (!r.empty()) recompute(master, r);

  // 3. Write the cached costs into the master over the whole window (Nav2's
  //    InflationLayer::updateCosts rule).
  const auto& g = grid_.data();
  auto& out = master.data();
  const bool inflate_unknown = params_.inflate_unknown;
  const std::uint8_t unknown_from = inflate_unknown ? kFreeSpace + 1 : kInscribedInflatedObstacle;
  for (int y = wy0; y < wy1; ++y) {
    const std::uint8_t* gr = g.data() + master.index(0, y);
    std::uint8_t* mr = out.data() + master.index(0, y);
    for (int x = wx0; x < wx1; ++x) {
      const std::uint8_t c = gr[x], mv = mr[x];
      mr[x] = mv == kNoInformation ? (c >= unknown_from ? c : mv) : (c > mv ? c : mv);
    }
  }
}

void InflationLayer::recompute(const Costmap2D& master, const CellWindow& w) {
  const int nx = master.size_x();
  const int R = cell_radius_;
  const int qx0 = std::max(0, w.min_x - R), qx1 = std::min(nx, w.max_x + R);
  const int qy0 = std::max(0, w.min_y - R), qy1 = std::min(master.size_y(), w.max_y + R);
  const int cap = R + 1;  // vertical distances beyond R never give a cost

  // Vertical distance to the nearest source in each column of the region (two sweeps).
  for (int x = qx0; x < qx1; ++x) col_dist_[master.index(x, qy0)] = sources_[master.index(x, qy0)] ? 0 : cap;
  for (int y = qy0 + 1; y < qy1; ++y) {
    const std::size_t row = master.index(0, y), prev = row - nx;
    for (int x = qx0; x < qx1; ++x) {
      col_dist_[row + x] = sources_[row + x] ? 0 : std::min(cap, col_dist_[prev + x] + 1);
    }
  }
  for (int y = qy1 - 2; y >= qy0; --y) {
    const std::size_t row = master.index(0, y), next = row + nx;
    for (int x = qx0; x < qx1; ++x) {
      col_dist_[row + x] = std::min(col_dist_[row + x], col_dist_[next + x] + 1);
    }
  }

  // Per output row: exact squared distance by the lower envelope of parabolas
  // (Felzenszwalb & Huttenlocher 2012), then the cost table.
  auto& g = grid_.data();
  const int n = qx1 - qx0;
  for (int y = w.min_y; y < w.max_y; ++y) {
    const std::size_t row = master.index(0, y);
    int k = -1;
    for (int i = 0; i < n; ++i) {
      const int gd = col_dist_[row + qx0 + i];
      if (gd > R) continue;
      const int f = gd * gd;
      row_f_[i] = f;
      double s = 0.0;
      while (k >= 0) {
        const int v = env_v_[k];
        // In double: i * i overflows an int beyond 46 340 cells (exact up to 2^53).
        const double di = i, dv = v;
        s = ((f + di * di) - (row_f_[v] + dv * dv)) / (2.0 * (di - dv));
        if (s > env_z_[k]) break;
        --k;
      }
      ++k;
      env_v_[k] = i;
      env_z_[k] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
      env_z_[k + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) {
      std::fill(g.begin() + static_cast<long>(row) + w.min_x, g.begin() + static_cast<long>(row) + w.max_x, kFreeSpace);
      continue;
    }
    int j = 0;
    for (int x = w.min_x; x < w.max_x; ++x) {
      const int i = x - qx0;
      while (env_z_[j + 1] < i) ++j;
      const int v = env_v_[j];
      const long long dx = i - v;  // a row may be wider than 46 340 cells: the square in 64 bits
      const long long d2 = dx * dx + row_f_[v];
      g[row + x] = d2 <= max_sq_ ? cost_by_sq_[static_cast<std::size_t>(d2)] : kFreeSpace;
    }
  }
}

}  // namespace proxnav::costmap
