// Full-stack simulation speed: world (laser, walkers), all five costmap layers, planning,
// control, executor and metrics, on the bundled house. Reports simulated seconds per wall second.
#include <benchmark/benchmark.h>

#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/mission/experiment.hpp"
#include "proxnav/mission/mission_runner.hpp"

using namespace proxnav;

namespace {
const std::string kSrc = PROXNAV_SOURCE_DIR;

// Issue 4: one robot and two walking people on the house; the robot drives to the kitchen.
// Arg 0: one thread; arg 1: with the helper thread (the social layer's drawing), as
// `proxnav simulate` and `proxnav run` use it.
void walkers_drive_to_kitchen(benchmark::State& state, bool line_of_sight) {
  const auto scenario = io::load_scenario(kSrc + "/scenarios/house_walkers.yaml");
  mission::MissionSpec spec = io::mission_from_scenario(scenario);
  spec.goto_goal = geometry::Pose2D{9.0, -3.0, 0.0};
  for (auto* sp : spec.costmap.social_params()) sp->line_of_sight = line_of_sight;
  double sim = 0.0;
  std::size_t ticks = 0;
  bool ok = true;
  for (auto _ : state) {
    mission::MissionRunner runner(spec, 1, mission::RunOptions{state.range(0) != 0});
    const auto r = runner.run();
    ok = ok && r.success;
    sim += r.sim_time_s;
    ticks += r.ticks;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim, benchmark::Counter::kIsRate);
  state.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
  if (!ok) state.SkipWithError("mission failed");
}
void BM_HouseTwoWalkersDriveToKitchen(benchmark::State& state) { walkers_drive_to_kitchen(state, false); }
BENCHMARK(BM_HouseTwoWalkersDriveToKitchen)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same run with social_layer.line_of_sight: each walker's zone is masked by the map's walls
// whenever she moves (the walkers pass the doorways, so their zones meet walls all the time).
void BM_HouseTwoWalkersLineOfSight(benchmark::State& state) { walkers_drive_to_kitchen(state, true); }
BENCHMARK(BM_HouseTwoWalkersLineOfSight)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Issue 6: one iteration of the approach protocol (approach p1, return home), per condition.
void BM_ApproachIteration(benchmark::State& state) {
  const auto base = io::load_mission(kSrc + "/scenarios/experiments/approach.yaml");
  auto plan = mission::approach_protocol(base, "p1", 8, 1);
  plan.conditions = {static_cast<mission::Condition>(state.range(0))};
  plan.jobs = 1;
  double sim = 0.0;
  for (auto _ : state) sim += mission::run_experiment(plan).sim_seconds;
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim, benchmark::Counter::kIsRate);
  state.SetLabel(mission::to_string(plan.conditions[0]));
}
BENCHMARK(BM_ApproachIteration)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
