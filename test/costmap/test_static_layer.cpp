// Static layer: draws the map on the first update, true overwrite vs use_maximum, resampling.
#include <gtest/gtest.h>

#include <memory>

#include "costmap/paint_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/static_layer.hpp"

namespace proxnav::costmap {
namespace {

Costmap2D small_map() {
  Costmap2D m(4, 3, 0.5, -1.0, -1.0, kFreeSpace);
  m.set_cost(0, 0, kLethalObstacle);
  m.set_cost(3, 2, kNoInformation);
  m.set_cost(1, 1, 100);
  return m;
}

TEST(StaticLayer, FirstUpdateDrawsWholeMapThenNothing) {
  LayeredCostmap lc(Costmap2D(4, 3, 0.5, -1.0, -1.0));
  auto& sl = static_cast<StaticLayer&>(lc.add_layer(std::make_unique<StaticLayer>("static", small_map())));
  EXPECT_EQ(sl.type(), "static");
  lc.update({});
  EXPECT_EQ(lc.master().cost(0, 0), kLethalObstacle);
  EXPECT_EQ(lc.master().cost(3, 2), kNoInformation);  // true overwrite copies unknown
  EXPECT_EQ(lc.master().cost(1, 1), 100);
  EXPECT_EQ(sl.map().cost(0, 0), kLethalObstacle);
  lc.update({});
  EXPECT_TRUE(lc.last_window().empty());
  sl.reset();
  lc.update({});
  EXPECT_EQ(lc.last_window(), lc.master().full_window());
}

TEST(StaticLayer, TrueOverwriteVersusMaximum) {
  Costmap2D below(4, 3, 0.5, -1.0, -1.0, 150);
  for (bool use_max : {false, true}) {
    LayeredCostmap lc(Costmap2D(4, 3, 0.5, -1.0, -1.0));
    lc.add_layer(std::make_unique<testing_layers::PaintLayer>("below", below));
    lc.add_layer(std::make_unique<StaticLayer>("static", small_map(), StaticLayer::Params{use_max}));
    lc.update({});
    EXPECT_EQ(lc.master().cost(1, 1), use_max ? 150 : 100);
    EXPECT_EQ(lc.master().cost(2, 1), use_max ? 150 : 0);
    EXPECT_EQ(lc.master().cost(3, 2), use_max ? 150 : 255);  // max skips unknown
  }
}

TEST(StaticLayer, ResamplesOntoMasterGeometry) {
  // Master at 0.25 m over the same area: each static cell covers 2x2 master cells; one extra
  // column off the static map is unknown.
  LayeredCostmap lc(Costmap2D(9, 6, 0.25, -1.0, -1.0));
  auto& sl = static_cast<StaticLayer&>(lc.add_layer(std::make_unique<StaticLayer>("static", small_map())));
  lc.update({});
  EXPECT_EQ(sl.map().size_x(), 9);
  EXPECT_EQ(lc.master().cost(1, 1), kLethalObstacle);
  EXPECT_EQ(lc.master().cost(2, 2), 100);
  EXPECT_EQ(lc.master().cost(8, 0), kNoInformation);
}

}  // namespace
}  // namespace proxnav::costmap
