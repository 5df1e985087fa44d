#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/io/image.hpp"
#include "proxnav/io/plot.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::io;

TEST(PlotTicks, RoundSteps) {
  EXPECT_EQ(nice_ticks(0.0, 1.0), (std::vector<double>{0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
  const auto t = nice_ticks(0.0, 100.0);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[1], 20.0);
  const auto u = nice_ticks(-0.3, 0.7, 4);
  ASSERT_EQ(u.size(), 4u);  // step 0.25: -0.25, 0, 0.25, 0.5
  EXPECT_DOUBLE_EQ(u[0], -0.25);
  EXPECT_EQ(u[1], 0.0);
  EXPECT_DOUBLE_EQ(u[3], 0.5);
  EXPECT_EQ(nice_ticks(2.0, 2.0), std::vector<double>{2.0});
  EXPECT_TRUE(nice_ticks(0.0, INFINITY).empty());
}

TEST(PlotTicks, Labels) {
  EXPECT_EQ(tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(tick_label(10.0, 5.0), "10");
  EXPECT_EQ(tick_label(-1.5, 0.5), "-1.5");
  EXPECT_EQ(tick_label(-1e-17, 0.2), "0.0");
  EXPECT_EQ(tick_label(0.6000000000000001, 0.2), "0.6");
}

TEST(PlotBox, QuartilesAndWhiskers) {
  // 1..9 and an outlier 100: type-7 quartiles of 10 values.
  const BoxStats b = box_stats({5, 1, 2, 3, 4, 6, 7, 8, 9, 100, NAN});
  EXPECT_EQ(b.n, 10u);
  EXPECT_DOUBLE_EQ(b.q1, 3.25);
  EXPECT_DOUBLE_EQ(b.median, 5.5);
  EXPECT_DOUBLE_EQ(b.q3, 7.75);
  EXPECT_DOUBLE_EQ(b.whisker_lo, 1.0);
  EXPECT_DOUBLE_EQ(b.whisker_hi, 9.0);  // 100 > q3 + 1.5 IQR = 14.5
  const BoxStats one = box_stats({2.0});
  EXPECT_DOUBLE_EQ(one.median, 2.0);
  EXPECT_DOUBLE_EQ(one.whisker_hi, 2.0);
  EXPECT_TRUE(std::isnan(box_stats({}).median));
}

namespace {

/// x 0..10, y 0..2, no legend: the plot area is x in [86, 976], y in [52, 536] (with a title).
PlotFrame fixed_frame(const char* title) {
  PlotFrame f;
  f.title = title;
  f.x_label = "t [s]";
  f.y_label = "d [m]";
  f.x_min = 0.0;
  f.x_max = 10.0;
  f.y_min = 0.0;
  f.y_max = 2.0;
  f.legend = false;
  return f;
}

}  // namespace

TEST(PlotLine, SizeShadeAndLinePixels) {
  const PlotFrame f = fixed_frame("distance");
  LineSeries s;
  s.x = {0.0, 10.0};
  s.y = {1.0, 1.0};
  s.colour = {255, 0, 0};
  s.width_px = 4.0;
  XShade sh;
  sh.intervals = {{2.0, 4.0}};
  sh.colour = {0, 200, 0};
  const RgbImage img = line_plot(f, {s}, {sh});
  EXPECT_EQ(img.width, 1000);
  EXPECT_EQ(img.height, 600);
  // Plot area: x in [86, 976], y in [52, 536]; x = 3 s -> 86 + 0.3 * 890 = 353; y = 1.25 -> 233.5
  // (between the grid lines at 1.0 and 1.5).
  EXPECT_EQ(img.at(353, 233), (Rgb{0, 200, 0}));
  // y = 1.0 -> pixel row 294; the red line crosses x = 7 s (709) there.
  EXPECT_EQ(img.at(709, 294), (Rgb{255, 0, 0}));
  // Outside the shade and the line: white.
  EXPECT_EQ(img.at(709, 233), (Rgb{255, 255, 255}));
}

TEST(PlotLine, PointsOnlySeriesDrawsDotsWithoutALine) {
  const PlotFrame f = fixed_frame("scatter");
  LineSeries s;
  s.x = {3.0, 7.0};
  s.y = {1.2, 1.2};
  s.colour = {255, 0, 0};
  s.connect = false;
  s.marker_radius_px = 5.0;
  const RgbImage img = line_plot(f, {s});
  // x = 3 s -> 86 + 0.3 * 890 = 353, y = 1.2 -> row 536 - 0.6 * 484 = 245.6 (off the grid lines):
  // a dot, red at 70 % over white.
  const Rgb dot = img.at(353, 245);
  EXPECT_EQ(dot[0], 255);
  EXPECT_NEAR(dot[1], 77, 2);
  EXPECT_NEAR(dot[2], 77, 2);
  EXPECT_EQ(img.at(353 + 3, 245), dot);  // inside the 5 px radius
  EXPECT_EQ(img.at(353 + 8, 245), (Rgb{255, 255, 255}));
  // Halfway between the two dots (x = 5 s -> 531): no line.
  EXPECT_EQ(img.at(531, 245), (Rgb{255, 255, 255}));
  // The same series connected draws the line there too.
  s.connect = true;
  EXPECT_EQ(line_plot(f, {s}).at(531, 245), (Rgb{255, 0, 0}));
}

TEST(PlotGroups, BoxesDrawnInGroupColours) {
  PlotFrame f;
  f.width = 600;
  f.height = 400;
  f.y_min = 0.0;
  f.y_max = 10.0;
  Group a{"a", {4, 5, 6}, {0, 0, 255}};
  Group b{"b", {}, {255, 0, 0}};
  const RgbImage img = group_plot(f, {a, b});
  EXPECT_EQ(img.width, 600);
  EXPECT_EQ(img.height, 400);
  // Group a's median line (y = 5) is drawn in its colour somewhere in the left half.
  bool found = false;
  for (int x = 86; x < 300 && !found; ++x)
    for (int y = 150; y < 330 && !found; ++y) found = img.at(x, y) == Rgb{0, 0, 255};
  EXPECT_TRUE(found);
  // The empty group draws no box in red.
  bool red = false;
  for (int x = 300; x < 576; ++x)
    for (int y = 20; y < 330; ++y) red = red || img.at(x, y) == Rgb{255, 0, 0};
  EXPECT_FALSE(red);
}

TEST(PlotMap, PathOverTheMapAtItsPixels) {
  // A 40 x 20 cell free map at 0.1 m, origin (-1, -1); a wall row at y cell 0.
  costmap::Costmap2D map(40, 20, 0.1, -1.0, -1.0, 0);
  for (int x = 0; x < 40; ++x) map.set_cost(x, 0, 254);
  MapOverlay o;
  o.scale = 4;
  o.title = "paths";
  MapPath p;
  p.points = {{-0.5, 0.0}, {2.5, 0.0}};
  p.colour = {255, 0, 0};
  p.alpha = 1.0;
  p.width_px = 3.0;
  o.paths.push_back(p);
  o.legend.push_back({"robot", {255, 0, 0}});
  const RgbImage img = map_overlay(map, o);
  EXPECT_EQ(img.width, 360);  // at least 360 wide for the title; the map is 160 px
  EXPECT_EQ(img.height, kMapTitleHeight + 80 + 12 + 22);
  const auto q = map_pixel(map, 4, std::nullopt, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(q[0], 80.0);  // (1 - (-1)) / 0.1 * 4
  EXPECT_DOUBLE_EQ(q[1], 40.0);  // (20 - 10) * 4
  EXPECT_EQ(img.at(80, kMapTitleHeight + 40), (Rgb{255, 0, 0}));
  // The lethal bottom row is black (B's colours), away from the path.
  EXPECT_EQ(img.at(20, kMapTitleHeight + 78), (Rgb{0, 0, 0}));
  // A view crops: x in [0, 2], y in [-1, 1] -> 80 x 80 px; (1, 0) at (40, 40).
  o.view = std::array<double, 4>{0.0, -1.0, 2.0, 1.0};
  const auto v = map_pixel(map, 4, o.view, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(v[0], 40.0);
  EXPECT_DOUBLE_EQ(v[1], 40.0);
  const RgbImage cropped = map_overlay(map, o);
  EXPECT_EQ(cropped.height, kMapTitleHeight + 80 + 12 + 22);
  EXPECT_EQ(cropped.at(40, kMapTitleHeight + 40), (Rgb{255, 0, 0}));
}

TEST(PlotMap, WritesAReadablePng) {
  proxnav::testing::TempDir tmp;
  costmap::Costmap2D map(10, 10, 0.1, 0.0, 0.0, 0);
  MapOverlay o;
  write_png(map_overlay(map, o), tmp / "m.png");
  EXPECT_EQ(png_size(tmp / "m.png"), (std::array<int, 2>{360, kMapTitleHeight + 30}));
}
