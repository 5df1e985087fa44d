// GridRegions against a brute-force 4-connected flood, and on a hand-drawn map.
#include "proxnav/navigation/grid_regions.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>
#include <vector>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/cost_model.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;

std::array<bool, 256> traversable_of(const CostModel& model) {
  std::array<bool, 256> t{};
  for (int c = 0; c < 256; ++c) t[c] = model.traversable(static_cast<std::uint8_t>(c));
  return t;
}

/// What a breadth-first flood from (sx, sy) through traversable 4-neighbours reaches.
GridRegions::Reach flood(const Costmap2D& m, const std::array<bool, 256>& t, int sx, int sy, int gx, int gy) {
  std::vector<char> seen(static_cast<std::size_t>(m.size_x()) * m.size_y(), 0);
  std::queue<std::pair<int, int>> q;
  q.push({sx, sy});
  seen[m.index(sx, sy)] = 1;
  GridRegions::Reach out;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    ++out.cells;
    out.contains_goal = out.contains_goal || (x == gx && y == gy);
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int u = x + dx, v = y + dy;
      if (!m.contains(u, v) || seen[m.index(u, v)] || !t[m.cost(u, v)]) continue;
      seen[m.index(u, v)] = 1;
      q.push({u, v});
    }
  }
  return out;
}

TEST(GridRegions, MatchesAFloodOnRandomGrids) {
  for (const bool allow_unknown : {false, true}) {
    const CostModel model{1.0, 0.016 * 252, allow_unknown};
    const auto t = traversable_of(model);
    GridRegions regions;  // reused across grids of different sizes
    for (unsigned seed = 1; seed <= 120; ++seed) {
      std::mt19937_64 rng(seed);
      // Rows of one, two and three 64-bit words, ending inside a word and on its end.
      static constexpr int kWidths[] = {1, 5, 8, 9, 63, 64, 65, 127, 128, 130, 23, 41};
      const int nx = kWidths[seed % 12], ny = 1 + static_cast<int>(seed % 17);
      Costmap2D m(nx, ny, 0.1, 0.0, 0.0);
      std::uniform_int_distribution<int> pick(0, 99);
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const int p = pick(rng);
          // Every value next to the thresholds: 252 | 253, 254, 255; 127 | 128 (the top bit).
          m.set_cost(x, y, p < 20 ? 254 : p < 26 ? 253 : p < 32 ? 255 : p < 38 ? 252 : p < 42 ? 127
                         : p < 46 ? 128 : p < 55 ? pick(rng) * 2 : 0);
        }
      regions.label(m, model);
      std::uniform_int_distribution<int> px(0, nx - 1), py(0, ny - 1);
      for (int k = 0; k < 30; ++k) {
        const int sx = px(rng), sy = py(rng), gx = px(rng), gy = py(rng);
        const auto want = flood(m, t, sx, sy, gx, gy);
        const auto got = regions.reach(sx, sy, gx, gy);
        EXPECT_EQ(got.cells, want.cells) << "seed " << seed << " start " << sx << "," << sy;
        EXPECT_EQ(got.contains_goal, want.contains_goal) << "seed " << seed;
        // Traversable cells: same region exactly when the flood joins them.
        if (t[m.cost(sx, sy)] && t[m.cost(gx, gy)]) {
          EXPECT_EQ(regions.region_of(sx, sy) == regions.region_of(gx, gy), want.contains_goal);
        }
        if (!t[m.cost(sx, sy)]) {
          EXPECT_EQ(regions.region_of(sx, sy), -1);
        }
      }
    }
  }
}

// Two rooms joined by a one-cell door, a closet with no door, and a U-shaped corridor whose
// arms meet only at the bottom (two runs in the upper rows, one region).
TEST(GridRegions, RoomsDoorsAndAUShape) {
  Costmap2D m(12, 8, 1.0, 0.0, 0.0);
  test::wall(m, 5, 0, 5, 7);        // rooms: columns 0-4 and 6-11
  m.set_cost(5, 2, costmap::kFreeSpace);  // the door
  test::wall(m, 0, 6, 4, 6);        // closet: columns 0-4 of row 7
  test::wall(m, 8, 1, 8, 7);        // the U: column 8 splits the east room above row 0
  GridRegions g;
  g.label(m, CostModel{});
  const int west = g.region_of(0, 0);
  EXPECT_EQ(g.region_of(11, 7), west);   // round the U and through the door
  EXPECT_EQ(g.region_of(5, 2), west);    // the door cell
  EXPECT_NE(g.region_of(0, 7), west);    // the closet
  EXPECT_EQ(g.region_of(5, 0), -1);      // wall
  EXPECT_EQ(g.cells(g.region_of(0, 7)), 5);
  // 12 x 8 = 96 cells; walls 7 (column 5 without the door) + 5 (the closet's) + 7 (column 8)
  // = 19; the closet 5.
  EXPECT_EQ(g.cells(west), 96 - 19 - 5);
  EXPECT_EQ(g.reach(0, 0, 11, 7).cells, 72);
  EXPECT_TRUE(g.reach(0, 0, 11, 7).contains_goal);
  EXPECT_FALSE(g.reach(0, 7, 11, 7).contains_goal);
  // Runs by row: 0: x 0-4, 6-11 (column 8 starts at row 1); 1, 3-5: 0-4, 6-7, 9-11; 2: 0-7
  // through the door, 9-11; 6: 6-7, 9-11; 7: the closet 0-4, 6-7, 9-11.
  EXPECT_EQ(g.runs(), 2u + 3u + 2u + 3u + 3u + 3u + 2u + 3u);
}

}  // namespace
}  // namespace proxnav::navigation
