#include "proxnav/proxemics/social_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "proxnav/costmap/line_of_sight.hpp"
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

namespace {
/// A number as the messages print it: %g (nan, inf, -0.4, 254).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The costmap YAML's bound on every radius [m].
constexpr double kMaxRadiusM = 50.0;

/// The input error for a person update_bounds refuses (kept out of line: the check is per
/// person and update, the message only for the error).
[[noreturn]] __attribute__((noinline, cold)) void throw_bad_person(const std::string& layer,
                                                                   const costmap::TrackedPerson& p) {
  std::string m = "SocialLayer '";
  m += layer;
  m += "': person '";
  m += p.id;
  m += "' has a non-finite ";
  if (!std::isfinite(p.pose.x) || !std::isfinite(p.pose.y)) {
    m += "position (";
    m += num(p.pose.x);
    m += ", ";
    m += num(p.pose.y);
    m += ")";
  } else if (p.heading_known && !std::isfinite(p.pose.yaw)) {
    m += "heading (";
    m += num(p.pose.yaw);
    m += ") with heading_known true (an unknown heading is heading_known false)";
  } else {
    m += "velocity (";
    m += num(p.velocity.x());
    m += ", ";
    m += num(p.velocity.y());
    m += ")";
  }
  throw std::invalid_argument(m);
}

const SocialLayer::Params& checked(const SocialLayer::Params& p) {
  if (std::string reason = validate(p); !reason.empty()) throw std::invalid_argument(reason);
  return p;
}
}  // namespace

std::string validate(const SocialLayer::Params& p) {
  const std::string who = "SocialLayer: ";
  const struct {
    const char* name;
    double value;
  } radii[] = {{"intimate_radius", p.intimate_radius}, {"personal_radius", p.personal_radius}, {"robot_radius", p.robot_radius}};
  for (const auto& r : radii) {
    if (!(std::isfinite(r.value) && r.value >= 0.0 && r.value <= kMaxRadiusM))
      return who + r.name + " must be a finite number >= 0 and <= " + num(kMaxRadiusM) + " m, got " + num(r.value);
  }
  if (!(p.personal_radius > p.intimate_radius))
    return who + "personal_radius must be greater than intimate_radius (" + num(p.intimate_radius) + " m), got " +
           num(p.personal_radius);
  if (p.intimate_cost < 1 || p.intimate_cost > costmap::kLethalObstacle)
    return who + "intimate_cost must be 1..254 (252 = reference), got " + std::to_string(p.intimate_cost);
  if (!(std::isfinite(p.amplitude) && p.amplitude > 0.0 && p.amplitude <= costmap::kLethalObstacle))
    return who + "amplitude must be a finite number > 0 and <= 254, got " + num(p.amplitude);
  if (!(std::isfinite(p.cutoff) && p.cutoff >= 0.0 && p.cutoff < p.amplitude))
    return who + "cutoff must be a finite number >= 0 and below amplitude (" + num(p.amplitude) + "), got " +
           num(p.cutoff);
  if (!(std::isfinite(p.speed_gain_s) && p.speed_gain_s >= 0.0))
    return who + "speed_gain_s must be a finite number >= 0 s, got " + num(p.speed_gain_s);
  return "";
}

SocialLayer::SocialLayer(std::string name, Params params, ProfileCatalog catalog)
    : costmap::Layer(std::move(name)), params_(checked(params)), catalog_(std::move(catalog)) {}

void SocialLayer::match_size(const costmap::Costmap2D& master) {
  grid_ = costmap::Costmap2D(master.size_x(), master.size_y(), master.resolution(),
                             master.origin_x(), master.origin_y(), costmap::kFreeSpace);
  drawn_.clear();
  bands_ = 0;  // nothing pending for a grid that no longer exists
  redraw_all_ = true;
}

void SocialLayer::reset() {
  grid_.reset(costmap::kFreeSpace);
  drawn_.clear();
  bands_ = 0;
  redraw_all_ = true;
}

void SocialLayer::set_params(const Params& p) {
  params_ = checked(p);
  redraw_all_ = true;
}

void SocialLayer::set_occluders(std::shared_ptr<const costmap::Costmap2D> occluders) {
  occluders_ = std::move(occluders);
  redraw_all_ = true;
}

bool SocialLayer::occluding() const {
  return params_.line_of_sight && occluders_ && occluders_->same_geometry(grid_);
}

void SocialLayer::compute_visibility(Footprint& f) {
  f.visible.clear();
  const costmap::CellWindow& w = f.cells;
  if (w.empty()) return;
  const int nx = w.max_x - w.min_x, ny = w.max_y - w.min_y;
  // Summed-area table of the occluder cells in the window: sat[(y)(nx+1) + x] counts those in
  // [min_x, min_x + x) x [min_y, min_y + y).
  const costmap::Costmap2D& occ = *occluders_;
  const auto occluder = [&](int x, int y) {  // window coordinates
    return occ.cost(w.min_x + x, w.min_y + y) == costmap::kLethalObstacle ? 1 : 0;
  };
  sat_.assign(static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1), 0);
  const auto at = [&](int x, int y) -> int& {
    return sat_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx + 1) + static_cast<std::size_t>(x)];
  };
  for (int y = 0; y < ny; ++y) {
    int row = 0;
    for (int x = 0; x < nx; ++x) {
      row += occluder(x, y);
      at(x + 1, y + 1) = at(x + 1, y) + row;
    }
  }
  if (at(nx, ny) == 0) return;  // nothing to hide behind: every cell is seen
  f.visible.assign(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 1);
  const geometry::Vec2 person(f.x, f.y);
  // The person's cell, relative to the window (it may lie outside it, or off the grid).
  const auto pc = grid_.world_to_map(f.x, f.y);
  const bool inside = pc && pc->x >= w.min_x && pc->x < w.max_x && pc->y >= w.min_y && pc->y < w.max_y;
  const int px = inside ? pc->x - w.min_x : 0, py = inside ? pc->y - w.min_y : 0;
  const int p_occ = inside ? occluder(px, py) : 0;
  std::size_t i = 0;
  for (int y = 0; y < ny; ++y) {
    for (int x = 0; x < nx; ++x, ++i) {
      if (inside) {
        // The walk from the person's cell to this one stays in the box of the two cells: with no
        // occluder there but the two end cells (which never count), the cell is seen.
        const int x0 = std::min(x, px), x1 = std::max(x, px) + 1, y0 = std::min(y, py), y1 = std::max(y, py) + 1;
        int n = at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0) - p_occ;
        if (x != px || y != py) n -= occluder(x, y);
        if (n == 0) continue;
      }
      f.visible[i] = costmap::line_of_sight(occ, person, grid_.map_to_world(w.min_x + x, w.min_y + y)) ? 1 : 0;
    }
  }
}

double forbidden_centre_radius(const SocialLayer::Params& p) {
  const double ri = std::max(0.0, p.intimate_radius);
  if (p.intimate_cost >= costmap::kLethalObstacle) return ri + std::max(0.0, p.robot_radius);
  if (p.intimate_cost >= costmap::kInscribedInflatedObstacle) return ri;
  return 0.0;
}

double SocialLayer::inner_radius() const {
  double ri = std::max(0.0, params_.intimate_radius);
  if (params_.intimate_cost >= costmap::kLethalObstacle) ri += std::max(0.0, params_.robot_radius);
  return ri;
}

double SocialLayer::cutoff_exponent() const {
  const double amp = params_.amplitude;
  return params_.cutoff > 0.0 && params_.cutoff < amp ? std::log(amp / params_.cutoff) : std::log(amp / 0.5);
}

double SocialLayer::zone_radius(const ActivityProfile& profile, double speed) const {
  double sf = profile.sigma_front;
  if (params_.speed_adaptive && profile.heading_known) sf = std::max(sf, params_.speed_gain_s * speed);
  const double smax = std::max({sf, profile.sigma_side, profile.sigma_rear});
  double r = cutoff_radius(smax, params_.cutoff, params_.amplitude);
  if (profile.max_radius) r = std::min(r, *profile.max_radius);
  return std::max(r, inner_radius());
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
  // The window is the zone's axis-aligned extent, not the square around f.radius: a walker's
  // front lobe (sigma_front 2v) sets the radius, its sides are far narrower. Each half of the
  // zone lies inside its full ellipse {e < e_cut}, whose half-widths are sqrt(e_cut c / det) and
  // sqrt(e_cut a / det) (det = ac - b^2); the intimate disc and ring add their radius; nothing
  // is drawn beyond f.radius. One cell of margin covers rounding, so the window holds every
  // cell draw() can write, and the drawing is the same as with the square.
  double hx = 0.0, hy = 0.0;
  const double e_cut = cutoff_exponent();
  if (e_cut > 0.0) {
    for (const double s_h : {f.sigma_front, f.sigma_rear}) {
      const GaussianForm g = gaussian_form(f.yaw, s_h, f.sigma_side);
      const double det = g.a * g.c - g.b * g.b;
      if (!(det > 0.0)) {
        hx = hy = f.radius;
        break;
      }
      hx = std::max(hx, std::sqrt(e_cut * g.c / det));
      hy = std::max(hy, std::sqrt(e_cut * g.a / det));
    }
  }
  const double inner = inner_radius();
  const double margin = grid_.resolution();
  hx = std::min(std::max(hx, inner), f.radius) + margin;
  hy = std::min(std::max(hy, inner), f.radius) + margin;
  costmap::Bounds b;
  b.expand(f.x - hx, f.y - hy);
  b.expand(f.x + hx, f.y + hy);
  f.cells = grid_.window_for(b);
  return f;
}

void SocialLayer::mark_dirty(const CellWindow& w, costmap::UpdateRegion& region) {
  if (w.empty()) return;
  dirty_.push_back(w);
  // Cell centres, so the master's window_for() maps back to exactly these cells.
  const auto lo = grid_.map_to_world(w.min_x, w.min_y);
  const auto hi = grid_.map_to_world(w.max_x - 1, w.max_y - 1);
  costmap::Bounds b;
  b.expand(lo.x(), lo.y());
  b.expand(hi.x(), hi.y());
  region.add(b);
}

void SocialLayer::update_bounds(const costmap::UpdateInput& input, costmap::UpdateRegion& region) {
  // Once per person and update, before anything changes: a non-finite pose is an input error,
  // not a person to leave out (the drawing's comparisons would drop her without a word).
  for (const auto& p : input.people) {
    const bool position = std::isfinite(p.pose.x) && std::isfinite(p.pose.y);
    const bool heading = !p.heading_known || std::isfinite(p.pose.yaw);
    const bool velocity = std::isfinite(p.velocity.x()) && std::isfinite(p.velocity.y());
    if (!(position && heading && velocity)) throw_bad_person(name(), p);
  }
  next_.clear();
  for (const auto& p : input.people) next_.push_back(make_footprint(p));
  match_of_.assign(next_.size(), -1);
  if (redraw_all_) {
    for (const auto& f : drawn_) mark_dirty(f.cells, region);
    for (const auto& f : next_) mark_dirty(f.cells, region);
    redraw_all_ = false;
  } else {
    matched_.assign(drawn_.size(), 0);
    for (std::size_t i = 0; i < next_.size(); ++i) {
      const Footprint& f = next_[i];
      if (i < drawn_.size() && !matched_[i] && drawn_[i].same_shape(f)) {
        match_of_[i] = static_cast<int>(i);
      } else {
        for (std::size_t j = 0; j < drawn_.size() && match_of_[i] < 0; ++j) {
          if (!matched_[j] && drawn_[j].same_shape(f)) match_of_[i] = static_cast<int>(j);
        }
      }
      if (match_of_[i] >= 0) {
        matched_[static_cast<std::size_t>(match_of_[i])] = 1;
      } else {
        mark_dirty(f.cells, region);
      }
    }
    for (std::size_t j = 0; j < drawn_.size(); ++j) {
      if (!matched_[j]) mark_dirty(drawn_[j].cells, region);
    }
  }
  // What each person sees: an unchanged zone keeps its mask (empty: it saw every cell). A match
  // means redraw_all_ was not set, so the option, the occluders and the grid are those the mask
  // was made with. A new or changed zone gets its own.
  if (occluding()) {
    for (std::size_t i = 0; i < next_.size(); ++i) {
      const int j = match_of_[i];
      if (j >= 0) {
        next_[i].visible = std::move(drawn_[static_cast<std::size_t>(j)].visible);
      } else {
        compute_visibility(next_[i]);
      }
    }
  }
  std::swap(drawn_, next_);
  // The bands to redraw, ready before prepare() (or assist()) draws them on either thread.
  build_dirty_spans();
  bands_ = (span_y1_ - span_y0_ + kBandRows - 1) / kBandRows;
  next_band_.store(0, std::memory_order_relaxed);
  dirty_.clear();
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
    row_first_.push_back(static_cast<int>(spans_.size()));
  }
}

void SocialLayer::prepare() {
  // Redraw every changed region from scratch: clear the union of the dirty windows, then draw
  // every zone touching it once (restricted to the dirty cells), band by band; the owner's
  // assist() may take some of the bands meanwhile.
  draw_bands();
}

void SocialLayer::assist() { draw_bands(); }

void SocialLayer::draw_bands() {
  auto& data = grid_.data();
  for (;;) {
    const int b = next_band_.fetch_add(1, std::memory_order_relaxed);
    if (b >= bands_) return;
    const int y_begin = span_y0_ + b * kBandRows, y_end = std::min(span_y1_, y_begin + kBandRows);
    for (int y = y_begin; y < y_end; ++y) {
      std::uint8_t* row = data.data() + grid_.index(0, y);
      for (int k = row_first_[y - span_y0_]; k < row_first_[y - span_y0_ + 1]; ++k)
        std::fill(row + spans_[k].x0, row + spans_[k].x1, costmap::kFreeSpace);
    }
    for (const auto& f : drawn_) {
      if (f.cells.min_y < y_end && f.cells.max_y > y_begin) draw(f, y_begin, y_end);
    }
  }
}

void SocialLayer::update_costs(costmap::Costmap2D& master, const CellWindow& window) {
  prepare();  // nothing left to draw when the LayeredCostmap called it
  if (!master.same_geometry(grid_)) return;
  if (params_.combine == costmap::CombineMode::kMax) {
    combine_max(master, grid_, master.clip(window));  // as costmap::combine clips
  } else {
    costmap::combine(master, grid_, window, params_.combine);
  }
}

void SocialLayer::draw(const Footprint& f, int y_begin, int y_end) {
  if (f.visible.empty()) {
    draw_zone<false>(f, y_begin, y_end);
  } else {
    draw_zone<true>(f, y_begin, y_end);
  }
}

template <bool kMasked>
void SocialLayer::draw_zone(const Footprint& f, int y_begin, int y_end) {
  const double res = grid_.resolution();
  const double ct = std::cos(f.yaw), st = std::sin(f.yaw);
  const GaussianForm front = gaussian_form(f.yaw, f.sigma_front, f.sigma_side);
  const GaussianForm rear = gaussian_form(f.yaw, f.sigma_rear, f.sigma_side);
  const double amp = params_.amplitude;
  const double e_cut = cutoff_exponent();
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
  // r(dx + h) = r(dx) * exp(-2 a h^2): two multiplications per cell instead of exp(). The costs
  // stay exactly those of the per-cell definition amp * exp(-e) truncated:
  //  - the runs of a row (intimate disc, ring, Gaussian part, front/rear) are found exactly
  //    with the per-cell tests (each is monotone along the row);
  //  - the product is re-seeded with exp() every kReseed cells; its relative error is then
  //    below `drift` (products: 64^2 * 2^-53; cell centres not exactly h apart: ~ulp(x) times
  //    the exponent's slope), and the product is used only where that cannot matter: where it
  //    lies within kGuard of an integer, or within 1e-7 (relative) of the cut-off, the cell is
  //    evaluated with exp() as before. Where drift could exceed 1e-10, every cell uses exp().
  constexpr int kReseed = 64;
  constexpr double kGuard = 1e-6;
  const double slope = 2.0 * (std::max(std::abs(front.a), std::abs(rear.a)) +
                              std::max(std::abs(front.b), std::abs(rear.b))) * (f.radius + res);
  const double x_end = grid_.origin_x() + grid_.size_x() * res;
  const double mag = std::max({std::abs(grid_.origin_x()), std::abs(x_end), std::abs(f.x)}) + 1.0;
  const double drift = 1e-12 + 1e-15 * slope * (mag + kReseed * res);
  const bool incremental = amp > 0.0 && amp < 1e6 && drift < 1e-10;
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
  const int y_lo = std::max({f.cells.min_y, span_y0_, y_begin}),
            y_hi = std::min({f.cells.max_y, span_y1_, y_end});
  // A monotone predicate (false then true) on [lo, hi): the first index where it holds, or hi.
  // Starts at a guess and walks, so a good guess costs one or two evaluations.
  auto first_true = [](int lo, int hi, double guess, auto pred) {
    int m = guess <= lo ? lo : guess >= hi ? hi : static_cast<int>(guess);
    if (m < hi && pred(m)) {
      while (m > lo && pred(m - 1)) --m;
    } else {
      while (m < hi && !pred(m)) ++m;
    }
    return m;
  };
  const int x_lo = f.cells.min_x, x_hi = f.cells.max_x;
  for (int my = y_lo; my < y_hi; ++my) {
    const int s_first = row_first_[my - span_y0_], s_last = row_first_[my - span_y0_ + 1];
    if (s_first == s_last) continue;
    const double dy = oy + (my + 0.5) * res - fy;
    const double dy2 = dy * dy;
    if (dy2 > rad2 || x_lo >= x_hi) continue;
    const double side_y = st * dy;
    std::uint8_t* row = data.data() + grid_.index(0, my);
    // Under line_of_sight: seen[mx - x_lo] is 0 where the person does not see the cell.
    const std::uint8_t* seen =
        kMasked ? f.visible.data() + static_cast<std::size_t>(my - f.cells.min_y) *
                                         static_cast<std::size_t>(x_hi - x_lo)
                : nullptr;
    auto dx_of = [&](int m) { return ox + (m + 0.5) * res - fx; };
    auto r2_of = [&](int m) {
      const double dx = dx_of(m);
      return dx * dx + dy2;
    };
    // Every cell of [from, to) exactly as the per-cell definition draws it.
    auto draw_general = [&](int from, int to) {
      for (int mx = from; mx < to; ++mx) {
        const double dx = dx_of(mx);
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
          const GaussianForm& form = ct * dx + side_y > 0.0 ? front : rear;
          const double e = form.exponent(dx, dy);
          if (e >= e_cut) continue;
          const double g = amp * std::exp(-e);
          c = static_cast<std::uint8_t>(std::min(g, double{costmap::kMaxNonObstacle}));
          if (c == 0) continue;
        }
        if constexpr (kMasked) {
          if (!seen[mx - x_lo]) continue;
        }
        std::uint8_t& cell = row[mx];
        if (cell < c) cell = c;
      }
    };
    // Gaussian cells [p0, p1) of one form (no sectors): the product recurrence. Returns where
    // it stopped (p1, or earlier if the product could under/overflow; the rest is general).
    // (always_inline: otherwise GCC keeps these lambdas out of line and reads every capture
    // from memory on each cell.)
    auto draw_product = [&](int p0, int p1, const GaussianForm& form,
                            double q) __attribute__((always_inline)) {
      double g = 0.0, r = 1.0;
      int steps = kReseed;
      for (int mx = p0; mx < p1; ++mx) {
        if (steps == kReseed) {
          const double dx = dx_of(mx);
          const double e = form.exponent(dx, dy);
          if (!(e < 500.0)) return mx;
          g = amp * std::exp(-e);
          r = std::exp(-(form.a * (2.0 * dx * h + h * h) + 2.0 * form.b * h * dy));
          if (!(r < 1e100)) return mx;
          steps = 0;
        } else {
          g *= r;
          r *= q;
          ++steps;
        }
        if (g <= g_lo) continue;  // certainly e >= e_cut
        std::uint8_t c;
        const int t = g >= 253.0 ? 253 : static_cast<int>(g);
        const double frac = g - t;
        if (g < g_hi || (t < 253 && (frac < kGuard || frac > 1.0 - kGuard))) {
          // Near the cut-off or a cost boundary: decide with the exact exponent and exp().
          const double dx = dx_of(mx);
          const double e = form.exponent(dx, dy);
          if (e >= e_cut) continue;
          const double ge = amp * std::exp(-e);
          c = static_cast<std::uint8_t>(std::min(ge, double{costmap::kMaxNonObstacle}));
        } else {
          c = static_cast<std::uint8_t>(std::min(t, int{costmap::kMaxNonObstacle}));
        }
        if (c == 0) continue;
        if constexpr (kMasked) {
          if (!seen[mx - x_lo]) continue;
        }
        std::uint8_t& cell = row[mx];
        if (cell < c) cell = c;
      }
      return p1;
    };
    // Gaussian cells [from, to) (all with inner2 < r2 <= min(rad2, maxr2)).
    auto draw_gaussian = [&](int from, int to) __attribute__((always_inline)) {
      if (from >= to) return;
      if (nz != 0 || !incremental) {
        draw_general(from, to);
        return;
      }
      // front(m) is monotone in m (dx is), so the run splits once into front and rear cells.
      const double guess = ct != 0.0 ? (fx - side_y / ct - ox) / res - 0.5 : from;
      int sw;
      bool first_front;
      if (ct >= 0.0) {
        sw = first_true(from, to, guess, [&](int m) { return ct * dx_of(m) + side_y > 0.0; });
        first_front = false;
      } else {
        sw = first_true(from, to, guess, [&](int m) { return !(ct * dx_of(m) + side_y > 0.0); });
        first_front = true;
      }
      int stop = draw_product(from, sw, first_front ? front : rear, first_front ? q_front : q_rear);
      draw_general(stop, sw);
      stop = draw_product(sw, to, first_front ? rear : front, first_front ? q_rear : q_front);
      draw_general(stop, to);
    };
    // r2 along the row falls to its minimum near the person's column and rises again, so
    // {r2 <= T} is one run [lo, hi), found exactly from the analytic guess.
    int mc = static_cast<int>(
        std::clamp(std::floor((fx - ox) / res), double(x_lo), double(x_hi - 1)));
    {
      const double r2c = r2_of(mc);
      if (mc > x_lo && r2_of(mc - 1) < r2c) --mc;
      else if (mc + 1 < x_hi && r2_of(mc + 1) < r2c) ++mc;
    }
    auto run_of = [&](double t, int& lo, int& hi) __attribute__((always_inline)) {
      if (!(r2_of(mc) <= t)) {
        lo = hi = mc;
        return;
      }
      const double half = std::sqrt(std::max(0.0, t - dy2));
      lo = first_true(x_lo, mc, std::ceil((fx - half - ox) / res - 0.5),
                      [&](int m) { return r2_of(m) <= t; });
      hi = first_true(mc + 1, x_hi, std::floor((fx + half - ox) / res - 0.5) + 1.0,
                      [&](int m) { return r2_of(m) > t; });
    };
    int a_lo, a_hi, b_lo, b_hi, i_lo, i_hi;
    run_of(std::min(rad2, maxr2), a_lo, a_hi);  // may carry a Gaussian cost
    run_of(std::min(inner2, rad2), b_lo, b_hi);  // intimate disc or ring
    run_of(std::min(ri2, rad2), i_lo, i_hi);     // intimate disc (inside [b_lo, b_hi))
    // (The mask comes as arguments, not captures: the unmasked closure stays {row}.)
    auto raise = [row](int from, int to, std::uint8_t c, [[maybe_unused]] const std::uint8_t* mask,
                       [[maybe_unused]] int mask_x0) {
      for (int mx = from; mx < to; ++mx) {
        if constexpr (kMasked) {
          if (!mask[mx - mask_x0]) continue;
        }
        row[mx] = std::max(row[mx], c);
      }
    };
    for (int s = s_first; s < s_last; ++s) {
      const int a = std::max(spans_[s].x0, x_lo), b = std::min(spans_[s].x1, x_hi);
      if (a >= b) continue;
      if (i_lo < i_hi) {
        raise(std::max(a, b_lo), std::min(b, i_lo), costmap::kInscribedInflatedObstacle, seen, x_lo);
        raise(std::max(a, i_lo), std::min(b, i_hi), intimate_cost, seen, x_lo);
        raise(std::max(a, i_hi), std::min(b, b_hi), costmap::kInscribedInflatedObstacle, seen, x_lo);
      } else {
        raise(std::max(a, b_lo), std::min(b, b_hi), costmap::kInscribedInflatedObstacle, seen, x_lo);
      }
      draw_gaussian(std::max(a, a_lo), std::min({b, a_hi, b_lo}));
      draw_gaussian(std::max({a, a_lo, b_hi}), std::min(b, a_hi));
    }
  }
}

}  // namespace proxnav::proxemics
