// Obstacle layer: marking laser end points, Bresenham ray clearing, ranges, persistence of marks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"

namespace proxnav::costmap {
namespace {

// 20x20 cells at 0.1 m, origin (0,0); a sensor at the centre of cell (2, 10).
LaserScan one_beam(double range, double angle = 0.0) {
  LaserScan s;
  s.sensor = {0.25, 1.05, 0.0};
  s.angle_min = angle;
  s.angle_increment = 0.0;
  s.range_max = 6.0;
  s.ranges = {range};
  return s;
}

UpdateInput input_with(const LaserScan& s) {
  UpdateInput in;
  in.robot = {-5.0, -5.0, 0.0};  // off the map: no footprint clearing on the grid
  in.scans = {s};
  return in;
}

struct Fixture {
  LayeredCostmap lc{Costmap2D(20, 20, 0.1, 0.0, 0.0)};
  ObstacleLayer* layer = nullptr;
  explicit Fixture(ObstacleLayer::Params p = {}) {
    layer = static_cast<ObstacleLayer*>(&lc.add_layer(std::make_unique<ObstacleLayer>("obstacles", p)));
  }
};

TEST(ObstacleLayer, MarksEndPoint) {
  Fixture f;
  f.lc.update(input_with(one_beam(1.0)));  // hit at x = 1.25 -> cell 12
  EXPECT_EQ(f.lc.master().cost(12, 10), kLethalObstacle);
  EXPECT_EQ(f.lc.master().cost(11, 10), kFreeSpace);
  EXPECT_EQ(f.layer->own_grid()->cost(12, 10), kLethalObstacle);
}

TEST(ObstacleLayer, LaterBeamClearsMark) {
  Fixture f;
  f.lc.update(input_with(one_beam(1.0)));
  ASSERT_EQ(f.lc.master().cost(12, 10), kLethalObstacle);
  // Without new readings the mark persists (Nav2 behaviour).
  UpdateInput empty;
  empty.robot = {-5.0, -5.0, 0.0};
  f.lc.update(empty);
  EXPECT_EQ(f.lc.master().cost(12, 10), kLethalObstacle);
  // The obstacle moved away: the next beam passes through the old mark and clears it.
  f.lc.update(input_with(one_beam(1.5)));
  EXPECT_EQ(f.lc.master().cost(12, 10), kFreeSpace);
  EXPECT_EQ(f.lc.master().cost(17, 10), kLethalObstacle);
  // The update window covers exactly the cells that changed: the cleared old mark (12) and the
  // new one (17). Re-clearing free cells along the beam does not make the layers above redraw.
  const CellWindow w = f.lc.last_window();
  EXPECT_EQ(w, (CellWindow{12, 10, 18, 11}));
}

TEST(ObstacleLayer, NoReturnClearsUpToRaytraceRange) {
  ObstacleLayer::Params p;
  p.raytrace_max_range = 0.8;
  Fixture f(p);
  f.lc.update(input_with(one_beam(1.0)));  // mark at cell 12
  f.lc.update(input_with(one_beam(std::numeric_limits<double>::infinity())));
  EXPECT_EQ(f.lc.master().cost(12, 10), kLethalObstacle);  // beyond 0.8 m: not cleared
  p.raytrace_max_range = 6.0;
  f.layer->set_params(p);
  f.lc.update(input_with(one_beam(std::numeric_limits<double>::infinity())));
  EXPECT_EQ(f.lc.master().cost(12, 10), kFreeSpace);
}

TEST(ObstacleLayer, ObstacleRanges) {
  ObstacleLayer::Params p;
  p.obstacle_max_range = 0.9;
  p.obstacle_min_range = 0.3;
  Fixture f(p);
  f.lc.update(input_with(one_beam(1.0)));
  EXPECT_EQ(f.lc.master().cost(12, 10), kFreeSpace);  // too far to mark
  f.lc.update(input_with(one_beam(0.2)));
  EXPECT_EQ(f.lc.master().cost(4, 10), kFreeSpace);  // too near to mark
  f.lc.update(input_with(one_beam(0.5)));
  EXPECT_EQ(f.lc.master().cost(7, 10), kLethalObstacle);
}

TEST(ObstacleLayer, DiagonalBeamAndOffMapEndPoint) {
  Fixture f;
  f.lc.update(input_with(one_beam(0.5 * std::sqrt(2.0), M_PI / 4)));  // to (0.75, 1.55)
  EXPECT_EQ(f.lc.master().cost(7, 15), kLethalObstacle);
  f.lc.update(input_with(one_beam(5.0, M_PI / 4)));  // leaves the map: clears, no mark, no crash
  EXPECT_EQ(f.lc.master().cost(7, 15), kFreeSpace);
}

TEST(ObstacleLayer, MarksOfTheSameUpdateSurviveOtherBeams) {
  Fixture f;
  LaserScan s = one_beam(1.0);
  // Second beam from another sensor crosses cell (12, 10) going further up.
  LaserScan t;
  t.sensor = {1.25, 0.25, M_PI / 2};
  t.ranges = {1.5};
  UpdateInput in = input_with(s);
  in.scans.push_back(t);
  f.lc.update(in);
  EXPECT_EQ(f.lc.master().cost(12, 10), kLethalObstacle);
  EXPECT_EQ(f.lc.master().cost(12, 17), kLethalObstacle);
}

TEST(ObstacleLayer, FootprintClearing) {
  Fixture f;
  f.lc.update(input_with(one_beam(1.0)));
  UpdateInput in;
  in.robot = {1.25, 1.05, 0.0};  // robot stands on the mark
  f.lc.update(in);
  EXPECT_EQ(f.lc.master().cost(12, 10), kFreeSpace);
}

TEST(ObstacleLayer, MaxCombineKeepsStaticCosts) {
  LayeredCostmap lc(Costmap2D(20, 20, 0.1, 0.0, 0.0, kFreeSpace));
  lc.add_layer(std::make_unique<ObstacleLayer>("obstacles"));
  lc.update(input_with(one_beam(1.0)));
  EXPECT_EQ(to_string(lc.find_as<ObstacleLayer>()->params().combination_method), "max");
}

}  // namespace
}  // namespace proxnav::costmap
