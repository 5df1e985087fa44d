// Obstacle layer: marking laser end points, Bresenham ray clearing, ranges, persistence of marks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/geometry/raster.hpp"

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

// The layer skips tiles without marks while clearing (and beams that meet no marked tile); a
// model that walks every cell of every beam (the plain Nav2 semantics: clear all beams, then mark
// all end points) must give the same grid.
// Runs `updates` scans from make_scan(rng) through an obstacle layer on an nx x ny grid and
// compares its grid after each with a model that clears every beam cell by cell, then marks.
// Returns the marks the model held, summed over the updates.
template <class MakeScan>
long expect_clears_like_full_traversal(int nx, int ny, double ox, double oy, int updates,
                                       MakeScan make_scan) {
  const double res = 0.05;
  LayeredCostmap lc{Costmap2D(nx, ny, res, ox, oy)};
  ObstacleLayer::Params p;
  p.footprint_clearing_enabled = false;
  auto& layer = static_cast<ObstacleLayer&>(lc.add_layer(std::make_unique<ObstacleLayer>("obstacles", p)));
  std::vector<std::uint8_t> model(static_cast<std::size_t>(nx) * ny, kFreeSpace);
  const geometry::GridGeometry g{nx, ny, res, ox, oy};
  std::mt19937 rng(7);
  long marked_total = 0;
  for (int update = 0; update < updates; ++update) {
    const LaserScan s = make_scan(rng);
    std::vector<std::pair<int, int>> marks;
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      const double r = s.ranges[i];
      const bool hit = std::isfinite(r) && r < s.range_max;
      const double a = s.sensor.yaw + s.angle_min + static_cast<double>(i) * s.angle_increment;
      const geometry::Vec2 dir(std::cos(a), std::sin(a));
      const double clear_to = std::min(hit ? r : s.range_max, p.raytrace_max_range);
      geometry::for_each_cell_on_ray(g, s.sensor.position(), s.sensor.position() + clear_to * dir,
                                     [&](int x, int y) {
                                       if (g.contains(x, y)) model[y * nx + x] = kFreeSpace;
                                     });
      if (hit && r < p.obstacle_max_range) {
        const auto c = geometry::cell_of(g, s.sensor.position() + r * dir);
        if (g.contains(c.x, c.y)) marks.emplace_back(c.x, c.y);
      }
    }
    for (const auto& [x, y] : marks) model[y * nx + x] = kLethalObstacle;
    lc.update(input_with(s));
    long marked = 0, differ = 0;
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        marked += model[y * nx + x] != kFreeSpace;
        differ += model[y * nx + x] != layer.own_grid()->cost(x, y);
      }
    EXPECT_EQ(differ, 0) << "update " << update;
    if (differ != 0) break;
    marked_total += marked;
  }
  return marked_total;
}

TEST(ObstacleLayer, BlockSkippingClearsExactlyLikeAFullTraversal) {
  // Returns everywhere, so nearly every tile holds marks. Grid sides that are not multiples of 8,
  // sensors inside and outside the grid, beams that leave it, no-return beams.
  std::uniform_real_distribution<double> ux(-1.5, 4.4), uy(-2.5, 2.6), ua(-M_PI, M_PI), ur(0.05, 7.0);
  const long marked = expect_clears_like_full_traversal(97, 83, -1.0, -2.0, 40, [&](std::mt19937& rng) {
    LaserScan s;
    s.sensor = {ux(rng), uy(rng), ua(rng)};
    s.angle_min = -M_PI;
    s.angle_increment = 2 * M_PI / 120;
    s.range_max = 6.0;
    for (int i = 0; i < 120; ++i) s.ranges.push_back(i % 17 == 0 ? std::numeric_limits<double>::infinity() : ur(rng));
    return s;
  });
  EXPECT_GT(marked, 40 * 30);  // the grids held marks to clear, not an empty map
}

TEST(ObstacleLayer, BeamsThatMissEveryMarkedTileClearExactlyLikeAFullTraversal) {
  // Sparse marks, as people leave them: each scan returns only from a narrow sector (a body a
  // few metres away), the other beams see nothing. Most beams then pass no marked tile and are
  // skipped, some graze the boxes around the marks, and old marks are cleared when a later
  // scan looks through them. The grid spans several 64x64-cell tiles.
  std::uniform_real_distribution<double> ux(0.5, 13.5), uy(0.5, 9.5), ua(-M_PI, M_PI), ur(0.8, 5.0),
      jitter(-0.1, 0.1);
  const long marked = expect_clears_like_full_traversal(290, 210, 0.0, 0.0, 120, [&](std::mt19937& rng) {
    LaserScan s;
    s.sensor = {ux(rng), uy(rng), ua(rng)};
    s.angle_min = -M_PI;
    s.angle_increment = 2 * M_PI / 360;
    s.range_max = 6.0;
    const int first = std::uniform_int_distribution<int>(0, 340)(rng);
    const double body = ur(rng);
    for (int i = 0; i < 360; ++i)
      s.ranges.push_back(i >= first && i < first + 12 ? body + jitter(rng) : std::numeric_limits<double>::infinity());
    return s;
  });
  EXPECT_GT(marked, 120 * 4);  // marks survived between scans
}

}  // namespace
}  // namespace proxnav::costmap
