#include <gtest/gtest.h>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/costmap_2d.hpp"

using namespace proxnav::costmap;

TEST(Costmap2D, WorldToMapAndCellCentres) {
  Costmap2D m(10, 8, 0.5, -1.0, 2.0);
  auto c = m.world_to_map(-1.0, 2.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, (Cell{0, 0}));
  c = m.world_to_map(3.99, 5.99);
  ASSERT_TRUE(c);
  EXPECT_EQ(*c, (Cell{9, 7}));
  EXPECT_FALSE(m.world_to_map(4.0, 3.0));
  EXPECT_FALSE(m.world_to_map(-1.01, 3.0));
  const auto w = m.map_to_world(2, 3);
  EXPECT_DOUBLE_EQ(w.x(), -1.0 + 2.5 * 0.5);
  EXPECT_DOUBLE_EQ(w.y(), 2.0 + 3.5 * 0.5);
  EXPECT_EQ(m.world_to_map_clamped(100, -100), (Cell{9, 0}));
}

TEST(Costmap2D, WindowForBoundsIsClippedAndHalfOpen) {
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  Bounds b;
  EXPECT_TRUE(m.window_for(b).empty());
  b.expand(2.5, 3.5);
  b.expand(4.2, 4.9);
  EXPECT_EQ(m.window_for(b), (CellWindow{2, 3, 5, 5}));
  b.expand(-5, 50);
  EXPECT_EQ(m.window_for(b), (CellWindow{0, 3, 5, 10}));
}

TEST(Combine, EachNav2ModeOnOneRow) {
  // master:   0   100  255  254  200
  // layer:   50   255   60   10  100
  auto run = [](CombineMode mode) {
    Costmap2D master(5, 1, 1.0, 0, 0), layer(5, 1, 1.0, 0, 0);
    const std::uint8_t mv[5] = {0, 100, 255, 254, 200}, lv[5] = {50, 255, 60, 10, 100};
    for (int i = 0; i < 5; ++i) {
      master.set_cost(i, 0, mv[i]);
      layer.set_cost(i, 0, lv[i]);
    }
    combine(master, layer, master.full_window(), mode);
    return master.data();
  };
  using V = std::vector<std::uint8_t>;
  EXPECT_EQ(run(CombineMode::kOverwrite), (V{50, 100, 60, 10, 100}));
  EXPECT_EQ(run(CombineMode::kTrueOverwrite), (V{50, 255, 60, 10, 100}));
  EXPECT_EQ(run(CombineMode::kMax), (V{50, 100, 60, 254, 200}));
  EXPECT_EQ(run(CombineMode::kMaxWithoutUnknownOverwrite), (V{50, 100, 255, 254, 200}));
  EXPECT_EQ(run(CombineMode::kAddition), (V{50, 100, 60, 252, 252}));
}

TEST(Combine, OnlyTouchesTheWindow) {
  Costmap2D master(4, 4, 1.0, 0, 0), layer(4, 4, 1.0, 0, 0, 200);
  combine(master, layer, CellWindow{1, 1, 3, 2}, CombineMode::kMax);
  int touched = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) touched += master.cost(x, y) == 200;
  EXPECT_EQ(touched, 2);
  EXPECT_EQ(master.cost(1, 1), 200);
  EXPECT_EQ(master.cost(2, 1), 200);
}
