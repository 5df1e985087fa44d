// Inflation on the bundled house (400x300 at 0.05 m): full inflation, incremental update after a
// person-sized obstacle moves, and a naive brute-force baseline in the same binary.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/io/map_server.hpp"

using namespace proxnav;
using namespace proxnav::costmap;

namespace {
Costmap2D house() { return io::load_map_server(std::string(PROXNAV_SOURCE_DIR) + "/scenarios/maps/house.yaml"); }

void stamp(Costmap2D& g, double wx, double wy, double r, std::uint8_t v) {
  for (int y = 0; y < g.size_y(); ++y)
    for (int x = 0; x < g.size_x(); ++x) {
      const auto c = g.map_to_world(x, y);
      if (std::hypot(c.x() - wx, c.y() - wy) <= r) g.set_cost(x, y, v);
    }
}

void BM_InflationFull(benchmark::State& st) {
  const Costmap2D map = house();
  Costmap2D master = map;
  InflationLayer inf("inflation");
  inf.match_size(master);
  for (auto _ : st) {
    master = map;
    inf.reset();
    inf.update_costs(master, master.full_window());
    benchmark::DoNotOptimize(master.data().data());
  }
}
BENCHMARK(BM_InflationFull)->Unit(benchmark::kMillisecond);

// One person-sized disc (r = 0.25 m) moves 0.1 m per update; the window covers old and new disc
// grown by the inflation radius (what the layered costmap passes).
void BM_InflationIncremental(benchmark::State& st) {
  const Costmap2D map = house();
  Costmap2D master = map;
  InflationLayer inf("inflation");
  inf.match_size(master);
  inf.update_costs(master, master.full_window());
  double px = 0.0;
  Costmap2D base = map;
  for (auto _ : st) {
    st.PauseTiming();
    const double old = px;
    px = px > 3.0 ? 0.0 : px + 0.1;
    UpdateRegion region;
    region.add_disc(old, -5.0, 0.25);
    region.add_disc(px, -5.0, 0.25);
    inf.update_bounds({}, region);
    const CellWindow w = master.window_for(region.bounding_box());
    Costmap2D now = map;
    stamp(now, px, -5.0, 0.25, kLethalObstacle);
    for (int y = w.min_y; y < w.max_y; ++y)
      for (int x = w.min_x; x < w.max_x; ++x) master.set_cost(x, y, now.cost(x, y));
    st.ResumeTiming();
    inf.update_costs(master, w);
    benchmark::DoNotOptimize(master.data().data());
  }
}
BENCHMARK(BM_InflationIncremental)->Unit(benchmark::kMicrosecond);

// Baseline: for every cell, brute-force distance to every lethal cell within the radius.
void BM_InflationNaive(benchmark::State& st) {
  const Costmap2D map = house();
  Costmap2D out = map;
  const int R = 11;
  for (auto _ : st) {
    for (int y = 0; y < map.size_y(); ++y)
      for (int x = 0; x < map.size_x(); ++x) {
        int best = 1 << 30;
        for (int dy = -R; dy <= R; ++dy)
          for (int dx = -R; dx <= R; ++dx)
            if (map.contains(x + dx, y + dy) && map.cost(x + dx, y + dy) == kLethalObstacle)
              best = std::min(best, dx * dx + dy * dy);
        const std::uint8_t c = best > R * R ? 0 : inflation_cost(std::sqrt(best) * 0.05, 0.22, 0.55, 3.0);
        out.set_cost(x, y, std::max(map.cost(x, y), c));
      }
    benchmark::DoNotOptimize(out.data().data());
  }
}
BENCHMARK(BM_InflationNaive)->Unit(benchmark::kMillisecond);
}  // namespace
