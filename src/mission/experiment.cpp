#include "proxnav/mission/experiment.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "proxnav/common/join.hpp"

namespace proxnav::mission {

std::uint64_t iteration_seed(std::uint64_t seed, int iteration) {
  // SplitMix64 of (seed, iteration): well-spread, stable across platforms.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(iteration + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<double> draw_headings(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(std::max(0, n)));
  for (int i = 0; i < n; ++i) {
    // 53 random bits -> [0, 1), mapped to (-pi, pi]; no std::uniform_real_distribution, whose
    // algorithm is implementation-defined.
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    out.push_back(geometry::normalize_angle(geometry::kPi - 2.0 * geometry::kPi * u));
  }
  return out;
}

ExperimentPlan approach_protocol(MissionSpec base, const std::string& person, int iterations,
                                 std::uint64_t seed) {
  ExperimentPlan plan;
  plan.name = "approach";
  plan.base = std::move(base);
  plan.iterations = iterations;
  plan.seed = seed;
  plan.parameters = draw_headings(seed, iterations);
  plan.parameter_name = "heading_rad";
  const auto headings = plan.parameters;
  plan.modify = [headings, person](MissionSpec& spec, int i) {
    if (i < 0 || static_cast<std::size_t>(i) >= headings.size())
      throw std::invalid_argument("approach_protocol: iteration " + std::to_string(i) + " has no heading (the plan drew " +
                                  std::to_string(headings.size()) + ")");
    for (auto& p : spec.world.people) {
      if (p.id == person) p.pose.yaw = headings[static_cast<std::size_t>(i)];
    }
  };
  return plan;
}

std::string validate(const ExperimentPlan& plan) {
  if (!plan.parameters.empty() && plan.iterations > 0 &&
      static_cast<std::size_t>(plan.iterations) > plan.parameters.size()) {
    return "ExperimentPlan '" + plan.name + "': iterations " + std::to_string(plan.iterations) + " exceeds the " +
           std::to_string(plan.parameters.size()) + " parameters" +
           (plan.parameter_name.empty() ? std::string() : " (" + plan.parameter_name + ")") +
           " the plan was made with, one per iteration (approach_protocol draws a heading for each of its "
           "iterations: make the plan for the iterations wanted)";
  }
  return "";
}

bool is_action(const std::string& label, const std::string& action) {
  const std::string name = label.substr(0, label.find(' '));
  if (name.size() != action.size()) return false;
  auto canon = [](char c) { return c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i < name.size(); ++i)
    if (canon(name[i]) != canon(action[i])) return false;
  return true;
}

std::string missing_actions_text(const std::vector<std::string>& steps, const std::vector<std::string>& measured) {
  auto from = steps.begin();
  for (std::size_t k = 0; k < measured.size(); ++k) {
    from = std::find_if(from, steps.end(), [&](const std::string& s) { return is_action(s, measured[k]); });
    if (from == steps.end()) return "no " + measured[k] + (k == 0 ? "" : " after its " + measured[k - 1]);
    ++from;
  }
  return "";
}

ServedPerson served_person(const MissionRunner& runner, const std::string& action) {
  ServedPerson out;
  for (const std::string& label : runner.plan_steps()) {
    if (!is_action(label, action)) continue;
    out.step = label;
    // The label is "action arg1 arg2 ...": PDDL names hold no space.
    for (std::size_t start = label.find(' '); start != std::string::npos && out.person.empty();) {
      const std::size_t end = label.find(' ', start + 1);
      const std::string arg = label.substr(start + 1, end == std::string::npos ? std::string::npos : end - start - 1);
      if (auto p = runner.bound_person(arg)) out.person = *p;
      start = end;
    }
    break;
  }
  return out;
}

ExperimentResult run_experiment(const ExperimentPlan& plan,
                                const std::function<void(std::size_t, std::size_t)>& progress,
                                const std::atomic<bool>* stop) {
  if (std::string reason = validate(plan); !reason.empty()) throw std::invalid_argument(reason);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n_iter = static_cast<std::size_t>(std::max(0, plan.iterations));
  const std::size_t total = plan.conditions.size() * n_iter;
  std::vector<RunRecord> slots(total);
  std::vector<char> done(total, 0);
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex mu;
  // The first run (in the order runs are handed out) that threw, and what: rethrown in the
  // caller once every worker has stopped, so the exception does not depend on `jobs`.
  std::atomic<bool> failed{false};
  std::size_t error_order = total;
  std::exception_ptr error;

  auto run_one = [&](std::size_t order) {
    // Runs go iteration by iteration, every condition of one before the next, so a run stopped
    // early (Ctrl-C) still pairs its conditions by iteration; results stay condition-major.
    const std::size_t ci = order % plan.conditions.size();
    const int it = static_cast<int>(order / plan.conditions.size());
    const std::size_t k = ci * n_iter + static_cast<std::size_t>(it);
    MissionSpec spec = plan.base;
    spec.condition = plan.conditions[ci];
    if (plan.modify) plan.modify(spec, it);
    RunRecord rec;
    rec.condition = plan.conditions[ci];
    rec.iteration = it;
    rec.parameter = static_cast<std::size_t>(it) < plan.parameters.size()
                        ? plan.parameters[static_cast<std::size_t>(it)]
                        : 0.0;
    rec.seed = iteration_seed(plan.seed, it);
    MissionRunner runner(std::move(spec), rec.seed);
    rec.result = runner.run(stop);
    if (rec.result.success && !plan.measured_actions.empty()) {
      // A run that never started what the experiment measures fails it, whatever its goals.
      std::vector<std::string> started;
      for (const auto& a : rec.result.actions) started.push_back(a.label);
      if (const std::string missing = missing_actions_text(started, plan.measured_actions); !missing.empty()) {
        rec.result.success = false;
        rec.result.reason = "the experiment measures " + join(plan.measured_actions, ", then ") +
                            ", and the run started " + missing;
        rec.result.metrics.success = false;
        rec.result.metrics.failure_reason = rec.result.reason;
      }
    }
    const int stride = std::max(1, plan.path_stride);
    for (std::size_t s = 0; s < rec.result.samples.size(); s += static_cast<std::size_t>(stride)) {
      rec.robot_path.push_back(rec.result.samples[s].robot);
    }
    if (!rec.result.samples.empty()) rec.robot_path.push_back(rec.result.samples.back().robot);
    if (!plan.keep_samples) {
      rec.result.samples.clear();
      rec.result.samples.shrink_to_fit();
    }
    const bool stopped = rec.result.cancelled;
    std::lock_guard<std::mutex> lock(mu);
    slots[k] = std::move(rec);
    done[k] = stopped ? 0 : 1;
    ++finished;
    if (progress) progress(finished, total);
  };

  auto worker = [&] {
    while (true) {
      if (stop && stop->load()) return;
      // After a failure no run starts: every run handed out before it (all with a smaller
      // order) finishes, so the smallest failing order is the one jobs = 1 meets first.
      if (failed.load()) return;
      const std::size_t order = next.fetch_add(1);
      if (order >= total || failed.load()) return;  // a run failed between the check and the hand-out
      try {
        run_one(order);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (order < error_order) {
          error_order = order;
          error = std::current_exception();
        }
        failed.store(true);
        return;
      }
    }
  };

  // No more workers than runs: the others would find nothing to do.
  const int jobs = static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, plan.jobs)), 1,
                                                            std::max<std::size_t>(1, total)));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);

  ExperimentResult r;
  r.planned_runs = total;
  for (std::size_t k = 0; k < total; ++k) {
    if (!done[k]) {
      r.complete = false;
      continue;
    }
    r.sim_seconds += slots[k].result.sim_time_s;
    r.runs.push_back(std::move(slots[k]));
  }
  r.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

const char* to_string(RelativeSample::Zone z) {
  switch (z) {
    case RelativeSample::Zone::kFront: return "front";
    case RelativeSample::Zone::kBeside: return "beside";
    case RelativeSample::Zone::kBehind: return "behind";
  }
  return "behind";
}

RelativeSample::Zone zone_of(double bearing_rad) {
  const double b = std::abs(geometry::normalize_angle(bearing_rad));
  if (b < geometry::kPi / 4) return RelativeSample::Zone::kFront;
  if (b <= 3 * geometry::kPi / 4) return RelativeSample::Zone::kBeside;
  return RelativeSample::Zone::kBehind;
}

std::vector<RelativeSample> relative_series(const MissionResult& r, const std::string& person,
                                            const std::vector<geometry::Vec2>& region,
                                            double from_s, double to_s) {
  std::vector<RelativeSample> out;
  for (const auto& s : r.samples) {
    if (s.time_s < from_s - 1e-9 || s.time_s > to_s + 1e-9) continue;
    for (const auto& p : s.people) {
      if (p.id != person) continue;
      RelativeSample q;
      q.time_s = s.time_s;
      q.distance_m = std::hypot(s.robot.x - p.pose.x, s.robot.y - p.pose.y);
      const geometry::Vec2 local = p.pose.to_local(s.robot.position());
      q.bearing_rad = std::atan2(local.y(), local.x());
      q.zone = zone_of(q.bearing_rad);
      q.in_region = !region.empty() && simulation::polygon_contains(region, p.pose.position());
      out.push_back(q);
    }
  }
  return out;
}

RelativeSummary summarise_relative(const std::vector<RelativeSample>& series, double dt_s) {
  RelativeSummary s;
  double open = 0.0, inside = 0.0, dist = 0.0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const auto& q = series[i];
    dist += q.distance_m;
    // Sample i stands for the tick interval that ends at it: the first sample starts the
    // window and has none, so the zone times add up to the window's τ.
    if (i == 0) continue;
    double* slot = nullptr;
    switch (q.zone) {
      case RelativeSample::Zone::kFront: slot = q.in_region ? &s.region_front_s : &s.front_s; break;
      case RelativeSample::Zone::kBeside: slot = q.in_region ? &s.region_beside_s : &s.beside_s; break;
      case RelativeSample::Zone::kBehind: slot = q.in_region ? &s.region_behind_s : &s.behind_s; break;
    }
    *slot += dt_s;
    (q.in_region ? inside : open) += dt_s;
  }
  s.mean_distance_m = series.empty() ? std::numeric_limits<double>::quiet_NaN()
                                     : dist / static_cast<double>(series.size());
  if (open > 0) s.beside_share_open = s.beside_s / open;
  if (open > 0) s.behind_share_open = s.behind_s / open;
  if (inside > 0) s.behind_share_region = s.region_behind_s / inside;
  return s;
}

}  // namespace proxnav::mission
