// Social layer update speed on a 400 x 300 map at 0.05 m (a house), against a reference-style
// baseline (clear the whole layer; per person test every cell of the zone's bounding box against
// a 32-gon of personal_z_radius by point-in-polygon; evaluate the Gaussian per cell).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "proxnav/costmap/combine.hpp"
#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/proxemics/asymmetric_gaussian.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/social_layer.hpp"

using namespace proxnav;

namespace {
costmap::Costmap2D house_grid() { return costmap::Costmap2D(400, 300, 0.05, -6.0, -8.0); }

/// People with 1.2 m zones (the Nav2 import's clip), spread over the map, all moving each update.
std::vector<costmap::TrackedPerson> people(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> ux(-4.5, 12.5), uy(-6.5, 5.5), ua(-3.1, 3.1);
  std::vector<costmap::TrackedPerson> v(n);
  for (int i = 0; i < n; ++i) {
    v[i].id = std::string("p").append(std::to_string(i));
    v[i].pose = {ux(rng), uy(rng), ua(rng)};
    v[i].activity = "zone12";
  }
  return v;
}

proxemics::ProfileCatalog catalog12() {
  auto c = proxemics::ProfileCatalog::builtin();
  proxemics::ActivityProfile p = *c.find("standing");  // sigma 0.8/1.0/1.0: cut-off 2.25 m
  p.name = "zone12";
  p.max_radius = 1.2;
  c.set(p);
  return c;
}

void move(std::vector<costmap::TrackedPerson>& ps, int tick) {
  for (auto& p : ps) {
    p.pose.x += (tick % 2 ? 0.03 : -0.03);
    p.pose.yaw = geometry::normalize_angle(p.pose.yaw + 0.01);
  }
}

/// The house grid with an outer wall and one inner wall with a doorway (x = 5 m).
costmap::Costmap2D walled_grid() {
  costmap::Costmap2D map = house_grid();
  for (int x = 0; x < 400; ++x) { map.set_cost(x, 20, 254); map.set_cost(x, 280, 254); }
  for (int y = 20; y < 280; ++y) { map.set_cost(20, y, 254); map.set_cost(380, y, 254); map.set_cost(220, y, y < 150 || y > 175 ? 254 : 0); }
  return map;
}

/// Social layer alone; range(1) = 1 turns on line_of_sight with walled_grid()'s walls.
void BM_SocialLayer(benchmark::State& st) {
  std::mt19937_64 rng(42);
  auto ps = people(static_cast<int>(st.range(0)), rng);
  costmap::Costmap2D master = house_grid();
  proxemics::SocialLayer::Params prm;
  prm.line_of_sight = st.range(1) != 0;
  proxemics::SocialLayer layer("social", prm, catalog12());
  layer.set_occluders(std::make_shared<const costmap::Costmap2D>(walled_grid()));
  layer.match_size(master);
  int tick = 0;
  for (auto _ : st) {
    move(ps, tick++);
    costmap::UpdateInput in;
    in.people = ps;
    costmap::UpdateRegion region;
    layer.update_bounds(in, region);
    const auto w = master.window_for(region.bounding_box());
    master.reset(w, 0);
    layer.update_costs(master, w);
    benchmark::DoNotOptimize(master.data().data());
  }
}

/// Reference-style: clear all, bounding box of the 32-gon, point-in-polygon, Gaussian per cell.
void BM_ReferenceBaseline(benchmark::State& st) {
  std::mt19937_64 rng(42);
  auto ps = people(static_cast<int>(st.range(0)), rng);
  costmap::Costmap2D master = house_grid();
  costmap::Costmap2D grid = house_grid();
  const double R = 1.2, res = 0.05;
  int tick = 0;
  for (auto _ : st) {
    move(ps, tick++);
    grid.reset(0);
    costmap::Bounds all;
    for (const auto& p : ps) {
      std::vector<geometry::Vec2> poly;
      for (int k = 0; k < 32; ++k) {
        const double a = p.pose.yaw + k * 2 * geometry::kPi / 32;
        poly.emplace_back(p.pose.x + R * std::cos(a), p.pose.y + R * std::sin(a));
      }
      double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
      for (const auto& q : poly) {
        x0 = std::min(x0, q.x()); y0 = std::min(y0, q.y()); x1 = std::max(x1, q.x()); y1 = std::max(y1, q.y());
      }
      all.expand(x0, y0);
      all.expand(x1, y1);
      const auto win = grid.window_for(costmap::Bounds{x0, y0, x1, y1});
      for (int my = win.min_y; my < win.max_y; ++my) {
        for (int mx = win.min_x; mx < win.max_x; ++mx) {
          const auto c = grid.map_to_world(mx, my);
          bool in = false;  // crossing-number point-in-polygon
          for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            if ((poly[i].y() > c.y()) != (poly[j].y() > c.y()) &&
                c.x() < (poly[j].x() - poly[i].x()) * (c.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x()) {
              in = !in;
            }
          }
          if (!in) continue;
          const double g = proxemics::asymmetric_gaussian(c.x() - p.pose.x, c.y() - p.pose.y, p.pose.yaw, 0.8, 1.0, 1.0);
          if (g <= 20) continue;
          const auto v = static_cast<std::uint8_t>(std::min(g, 252.0));
          if (grid.cost(mx, my) < v) grid.set_cost(mx, my, v);
        }
      }
    }
    (void)res;
    const auto w = master.window_for(all);
    master.reset(w, 0);
    costmap::combine(master, grid, w, costmap::CombineMode::kMax);
    benchmark::DoNotOptimize(master.data().data());
  }
}

/// Full layered update per tick (static, obstacle, people filter, inflation, social) with one
/// person moving and no scans (the laser's cost is not the costmap's).
void BM_FullLayeredOneMovingPerson(benchmark::State& st) {
  auto cfg = proxemics::CostmapConfig::defaults();
  for (auto* sp : cfg.social_params()) sp->line_of_sight = st.range(0) != 0;
  auto lc = proxemics::build_costmap(cfg, walled_grid(), catalog12());
  costmap::UpdateInput in;
  in.robot = {-1, -3, 0};
  costmap::TrackedPerson p;
  p.id = "p";
  p.pose = {2.5, -3, 0};
  p.activity = "standing";
  in.people = {p};
  lc->update(in);
  int tick = 0;
  for (auto _ : st) {
    in.people[0].pose.x = 2.5 + (tick++ % 2 ? 0.05 : -0.05);
    lc->update(in);
    benchmark::DoNotOptimize(lc->master().data().data());
  }
}
}  // namespace

// Args: people, line_of_sight (0 off, the default; 1 on).
BENCHMARK(BM_SocialLayer)->Args({1, 0})->Args({10, 0})->Args({100, 0})->Args({1, 1})->Args({10, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReferenceBaseline)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FullLayeredOneMovingPerson)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
