#include "proxnav/proxemics/social_layer.hpp"

#include <algorithm>
#include <cmath>

#include "proxnav/geometry/sector.hpp"
#include "proxnav/proxemics/asymmetric_gaussian.hpp"

namespace proxnav::proxemics {

using costmap::CellWindow;

namespace {
/// costmap::combine(..., kMax) cell for cell, as a branch-free loop the compiler vectorises:
/// the layer's value replaces the master's when it is known and greater, or the master is unknown.
void combine_max(costmap::Costmap2D& master, const costmap::Costmap2D& layer, const CellWindow& w) {
  if (w.empty()) return;
  std::uint8_t* m = master.data().data();
  const std::uint8_t* l = layer.data().data();
  for (int y = w.min_y; y < w.max_y; ++y) {
    std::uint8_t* mr = m + master.index(w.min_x, y);
    const std::uint8_t* lr = l + master.index(w.min_x, y);
    const int n = w.max_x - w.min_x;
    for (int i = 0; i < n; ++i) {
      const std::uint8_t lv = lr[i], mv = mr[i];
      const bool take = lv != costmap::kNoInformation && (mv == costmap::kNoInformation || mv < lv);
      mr[i] = take ? lv : mv;
    }
  }
}
}  // namespace

bool SocialLayer::Footprint::same_shape(const Footprint& o) const {
  if (x != o.x || y != o.y || circular != o.circular || n_zones != o.n_zones) return false;
  if (!circular && yaw != o.yaw) return false;
  if (sigma_front != o.sigma_front || sigma_side != o.sigma_side || sigma_rear != o.sigma_rear ||
      max_radius != o.max_radius || radius != o.radius || !(cells == o.cells)) {
    return false;
  }
  for (std::size_t i = 0; i < n_zones; ++i) {
    if (!(zones[i] == o.zones[i])) return false;
  }
  return true;
}

SocialLayer::SocialLayer(std::string name, Params params, ProfileCatalog catalog)
    : costmap::Layer(std::move(name)), params_(params), catalog_(std::move(catalog)) {}

void SocialLayer::match_size(const costmap::Costmap2D& master) {
  grid_ = costmap::Costmap2D(master.size_x(), master.size_y(), master.resolution(),
                             master.origin_x(), master.origin_y(), costmap::kFreeSpace);
  drawn_.clear();
  redraw_all_ = true;
}

void SocialLayer::reset() {
  grid_.reset(costmap::kFreeSpace);
  drawn_.clear();
  redraw_all_ = true;
}

void SocialLayer::set_params(const Params& p) {
  params_ = p;
  redraw_all_ = true;
}

double SocialLayer::zone_radius(const ActivityProfile& profile, double speed) const {
  double sf = profile.sigma_front;
  if (params_.speed_adaptive && profile.heading_known) sf = std::max(sf, params_.speed_gain_s * speed);
  const double smax = std::max({sf, profile.sigma_side, profile.sigma_rear});
  double r = cutoff_radius(smax, params_.cutoff, params_.amplitude);
  if (profile.max_radius) r = std::min(r, *profile.max_radius);
  double ri = std::max(0.0, params_.intimate_radius);
  if (params_.intimate_cost >= costmap::kLethalObstacle) ri += std::max(0.0, params_.robot_radius);
  return std::max(r, ri);
}

SocialLayer::Footprint SocialLayer::make_footprint(const costmap::TrackedPerson& p) const {
  const ActivityProfile& prof = catalog_.get(p.activity);
  Footprint f;
  f.x = p.pose.x;
  f.y = p.pose.y;
  f.circular = !(p.heading_known && prof.heading_known);
  f.yaw = f.circular ? 0.0 : p.pose.yaw;
  const double speed = p.velocity.norm();
  if (f.circular) {
    const double s = std::max({prof.sigma_front, prof.sigma_side, prof.sigma_rear});
    f.sigma_front = f.sigma_side = f.sigma_rear = s;
  } else {
    f.sigma_front = prof.sigma_front;
    if (params_.speed_adaptive) f.sigma_front = std::max(f.sigma_front, params_.speed_gain_s * speed);
    f.sigma_side = prof.sigma_side;
    f.sigma_rear = prof.sigma_rear;
  }
  f.max_radius = prof.max_radius ? *prof.max_radius : 0.0;
  // Cooperation sectors are relative to the heading; without a heading there is no "front".
  if (!f.circular) {
    f.n_zones = std::min(prof.cooperation_zones.size(), kMaxCooperationZones);
    for (std::size_t i = 0; i < f.n_zones; ++i) f.zones[i] = prof.cooperation_zones[i];
  }
  ActivityProfile eff = prof;
  eff.sigma_front = f.sigma_front;
  eff.sigma_side = f.sigma_side;
  eff.sigma_rear = f.sigma_rear;
  eff.heading_known = true;
  f.radius = zone_radius(eff, 0.0);
  costmap::Bounds b;
  b.expand_disc(f.x, f.y, f.radius);
  f.cells = grid_.window_for(b);
  return f;
}

void SocialLayer::mark_dirty(const CellWindow& w, costmap::Bounds& bounds) {
  if (w.empty()) return;
  dirty_.push_back(w);
  // Cell centres, so the master's window_for() maps back to exactly these cells.
  const auto lo = grid_.map_to_world(w.min_x, w.min_y);
  const auto hi = grid_.map_to_world(w.max_x - 1, w.max_y - 1);
  bounds.expand(lo.x(), lo.y());
  bounds.expand(hi.x(), hi.y());
}

void SocialLayer::update_bounds(const costmap::UpdateInput& input, costmap::Bounds& bounds) {
  next_.clear();
  for (const auto& p : input.people) next_.push_back(make_footprint(p));
  if (redraw_all_) {
    for (const auto& f : drawn_) mark_dirty(f.cells, bounds);
    for (const auto& f : next_) mark_dirty(f.cells, bounds);
    redraw_all_ = false;
  } else {
    matched_.assign(drawn_.size(), 0);
    for (std::size_t i = 0; i < next_.size(); ++i) {
      const Footprint& f = next_[i];
      bool found = false;
      if (i < drawn_.size() && !matched_[i] && drawn_[i].same_shape(f)) {
        matched_[i] = 1;
        found = true;
      } else {
        for (std::size_t j = 0; j < drawn_.size() && !found; ++j) {
          if (!matched_[j] && drawn_[j].same_shape(f)) {
            matched_[j] = 1;
            found = true;
          }
        }
      }
      if (!found) mark_dirty(f.cells, bounds);
    }
    for (std::size_t j = 0; j < drawn_.size(); ++j) {
      if (!matched_[j]) mark_dirty(drawn_[j].cells, bounds);
    }
  }
  std::swap(drawn_, next_);
}

void SocialLayer::build_dirty_spans() {
  spans_.clear();
  row_first_.clear();
  span_y0_ = span_y1_ = 0;
  if (dirty_.empty()) return;
  int y0 = dirty_.front().min_y, y1 = dirty_.front().max_y;
  for (const auto& d : dirty_) {
    y0 = std::min(y0, d.min_y);
    y1 = std::max(y1, d.max_y);
  }
  span_y0_ = y0;
  span_y1_ = y1;
  row_first_.push_back(0);
  auto& data = grid_.data();
  for (int y = y0; y < y1; ++y) {
    row_scratch_.clear();
    for (const auto& d : dirty_) {
      if (y >= d.min_y && y < d.max_y) row_scratch_.push_back({d.min_x, d.max_x});
    }
    std::sort(row_scratch_.begin(), row_scratch_.end(),
              [](const Span& a, const Span& b) { return a.x0 < b.x0; });
    const std::size_t first = spans_.size();
    for (const Span& s : row_scratch_) {
      if (spans_.size() > first && s.x0 <= spans_.back().x1) {
        spans_.back().x1 = std::max(spans_.back().x1, s.x1);
      } else {
        spans_.push_back(s);
      }
    }
    std::uint8_t* row = data.data() + grid_.index(0, y);
    for (std::size_t k = first; k < spans_.size(); ++k) {
      std::fill(row + spans_[k].x0, row + spans_[k].x1, costmap::kFreeSpace);
    }
    row_first_.push_back(static_cast<int>(spans_.size()));
  }
}

void SocialLayer::update_costs(costmap::Costmap2D& master, const CellWindow& window) {
  // Redraw every changed region from scratch: clear the union of the dirty windows, then draw
  // every zone touching it once (restricted to the dirty cells).
  if (!dirty_.empty()) {
    build_dirty_spans();
    for (const auto& f : drawn_) {
      if (f.cells.min_y < span_y1_ && f.cells.max_y > span_y0_) draw(f);
    }
  }
  dirty_.clear();
  if (!master.same_geometry(grid_)) return;
  if (params_.combine == costmap::CombineMode::kMax) {
    combine_max(master, grid_, window);
  } else {
    costmap::combine(master, grid_, window, params_.combine);
  }
}

void SocialLayer::draw(const Footprint& f) {
  const double res = grid_.resolution();
  const double ct = std::cos(f.yaw), st = std::sin(f.yaw);
  const GaussianForm front = gaussian_form(f.yaw, f.sigma_front, f.sigma_side);
  const GaussianForm rear = gaussian_form(f.yaw, f.sigma_rear, f.sigma_side);
  const double amp = params_.amplitude;
  const double e_cut = params_.cutoff > 0.0 && params_.cutoff < amp ? std::log(amp / params_.cutoff)
                                                                     : std::log(amp / 0.5);
  const double ri = std::max(0.0, params_.intimate_radius);
  const double ri2 = ri * ri;
  const bool ring = params_.intimate_cost >= costmap::kLethalObstacle && params_.robot_radius > 0.0;
  const double ring_r = ri + std::max(0.0, params_.robot_radius);
  const double ring2 = ring ? ring_r * ring_r : -1.0;
  const auto intimate_cost =
      static_cast<std::uint8_t>(std::clamp(params_.intimate_cost, 0, int{costmap::kLethalObstacle}));
  const double rad2 = f.radius * f.radius;
  const double maxr2 = f.max_radius > 0.0 ? f.max_radius * f.max_radius : 1e300;
  const double pers2 = params_.personal_radius * params_.personal_radius;
  double ux[kMaxCooperationZones], uy[kMaxCooperationZones], ch[kMaxCooperationZones];
  for (std::size_t k = 0; k < f.n_zones; ++k) {
    const double dir = f.yaw + f.zones[k].direction;
    ux[k] = std::cos(dir);
    uy[k] = std::sin(dir);
    ch[k] = std::cos(std::min(0.5 * f.zones[k].width, geometry::kPi));
  }
  // Along a row the exponent is quadratic in dx, so g(dx + h) = g(dx) * r and
  // r(dx + h) = r(dx) * exp(-2 a h^2): two multiplications per cell instead of exp(). Every
  // decision (discs, sectors, front/rear, cut-off) still uses the exact per-cell exponent; the
  // product is re-seeded with exp() every kReseed cells, and a cell whose product lies within
  // kGuard of an integer (where truncation to a cost could differ) is evaluated with exp(), so
  // costs are exactly those of amp * exp(-e) per cell (the product's relative error is < 1e-12).
  constexpr int kReseed = 64;
  constexpr double kGuard = 1e-6;
  const bool incremental = amp > 0.0 && amp < 1e6;
  const double h = res;
  const double q_front = std::exp(-2.0 * front.a * h * h);
  const double q_rear = std::exp(-2.0 * rear.a * h * h);
  const double inner2 = std::max(ri2, ring2);
  // g at the cut-off, widened by far more than the product's error: outside [g_lo, g_hi] the
  // product alone decides e >= e_cut; inside it the exponent is evaluated.
  const double g_cut = amp * std::exp(-e_cut);
  const double g_lo = g_cut * (1.0 - 1e-7), g_hi = g_cut * (1.0 + 1e-7);
  auto& data = grid_.data();
  const double ox = grid_.origin_x(), oy = grid_.origin_y();
  // Locals, not f's members: every store to the uint8 grid may alias them otherwise.
  const double fx = f.x, fy = f.y;
  const std::size_t nz = f.n_zones;
  const int y_lo = std::max(f.cells.min_y, span_y0_), y_hi = std::min(f.cells.max_y, span_y1_);
  for (int my = y_lo; my < y_hi; ++my) {
    const int s_first = row_first_[my - span_y0_], s_last = row_first_[my - span_y0_ + 1];
    if (s_first == s_last) continue;
    const double dy = oy + (my + 0.5) * res - fy;
    const double dy2 = dy * dy;
    if (dy2 > rad2) continue;
    // Cells of this row that can be within f.radius (one cell of slack; each cell is still
    // tested exactly below).
    const double half = std::sqrt(rad2 - dy2);
    int x_lo = f.cells.min_x, x_hi = f.cells.max_x;
    const double dlo = std::floor((fx - half - ox) / res - 0.5) - 1.0;
    const double dhi = std::ceil((fx + half - ox) / res - 0.5) + 2.0;
    if (dlo > x_lo) x_lo = static_cast<int>(dlo);
    if (dhi < x_hi) x_hi = static_cast<int>(dhi);
    if (x_lo >= x_hi) continue;
    const double side_y = st * dy;
    std::uint8_t* row = data.data() + grid_.index(0, my);
    // Every cell of [from, to) exactly as a per-cell evaluation would draw it.
    auto draw_cells = [&](int from, int to) {
      bool have = false, cur_front = false;
      int next_mx = 0, steps = 0;
      double g = 0.0, r = 1.0, q = 1.0;
      for (int mx = from; mx < to; ++mx) {
        const double dx = ox + (mx + 0.5) * res - fx;
        const double r2 = dx * dx + dy2;
        if (r2 > rad2) continue;
        std::uint8_t c = 0;
        if (r2 <= ri2) {
          c = intimate_cost;
        } else if (r2 <= ring2) {
          c = costmap::kInscribedInflatedObstacle;
        } else {
          if (r2 > maxr2) continue;
          if (nz != 0 && r2 < pers2) {
            bool in = false;
            for (std::size_t k = 0; k < nz && !in; ++k) {
              in = geometry::vector_in_sector(dx, dy, ux[k], uy[k], ch[k]);
            }
            if (in) continue;
          }
          const bool is_front = ct * dx + side_y > 0.0;
          const GaussianForm& form = is_front ? front : rear;
          if (!incremental) {
            const double e = form.exponent(dx, dy);
            if (e >= e_cut) continue;
            const double ge = amp * std::exp(-e);
            c = static_cast<std::uint8_t>(std::min(ge, double{costmap::kMaxNonObstacle}));
          } else if (have && is_front == cur_front && mx == next_mx && steps < kReseed) {
            g *= r;
            r *= q;
            ++steps;
            next_mx = mx + 1;
            if (g <= g_lo) continue;  // certainly e >= e_cut
            double e = 0.0;
            bool have_e = false;
            if (g < g_hi) {  // too close to the cut-off to tell from g
              e = form.exponent(dx, dy);
              have_e = true;
              if (e >= e_cut) continue;
            }
            if (g >= 253.0) {
              c = costmap::kMaxNonObstacle;
            } else {
              const int t = static_cast<int>(g);
              const double frac = g - t;
              if (frac < kGuard || frac > 1.0 - kGuard) {
                if (!have_e) e = form.exponent(dx, dy);
                const double ge = amp * std::exp(-e);
                c = static_cast<std::uint8_t>(std::min(ge, double{costmap::kMaxNonObstacle}));
              } else {
                c = static_cast<std::uint8_t>(std::min(t, int{costmap::kMaxNonObstacle}));
              }
            }
          } else {
            const double e = form.exponent(dx, dy);
            if (e >= e_cut) continue;
            g = amp * std::exp(-e);
            r = std::exp(-(form.a * (2.0 * dx * h + h * h) + 2.0 * form.b * h * dy));
            q = is_front ? q_front : q_rear;
            have = true;
            cur_front = is_front;
            steps = 0;
            next_mx = mx + 1;
            c = static_cast<std::uint8_t>(std::min(g, double{costmap::kMaxNonObstacle}));
          }
          if (c == 0) continue;
        }
        std::uint8_t& cell = row[mx];
        if (cell < c) cell = c;
      }
    };
    // Cells [in_lo, in_hi) inside the intimate disc or the ring (r2 <= inner2): r2 along a row
    // is monotone on each side of the person, so testing both ends exactly proves it for all.
    int in_lo = x_hi, in_hi = x_hi;
    if (inner2 > dy2 && inner2 <= rad2) {
      const double ih = std::sqrt(inner2 - dy2);
      const double dl = std::ceil((fx - ih - ox) / res - 0.5) + 1.0;
      const double dh = std::floor((fx + ih - ox) / res - 0.5);
      if (dl >= x_lo && dh < x_hi && dl <= dh) {
        const int l = static_cast<int>(dl), hh = static_cast<int>(dh);
        const double dxl = ox + (l + 0.5) * res - fx, dxh = ox + (hh + 0.5) * res - fx;
        if (dxl * dxl + dy2 <= inner2 && dxh * dxh + dy2 <= inner2) {
          in_lo = l;
          in_hi = hh + 1;
        }
      }
    }
    for (int s = s_first; s < s_last; ++s) {
      const int a = std::max(spans_[s].x0, x_lo), b = std::min(spans_[s].x1, x_hi);
      if (a >= b) continue;
      draw_cells(a, std::min(b, in_lo));
      for (int mx = std::max(a, in_lo), e = std::min(b, in_hi); mx < e; ++mx) {
        const double dx = ox + (mx + 0.5) * res - fx;
        const std::uint8_t c =
            dx * dx + dy2 <= ri2 ? intimate_cost : costmap::kInscribedInflatedObstacle;
        std::uint8_t& cell = row[mx];
        if (cell < c) cell = c;
      }
      draw_cells(std::max(a, in_hi), b);
    }
  }
}

}  // namespace proxnav::proxemics
