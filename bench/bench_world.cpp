// World step cost: the house with two social-force walkers, with and without a laser scan per
// tick (the world's share of the full-stack simulation budget). Reports simulated seconds per
// wall second as "realtime_x".
#include <benchmark/benchmark.h>

#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/simulation/world.hpp"

namespace {

proxnav::simulation::WorldSpec walkers_spec() {
  return proxnav::io::load_scenario(std::string(PROXNAV_SOURCE_DIR) + "/scenarios/house_walkers.yaml")
      .world;
}

void run(benchmark::State& state, bool with_laser) {
  const auto spec = walkers_spec();
  proxnav::simulation::World world(spec, 1);
  const double dt = 1.0 / spec.rates.sim_hz;
  double checksum = 0.0;
  long ticks = 0;
  for (auto _ : state) {
    // The robot turns on the spot so the scan changes every tick without leaving home.
    world.step(dt, {0.0, 0.5});
    if (with_laser) {
      const auto scan = world.scan();
      checksum += scan.ranges[ticks % scan.ranges.size()];
    }
    ++ticks;
  }
  benchmark::DoNotOptimize(checksum);
  state.counters["realtime_x"] =
      benchmark::Counter(dt, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WorldStep_TwoWalkers(benchmark::State& state) { run(state, false); }
void BM_WorldStep_TwoWalkers_Laser360(benchmark::State& state) { run(state, true); }

void BM_LaserScan_House(benchmark::State& state) {
  const auto spec = walkers_spec();
  proxnav::simulation::World world(spec, 1);
  for (auto _ : state) benchmark::DoNotOptimize(world.scan());
}

}  // namespace

BENCHMARK(BM_WorldStep_TwoWalkers);
BENCHMARK(BM_WorldStep_TwoWalkers_Laser360);
BENCHMARK(BM_LaserScan_House);
