#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/geometry/raster.hpp"

using namespace proxnav;
using namespace proxnav::costmap;

namespace {
LaserScan one_beam(double x, double y, double angle, double range) {
  LaserScan s;
  s.sensor = {x, y, 0.0};
  s.angle_min = angle;
  s.angle_increment = 0.0;
  s.range_max = 6.0;
  s.ranges = {range};
  return s;
}
}  // namespace

TEST(RayTraversal, VisitsEveryCellTheSegmentCrosses) {
  const geometry::GridGeometry g{10, 10, 1.0, 0.0, 0.0};
  std::vector<std::pair<int, int>> cells;
  geometry::for_each_cell_on_ray(g, {0.5, 0.5}, {3.5, 1.6}, [&](int x, int y) { cells.push_back({x, y}); });
  // dx 3, dy 1.1: crosses x = 1 at t = 0.167, y = 1 at t = 0.455, x = 2 at 0.5, x = 3 at 0.833.
  const std::vector<std::pair<int, int>> expected{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}};
  EXPECT_EQ(cells, expected);
  cells.clear();
  geometry::for_each_cell_on_ray(g, {2.2, 7.9}, {2.7, 7.1}, [&](int x, int y) { cells.push_back({x, y}); });
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{2, 7}}));
  cells.clear();
  geometry::for_each_cell_on_ray(g, {5.5, 5.5}, {3.2, 5.5}, [&](int x, int y) { cells.push_back({x, y}); });
  EXPECT_EQ(cells, (std::vector<std::pair<int, int>>{{5, 5}, {4, 5}, {3, 5}}));
}

TEST(ObstacleLayer, ALongerBeamAlwaysClearsItsOwnEarlierMark) {
  // A person stood 2.6 m away and walked off: every beam that marked their surface later passes
  // through the marked cell. No ghost may remain, for any beam direction.
  int ghosts = 0;
  for (int k = 0; k < 720; ++k) {
    const double angle = geometry::kPi * k / 360.0;
    LayeredCostmap lc(Costmap2D(160, 160, 0.05, -4.0, -4.0));
    ObstacleLayer::Params p;
    p.footprint_clearing_enabled = false;
    lc.add_layer(std::make_unique<ObstacleLayer>("obstacle", p));
    UpdateInput in;
    in.robot = {0.013, -0.021, 0.0};
    in.scans = {one_beam(0.013, -0.021, angle, 2.6)};
    lc.update(in);
    const double hx = 0.013 + 2.6 * std::cos(angle), hy = -0.021 + 2.6 * std::sin(angle);
    ASSERT_EQ(lc.master().cost_at(hx, hy).value(), kLethalObstacle);
    in.scans = {one_beam(0.013, -0.021, angle, 3.5)};
    lc.update(in);
    ghosts += lc.master().cost_at(hx, hy).value() != kFreeSpace;
  }
  EXPECT_EQ(ghosts, 0);
}
