// Global planners on the house map: grid A* (target <= 5 ms per query) against OMPL's planners.
// Run: build-nav/bench_planners --benchmark_counters_tabular=true (Release). The map is
// scenarios/maps/house.yaml + inflation (or a synthetic copy of its walls when not generated).
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/navigation/astar_planner.hpp"
#include "proxnav/navigation/grid_regions.hpp"
#include "proxnav/navigation/ompl_planner.hpp"
#include "proxnav/navigation/path_smoother.hpp"

namespace {

using proxnav::costmap::Costmap2D;
using proxnav::geometry::Pose2D;
namespace nav = proxnav::navigation;

/// Synthetic stand-in with the house's walls (scenarios/maps/house_walls.yaml) when the
/// map_server files have not been generated: 400 x 300 cells at 0.05 m, origin (-6, -8).
Costmap2D synthetic_house() {
  Costmap2D m(400, 300, 0.05, -6.0, -8.0);
  auto box = [&m](double x0, double y0, double x1, double y1) {
    const auto a = m.world_to_map_clamped(x0, y0), b = m.world_to_map_clamped(x1, y1);
    for (int y = a.y; y <= b.y; ++y)
      for (int x = a.x; x <= b.x; ++x) m.set_cost(x, y, proxnav::costmap::kLethalObstacle);
  };
  const double t = 0.05;  // half the wall thickness
  const std::array<std::array<double, 4>, 12> walls = {{{-5.05, -7.0, 13.05, -7.0}, {-5.05, 6.0, 13.05, 6.0},
                                                        {-5.0, -7.0, -5.0, 6.0},     {13.0, -7.0, 13.0, 6.0},
                                                        {5.0, -7.0, 5.0, -3.6},      {5.0, -2.4, 5.0, 0.0},
                                                        {-5.0, 0.0, -3.0, 0.0},      {-2.0, 0.0, 5.5, 0.0},
                                                        {6.5, 0.0, 10.0, 0.0},       {11.0, 0.0, 13.0, 0.0},
                                                        {4.0, 0.0, 4.0, 6.0},        {8.0, 0.0, 8.0, 6.0}}};
  for (const auto& w : walls)
    box(std::min(w[0], w[2]) - (w[0] == w[2] ? t : 0), std::min(w[1], w[3]) - (w[1] == w[3] ? t : 0),
        std::max(w[0], w[2]) + (w[0] == w[2] ? t : 0) - 1e-9, std::max(w[1], w[3]) + (w[1] == w[3] ? t : 0) - 1e-9);
  box(-4.2, -6.2, -3.0, -5.2);
  box(-4.8, -1.5, -3.2, -0.8);
  box(12.3, -6.5, 12.9, -1.0);
  box(-4.8, 3.5, -2.8, 5.8);
  return m;
}

/// The house costmap: static layer (house.yaml if generated, else the synthetic copy) + inflation.
const Costmap2D& house() {
  static const Costmap2D master = [] {
    const auto yaml = std::filesystem::path(PROXNAV_SOURCE_DIR) / "scenarios/maps/house.yaml";
    Costmap2D map = std::filesystem::exists(yaml) ? proxnav::io::load_map_server(yaml) : synthetic_house();
    proxnav::costmap::LayeredCostmap lc(Costmap2D(map.size_x(), map.size_y(), map.resolution(),
                                                  map.origin_x(), map.origin_y()));
    lc.add_layer(std::make_unique<proxnav::costmap::StaticLayer>("static", map));
    lc.add_layer(std::make_unique<proxnav::costmap::InflationLayer>("inflation"));
    lc.update({});
    return lc.master();
  }();
  return master;
}

/// House plus a person's zone at (x, y) drawn as graded costs (Gaussian, sigma 0.6 m, peak 252).
Costmap2D house_with_zone_at(double px, double py) {
  Costmap2D c = house();
  for (int y = 0; y < c.size_y(); ++y)
    for (int x = 0; x < c.size_x(); ++x) {
      const auto w = c.map_to_world(x, y);
      const double r2 = std::pow(w.x() - px, 2) + std::pow(w.y() - py, 2);
      const auto g = static_cast<std::uint8_t>(std::min(252.0, 252.0 * std::exp(-r2 / (2 * 0.36))));
      if (c.cost(x, y) < g) c.set_cost(x, y, g);
    }
  return c;
}
/// A standing person at (2.5, -3), on the way from home to the kitchen.
const Costmap2D& house_with_person() {
  static const Costmap2D m = house_with_zone_at(2.5, -3.0);
  return m;
}
/// A person in the living room's doorway (5, -3): every path to the kitchen crosses her graded
/// zone, so A* expands most of the living room first (the heavy plans of bench_mission).
const Costmap2D& house_with_person_in_doorway() {
  static const Costmap2D m = house_with_zone_at(5.0, -3.0);
  return m;
}

const Pose2D kHome{-1.0, -3.0, 0.0};
const Pose2D kKitchen{9.0, -3.0, 0.0};
const Pose2D kBedroom{-1.0, 3.0, 0.0};

struct Query {
  const Costmap2D* (*map)();
  Pose2D goal;
};
const Costmap2D* plain() { return &house(); }
const Costmap2D* person() { return &house_with_person(); }
const Costmap2D* doorway() { return &house_with_person_in_doorway(); }
const std::array<Query, 4> kQueries = {
    {{plain, kKitchen}, {plain, kBedroom}, {person, kKitchen}, {doorway, kKitchen}}};
const std::array<const char*, 4> kQueryNames = {"kitchen", "bedroom", "kitchen_person", "kitchen_doorway"};

void BM_AStar(benchmark::State& state) {
  const auto& q = kQueries[state.range(0)];
  const Costmap2D& m = *q.map();
  nav::AStarPlanner planner;
  nav::PlanResult r;
  for (auto _ : state) {
    r = planner.plan(m, kHome, q.goal);
    benchmark::DoNotOptimize(r.path.poses.data());  // (1.7.0 corrupts a double passed here)
  }
  if (!r.ok) state.SkipWithError(r.text.c_str());
  state.SetLabel(kQueryNames[state.range(0)]);
  state.counters["grid_cost"] = r.cost;
  state.counters["line_cost"] = nav::path_cost(m, r.path, planner.params().cost).cost;
  state.counters["length_m"] = r.path.length();
  state.counters["expanded"] = static_cast<double>(planner.last_expansions());
}
BENCHMARK(BM_AStar)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

/// The house with a person standing in the living room's doorway (5, -3) as an obstacle: her
/// lethal disc and its inscribed ring close the door, so the kitchen cannot be reached.
const Costmap2D& house_with_doorway_blocked() {
  static const Costmap2D m = [] {
    Costmap2D c = house();
    for (int y = 0; y < c.size_y(); ++y)
      for (int x = 0; x < c.size_x(); ++x) {
        const auto w = c.map_to_world(x, y);
        if (std::hypot(w.x() - 5.0, w.y() + 3.0) < 0.75) c.set_cost(x, y, proxnav::costmap::kLethalObstacle);
      }
    return c;
  }();
  return m;
}

/// No path home -> kitchen: the search stops at the region check (after 1/128 of the map's cells)
/// instead of exhausting the living room's region. range 0: a first call (search, then check);
/// 1: the call after a no-path (the check alone).
void BM_AStarNoPath(benchmark::State& state) {
  const Costmap2D& m = house_with_doorway_blocked();
  nav::AStarPlanner planner;
  nav::PlanResult r;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      state.PauseTiming();
      planner = nav::AStarPlanner();  // forget the previous no-path
      state.ResumeTiming();
    }
    r = planner.plan(m, kHome, kKitchen);
    benchmark::DoNotOptimize(r.text.data());
  }
  if (r.reason != nav::PlanFailure::kNoPath) state.SkipWithError("expected no path");
  state.counters["region"] = static_cast<double>(planner.last_expansions());
  state.counters["expanded"] = static_cast<double>(planner.last_searched());
}
BENCHMARK(BM_AStarNoPath)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Labelling the regions of the house (the region check), with a person's zone in the doorway.
void BM_GridRegions(benchmark::State& state) {
  const Costmap2D& m = house_with_person_in_doorway();
  const nav::CostModel model;
  nav::GridRegions regions;
  for (auto _ : state) {
    regions.label(m, model);
    benchmark::DoNotOptimize(regions.runs());
  }
  state.counters["runs"] = static_cast<double>(regions.runs());
  state.counters["cells"] = static_cast<double>(m.size_x()) * m.size_y();
}
BENCHMARK(BM_GridRegions)->Unit(benchmark::kMicrosecond);

void BM_AStarSmoothed(benchmark::State& state) {
  const auto& q = kQueries[state.range(0)];
  const Costmap2D& m = *q.map();
  nav::AStarPlanner planner;
  nav::Path p;
  for (auto _ : state) {
    const auto r = planner.plan(m, kHome, q.goal);
    p = nav::smooth_path(m, r.path, planner.params().cost);
    benchmark::DoNotOptimize(p.poses.data());
  }
  state.SetLabel(kQueryNames[state.range(0)]);
  state.counters["line_cost"] = nav::path_cost(m, p, planner.params().cost).cost;
  state.counters["length_m"] = p.length();
}
BENCHMARK(BM_AStarSmoothed)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

/// OMPL with a time budget [ms] (range 2); cost_ratio = OMPL line cost / A* line cost (< 1 beats
/// the raw grid path), ratio_smoothed against the smoothed A* path.
void BM_Ompl(benchmark::State& state, std::string algorithm) {
  const auto& q = kQueries[state.range(0)];
  const Costmap2D& m = *q.map();
  nav::AStarPlanner astar;
  const auto ar = astar.plan(m, kHome, q.goal);
  const double a_cost = nav::path_cost(m, ar.path, astar.params().cost).cost;
  const double s_cost = nav::path_cost(m, nav::smooth_path(m, ar.path, astar.params().cost), astar.params().cost).cost;
  nav::OmplParams p;
  p.algorithm = algorithm;
  p.time_limit_s = state.range(1) / 1000.0;
  double sum_ratio = 0, sum_ratio_s = 0, best = 1e9;
  int ok = 0, runs = 0, at_or_below = 0;
  for (auto _ : state) {
    p.seed = static_cast<std::uint32_t>(++runs);
    nav::OmplPlanner planner(p);
    const auto r = planner.plan(m, kHome, q.goal);
    if (!r.ok) continue;
    ++ok;
    sum_ratio += r.cost / a_cost;
    sum_ratio_s += r.cost / s_cost;
    best = std::min(best, r.cost / a_cost);
    if (r.cost <= a_cost) ++at_or_below;
  }
  state.SetLabel(kQueryNames[state.range(0)]);
  state.counters["success"] = runs ? static_cast<double>(ok) / runs : 0.0;
  state.counters["cost_ratio"] = ok ? sum_ratio / ok : 0.0;
  state.counters["best_ratio"] = ok ? best : 0.0;
  state.counters["ratio_smoothed"] = ok ? sum_ratio_s / ok : 0.0;
  state.counters["le_astar"] = runs ? static_cast<double>(at_or_below) / runs : 0.0;
}
BENCHMARK_CAPTURE(BM_Ompl, rrtstar, std::string("rrtstar"))
    ->ArgsProduct({{0, 1, 2}, {10, 50, 200}})->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ompl, informed_rrtstar, std::string("informed_rrtstar"))
    ->ArgsProduct({{0, 1, 2}, {10, 50, 200}})->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ompl, bitstar, std::string("bitstar"))
    ->ArgsProduct({{0, 1, 2}, {10, 50, 200}})->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ompl, prmstar, std::string("prmstar"))
    ->ArgsProduct({{0, 1, 2}, {10, 50, 200}})->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace
