// UpdateRegion and disjoint_windows: which cell windows an update redraws; far-apart changes stay
// apart and the result still equals a full recomputation; obstacle changes hidden by the map.
#include <gtest/gtest.h>

#include <memory>

#include "costmap/paint_layer.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/costmap/update_region.hpp"

namespace proxnav::costmap {
namespace {

using testing_layers::PaintLayer;

// 100 x 100 cells of 1 m, origin (0, 0): a world rectangle maps to the same cell numbers.
Bounds box(double x0, double y0, double x1, double y1) { return {x0, y0, x1, y1}; }

TEST(UpdateRegion, FarApartRectanglesStayApart) {
  const Costmap2D map(100, 100, 1.0, 0.0, 0.0);
  UpdateRegion r;
  r.add(box(10.5, 10.5, 19.5, 19.5));  // cells [10, 20)
  r.add(box(80.5, 80.5, 89.5, 89.5));  // cells [80, 90)
  const auto w = disjoint_windows(map, r);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], (CellWindow{10, 10, 20, 20}));
  EXPECT_EQ(w[1], (CellWindow{80, 80, 90, 90}));
  // Nav2's single box would redraw 6400 cells instead of 200.
  EXPECT_EQ(map.window_for(r.bounding_box()).area(), 6400);
  EXPECT_EQ(bounding_window(w), (CellWindow{10, 10, 90, 90}));
}

TEST(UpdateRegion, OverlappingAndCheapMergesBecomeOneBox) {
  const Costmap2D map(100, 100, 1.0, 0.0, 0.0);
  UpdateRegion r;
  r.add(box(10.5, 10.5, 19.5, 19.5));  // [10, 20)
  r.add(box(15.5, 15.5, 24.5, 24.5));  // [15, 25): overlaps -> must merge
  r.add(box(40.5, 10.5, 49.5, 19.5));  // [40, 50) x [10, 20): box with the first is 600 > 100 + 225
  r.add(box(50.5, 10.5, 59.5, 19.5));  // [50, 60) x [10, 20): side by side with the third -> cheap
  const auto w = disjoint_windows(map, r);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], (CellWindow{10, 10, 25, 25}));
  EXPECT_EQ(w[1], (CellWindow{40, 10, 60, 20}));
}

TEST(UpdateRegion, MergeCascadesUntilDisjoint) {
  const Costmap2D map(100, 100, 1.0, 0.0, 0.0);
  UpdateRegion r;
  r.add(box(0.5, 0.5, 9.5, 9.5));     // [0, 10)
  r.add(box(30.5, 0.5, 39.5, 9.5));   // [30, 40) x [0, 10)
  r.add(box(5.5, 5.5, 34.5, 6.5));    // a bar overlapping both: all three become one
  const auto w = disjoint_windows(map, r);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], (CellWindow{0, 0, 40, 10}));
}

TEST(UpdateRegion, GrowClipAndFullMap) {
  const Costmap2D map(100, 100, 1.0, 0.0, 0.0);
  UpdateRegion r;
  r.add(box(1.5, 1.5, 1.5, 1.5));  // one cell
  r.add(Bounds{});                 // empty: ignored
  EXPECT_EQ(r.rects().size(), 1u);
  r.grow(3.0);
  EXPECT_EQ(disjoint_windows(map, r), (std::vector<CellWindow>{{0, 0, 5, 5}}));  // clipped at 0
  r.add_grid(map);
  EXPECT_EQ(disjoint_windows(map, r), (std::vector<CellWindow>{{0, 0, 100, 100}}));
  EXPECT_TRUE(disjoint_windows(map, UpdateRegion{}).empty());
}

// Two obstacles moving in opposite corners under inflation: two windows, far fewer cells than
// their bounding box, and the master equals a full recomputation after every move.
TEST(LayeredCostmap, FarApartChangesAreRedrawnSeparatelyAndExactly) {
  const int n = 120;
  const double res = 0.05;
  LayeredCostmap inc(Costmap2D(n, n, res, 0.0, 0.0));
  auto& paint = static_cast<PaintLayer&>(
      inc.add_layer(std::make_unique<PaintLayer>("paint", Costmap2D(n, n, res, 0.0, 0.0))));
  inc.add_layer(std::make_unique<InflationLayer>("inflation"));
  inc.update({});
  for (int step = 0; step < 6; ++step) {
    Costmap2D now(n, n, res, 0.0, 0.0);
    now.set_cost(15 + step, 15, kLethalObstacle);
    now.set_cost(100 - step, 104, kLethalObstacle);
    paint.paint(now);
    inc.update({});
    ASSERT_EQ(inc.last_windows().size(), 2u) << "step " << step;
    long area = 0;
    for (const auto& w : inc.last_windows()) area += w.area();
    EXPECT_LT(area * 4, inc.last_window().area()) << "step " << step;

    LayeredCostmap full(Costmap2D(n, n, res, 0.0, 0.0));
    full.add_layer(std::make_unique<PaintLayer>("paint", now));
    full.add_layer(std::make_unique<InflationLayer>("inflation"));
    full.update({});
    EXPECT_EQ(inc.master().data(), full.master().data()) << "step " << step;
  }
}

LaserScan beam(double x, double y, double range) {
  LaserScan s;
  s.sensor = {x, y, 0.0};
  s.angle_min = 0.0;
  s.angle_increment = 0.0;
  s.range_max = 6.0;
  s.ranges = {range};
  return s;
}

// A laser return on a wall the static map already has changes the obstacle layer's own grid but
// cannot change the master (max combination): nothing is redrawn. A return in free space is.
TEST(ObstacleLayer, ChangesOnStaticLethalCellsNeedNoRedraw) {
  Costmap2D map(20, 20, 0.1, 0.0, 0.0, kFreeSpace);
  for (int y = 0; y < 20; ++y) map.set_cost(15, y, kLethalObstacle);  // a wall at x = 1.5..1.6 m
  LayeredCostmap lc(Costmap2D(20, 20, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<StaticLayer>("static", map));
  auto& obs = static_cast<ObstacleLayer&>(lc.add_layer(std::make_unique<ObstacleLayer>("obstacles")));
  UpdateInput in;
  in.robot = {-5.0, -5.0, 0.0};
  lc.update(in);  // the first update is full
  in.scans = {beam(0.25, 1.05, 1.30)};  // hits the wall cell (15, 10)
  lc.update(in);
  // Not marked in the layer (the static map already makes it lethal in the master): no redraw.
  EXPECT_EQ(obs.own_grid()->cost(15, 10), kFreeSpace);
  EXPECT_EQ(lc.master().cost(15, 10), kLethalObstacle);
  EXPECT_TRUE(lc.last_windows().empty());
  EXPECT_EQ(obs.lethal_mask(), lc.find("static")->own_grid());
  in.scans = {beam(0.25, 1.05, 0.80)};  // an obstacle in free space at cell (10, 10)
  lc.update(in);
  EXPECT_EQ(lc.last_windows(), (std::vector<CellWindow>{{10, 10, 11, 11}}));
  EXPECT_EQ(lc.master().cost(10, 10), kLethalObstacle);

  // Overwriting combination: the layer's value reaches the master, so every change counts.
  ObstacleLayer::Params p;
  p.combination_method = CombineMode::kOverwrite;
  obs.set_params(p);
  EXPECT_EQ(obs.lethal_mask(), nullptr);
  in.scans = {beam(0.25, 1.05, 1.30)};
  lc.update(in);
  EXPECT_EQ(obs.own_grid()->cost(15, 10), kLethalObstacle);  // marked: it reaches the master
}

}  // namespace
}  // namespace proxnav::costmap
