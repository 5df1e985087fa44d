// Small cairo plots: line series with shaded x-intervals, box + strip plots of groups, and robot
// paths drawn over a rendered map. Rendered to RgbImage (pixels testable), written as PNG.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/io/image.hpp"

namespace proxnav::io {

/// The i-th colour of a fixed, colour-blind-friendly palette (cycles after 8).
Rgb palette_colour(std::size_t i);

/// Axes and frame of a plot. Unset limits are taken from the data (with a 5% margin).
struct PlotFrame {
  int width = 1000;   ///< [px]
  int height = 600;   ///< [px]
  std::string title;
  std::string x_label;
  std::string y_label;
  std::optional<double> x_min, x_max, y_min, y_max;
  bool legend = true;
};

/// A polyline (x[i], y[i]); non-finite points break the line.
struct LineSeries {
  std::string label;
  std::vector<double> x, y;
  Rgb colour{31, 119, 180};
  double width_px = 2.0;
  bool connect = true;            ///< draw the polyline (false: points only, a scatter plot)
  double marker_radius_px = 0.0;  ///< > 0: a translucent dot at every finite point
};

/// Shaded vertical bands [x0, x1] (e.g. "person in the doorway"); one legend entry per shade.
struct XShade {
  std::string label;
  std::vector<std::pair<double, double>> intervals;
  Rgb colour{200, 200, 200};
  double alpha = 1.0;  ///< opacity (overlapping shades of several series blend)
};

/// One group of a box/strip plot (e.g. a condition's values of one metric).
struct Group {
  std::string label;
  std::vector<double> values;  ///< non-finite values are ignored
  Rgb colour{31, 119, 180};
};

/// About 4–8 round tick positions covering [lo, hi] (steps 1, 2, 2.5 or 5 × 10^k).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// Tick text with as many decimals as the step needs ("0.25", "10", "-1.5").
std::string tick_label(double value, double step);

/// Five-number summary of a box plot: quartiles by linear interpolation (type 7), whiskers at the
/// most extreme values within 1.5 IQR of the box. NaN everywhere when there is no finite value.
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, whisker_lo = 0, whisker_hi = 0;
  std::size_t n = 0;
};
BoxStats box_stats(std::vector<double> values);

/// Line plot: shades first, then the series (lines, then their dots), axes with ticks, labels,
/// title, legend.
RgbImage line_plot(const PlotFrame& frame, const std::vector<LineSeries>& series,
                   const std::vector<XShade>& shades = {});
/// One box (quartiles, median, whiskers) per group with every value drawn as a point beside it
/// (deterministic horizontal jitter); the group labels under the x axis, n under each label.
RgbImage group_plot(const PlotFrame& frame, const std::vector<Group>& groups);

/// A path drawn on a map.
struct MapPath {
  std::vector<geometry::Vec2> points;  ///< [m]
  Rgb colour{31, 119, 180};
  double width_px = 1.5;
  double alpha = 0.5;                  ///< opacity (many overlaid paths stay readable)
  bool dashed = false;
};

/// A marked point on a map (a person or a start): a disc of `radius_m`, a heading arrow when set.
struct MapMarker {
  geometry::Vec2 position{0, 0};
  double radius_m = 0.25;
  std::optional<double> heading_rad;
  std::string label;
  Rgb colour{40, 40, 40};
};

struct MapOverlay {
  std::string title;
  std::vector<MapPath> paths;
  std::vector<MapMarker> markers;
  std::vector<std::pair<std::string, Rgb>> legend;  ///< (text, colour) entries under the map
  std::vector<std::vector<geometry::Vec2>> regions; ///< outlined polygons (e.g. the doorway)
  int scale = 3;                                    ///< pixels per map cell (1..16)
  /// World window to show [m]: {xmin, ymin, xmax, ymax}; unset = the whole map.
  std::optional<std::array<double, 4>> view;
};

/// The map (B's renderer, static costs) cropped to the view, with a title bar, the regions,
/// paths (in order) and markers (translucent) drawn on top, a 1 m scale bar in the map's
/// lower-right corner and a legend strip.
RgbImage map_overlay(const costmap::Costmap2D& map, const MapOverlay& overlay);

/// Pixel of a world point in map_overlay's picture (before the title bar offset is added):
/// column and row of the map render at `scale` with the view's top-left corner at (0, 0).
std::array<double, 2> map_pixel(const costmap::Costmap2D& map, int scale,
                                const std::optional<std::array<double, 4>>& view, double x_m,
                                double y_m);
/// Height of map_overlay's title bar [px].
inline constexpr int kMapTitleHeight = 30;

}  // namespace proxnav::io
