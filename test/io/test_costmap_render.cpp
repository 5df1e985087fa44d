// Costmap pictures: the legend is never cut off, padding beside a narrow map is not free-space
// white, and labels stay inside the map.
#include <gtest/gtest.h>

#include <algorithm>

#include "proxnav/io/costmap_render.hpp"

namespace proxnav::io {
namespace {

/// The rightmost column in rows [y0, y1) whose pixel differs from `background`, or -1.
int rightmost_ink(const RgbImage& img, int y0, int y1, Rgb background) {
  int right = -1;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != background) right = std::max(right, x);
  return right;
}

// A 2 x 2 m area at scale 1 is 40 px wide; the legend was drawn on a fixed 520 px canvas and its
// last key ("unknown 255") ended off the picture, as did a long title.
TEST(CostmapRender, TheLegendAndTitleAreNeverCut) {
  const costmap::Costmap2D grid(40, 40, 0.05, 0.0, 0.0, 0);
  RenderOptions o;
  o.scale = 1;
  RgbImage img = render_costmap(grid, {}, o);
  EXPECT_EQ(img.height, 40 + 46);
  const Rgb strip{245, 245, 245};
  const int keys = rightmost_ink(img, 40 + 20, 40 + 46, strip);
  EXPECT_GT(keys, 520);                 // beyond the old canvas: the last key was cut
  EXPECT_LT(keys, img.width - 2);       // now all of it is inside
  EXPECT_GT(img.width, 520);
  EXPECT_LT(img.width, keys + 20);      // and the picture is not wider than it needs

  o.title = std::string(90, 'W');       // wider than the keys
  img = render_costmap(grid, {}, o);
  const int title = rightmost_ink(img, 40, 40 + 20, strip);
  EXPECT_GT(title, keys + 100);
  EXPECT_LT(title, img.width - 2);

  // A map wider than the legend sets the width alone, as before.
  const costmap::Costmap2D wide(400, 20, 0.05, 0.0, 0.0, 0);
  o.title.clear();
  o.scale = 2;
  EXPECT_EQ(render_costmap(wide, {}, o).width, 800);
}

// Beside a map narrower than the legend the canvas is grey, not the white of free cells.
TEST(CostmapRender, PaddingBesideANarrowMapIsNotFreeSpace) {
  const costmap::Costmap2D grid(40, 40, 0.05, 0.0, 0.0, 0);
  RenderOptions o;
  o.scale = 1;
  const RgbImage img = render_costmap(grid, {}, o);
  EXPECT_EQ(img.at(20, 20), (Rgb{255, 255, 255}));   // a free cell
  EXPECT_EQ(img.at(100, 20), (Rgb{204, 204, 204}));  // beside the map
  EXPECT_EQ(img.at(img.width - 1, 0), (Rgb{204, 204, 204}));
}

// A person by the top edge: her label went above the picture and was cut. The label's pixels
// (where the picture with labels differs from the one without) now start inside it and hold the
// whole line of text.
TEST(CostmapRender, LabelsStayInsideTheMap) {
  const costmap::Costmap2D grid(60, 60, 0.05, 0.0, 0.0, 0);
  costmap::TrackedPerson p;
  p.id = "p1";
  p.activity = "standing";
  p.pose = {1.5, 2.85, 0.0};  // 0.15 m below the top edge
  RenderOptions o;
  o.scale = 4;
  o.legend = false;
  const RgbImage with = render_costmap(grid, {p}, o);
  o.labels = false;
  const RgbImage without = render_costmap(grid, {p}, o);
  int top = with.height, bottom = -1, left = with.width, right = -1;
  for (int y = 0; y < with.height; ++y)
    for (int x = 0; x < with.width; ++x)
      if (with.at(x, y) != without.at(x, y)) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
        left = std::min(left, x);
        right = std::max(right, x);
      }
  ASSERT_GE(bottom, 0);
  EXPECT_GE(top, 1);
  EXPECT_GE(bottom - top, 9);   // the font's 10..18 px: a whole line, ascenders to descenders
  EXPECT_GT(right - left, 40);  // "standing"
  EXPECT_LT(right, with.width - 1);

  // Beside the left edge the label is moved in, not cut.
  p.pose = {0.05, 1.5, 0.0};
  o.labels = true;
  const RgbImage side = render_costmap(grid, {p}, o);
  o.labels = false;
  const RgbImage side_without = render_costmap(grid, {p}, o);
  int side_left = side.width;
  for (int y = 0; y < side.height; ++y)
    for (int x = 0; x < side.width; ++x)
      if (side.at(x, y) != side_without.at(x, y)) side_left = std::min(side_left, x);
  EXPECT_GE(side_left, 1);
}

}  // namespace
}  // namespace proxnav::io
