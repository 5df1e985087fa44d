#include "proxnav/io/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "proxnav/io/costmap_render.hpp"

namespace proxnav::io {
namespace {

constexpr const char* kFont = "DejaVu Sans";

/// A cairo RGB24 surface + context, copied into an RgbImage at the end.
class Canvas {
 public:
  Canvas(int w, int h) {
    if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide)
      throw std::invalid_argument("plot size out of range: " + std::to_string(w) + " x " + std::to_string(h));
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
    cr_ = cairo_create(surface_);
    if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
      cairo_destroy(cr_);
      cairo_surface_destroy(surface_);
      throw std::runtime_error("cannot create a cairo surface");
    }
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
  }
  ~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;
  cairo_t* cr() { return cr_; }

  void draw_image(const RgbImage& img, int x0, int y0) {
    cairo_surface_flush(surface_);
    unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    const int w = cairo_image_surface_get_width(surface_), h = cairo_image_surface_get_height(surface_);
    for (int y = 0; y < img.height; ++y) {
      const int py = y0 + y;
      if (py < 0 || py >= h) continue;
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(py) * stride);
      for (int x = 0; x < img.width; ++x) {
        const int px = x0 + x;
        if (px < 0 || px >= w) continue;
        const Rgb c = img.at(x, y);
        row[px] = 0xFF000000u | (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
      }
    }
    cairo_surface_mark_dirty(surface_);
  }

  RgbImage image() {
    cairo_surface_flush(surface_);
    const int w = cairo_image_surface_get_width(surface_), h = cairo_image_surface_get_height(surface_);
    RgbImage out(w, h);
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    for (int y = 0; y < h; ++y) {
      const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < w; ++x) {
        const std::uint32_t p = row[x];
        out.set(x, y, {static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 8),
                       static_cast<std::uint8_t>(p)});
      }
    }
    return out;
  }

 private:
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

void set_colour(cairo_t* cr, Rgb c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, alpha);
}

void font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, kFont, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

/// Text anchored at (x, y): ax 0 left, 0.5 centre, 1 right; y is the baseline.
void text(cairo_t* cr, double x, double y, const std::string& s, double ax = 0.0) {
  cairo_move_to(cr, x - ax * text_width(cr, s), y);
  cairo_show_text(cr, s.c_str());
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  /// Applies the frame's fixed limits and a margin; a degenerate range gets a unit width.
  void finish(std::optional<double> fix_lo, std::optional<double> fix_hi, double margin) {
    if (!(lo <= hi)) {
      lo = 0.0;
      hi = 1.0;
    }
    if (hi - lo < 1e-12) {
      const double d = std::max(std::abs(lo) * 0.1, 0.5);
      lo -= d;
      hi += d;
    } else {
      const double m = (hi - lo) * margin;
      lo -= m;
      hi += m;
    }
    if (fix_lo) lo = *fix_lo;
    if (fix_hi) hi = *fix_hi;
    if (!(hi > lo)) hi = lo + 1.0;
  }
};

/// The plot area in pixels and the mapping from data to pixels.
struct Axes {
  double left, top, right, bottom;  // pixels
  Range x, y;
  double px(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * (right - left); }
  double py(double v) const { return bottom - (v - y.lo) / (y.hi - y.lo) * (bottom - top); }
};

Axes make_axes(const PlotFrame& f, Range x, Range y) {
  Axes a{86.0, f.title.empty() ? 20.0 : 52.0, f.width - 24.0, f.height - 64.0, x, y};
  if (a.right - a.left < 50 || a.bottom - a.top < 50) throw std::invalid_argument("plot too small");
  return a;
}

void draw_frame_text(cairo_t* cr, const PlotFrame& f, const Axes& a) {
  set_colour(cr, {20, 20, 20});
  if (!f.title.empty()) {
    font(cr, 20, true);
    text(cr, f.width / 2.0, 32, f.title, 0.5);
  }
  font(cr, 15);
  if (!f.x_label.empty()) text(cr, (a.left + a.right) / 2, f.height - 14.0, f.x_label, 0.5);
  if (!f.y_label.empty()) {
    cairo_save(cr);
    cairo_translate(cr, 22, (a.top + a.bottom) / 2);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, f.y_label, 0.5);
    cairo_restore(cr);
  }
}

void draw_y_axis(cairo_t* cr, const Axes& a) {
  const auto ticks = nice_ticks(a.y.lo, a.y.hi);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  font(cr, 13);
  for (double t : ticks) {
    const double y = std::round(a.py(t)) + 0.5;
    set_colour(cr, {225, 225, 225});
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, a.left, y);
    cairo_line_to(cr, a.right, y);
    cairo_stroke(cr);
    set_colour(cr, {40, 40, 40});
    cairo_move_to(cr, a.left - 6, y);
    cairo_line_to(cr, a.left, y);
    cairo_stroke(cr);
    text(cr, a.left - 9, y + 4.5, tick_label(t, step), 1.0);
  }
}

void draw_x_ticks(cairo_t* cr, const Axes& a) {
  const auto ticks = nice_ticks(a.x.lo, a.x.hi, 8);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  font(cr, 13);
  for (double t : ticks) {
    const double x = std::round(a.px(t)) + 0.5;
    set_colour(cr, {225, 225, 225});
    cairo_set_line_width(cr, 1);
    cairo_move_to(cr, x, a.top);
    cairo_line_to(cr, x, a.bottom);
    cairo_stroke(cr);
    set_colour(cr, {40, 40, 40});
    cairo_move_to(cr, x, a.bottom);
    cairo_line_to(cr, x, a.bottom + 6);
    cairo_stroke(cr);
    text(cr, x, a.bottom + 22, tick_label(t, step), 0.5);
  }
}

void draw_box_outline(cairo_t* cr, const Axes& a) {
  set_colour(cr, {40, 40, 40});
  cairo_set_line_width(cr, 1.2);
  cairo_rectangle(cr, a.left + 0.5, a.top + 0.5, a.right - a.left - 1, a.bottom - a.top - 1);
  cairo_stroke(cr);
}

struct LegendEntry {
  std::string label;
  Rgb colour;
  bool filled;  // a swatch (shade) instead of a line sample
};

/// Draws the legend in the corner of the plot area that covers the fewest of `points` (pixels).
void draw_legend(cairo_t* cr, const Axes& a, const std::vector<LegendEntry>& entries,
                 const std::vector<std::array<double, 2>>& points) {
  if (entries.empty()) return;
  font(cr, 14);
  double w = 0;
  for (const auto& e : entries) w = std::max(w, text_width(cr, e.label));
  const double row = 22, bw = w + 56, bh = row * static_cast<double>(entries.size()) + 10;
  // Corners: top right, bottom right, top left, bottom left; ties keep the earlier.
  const std::array<std::array<double, 2>, 4> corners{{{a.right - bw - 10, a.top + 10},
                                                      {a.right - bw - 10, a.bottom - bh - 10},
                                                      {a.left + 10, a.top + 10},
                                                      {a.left + 10, a.bottom - bh - 10}}};
  std::size_t best = 0, best_count = std::numeric_limits<std::size_t>::max();
  for (std::size_t c = 0; c < corners.size(); ++c) {
    std::size_t n = 0;
    for (const auto& p : points) {
      if (p[0] >= corners[c][0] - 4 && p[0] <= corners[c][0] + bw + 4 && p[1] >= corners[c][1] - 4 &&
          p[1] <= corners[c][1] + bh + 4)
        ++n;
    }
    if (n < best_count) {
      best = c;
      best_count = n;
    }
  }
  const double x0 = corners[best][0], y0 = corners[best][1];
  cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
  cairo_rectangle(cr, x0, y0, bw, bh);
  cairo_fill_preserve(cr);
  set_colour(cr, {150, 150, 150});
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double cy = y0 + 5 + row * (static_cast<double>(i) + 0.5);
    if (entries[i].filled) {
      set_colour(cr, entries[i].colour);
      cairo_rectangle(cr, x0 + 10, cy - 7, 28, 14);
      cairo_fill(cr);
    } else {
      set_colour(cr, entries[i].colour);
      cairo_set_line_width(cr, 3);
      cairo_move_to(cr, x0 + 10, cy);
      cairo_line_to(cr, x0 + 38, cy);
      cairo_stroke(cr);
    }
    set_colour(cr, {20, 20, 20});
    text(cr, x0 + 46, cy + 5, entries[i].label);
  }
}

double type7_quantile(const std::vector<double>& sorted, double q) {
  const double h = (static_cast<double>(sorted.size()) - 1.0) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Rgb palette_colour(std::size_t i) {
  // Okabe–Ito (colour-blind safe), black last.
  static const Rgb kPalette[] = {{0, 114, 178},  {213, 94, 0},  {0, 158, 115}, {204, 121, 167},
                                 {230, 159, 0},  {86, 180, 233}, {240, 228, 66}, {0, 0, 0}};
  return kPalette[i % 8];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-300) return {lo};
  target = std::max(2, target);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (raw <= step * 1.0000001) break;
  }
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0; k < 1000; ++k) {
    const double t = first + k * step;
    if (t > hi + step * 1e-9) break;
    out.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return out;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  const double s = std::abs(step);
  if (s > 0 && std::isfinite(s)) {
    while (decimals < 10 && std::abs(s * std::pow(10.0, decimals) - std::round(s * std::pow(10.0, decimals))) > 1e-6)
      ++decimals;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string out = buf;
  if (out.size() > 1 && out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

BoxStats box_stats(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  BoxStats b;
  b.n = values.size();
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    b.q1 = b.median = b.q3 = b.whisker_lo = b.whisker_hi = nan;
    return b;
  }
  std::sort(values.begin(), values.end());
  b.q1 = type7_quantile(values, 0.25);
  b.median = type7_quantile(values, 0.5);
  b.q3 = type7_quantile(values, 0.75);
  const double iqr = b.q3 - b.q1;
  b.whisker_lo = b.q1;
  b.whisker_hi = b.q3;
  for (double v : values) {
    if (v >= b.q1 - 1.5 * iqr) {
      b.whisker_lo = std::min(v, b.q1);
      break;
    }
  }
  for (auto it = values.rbegin(); it != values.rend(); ++it) {
    if (*it <= b.q3 + 1.5 * iqr) {
      b.whisker_hi = std::max(*it, b.q3);
      break;
    }
  }
  return b;
}

RgbImage line_plot(const PlotFrame& frame, const std::vector<LineSeries>& series,
                   const std::vector<XShade>& shades) {
  Range xr, yr;
  for (const auto& s : series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
    }
  }
  xr.finish(frame.x_min, frame.x_max, 0.0);
  yr.finish(frame.y_min, frame.y_max, 0.05);
  Canvas c(frame.width, frame.height);
  cairo_t* cr = c.cr();
  const Axes a = make_axes(frame, xr, yr);

  cairo_save(cr);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_clip(cr);
  for (const auto& sh : shades) {
    set_colour(cr, sh.colour, sh.alpha);
    for (const auto& [x0, x1] : sh.intervals) {
      const double p0 = a.px(std::min(x0, x1)), p1 = a.px(std::max(x0, x1));
      cairo_rectangle(cr, p0, a.top, std::max(1.0, p1 - p0), a.bottom - a.top);
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
  draw_y_axis(cr, a);
  draw_x_ticks(cr, a);

  cairo_save(cr);
  cairo_rectangle(cr, a.left, a.top, a.right - a.left, a.bottom - a.top);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.connect) {
      set_colour(cr, s.colour);
      cairo_set_line_width(cr, s.width_px);
      bool pen = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          pen = false;
          continue;
        }
        if (pen) cairo_line_to(cr, a.px(s.x[i]), a.py(s.y[i]));
        else cairo_move_to(cr, a.px(s.x[i]), a.py(s.y[i]));
        pen = true;
      }
      cairo_stroke(cr);
    }
    if (s.marker_radius_px > 0.0) {
      set_colour(cr, s.colour, 0.7);
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, a.px(s.x[i]), a.py(s.y[i]), s.marker_radius_px, 0.0, 2.0 * M_PI);
      }
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);
  draw_box_outline(cr, a);
  draw_frame_text(cr, frame, a);
  if (frame.legend) {
    std::vector<LegendEntry> entries;
    for (const auto& s : series)
      if (!s.label.empty()) entries.push_back({s.label, s.colour, false});
    for (const auto& sh : shades)
      if (!sh.label.empty()) entries.push_back({sh.label, sh.colour, true});
    std::vector<std::array<double, 2>> pts;
    for (const auto& s : series)
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.push_back({a.px(s.x[i]), a.py(s.y[i])});
    draw_legend(cr, a, entries, pts);
  }
  return c.image();
}

RgbImage group_plot(const PlotFrame& frame, const std::vector<Group>& groups) {
  Range xr, yr;
  xr.lo = 0.5;
  xr.hi = static_cast<double>(std::max<std::size_t>(1, groups.size())) + 0.5;
  for (const auto& g : groups)
    for (double v : g.values) yr.add(v);
  yr.finish(frame.y_min, frame.y_max, 0.08);
  PlotFrame f = frame;
  Canvas c(f.width, f.height);
  cairo_t* cr = c.cr();
  Axes a = make_axes(f, xr, yr);
  a.bottom -= 18;  // room for "n = ..." under the group labels
  draw_y_axis(cr, a);

  const double slot = (a.right - a.left) / static_cast<double>(std::max<std::size_t>(1, groups.size()));
  const double bw = std::min(slot * 0.3, 120.0);
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    const double cx = a.px(static_cast<double>(gi) + 1.0) - bw * 0.45;
    const BoxStats b = box_stats(g.values);
    set_colour(cr, {20, 20, 20});
    font(cr, 15, true);
    text(cr, a.px(static_cast<double>(gi) + 1.0), a.bottom + 22, g.label, 0.5);
    font(cr, 12);
    text(cr, a.px(static_cast<double>(gi) + 1.0), a.bottom + 40, "n = " + std::to_string(b.n), 0.5);
    if (b.n == 0) continue;
    // Box.
    set_colour(cr, g.colour, 0.25);
    cairo_rectangle(cr, cx - bw / 2, a.py(b.q3), bw, std::max(1.0, a.py(b.q1) - a.py(b.q3)));
    cairo_fill_preserve(cr);
    set_colour(cr, g.colour);
    cairo_set_line_width(cr, 1.8);
    cairo_stroke(cr);
    // Median, whiskers.
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, cx - bw / 2, a.py(b.median));
    cairo_line_to(cr, cx + bw / 2, a.py(b.median));
    cairo_stroke(cr);
    cairo_set_line_width(cr, 1.5);
    for (auto [from, to] : {std::pair{b.q3, b.whisker_hi}, std::pair{b.q1, b.whisker_lo}}) {
      cairo_move_to(cr, cx, a.py(from));
      cairo_line_to(cr, cx, a.py(to));
      cairo_move_to(cr, cx - bw / 4, a.py(to));
      cairo_line_to(cr, cx + bw / 4, a.py(to));
      cairo_stroke(cr);
    }
    // Points, jittered by a fixed low-discrepancy sequence.
    std::size_t k = 0;
    for (double v : g.values) {
      if (!std::isfinite(v)) continue;
      const double j = std::fmod(0.5 + 0.6180339887498949 * static_cast<double>(k++), 1.0);
      const double x = cx + bw / 2 + 8 + j * bw * 0.7;
      set_colour(cr, g.colour, 0.6);
      cairo_arc(cr, x, a.py(v), 3.0, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
  draw_box_outline(cr, a);
  draw_frame_text(cr, f, a);
  return c.image();
}

namespace {
/// The view's pixel rectangle {x0, y0, x1, y1} in the full render at scale s (clamped to it).
std::array<int, 4> view_pixels(const costmap::Costmap2D& map, int s,
                               const std::optional<std::array<double, 4>>& view) {
  const int fw = map.size_x() * s, fh = map.size_y() * s;
  if (!view) return {0, 0, fw, fh};
  const double res = map.resolution();
  const auto& v = *view;
  int x0 = static_cast<int>(std::floor((v[0] - map.origin_x()) / res)) * s;
  int x1 = static_cast<int>(std::ceil((v[2] - map.origin_x()) / res)) * s;
  int y0 = static_cast<int>(std::floor(static_cast<double>(map.size_y()) - (v[3] - map.origin_y()) / res)) * s;
  int y1 = static_cast<int>(std::ceil(static_cast<double>(map.size_y()) - (v[1] - map.origin_y()) / res)) * s;
  x0 = std::clamp(x0, 0, fw);
  x1 = std::clamp(x1, x0, fw);
  y0 = std::clamp(y0, 0, fh);
  y1 = std::clamp(y1, y0, fh);
  return {x0, y0, x1, y1};
}
}  // namespace

std::array<double, 2> map_pixel(const costmap::Costmap2D& map, int scale,
                                const std::optional<std::array<double, 4>>& view, double x_m,
                                double y_m) {
  const int s = std::clamp(scale, 1, 16);
  const auto v = view_pixels(map, s, view);
  const double res = map.resolution();
  const double col = (x_m - map.origin_x()) / res * s - v[0];
  const double row = (static_cast<double>(map.size_y()) - (y_m - map.origin_y()) / res) * s - v[1];
  return {col, row};
}

RgbImage map_overlay(const costmap::Costmap2D& map, const MapOverlay& o) {
  const int s = std::clamp(o.scale, 1, 16);
  RenderOptions ro;
  ro.scale = s;
  ro.labels = false;
  ro.legend = false;
  const RgbImage full = render_costmap(map, {}, ro);
  const auto [cx0, cy0, cx1, cy1] = view_pixels(map, s, o.view);
  if (cx1 - cx0 < 1 || cy1 - cy0 < 1) throw std::invalid_argument("map_overlay: the view does not overlap the map");
  RgbImage crop(cx1 - cx0, cy1 - cy0);
  for (int y = cy0; y < cy1; ++y)
    for (int x = cx0; x < cx1; ++x) crop.set(x - cx0, y - cy0, full.at(x, y));

  const int legend_rows = static_cast<int>(o.legend.size());
  const int legend_h = legend_rows > 0 ? 12 + 22 * legend_rows : 0;
  const int w = std::max(crop.width, 360);
  const int h = kMapTitleHeight + crop.height + legend_h;
  Canvas c(w, h);
  cairo_t* cr = c.cr();
  c.draw_image(crop, 0, kMapTitleHeight);
  const double ppm = s / map.resolution();
  auto pix = [&](const geometry::Vec2& p) {
    const auto q = map_pixel(map, s, o.view, p.x(), p.y());
    return std::array<double, 2>{q[0], q[1] + kMapTitleHeight};
  };

  cairo_save(cr);
  cairo_rectangle(cr, 0, kMapTitleHeight, crop.width, crop.height);
  cairo_clip(cr);
  for (const auto& poly : o.regions) {
    if (poly.size() < 2) continue;
    cairo_set_source_rgba(cr, 0.55, 0.55, 0.55, 0.18);
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto q = pix(poly[i]);
      if (i == 0) cairo_move_to(cr, q[0], q[1]);
      else cairo_line_to(cr, q[0], q[1]);
    }
    cairo_close_path(cr);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.9);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const auto& p : o.paths) {
    if (p.points.size() < 2) continue;
    set_colour(cr, p.colour, p.alpha);
    cairo_set_line_width(cr, p.width_px);
    const double dash[] = {3.0 * p.width_px, 2.5 * p.width_px};
    if (p.dashed) cairo_set_dash(cr, dash, 2, 0);
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const auto q = pix(p.points[i]);
      if (i == 0) cairo_move_to(cr, q[0], q[1]);
      else cairo_line_to(cr, q[0], q[1]);
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (const auto& m : o.markers) {
    const auto q = pix(m.position);
    const double r = std::max(3.0, m.radius_m * ppm);
    set_colour(cr, m.colour, 0.45);
    cairo_new_path(cr);  // show_text leaves a current point; arc would join it
    cairo_arc(cr, q[0], q[1], r, 0, 2 * M_PI);
    cairo_fill_preserve(cr);
    set_colour(cr, m.colour, 0.9);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    if (m.heading_rad) {
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, q[0], q[1]);
      cairo_line_to(cr, q[0] + r * std::cos(*m.heading_rad), q[1] - r * std::sin(*m.heading_rad));
      cairo_stroke(cr);
    }
    if (!m.label.empty()) {
      font(cr, 13, true);
      set_colour(cr, {20, 20, 20});
      text(cr, q[0], q[1] - r - 5, m.label, 0.5);
    }
  }
  // 1 m scale bar, lower right of the map.
  if (ppm * 1.0 < crop.width * 0.5) {
    const double x1 = crop.width - 14.0, x0 = x1 - ppm, y = kMapTitleHeight + crop.height - 14.0;
    cairo_set_source_rgba(cr, 1, 1, 1, 0.8);
    cairo_rectangle(cr, x0 - 6, y - 20, ppm + 12, 28);
    cairo_fill(cr);
    set_colour(cr, {20, 20, 20});
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x1, y);
    cairo_stroke(cr);
    font(cr, 12);
    text(cr, (x0 + x1) / 2, y - 6, "1 m", 0.5);
  }
  cairo_restore(cr);

  set_colour(cr, {20, 20, 20});
  font(cr, 16, true);
  text(cr, 8, 21, o.title);
  font(cr, 14);
  for (int i = 0; i < legend_rows; ++i) {
    const double cy = kMapTitleHeight + crop.height + 6 + 22 * (i + 0.5);
    set_colour(cr, o.legend[static_cast<std::size_t>(i)].second);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, 10, cy);
    cairo_line_to(cr, 38, cy);
    cairo_stroke(cr);
    set_colour(cr, {20, 20, 20});
    text(cr, 46, cy + 5, o.legend[static_cast<std::size_t>(i)].first);
  }
  return c.image();
}

}  // namespace proxnav::io
