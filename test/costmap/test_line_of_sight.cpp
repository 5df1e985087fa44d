#include "proxnav/costmap/line_of_sight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "proxnav/costmap/cost_values.hpp"

using namespace proxnav;
using costmap::Costmap2D;
using costmap::line_of_sight;
using geometry::Vec2;

namespace {
// 10 x 10 cells of 1 m, origin (0, 0): cell (i, j) is [i, i+1) x [j, j+1).
Costmap2D grid() { return Costmap2D(10, 10, 1.0, 0.0, 0.0, costmap::kFreeSpace); }

void wall_column(Costmap2D& g, int x, int y0, int y1) {
  for (int y = y0; y < y1; ++y) g.set_cost(x, y, costmap::kLethalObstacle);
}

/// Reference: the segment meets the closed square of a lethal cell other than the end cells.
bool reference(const Costmap2D& g, Vec2 a, Vec2 b) {
  const int ax = static_cast<int>(std::floor(a.x())), ay = static_cast<int>(std::floor(a.y()));
  const int bx = static_cast<int>(std::floor(b.x())), by = static_cast<int>(std::floor(b.y()));
  for (int y = 0; y < g.size_y(); ++y) {
    for (int x = 0; x < g.size_x(); ++x) {
      if (g.cost(x, y) != costmap::kLethalObstacle) continue;
      if ((x == ax && y == ay) || (x == bx && y == by)) continue;
      // Slab test of the segment against [x, x+1] x [y, y+1].
      double t0 = 0.0, t1 = 1.0;
      bool hit = true;
      for (int k = 0; k < 2 && hit; ++k) {
        const double p = a[k], d = b[k] - a[k], lo = k == 0 ? x : y, hi = lo + 1.0;
        if (d == 0.0) {
          hit = p >= lo && p <= hi;
        } else {
          double u = (lo - p) / d, v = (hi - p) / d;
          if (u > v) std::swap(u, v);
          t0 = std::max(t0, u);
          t1 = std::min(t1, v);
          hit = t0 <= t1;
        }
      }
      if (hit) return false;
    }
  }
  return true;
}
}  // namespace

TEST(LineOfSight, AWallBetweenHidesAndTheCellsBeforeItAreSeen) {
  Costmap2D g = grid();
  wall_column(g, 5, 0, 10);
  EXPECT_FALSE(line_of_sight(g, {2.5, 5.5}, {7.5, 5.5}));
  EXPECT_FALSE(line_of_sight(g, {7.5, 5.5}, {2.5, 5.5}));
  EXPECT_TRUE(line_of_sight(g, {2.5, 5.5}, {4.5, 5.5}));
  EXPECT_TRUE(line_of_sight(g, {2.5, 5.5}, {4.5, 9.9}));
  // The end cells never count: a wall cell itself is seen, and so is everything from inside one.
  EXPECT_TRUE(line_of_sight(g, {2.5, 5.5}, {5.5, 5.5}));
  EXPECT_TRUE(line_of_sight(g, {5.5, 5.5}, {8.5, 5.5}));
  EXPECT_FALSE(line_of_sight(g, {5.5, 5.5}, {7.5, 2.5}));  // leaves through wall cell (5, 4)
  EXPECT_TRUE(line_of_sight(g, {3.2, 1.7}, {3.2, 1.7}));
}

TEST(LineOfSight, ADoorwaySeesThroughOnlyAlongLinesThatPassTheGap) {
  Costmap2D g = grid();
  wall_column(g, 5, 0, 5);
  wall_column(g, 5, 6, 10);  // gap: cell (5, 5), y in [5, 6)
  EXPECT_TRUE(line_of_sight(g, {2.5, 5.5}, {7.5, 5.5}));
  // Crosses x = 5 .. 6 at y = 5.5 .. 5.9: through the gap.
  EXPECT_TRUE(line_of_sight(g, {2.5, 4.5}, {8.5, 6.9}));
  // Crosses x = 5 at y = 4.5: the wall below the gap.
  EXPECT_FALSE(line_of_sight(g, {2.5, 2.5}, {7.5, 6.5}));
  EXPECT_FALSE(line_of_sight(g, {2.5, 2.5}, {7.5, 2.5}));
}

TEST(LineOfSight, GrazingACornerCountsSoADiagonalWallDoesNotLeak) {
  Costmap2D g = grid();
  g.set_cost(3, 2, costmap::kLethalObstacle);
  g.set_cost(2, 3, costmap::kLethalObstacle);
  // The diagonal from (1.5, 1.5) passes exactly through the corner (3, 3) between them.
  EXPECT_FALSE(line_of_sight(g, {1.5, 1.5}, {4.5, 4.5}));
  EXPECT_FALSE(line_of_sight(g, {4.5, 4.5}, {1.5, 1.5}));
  g.set_cost(2, 3, costmap::kFreeSpace);  // one of the two is enough
  EXPECT_FALSE(line_of_sight(g, {1.5, 1.5}, {4.5, 4.5}));
  // Slightly off the corner, the line passes beside the remaining cell.
  EXPECT_TRUE(line_of_sight(g, {1.5, 1.6}, {4.5, 4.6}));
  EXPECT_FALSE(line_of_sight(g, {1.6, 1.5}, {4.6, 4.5}));
}

TEST(LineOfSight, OnlyLethalCellsOccludeAndOffTheGridNothingDoes) {
  Costmap2D g = grid();
  for (int y = 0; y < 10; ++y) g.set_cost(4, y, costmap::kInscribedInflatedObstacle);
  for (int y = 0; y < 10; ++y) g.set_cost(6, y, costmap::kNoInformation);
  EXPECT_TRUE(line_of_sight(g, {1.5, 5.5}, {8.5, 5.5}));
  wall_column(g, 5, 0, 10);
  // Ends off the grid: the part on it still crosses the wall.
  EXPECT_FALSE(line_of_sight(g, {-5.0, 5.5}, {15.0, 5.5}));
  EXPECT_FALSE(line_of_sight(g, {-1e12, 5.5}, {1e12, 5.7}));
  EXPECT_TRUE(line_of_sight(g, {-5.0, 12.0}, {15.0, 12.0}));  // wholly above the grid
  EXPECT_TRUE(line_of_sight(g, {-5.0, -5.0}, {-1.0, 20.0}));  // wholly to its left
  EXPECT_TRUE(line_of_sight(g, {1.5, 1.5}, {std::nan(""), 1.5}));
  // A grid with another origin and resolution: world metres, not cells.
  Costmap2D h(40, 40, 0.05, -1.0, -1.0, costmap::kFreeSpace);
  for (int y = 0; y < 40; ++y) h.set_cost(20, y, costmap::kLethalObstacle);  // x in [0, 0.05)
  EXPECT_FALSE(line_of_sight(h, {-0.5, 0.0}, {0.5, 0.0}));
  EXPECT_TRUE(line_of_sight(h, {-0.5, 0.0}, {-0.01, 0.4}));
}

// On random grids and random segments the traversal agrees with the exact test against every
// cell square (random ends never run exactly along a grid line, where the two could differ).
TEST(LineOfSight, AgreesWithTheExactSquareTestOnRandomGrids) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 11.0);
  int hidden = 0, seen = 0, mismatches = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Costmap2D g = grid();
    for (int y = 0; y < 10; ++y)
      for (int x = 0; x < 10; ++x)
        if (rng() % 100 < 12) g.set_cost(x, y, costmap::kLethalObstacle);
    for (int k = 0; k < 100; ++k) {
      const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
      const bool got = line_of_sight(g, a, b);
      mismatches += got != reference(g, a, b);
      (got ? seen : hidden) += 1;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(hidden, 1000);  // both outcomes well represented
  EXPECT_GT(seen, 1000);
}
