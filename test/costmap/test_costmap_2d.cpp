#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav::costmap;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

using proxnav::testing::invalid_argument_of;
}  // namespace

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

// Until session 23 these were accepted: world_to_map then gave cell (-2147483648, ...) and
// cost_at read far outside the grid.
TEST(Costmap2D, RefusesAnUnusableGeometry) {
  auto what = [](int nx, int ny, double res, double ox, double oy) {
    return invalid_argument_of([&] { Costmap2D(nx, ny, res, ox, oy); });
  };
  EXPECT_EQ(what(10, 10, 0.0, 0, 0), "Costmap2D: resolution must be a finite number > 0 m/cell, got 0");
  EXPECT_EQ(what(10, 10, kNaN, 0, 0), "Costmap2D: resolution must be a finite number > 0 m/cell, got nan");
  EXPECT_EQ(what(10, 10, -0.05, 0, 0), "Costmap2D: resolution must be a finite number > 0 m/cell, got -0.05");
  EXPECT_EQ(what(10, 10, kInf, 0, 0), "Costmap2D: resolution must be a finite number > 0 m/cell, got inf");
  EXPECT_EQ(what(10, 10, 0.05, kNaN, 0), "Costmap2D: origin_x must be a finite number [m], got nan");
  EXPECT_EQ(what(10, 10, 0.05, 0, -kInf), "Costmap2D: origin_y must be a finite number [m], got -inf");
  EXPECT_EQ(what(-3, 10, 0.05, 0, 0), "Costmap2D: size_x must be >= 0 cells, got -3");
  EXPECT_EQ(what(10, -1, 0.05, 0, 0), "Costmap2D: size_y must be >= 0 cells, got -1");
  EXPECT_EQ(validate_geometry(10, 10, 0.0, 0, 0), "resolution must be a finite number > 0 m/cell, got 0");
  // Usable geometries, an empty grid included.
  EXPECT_EQ(validate_geometry(10, 8, 0.5, -1.0, 2.0), "");
  EXPECT_EQ(what(0, 0, 0.05, 0, 0), "");
  EXPECT_EQ(Costmap2D(0, 5, 1.0, 0, 0).data().size(), 0u);
}

TEST(Costmap2D, NonFiniteOrFarPointsAreOffTheMap) {
  const Costmap2D m(10, 10, 1.0, 0.0, 0.0, 7);
  EXPECT_FALSE(m.world_to_map(kNaN, 5.0));
  EXPECT_FALSE(m.world_to_map(5.0, kNaN));
  EXPECT_FALSE(m.world_to_map(kInf, 5.0));
  EXPECT_FALSE(m.world_to_map(5.0, -kInf));
  EXPECT_FALSE(m.world_to_map(1e300, 5.0));   // past int's range in cells
  EXPECT_FALSE(m.world_to_map(-1e300, 5.0));
  EXPECT_FALSE(m.cost_at(kNaN, kNaN));
  EXPECT_EQ(m.cost_at(5.0, 5.0), std::optional<std::uint8_t>(7));
  EXPECT_EQ(m.world_to_map_clamped(kNaN, kNaN), (Cell{0, 0}));
  EXPECT_EQ(m.world_to_map_clamped(kInf, -kInf), (Cell{9, 0}));
  EXPECT_EQ(m.world_to_map_clamped(1e300, -1e300), (Cell{9, 0}));
}

// Until session 23 a NaN rectangle was not empty and gave the window [-2147483648, ...).
TEST(Costmap2D, WindowForANaNOrInfiniteRectangle) {
  const Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  const Bounds nan_min{kNaN, 0.0, 5.0, 5.0}, nan_max{0.0, 0.0, 5.0, kNaN};
  EXPECT_TRUE(nan_min.empty());
  EXPECT_TRUE(nan_max.empty());
  EXPECT_EQ(m.window_for(nan_min), CellWindow{});
  EXPECT_EQ(m.window_for(nan_max), CellWindow{});
  EXPECT_EQ(m.window_for(Bounds{-kInf, -kInf, kInf, kInf}), (CellWindow{0, 0, 10, 10}));
  EXPECT_EQ(m.window_for(Bounds{-1e300, 2.5, 1e300, 3.5}), (CellWindow{0, 2, 10, 4}));
  EXPECT_EQ(m.window_for(Bounds{1e300, 1e300, kInf, kInf}), (CellWindow{10, 10, 10, 10}));
  // expand ignores a NaN point, so the rectangle stays as it was.
  Bounds b;
  b.expand(kNaN, kNaN);
  EXPECT_TRUE(b.empty());
  b.expand(1.5, 1.5);
  b.expand(kNaN, 8.5);
  EXPECT_EQ(m.window_for(b), (CellWindow{1, 1, 2, 9}));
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

// Until session 23 a window past the grid wrote past the buffer (rows above the top) or into the
// row before (a negative min_x).
TEST(Costmap2D, ResetClipsTheWindowToTheGrid) {
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  m.reset(CellWindow{0, 0, 10, 12}, 7);
  ASSERT_EQ(m.data().size(), 100u);
  EXPECT_EQ(std::count(m.data().begin(), m.data().end(), 7), 100);
  m.reset(CellWindow{-2, 8, 3, 20}, 9);  // clipped to x 0..2, y 8..9
  EXPECT_EQ(std::count(m.data().begin(), m.data().end(), 9), 6);
  for (int y = 8; y < 10; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(m.cost(x, y), 9) << x << "," << y;
  EXPECT_EQ(m.cost(8, 7), 7);  // the end of the row below: min_x -2 wrote here
  EXPECT_EQ(m.cost(9, 7), 7);
  m.reset(CellWindow{20, 0, 30, 10}, 1);  // wholly off the grid: nothing
  m.reset(CellWindow{5, 5, 3, 3}, 1);     // empty
  EXPECT_EQ(std::count(m.data().begin(), m.data().end(), 1), 0);
  EXPECT_EQ(m.clip(CellWindow{-2, 8, 3, 20}), (CellWindow{0, 8, 3, 10}));
  EXPECT_EQ(m.clip(CellWindow{20, 0, 30, 10}), CellWindow{});
  EXPECT_EQ(m.clip(CellWindow{2, 3, 4, 5}), (CellWindow{2, 3, 4, 5}));
}

// Until session 23 combine read (and wrote) past the smaller grid when the geometries differed.
TEST(Combine, RefusesALayerOfAnotherGeometry) {
  Costmap2D master(100, 100, 0.05, 0.0, 0.0);
  auto what = [&](const Costmap2D& layer) {
    return invalid_argument_of([&] { combine(master, layer, master.full_window(), CombineMode::kMax); });
  };
  EXPECT_EQ(what(Costmap2D(10, 10, 0.05, 0.0, 0.0, 200)),
            "combine: the layer is 10 x 10 cells at 0.05 m/cell, origin (0, 0) m, the master 100 x 100 "
            "cells at 0.05 m/cell, origin (0, 0) m (the same geometry is required)");
  EXPECT_EQ(what(Costmap2D(100, 100, 0.1, 0.0, 0.0, 200)),
            "combine: the layer is 100 x 100 cells at 0.1 m/cell, origin (0, 0) m, the master 100 x 100 "
            "cells at 0.05 m/cell, origin (0, 0) m (the same geometry is required)");
  EXPECT_EQ(what(Costmap2D(100, 100, 0.05, -2.5, 1.25, 200)),
            "combine: the layer is 100 x 100 cells at 0.05 m/cell, origin (-2.5, 1.25) m, the master "
            "100 x 100 cells at 0.05 m/cell, origin (0, 0) m (the same geometry is required)");
  EXPECT_EQ(std::count(master.data().begin(), master.data().end(), 0), 100 * 100);  // untouched
}

TEST(Combine, ClipsTheWindowToTheGrid) {
  Costmap2D master(4, 4, 1.0, 0, 0), layer(4, 4, 1.0, 0, 0, 200);
  combine(master, layer, CellWindow{-1, 2, 9, 9}, CombineMode::kMax);  // rows 2 and 3
  EXPECT_EQ(std::count(master.data().begin(), master.data().end(), 200), 8);
  for (int x = 0; x < 4; ++x) {
    EXPECT_EQ(master.cost(x, 1), 0);
    EXPECT_EQ(master.cost(x, 2), 200);
    EXPECT_EQ(master.cost(x, 3), 200);
  }
  combine(master, layer, CellWindow{-1, -5, 9, 1}, CombineMode::kTrueOverwrite);  // row 0
  EXPECT_EQ(std::count(master.data().begin(), master.data().end(), 200), 12);
  EXPECT_EQ(master.cost(3, 0), 200);
  EXPECT_EQ(master.cost(3, 1), 0);
}
