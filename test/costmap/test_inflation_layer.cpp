// Inflation layer: Nav2 cost values at hand-checked distances, the unknown-cell rules, and
// incremental updates that equal a full recomputation on every cell.
#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "costmap/paint_layer.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::costmap {
namespace {

using testing_layers::PaintLayer;

TEST(InflationCost, NavTwoFormula) {
  EXPECT_EQ(inflation_cost(0.0, 0.22, 0.55, 3.0), 254);
  EXPECT_EQ(inflation_cost(0.1, 0.22, 0.55, 3.0), 253);
  EXPECT_EQ(inflation_cost(0.22, 0.22, 0.55, 3.0), 253);
  // 252 * exp(-3 * (0.3 - 0.22)) = 198.23 -> 198 (truncated, as Nav2).
  EXPECT_EQ(inflation_cost(0.3, 0.22, 0.55, 3.0), 198);
  EXPECT_EQ(inflation_cost(0.5, 0.22, 0.55, 3.0), 108);
  EXPECT_EQ(inflation_cost(0.55, 0.22, 0.55, 3.0), 93);  // 252 * exp(-0.99) = 93.6
  EXPECT_EQ(inflation_cost(0.56, 0.22, 0.55, 3.0), 0);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Until session 23 a negative k cast 252 e^(k...) > 255 to uint8 (undefined; 320 came out as 64)
// and a NaN argument cast NaN.
TEST(InflationCost, StaysInTheDocumentedRangeForAnyInput) {
  // k = -3: 252 e^{0.09} = 275.7, 252 e^{0.24} = 320.4, 252 e^{0.99} = 678.2 -> all 252.
  EXPECT_EQ(inflation_cost(0.25, 0.22, 0.55, -3.0), 252);
  EXPECT_EQ(inflation_cost(0.30, 0.22, 0.55, -3.0), 252);
  EXPECT_EQ(inflation_cost(0.55, 0.22, 0.55, -3.0), 252);
  EXPECT_EQ(inflation_cost(0.30, 0.22, 0.55, -kInf), 252);
  EXPECT_EQ(inflation_cost(0.30, 0.22, 0.55, kInf), 0);
  EXPECT_EQ(inflation_cost(0.30, 0.22, 0.55, kNaN), 0);
  EXPECT_EQ(inflation_cost(kNaN, 0.22, 0.55, 3.0), 0);
  EXPECT_EQ(inflation_cost(0.30, kNaN, 0.55, 3.0), 0);
  EXPECT_EQ(inflation_cost(-kInf, 0.22, 0.55, 3.0), 254);
  EXPECT_EQ(inflation_cost(kInf, 0.22, 0.55, 3.0), 0);
  EXPECT_EQ(inflation_cost(1e300, 0.22, kInf, 3.0), 0);
  EXPECT_EQ(inflation_cost(0.30, 0.22, 0.55, 0.0), 252);  // k = 0: flat 252 (Nav2 allows it)
}

std::string invalid_argument_of(const InflationLayer::Params& p) {
  try {
    InflationLayer layer("inflation", p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Until session 23: k -3 gave wrapped non-monotone costs, inflation_radius inf a bare bad_alloc.
TEST(InflationLayer, RefusesUnusableParams) {
  auto with = [](auto set) {
    InflationLayer::Params p;
    set(p);
    return invalid_argument_of(p);
  };
  EXPECT_EQ(with([](auto& p) { p.cost_scaling_factor = -3.0; }),
            "InflationLayer: cost_scaling_factor must be a finite number >= 0 [1/m], got -3");
  EXPECT_EQ(with([](auto& p) { p.cost_scaling_factor = kNaN; }),
            "InflationLayer: cost_scaling_factor must be a finite number >= 0 [1/m], got nan");
  EXPECT_EQ(with([](auto& p) { p.inflation_radius = kInf; }),
            "InflationLayer: inflation_radius must be a finite number in [0, 100] m, got inf");
  EXPECT_EQ(with([](auto& p) { p.inflation_radius = -0.1; }),
            "InflationLayer: inflation_radius must be a finite number in [0, 100] m, got -0.1");
  EXPECT_EQ(with([](auto& p) { p.inflation_radius = 100.5; }),
            "InflationLayer: inflation_radius must be a finite number in [0, 100] m, got 100.5");
  EXPECT_EQ(with([](auto& p) { p.inscribed_radius = kNaN; }),
            "InflationLayer: inscribed_radius must be a finite number >= 0 m, got nan");
  // The edges are usable: Nav2 accepts 0 for both.
  EXPECT_EQ(with([](auto& p) { p.cost_scaling_factor = 0.0; p.inflation_radius = 0.0; }), "");
  EXPECT_EQ(with([](auto& p) { p.inflation_radius = 100.0; }), "");
  EXPECT_EQ(validate(InflationLayer::Params{}), "");

  // set_params refuses the same and keeps the parameters it had.
  InflationLayer layer("inflation");
  InflationLayer::Params bad;
  bad.cost_scaling_factor = -3.0;
  try {
    layer.set_params(bad);
    ADD_FAILURE() << "set_params accepted cost_scaling_factor -3";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "InflationLayer: cost_scaling_factor must be a finite number >= 0 [1/m], got -3");
  }
  EXPECT_EQ(layer.params().cost_scaling_factor, 3.0);
}

// A radius past the grid's diagonal gives the same costs with a kernel no wider than the
// diagonal (until session 23, 100 m at 1 mm per cell asked for a 10^10-entry kernel).
TEST(InflationLayer, KernelStopsAtTheGridDiagonal) {
  InflationLayer::Params p;
  p.inflation_radius = 100.0;
  {
    Costmap2D paint(10, 10, 0.1, 0.0, 0.0, kFreeSpace);
    paint.set_cost(5, 5, kLethalObstacle);
    LayeredCostmap lc(Costmap2D(10, 10, 0.1, 0.0, 0.0));
    lc.add_layer(std::make_unique<PaintLayer>("paint", paint));
    lc.add_layer(std::make_unique<InflationLayer>("inflation", p));
    lc.update({});
    EXPECT_EQ(lc.find_as<InflationLayer>()->cell_inflation_radius(), 15);  // ceil(hypot(10, 10))
    EXPECT_EQ(lc.master().cost(9, 5), 146);  // d = 0.4, as with radius 0.55
    EXPECT_EQ(lc.master().cost(0, 5), 108);  // d = 0.5
    EXPECT_EQ(lc.master().cost(9, 9), 89);   // d = 0.566: 0 with radius 0.55
    EXPECT_EQ(lc.master().cost(0, 0), 58);   // d = 0.707: 252 exp(-3 * 0.487)
  }
  p.inscribed_radius = 0.001;
  Costmap2D paint(10, 10, 0.001, 0.0, 0.0, kFreeSpace);
  paint.set_cost(5, 5, kLethalObstacle);
  LayeredCostmap lc(Costmap2D(10, 10, 0.001, 0.0, 0.0));
  lc.add_layer(std::make_unique<PaintLayer>("paint", paint));
  lc.add_layer(std::make_unique<InflationLayer>("inflation", p));
  lc.update({});
  EXPECT_EQ(lc.find_as<InflationLayer>()->cell_inflation_radius(), 15);
  EXPECT_EQ(lc.master().cost(6, 5), 253);  // d = 1 mm = inscribed
  EXPECT_EQ(lc.master().cost(7, 5), 251);  // d = 2 mm: 252 exp(-0.003)
  EXPECT_EQ(lc.master().cost(9, 9), 248);  // d = 5.66 mm
  EXPECT_EQ(lc.master().cost(0, 0), 247);  // d = 7.07 mm
}

// One lethal cell in the middle of a 10x10 grid at 0.1 m: expected values at several distances.
TEST(InflationLayer, SingleLethalCellTenByTen) {
  Costmap2D paint(10, 10, 0.1, 0.0, 0.0, kFreeSpace);
  paint.set_cost(5, 5, kLethalObstacle);
  LayeredCostmap lc(Costmap2D(10, 10, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<PaintLayer>("paint", paint));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.update({});
  const Costmap2D& m = lc.master();
  EXPECT_EQ(m.cost(5, 5), 254);
  EXPECT_EQ(m.cost(6, 5), 253);  // d = 0.1
  EXPECT_EQ(m.cost(6, 6), 253);  // d = 0.141
  EXPECT_EQ(m.cost(7, 5), 253);  // d = 0.2
  EXPECT_EQ(m.cost(7, 6), 249);  // d = 0.224: 252 exp(-3 * 0.0036)
  EXPECT_EQ(m.cost(7, 7), 208);  // d = 0.283
  EXPECT_EQ(m.cost(8, 5), 198);  // d = 0.3
  EXPECT_EQ(m.cost(5, 2), 198);  // d = 0.3 (below)
  EXPECT_EQ(m.cost(8, 6), 188);  // d = 0.316
  EXPECT_EQ(m.cost(8, 7), 165);  // d = 0.361
  EXPECT_EQ(m.cost(9, 5), 146);  // d = 0.4
  EXPECT_EQ(m.cost(8, 8), 136);  // d = 0.424
  EXPECT_EQ(m.cost(9, 7), 127);  // d = 0.447
  EXPECT_EQ(m.cost(0, 5), 108);  // d = 0.5
  EXPECT_EQ(m.cost(0, 6), 105);  // d = 0.510
  EXPECT_EQ(m.cost(0, 7), 96);   // d = 0.539
  EXPECT_EQ(m.cost(1, 1), 0);    // d = 0.566 > 0.55
  EXPECT_EQ(m.cost(0, 0), 0);
  // The layer's own grid holds the same inflation values.
  EXPECT_EQ(lc.find_as<InflationLayer>()->own_grid()->cost(8, 5), 198);
}

TEST(InflationLayer, NeverLowersACostAndKeepsUnknown) {
  Costmap2D paint(10, 10, 0.1, 0.0, 0.0, kFreeSpace);
  paint.set_cost(5, 5, kLethalObstacle);
  paint.set_cost(9, 5, 200);            // higher than the 146 inflation gives there
  paint.set_cost(8, 5, kNoInformation);  // 198 from inflation: unknown stays unknown
  paint.set_cost(6, 5, kNoInformation);  // 253 from inflation: Nav2 overwrites unknown
  LayeredCostmap lc(Costmap2D(10, 10, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<PaintLayer>("paint", paint, CombineMode::kTrueOverwrite));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.update({});
  EXPECT_EQ(lc.master().cost(9, 5), 200);
  EXPECT_EQ(lc.master().cost(8, 5), 255);
  EXPECT_EQ(lc.master().cost(6, 5), 253);

  InflationLayer::Params p;
  p.inflate_unknown = true;
  lc.find_as<InflationLayer>()->set_params(p);
  lc.update({});
  EXPECT_EQ(lc.master().cost(8, 5), 198);
}

TEST(InflationLayer, InflateAroundUnknown) {
  Costmap2D paint(10, 10, 0.1, 0.0, 0.0, kFreeSpace);
  paint.set_cost(5, 5, kNoInformation);
  LayeredCostmap lc(Costmap2D(10, 10, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<PaintLayer>("paint", paint, CombineMode::kTrueOverwrite));
  InflationLayer::Params p;
  lc.add_layer(std::make_unique<InflationLayer>("inflation", p));
  lc.update({});
  EXPECT_EQ(lc.master().cost(8, 5), 0);
  p.inflate_around_unknown = true;
  lc.find_as<InflationLayer>()->set_params(p);
  lc.update({});
  EXPECT_EQ(lc.master().cost(8, 5), 198);
  EXPECT_EQ(lc.master().cost(5, 5), 254);  // Nav2: the unknown source itself becomes lethal
}

// Lethal costs written by a layer above inflation (e.g. the social layer's intimate zone) are
// never inflated, also in incremental updates where the master outside the window holds them.
TEST(InflationLayer, IgnoresCostsOfLayersAboveIt) {
  Costmap2D paint(20, 20, 0.1, 0.0, 0.0, kFreeSpace);
  Costmap2D top(20, 20, 0.1, 0.0, 0.0, kFreeSpace);
  top.set_cost(10, 10, kLethalObstacle);
  LayeredCostmap lc(Costmap2D(20, 20, 0.1, 0.0, 0.0));
  auto& pl = static_cast<PaintLayer&>(lc.add_layer(std::make_unique<PaintLayer>("paint", paint)));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.add_layer(std::make_unique<PaintLayer>("top", top));
  lc.update({});
  EXPECT_EQ(lc.master().cost(10, 10), 254);
  EXPECT_EQ(lc.master().cost(11, 10), 0);
  Costmap2D p2 = paint;
  p2.set_cost(2, 2, kLethalObstacle);
  pl.paint(p2);
  lc.update({});
  EXPECT_LT(lc.last_window().area(), 400);
  EXPECT_EQ(lc.master().cost(11, 10), 0);
  EXPECT_EQ(lc.master().cost(3, 2), 253);
}

// update_costs called directly with a window larger than the grid works on the grid's cells
// (until session 23 its loops read and wrote past both grids).
TEST(InflationLayer, UpdateCostsClipsTheWindowToTheGrid) {
  Costmap2D master(10, 10, 0.1, 0.0, 0.0);
  master.set_cost(5, 5, kLethalObstacle);
  InflationLayer layer("inflation");
  layer.match_size(master);
  layer.update_costs(master, CellWindow{-4, -3, 14, 25});
  ASSERT_EQ(master.data().size(), 100u);
  EXPECT_EQ(master.cost(5, 5), 254);
  EXPECT_EQ(master.cost(6, 5), 253);  // d = 0.1
  EXPECT_EQ(master.cost(8, 5), 198);  // d = 0.3
  EXPECT_EQ(master.cost(0, 5), 108);  // d = 0.5
  EXPECT_EQ(master.cost(0, 0), 0);
  EXPECT_EQ(layer.own_grid()->cost(9, 7), 127);  // d = 0.447
}

// A row wider than 46 340 cells: the distance transform's squares (i * i, (i - v)^2) overflowed
// an int there (undefined; UBSan reports it) until session 24. 50 000 x 3 cells at 0.1 m, two
// lethal cells far apart: both are inflated exactly as in the ten-by-ten test.
TEST(InflationLayer, ARowWiderThanTheIntSquareLimitIsInflatedExactly) {
  constexpr int kWide = 50000;
  Costmap2D master(kWide, 3, 0.1, 0.0, 0.0);
  master.set_cost(2, 1, kLethalObstacle);
  master.set_cost(kWide - 5, 1, kLethalObstacle);
  InflationLayer layer("inflation");
  layer.match_size(master);
  layer.update_costs(master, CellWindow{0, 0, kWide, 3});
  for (const int x0 : {2, kWide - 5}) {
    EXPECT_EQ(master.cost(x0, 1), 254) << x0;
    EXPECT_EQ(master.cost(x0 + 1, 1), 253) << x0;  // d = 0.1
    EXPECT_EQ(master.cost(x0 + 3, 1), 198) << x0;  // d = 0.3
    EXPECT_EQ(master.cost(x0 + 3, 2), 188) << x0;  // d = 0.316
    EXPECT_EQ(master.cost(x0 + 4, 1), 146) << x0;  // d = 0.4
    EXPECT_EQ(master.cost(x0 - 2, 0), 249) << x0;  // d = 0.224
  }
  EXPECT_EQ(master.cost(kWide / 2, 1), 0);
  EXPECT_EQ(master.cost(kWide - 11, 1), 0);  // d = 0.6 > 0.55
  EXPECT_EQ(master.cost(kWide - 10, 1), 108);  // d = 0.5
}

Costmap2D random_obstacles(std::mt19937_64& rng, int nx, int ny, double res) {
  Costmap2D g(nx, ny, res, -1.0, 2.0, kFreeSpace);
  std::uniform_int_distribution<int> ux(0, nx - 1), uy(0, ny - 1), len(1, 12), coin(0, 3);
  for (int i = 0; i < 25; ++i) {
    const int x = ux(rng), y = uy(rng), l = len(rng), c = coin(rng);
    for (int t = 0; t < l; ++t) {
      const int cx = c == 0 ? x + t : x, cy = c == 1 ? y + t : y;
      if (g.contains(cx, cy)) g.set_cost(cx, cy, c == 3 ? kNoInformation : kLethalObstacle);
    }
  }
  return g;
}

void stamp_disc(Costmap2D& g, int cx, int cy, int r, std::uint8_t v) {
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x)
      if (g.contains(x, y) && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) g.set_cost(x, y, v);
}

// Random obstacles; a person-sized blob moves; incremental result == full recomputation.
TEST(InflationLayer, IncrementalEqualsFullRecomputation) {
  std::mt19937_64 rng(42);
  const int nx = 90, ny = 70;
  const double res = 0.05;
  for (int trial = 0; trial < 3; ++trial) {
    const Costmap2D base = random_obstacles(rng, nx, ny, res);
    InflationLayer::Params p;
    p.inflate_unknown = trial == 1;
    p.inflate_around_unknown = trial == 2;
    LayeredCostmap inc(Costmap2D(nx, ny, res, -1.0, 2.0));
    auto& pl = static_cast<PaintLayer&>(inc.add_layer(std::make_unique<PaintLayer>("paint", base)));
    inc.add_layer(std::make_unique<InflationLayer>("inflation", p));
    auto& top = static_cast<PaintLayer&>(inc.add_layer(
        std::make_unique<PaintLayer>("top", Costmap2D(nx, ny, res, -1.0, 2.0, kFreeSpace))));
    inc.update({});
    std::uniform_int_distribution<int> ux(0, nx - 1), uy(0, ny - 1), step(-6, 6);
    int px = ux(rng), py = uy(rng);
    for (int move = 0; move < 40; ++move) {
      px = std::clamp(px + step(rng), 0, nx - 1);
      py = std::clamp(py + step(rng), 0, ny - 1);
      Costmap2D now = base;
      stamp_disc(now, px, py, 5, kLethalObstacle);
      pl.paint(now);
      Costmap2D social(nx, ny, res, -1.0, 2.0, kFreeSpace);
      stamp_disc(social, ux(rng), uy(rng), 3, kLethalObstacle);
      top.paint(social);
      inc.update({});
      ASSERT_LT(inc.last_window().area(), static_cast<long>(nx) * ny) << "not incremental";

      LayeredCostmap full(Costmap2D(nx, ny, res, -1.0, 2.0));
      full.add_layer(std::make_unique<PaintLayer>("paint", now));
      full.add_layer(std::make_unique<InflationLayer>("inflation", p));
      full.add_layer(std::make_unique<PaintLayer>("top", social));
      full.update({});
      int diff = 0;
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) diff += inc.master().cost(x, y) != full.master().cost(x, y);
      ASSERT_EQ(diff, 0) << "trial " << trial << " move " << move << "\n"
                         << proxnav::testing::ascii(inc.master());
    }
  }
}

// Brute force check of the distance transform against every source cell.
TEST(InflationLayer, MatchesBruteForceDistance) {
  std::mt19937_64 rng(7);
  const Costmap2D base = random_obstacles(rng, 60, 40, 0.05);
  LayeredCostmap lc(Costmap2D(60, 40, 0.05, -1.0, 2.0));
  lc.add_layer(std::make_unique<PaintLayer>("paint", base, CombineMode::kTrueOverwrite));
  lc.add_layer(std::make_unique<InflationLayer>("inflation"));
  lc.update({});
  const Costmap2D* own = lc.find_as<InflationLayer>()->own_grid();
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 60; ++x) {
      double best = 1e9;
      for (int sy = 0; sy < 40; ++sy)
        for (int sx = 0; sx < 60; ++sx)
          if (base.cost(sx, sy) == kLethalObstacle)
            best = std::min(best, std::hypot(sx - x, sy - y) * 0.05);
      ASSERT_EQ(own->cost(x, y), inflation_cost(best, 0.22, 0.55, 3.0)) << x << "," << y;
    }
  }
}

}  // namespace
}  // namespace proxnav::costmap
