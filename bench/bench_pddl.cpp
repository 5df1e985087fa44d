// PDDL planner benchmarks: parse + ground + plan of the social domain's problems, greedy gripper
// and blocks world growing with size, optimal gripper. Run: ./bench_pddl (Release build).
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "proxnav/pddl/reader.hpp"
#include "proxnav/pddl/solve.hpp"

namespace {
using namespace proxnav::pddl;

std::string src(const std::string& p) {
  return read_text_file(std::string(PROXNAV_SOURCE_DIR) + "/" + p, 1 << 20);
}

std::string gripper_problem(int n) {
  std::string objs, init = "(at-robby a) (free left) (free right)", goal;
  for (int i = 1; i <= n; ++i) {
    objs += " ball" + std::to_string(i);
    init += " (at ball" + std::to_string(i) + " a)";
    goal += " (at ball" + std::to_string(i) + " b)";
  }
  return "(define (problem g) (:domain gripper) (:objects a b - room" + objs + " - ball) (:init " + init +
         ") (:goal (and" + goal + ")))";
}

std::string blocks_problem(int n) {
  std::string objs, init = "(handempty) (clear b1) (ontable b" + std::to_string(n) + ")", goal;
  for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
  for (int i = 1; i < n; ++i) {
    init += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
    goal += " (on b" + std::to_string(i + 1) + " b" + std::to_string(i) + ")";
  }
  return "(define (problem b) (:domain blocks) (:objects" + objs + ") (:init " + init + ") (:goal (and" + goal + ")))";
}

/// 12 blocks in two towers (b1..b6, b7..b12) to be interleaved into one: b1 on b7 on b2 on b8 ...
std::string blocks_mixed_problem(int n) {
  const int h = n / 2;
  std::string objs, init = "(handempty) (clear b1) (clear b" + std::to_string(h + 1) + ")", goal;
  for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
  for (int i = 1; i <= n; ++i) {
    if (i == h || i == n) init += " (ontable b" + std::to_string(i) + ")";
    else init += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
  }
  std::vector<int> order;
  for (int i = 1; i <= h; ++i) {
    order.push_back(i);
    order.push_back(i + h);
  }
  for (std::size_t k = 0; k + 1 < order.size(); ++k)
    goal += " (on b" + std::to_string(order[k]) + " b" + std::to_string(order[k + 1]) + ")";
  return "(define (problem b) (:domain blocks) (:objects" + objs + ") (:init " + init + ") (:goal (and" + goal + ")))";
}

/// Parse both texts, ground, plan; report plan length and expansions.
void run(benchmark::State& state, const std::string& dom, const std::string& prob, SearchMode mode) {
  SolveResult r;
  for (auto _ : state) {
    auto d = std::make_shared<Domain>(parse_domain(dom, "d"));
    auto p = std::make_shared<Problem>(parse_problem(*d, prob, "p"));
    SearchOptions o;
    o.mode = mode;
    r = solve(d, p, o);
    benchmark::DoNotOptimize(r.plan.steps.data());
  }
  if (r.status != SearchStatus::Solved) state.SkipWithError(r.reason.c_str());
  state.counters["steps"] = static_cast<double>(r.plan.steps.size());
  state.counters["expanded"] = static_cast<double>(r.expanded);
}

void BM_SocialProblem(benchmark::State& state) {
  static const char* kProblems[] = {"approach_return_home", "escort_kitchen", "follow", "approach_escort_return"};
  const std::string name = kProblems[state.range(0)];
  state.SetLabel(name);
  run(state, src("domains/social_nav.pddl"), src("domains/problems/" + name + ".pddl"), SearchMode::Greedy);
}
BENCHMARK(BM_SocialProblem)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

void BM_ReferenceProblem(benchmark::State& state) {
  run(state, src("domains/reference/social_navigation.pddl"),
      src("domains/reference/problems/approach_escort_follow.pddl"), SearchMode::Greedy);
}
BENCHMARK(BM_ReferenceProblem)->Unit(benchmark::kMicrosecond);

void BM_GripperGreedy(benchmark::State& state) {
  run(state, src("test/pddl/data/gripper.pddl"), gripper_problem(static_cast<int>(state.range(0))), SearchMode::Greedy);
}
BENCHMARK(BM_GripperGreedy)->Arg(5)->Arg(10)->Arg(20)->Arg(30)->Arg(40)->Unit(benchmark::kMillisecond);

void BM_BlocksGreedy(benchmark::State& state) {
  run(state, src("test/pddl/data/blocks.pddl"), blocks_problem(static_cast<int>(state.range(0))), SearchMode::Greedy);
}
BENCHMARK(BM_BlocksGreedy)->Arg(6)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_BlocksMixedGreedy(benchmark::State& state) {
  run(state, src("test/pddl/data/blocks.pddl"), blocks_mixed_problem(static_cast<int>(state.range(0))), SearchMode::Greedy);
}
BENCHMARK(BM_BlocksMixedGreedy)->Arg(6)->Arg(8)->Arg(10)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_GripperOptimal(benchmark::State& state) {
  run(state, src("test/pddl/data/gripper.pddl"), gripper_problem(static_cast<int>(state.range(0))), SearchMode::Optimal);
}
BENCHMARK(BM_GripperOptimal)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
