// Layered costmap window semantics: first update is full, later ones only where layers changed,
// cells outside the window keep their values, reset forces a full redraw.
#include <gtest/gtest.h>

#include <memory>

#include "costmap/paint_layer.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/static_layer.hpp"

namespace proxnav::costmap {
namespace {

using testing_layers::PaintLayer;

TEST(LayeredCostmap, WindowSemantics) {
  Costmap2D map(10, 10, 1.0, 0.0, 0.0, kFreeSpace);
  map.set_cost(0, 0, kLethalObstacle);
  LayeredCostmap lc(Costmap2D(10, 10, 1.0, 0.0, 0.0));
  lc.add_layer(std::make_unique<StaticLayer>("static", map));
  auto& paint = static_cast<PaintLayer&>(
      lc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(10, 10, 1.0, 0.0, 0.0))));
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{0, 0, 10, 10}));
  lc.update({});
  EXPECT_TRUE(lc.last_window().empty());

  Costmap2D p(10, 10, 1.0, 0.0, 0.0);
  p.set_cost(5, 6, 77);
  paint.paint(p);
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{5, 6, 6, 7}));
  EXPECT_EQ(lc.master().cost(5, 6), 77);
  EXPECT_EQ(lc.master().cost(0, 0), kLethalObstacle);  // outside the window: kept

  paint.paint(Costmap2D(10, 10, 1.0, 0.0, 0.0));
  lc.update({});
  EXPECT_EQ(lc.master().cost(5, 6), 0);  // no stale cost

  lc.reset();
  lc.update({});
  EXPECT_EQ(lc.last_window(), (CellWindow{0, 0, 10, 10}));
  EXPECT_EQ(lc.master().cost(0, 0), kLethalObstacle);
}

TEST(LayeredCostmap, InflationGrowsWindowByRadius) {
  LayeredCostmap lc(Costmap2D(40, 40, 0.1, 0.0, 0.0));
  auto& paint = static_cast<PaintLayer&>(
      lc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(40, 40, 0.1, 0.0, 0.0))));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.update({});
  Costmap2D p(40, 40, 0.1, 0.0, 0.0);
  p.set_cost(20, 20, kLethalObstacle);
  paint.paint(p);
  lc.update({});
  // radius 0.55 m = 6 cells (ceil), plus one safety cell each side.
  EXPECT_EQ(lc.find_as<InflationLayer>()->cell_inflation_radius(), 6);
  const CellWindow w = lc.last_window();
  EXPECT_LE(w.min_x, 14);
  EXPECT_GE(w.max_x, 27);
  EXPECT_EQ(lc.master().cost(25, 20), 108);  // d = 0.5 m
}

}  // namespace
}  // namespace proxnav::costmap
