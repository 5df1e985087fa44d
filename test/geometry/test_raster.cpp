// Rasterisation: Bresenham lines visit both ends in order, thick segments, discs and boxes.
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "proxnav/geometry/raster.hpp"

namespace proxnav::geometry {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells line(int x0, int y0, int x1, int y1) {
  Cells out;
  for_each_cell_on_line(x0, y0, x1, y1, [&](int x, int y) { out.emplace_back(x, y); });
  return out;
}

TEST(Bresenham, AxisAlignedAndSinglePoint) {
  EXPECT_EQ(line(2, 3, 2, 3), (Cells{{2, 3}}));
  EXPECT_EQ(line(0, 0, 3, 0), (Cells{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_EQ(line(1, 2, 1, -1), (Cells{{1, 2}, {1, 1}, {1, 0}, {1, -1}}));
}

TEST(Bresenham, DiagonalAndShallow) {
  EXPECT_EQ(line(0, 0, 3, 3), (Cells{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  // Ties round up, as Nav2's bresenham2D (error starts at half the major delta).
  EXPECT_EQ(line(0, 0, 4, 2), (Cells{{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}}));
  EXPECT_EQ(line(0, 0, -2, 5), (Cells{{0, 0}, {0, 1}, {-1, 2}, {-1, 3}, {-2, 4}, {-2, 5}}));
}

TEST(Bresenham, EightConnectedAndStoppable) {
  const Cells c = line(-7, 3, 11, -4);
  ASSERT_EQ(c.size(), 19u);  // max(|dx|, |dy|) + 1
  EXPECT_EQ(c.front(), std::make_pair(-7, 3));
  EXPECT_EQ(c.back(), std::make_pair(11, -4));
  for (std::size_t i = 1; i < c.size(); ++i) {
    EXPECT_LE(std::abs(c[i].first - c[i - 1].first), 1);
    EXPECT_LE(std::abs(c[i].second - c[i - 1].second), 1);
  }
  int n = 0;
  EXPECT_FALSE(for_each_cell_on_line(0, 0, 10, 0, [&](int x, int) { ++n; return x < 4; }));
  EXPECT_EQ(n, 5);
  struct C { int x, y; };
  n = 0;
  EXPECT_TRUE(for_each_cell_on_line(C{0, 0}, C{2, 2}, [&](int, int) { ++n; }));
  EXPECT_EQ(n, 3);
}

std::set<std::pair<int, int>> collect_segment(const GridGeometry& g, const Segment& s, double t) {
  std::set<std::pair<int, int>> out;
  std::size_t visits = 0;
  rasterise_segment(g, s, t, [&](int x, int y) { out.emplace(x, y); ++visits; });
  EXPECT_EQ(visits, out.size()) << "a cell was visited twice";
  return out;
}

TEST(Raster, ThickWallIsTwoCellsWideWithFlatEnds) {
  const GridGeometry g{40, 40, 0.05, -1.0, -1.0};
  // Wall x = 0 from y = -0.5 to 0.5, 0.10 m thick: cell columns 19 and 20 (centres -0.025, 0.025),
  // rows whose centres lie in [-0.5, 0.5]: 10..29.
  const auto cells = collect_segment(g, {{0.0, -0.5}, {0.0, 0.5}}, 0.10);
  EXPECT_EQ(cells.size(), 40u);
  EXPECT_TRUE(cells.count({19, 10}) && cells.count({20, 29}));
  EXPECT_FALSE(cells.count({19, 9}) || cells.count({21, 15}) || cells.count({18, 15}));
}

TEST(Raster, ThinSegmentIsUnbroken) {
  const GridGeometry g{20, 20, 0.1, 0.0, 0.0};
  const auto cells = collect_segment(g, {{0.05, 0.05}, {1.85, 0.95}}, 0.0);
  EXPECT_EQ(cells.size(), 19u);  // Bresenham from cell (0,0) to (18,9)
  EXPECT_TRUE(cells.count({0, 0}) && cells.count({18, 9}));
}

TEST(Raster, DiscAndBox) {
  const GridGeometry g{10, 10, 1.0, 0.0, 0.0};
  std::set<std::pair<int, int>> disc;
  rasterise_disc(g, {5.5, 5.5}, 1.0, [&](int x, int y) { disc.emplace(x, y); });
  EXPECT_EQ(disc, (std::set<std::pair<int, int>>{{5, 5}, {4, 5}, {6, 5}, {5, 4}, {5, 6}}));
  std::set<std::pair<int, int>> tiny;
  rasterise_disc(g, {2.2, 3.9}, 0.1, [&](int x, int y) { tiny.emplace(x, y); });
  EXPECT_EQ(tiny, (std::set<std::pair<int, int>>{{2, 3}}));
  std::set<std::pair<int, int>> box;
  rasterise_box(g, {1.0, 1.0}, {3.0, 2.0}, [&](int x, int y) { box.emplace(x, y); });
  // Centres 1.5, 2.5 in x and 1.5 in y; edges on cell borders do not grow the box.
  EXPECT_EQ(box, (std::set<std::pair<int, int>>{{1, 1}, {2, 1}}));
  std::set<std::pair<int, int>> thin;
  rasterise_box(g, {2.2, 3.1}, {2.4, 3.3}, [&](int x, int y) { thin.emplace(x, y); });
  EXPECT_EQ(thin, (std::set<std::pair<int, int>>{{2, 3}}));
  std::set<std::pair<int, int>> clipped;
  rasterise_box(g, {-5.0, 8.5}, {0.5, 20.0}, [&](int x, int y) { clipped.emplace(x, y); });
  EXPECT_EQ(clipped, (std::set<std::pair<int, int>>{{0, 8}, {0, 9}}));
}

}  // namespace
}  // namespace proxnav::geometry
