// Rasterisation: Bresenham lines visit both ends in order, thick segments, discs and boxes.
#include <gtest/gtest.h>

#include <set>
#include <tuple>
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

// A ray to 1e20 m (an obstacle layer's raytrace_max_range of 1e20 with a far return) cast
// floor(1e20) to int; its first cells and their spans are the exact ray's.
TEST(Raster, ARayFarBeyondTheIntRangeVisitsItsFirstCells) {
  const GridGeometry g{10, 10, 1.0, 0.0, 0.0};
  std::vector<std::tuple<int, int, double, double>> spans;
  for_each_cell_span_on_ray(
      g, Vec2(0.5, 0.5), Vec2(1e20, 0.5), [&](int x, int y, double t0, double t1) { spans.emplace_back(x, y, t0, t1); },
      4);
  ASSERT_EQ(spans.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(std::get<0>(spans[i]), i);
    EXPECT_EQ(std::get<1>(spans[i]), 0);
  }
  EXPECT_NEAR(std::get<3>(spans[0]) * 1e20, 0.5, 1e-6);  // the x = 1 boundary, on the whole ray
  EXPECT_NEAR(std::get<3>(spans[3]) * 1e20, 3.5, 1e-6);
  spans.clear();
  for_each_cell_span_on_ray(g, Vec2(-1e20, 0.5), Vec2(0.5, 0.5),
                            [&](int x, int y, double t0, double t1) { spans.emplace_back(x, y, t0, t1); });
  EXPECT_TRUE(spans.empty());  // a start beyond the int range: nothing
}

TEST(Raster, RaySpansTileTheSegmentInOrder) {
  const GridGeometry g{10, 10, 0.5, -1.0, 0.0};
  // From (-0.9, 0.1) to (2.6, 1.6): dx = 7 cells, dy = 3 cells in grid units.
  const Vec2 a(-0.9, 0.1), b(2.6, 1.6);
  std::vector<std::tuple<int, int, double, double>> spans;
  for_each_cell_span_on_ray(g, a, b, [&](int x, int y, double t0, double t1) { spans.emplace_back(x, y, t0, t1); });
  ASSERT_EQ(spans.size(), 11u);  // 7 x-steps + 3 y-steps + the first cell
  EXPECT_EQ(std::get<0>(spans.front()), 0);
  EXPECT_EQ(std::get<1>(spans.front()), 0);
  EXPECT_EQ(std::get<0>(spans.back()), 7);
  EXPECT_EQ(std::get<1>(spans.back()), 3);
  EXPECT_DOUBLE_EQ(std::get<2>(spans.front()), 0.0);
  EXPECT_DOUBLE_EQ(std::get<3>(spans.back()), 1.0);
  for (std::size_t i = 0; i < spans.size(); ++i) {
    const auto [x, y, t0, t1] = spans[i];
    EXPECT_LE(t0, t1);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(t0, std::get<3>(spans[i - 1]));
    }
    // The middle of the span lies in the cell.
    const Vec2 m = a + 0.5 * (t0 + t1) * (b - a);
    const CellIndex c = cell_of(g, m);
    EXPECT_EQ(c.x, x);
    EXPECT_EQ(c.y, y);
  }
  // The first x boundary (x = -0.5) is crossed at t = 0.4 / 3.5.
  EXPECT_NEAR(std::get<3>(spans.front()), 0.4 / 3.5, 1e-12);
  // The cell sequence is the one for_each_cell_on_ray gives.
  std::vector<std::pair<int, int>> cells;
  for_each_cell_on_ray(g, a, b, [&](int x, int y) { cells.emplace_back(x, y); });
  ASSERT_EQ(cells.size(), spans.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(cells[i].first, std::get<0>(spans[i]));
    EXPECT_EQ(cells[i].second, std::get<1>(spans[i]));
  }
}

}  // namespace
}  // namespace proxnav::geometry
