#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "proxnav/mission/experiment.hpp"
#include "proxnav_test/helpers.hpp"
#include "room_fixture.hpp"

using namespace proxnav;
using namespace proxnav::mission;
using geometry::kPi;

TEST(Experiment, HeadingsAreSeededUniformAndInRange) {
  const auto a = draw_headings(42, 1000);
  const auto b = draw_headings(42, 1000);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, draw_headings(43, 1000));
  double mean = 0.0;
  for (double h : a) {
    EXPECT_GT(h, -kPi);
    EXPECT_LE(h, kPi);
    mean += h / 1000.0;
  }
  EXPECT_NEAR(mean, 0.0, 0.2);  // uniform on (-pi, pi]: std of the mean ~0.057
  // The first heading for seed 42 is fixed by the algorithm (53-bit mt19937_64 draw).
  std::mt19937_64 rng(42);
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  EXPECT_DOUBLE_EQ(a[0], geometry::normalize_angle(kPi - 2 * kPi * u));
}

TEST(Experiment, IterationSeedsDifferAndAreStable) {
  EXPECT_EQ(iteration_seed(1, 0), iteration_seed(1, 0));
  EXPECT_NE(iteration_seed(1, 0), iteration_seed(1, 1));
  EXPECT_NE(iteration_seed(1, 0), iteration_seed(2, 0));
}

TEST(Experiment, ZonesByBearing) {
  EXPECT_EQ(zone_of(0.0), RelativeSample::Zone::kFront);
  EXPECT_EQ(zone_of(0.7), RelativeSample::Zone::kFront);
  EXPECT_EQ(zone_of(-kPi / 2), RelativeSample::Zone::kBeside);
  EXPECT_EQ(zone_of(3 * kPi / 4), RelativeSample::Zone::kBeside);
  EXPECT_EQ(zone_of(2.5), RelativeSample::Zone::kBehind);
  EXPECT_EQ(zone_of(kPi), RelativeSample::Zone::kBehind);
}

TEST(Experiment, RelativeSeriesAndSummaryOnAHandMadeRun) {
  MissionResult r;
  // Person at the origin heading +x; robot: right side (2 samples), behind (1, in the region),
  // front (1).
  const std::vector<geometry::Pose2D> robot{{0.2, -0.6, 0}, {0.0, -0.7, 0}, {-0.8, 0, 0}, {0.9, 0, 0}};
  for (std::size_t i = 0; i < robot.size(); ++i) {
    metrics::Sample s;
    s.time_s = 0.05 * static_cast<double>(i);
    s.robot = robot[i];
    s.people.push_back({"p1", {i == 2 ? 5.0 : 0.0, 0.0, 0.0}, 0.25});
    if (i == 2) s.robot.x += 5.0;
    r.samples.push_back(s);
  }
  const std::vector<geometry::Vec2> door{{4, -1}, {6, -1}, {6, 1}, {4, 1}};
  const auto series = relative_series(r, "p1", door);
  ASSERT_EQ(series.size(), 4u);
  EXPECT_EQ(series[0].zone, RelativeSample::Zone::kBeside);
  EXPECT_NEAR(series[0].distance_m, std::hypot(0.2, 0.6), 1e-12);
  EXPECT_NEAR(series[1].bearing_rad, -kPi / 2, 1e-12);
  EXPECT_TRUE(series[2].in_region);
  EXPECT_EQ(series[2].zone, RelativeSample::Zone::kBehind);
  EXPECT_EQ(series[3].zone, RelativeSample::Zone::kFront);
  // Each sample after the first counts the tick ending at it: the first (beside) only starts
  // the window, so the zone times add up to 3 ticks, the series' τ.
  const auto sum = summarise_relative(series, 0.05);
  EXPECT_DOUBLE_EQ(sum.beside_s, 0.05);
  EXPECT_NEAR(sum.beside_s + sum.front_s + sum.behind_s + sum.region_beside_s + sum.region_behind_s +
                  sum.region_front_s, 3 * 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(sum.front_s, 0.05);
  EXPECT_DOUBLE_EQ(sum.region_behind_s, 0.05);
  EXPECT_NEAR(sum.beside_share_open, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(sum.behind_share_region, 1.0);
  EXPECT_NEAR(sum.mean_distance_m, (std::hypot(0.2, 0.6) + 0.7 + 0.8 + 0.9) / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(sum.behind_share_open, 0.0);  // no open-space sample is behind
  // Open space: behind (the window's start), behind, beside; one doorway sample: shares of each
  // part's own time.
  std::vector<RelativeSample> q(4);
  q[0].zone = q[1].zone = RelativeSample::Zone::kBehind;
  q[2].zone = RelativeSample::Zone::kBeside;
  q[3].zone = RelativeSample::Zone::kBeside;
  q[3].in_region = true;
  const auto mixed = summarise_relative(q, 0.5);
  EXPECT_NEAR(mixed.behind_share_open, 0.5, 1e-12);
  EXPECT_NEAR(mixed.beside_share_open, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(mixed.behind_share_region, 0.0);
  EXPECT_DOUBLE_EQ(mixed.region_beside_s, 0.5);
  // Never in the doorway: its share has no figure (NaN), the open-space ones do.
  q.pop_back();
  const auto open_only = summarise_relative(q, 0.5);
  EXPECT_TRUE(std::isnan(open_only.behind_share_region));
  EXPECT_NEAR(open_only.behind_share_open, 0.5, 1e-12);
}

TEST(Experiment, ResultsDoNotDependOnTheNumberOfJobs) {
  auto plan = approach_protocol(proxnav::testing::room_mission(0.0), "p1", 3, 5);
  plan.conditions = {Condition::kDefault, Condition::kProposed};
  plan.jobs = 1;
  const auto one = run_experiment(plan);
  plan.jobs = 2;
  std::size_t calls = 0;
  const auto two = run_experiment(plan, [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(total, 6u);
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(calls, 6u);
  ASSERT_EQ(one.runs.size(), 6u);
  ASSERT_EQ(two.runs.size(), 6u);
  EXPECT_TRUE(one.complete);
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(one.runs[k].condition, two.runs[k].condition);
    EXPECT_EQ(one.runs[k].iteration, two.runs[k].iteration);
    EXPECT_EQ(one.runs[k].parameter, plan.parameters[k % 3]);
    EXPECT_EQ(one.runs[k].result.metrics.tau_s, two.runs[k].result.metrics.tau_s);
    EXPECT_EQ(one.runs[k].result.metrics.path_length_m, two.runs[k].result.metrics.path_length_m);
    EXPECT_EQ(one.runs[k].result.metrics.d_min_m, two.runs[k].result.metrics.d_min_m);
    EXPECT_EQ(one.runs[k].robot_path.size(), two.runs[k].robot_path.size());
    EXPECT_TRUE(one.runs[k].result.samples.empty());  // stripped (keep_samples false)
  }
  EXPECT_EQ(one.runs[0].condition, Condition::kDefault);
  EXPECT_EQ(one.runs[3].condition, Condition::kProposed);
}

TEST(Experiment, StopFlagEndsEarlyAndMarksIncomplete) {
  auto plan = approach_protocol(proxnav::testing::room_mission(0.0), "p1", 4, 5);
  std::atomic<bool> stop{true};
  const auto r = run_experiment(plan, {}, &stop);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(r.runs.empty());
  EXPECT_EQ(r.planned_runs, 12u);
}

TEST(Experiment, RunsGoIterationByIterationSoAStoppedRunStaysPaired) {
  auto plan = approach_protocol(proxnav::testing::room_mission(0.0), "p1", 4, 5);
  plan.conditions = {Condition::kDefault, Condition::kProposed};
  plan.jobs = 1;
  std::atomic<bool> stop{false};
  const auto r = run_experiment(plan, [&](std::size_t done, std::size_t) { stop = done >= 4; }, &stop);
  EXPECT_FALSE(r.complete);
  ASSERT_EQ(r.runs.size(), 4u);  // iterations 0 and 1 of both conditions, condition-major
  const std::vector<std::pair<Condition, int>> want{
      {Condition::kDefault, 0}, {Condition::kDefault, 1}, {Condition::kProposed, 0}, {Condition::kProposed, 1}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.runs[i].condition, want[i].first) << i;
    EXPECT_EQ(r.runs[i].iteration, want[i].second) << i;
  }
}

TEST(Experiment, MeasuredActionsAreMatchedByNameInOrder) {
  EXPECT_TRUE(is_action("escort r1 p1 kitchen", "escort"));
  EXPECT_TRUE(is_action("return-home r1 home", "return_home"));
  EXPECT_TRUE(is_action("Approach r1 p1", "approach"));
  EXPECT_FALSE(is_action("escorting r1 p1", "escort"));
  EXPECT_FALSE(is_action("move r1 escort", "escort"));
  const std::vector<std::string> plan{"move r1 home hall", "approach r1 p1 hall", "return_home r1 hall home"};
  EXPECT_EQ(missing_actions_text(plan, {"approach", "return_home"}), "");
  EXPECT_EQ(missing_actions_text(plan, {"escort"}), "no escort");
  EXPECT_EQ(missing_actions_text({"return_home r1 hall home", "approach r1 p1 hall"}, {"approach", "return_home"}),
            "no return_home after its approach");
  EXPECT_EQ(missing_actions_text({}, {"follow"}), "no follow");
}

// A run that never starts what the experiment measures fails, though its mission succeeded (a
// goal without the approach: the robot only drives home).
TEST(Experiment, ARunWithoutTheMeasuredActionsFails) {
  auto plan = approach_protocol(proxnav::testing::room_mission(0.0, "(robot_at r1 home)"), "p1", 1, 5);
  plan.conditions = {Condition::kProposed};
  plan.measured_actions = {"approach", "return_home"};
  const auto r = run_experiment(plan);
  ASSERT_EQ(r.runs.size(), 1u);
  const auto& m = r.runs[0].result;
  ASSERT_FALSE(m.actions.empty());
  for (const auto& a : m.actions) EXPECT_FALSE(is_action(a.label, "approach")) << a.label;
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.metrics.success);
  EXPECT_EQ(m.reason, "the experiment measures approach, then return_home, and the run started no approach");
  EXPECT_EQ(m.metrics.failure_reason, m.reason);
  plan.measured_actions.clear();  // nothing measured: the mission's own verdict
  EXPECT_TRUE(run_experiment(plan).runs[0].result.success);
}

namespace {
using proxnav::testing::invalid_argument_of;
}  // namespace

TEST(Experiment, APlanWithMoreIterationsThanItsHeadingsIsRefusedBeforeAnyRun) {
  // Until session 23: headings.at(3) threw in the modifier; with jobs 2 std::terminate.
  auto plan = approach_protocol(proxnav::testing::room_mission(0.0), "p1", 3, 1);
  plan.conditions = {Condition::kProposed};
  EXPECT_EQ(validate(plan), "");
  plan.iterations = 4;
  const std::string want =
      "ExperimentPlan 'approach': iterations 4 exceeds the 3 parameters (heading_rad) the plan was made with, one "
      "per iteration (approach_protocol draws a heading for each of its iterations: make the plan for the "
      "iterations wanted)";
  EXPECT_EQ(validate(plan), want);
  for (int jobs : {1, 2}) {
    plan.jobs = jobs;
    std::size_t calls = 0;
    EXPECT_EQ(invalid_argument_of([&] { (void)run_experiment(plan, [&](std::size_t, std::size_t) { ++calls; }); }),
              want)
        << "jobs " << jobs;
    EXPECT_EQ(calls, 0u) << "no run before the refusal, jobs " << jobs;
  }
  // The modifier on its own names the iteration it has no heading for.
  MissionSpec spec = plan.base;
  EXPECT_EQ(invalid_argument_of([&] { plan.modify(spec, 3); }), "approach_protocol: iteration 3 has no heading (the plan drew 3)");
  EXPECT_EQ(invalid_argument_of([&] { plan.modify(spec, 2); }), "");
  EXPECT_EQ(spec.world.people[0].pose.yaw, plan.parameters[2]);
}

TEST(Experiment, AnExceptionInARunReachesTheCallerTheSameForAnyJobs) {
  // Iterations 1 and later throw (iteration 0 runs the mission). The first failing run in the
  // order runs are handed out is rethrown, with its type, whatever the number of workers; until
  // session 23 jobs > 1 ended the process through std::terminate.
  ExperimentPlan plan;
  plan.name = "throwing";
  plan.base = proxnav::testing::room_mission(0.0);
  plan.conditions = {Condition::kDefault, Condition::kProposed};
  plan.iterations = 5;
  plan.modify = [](MissionSpec&, int i) {
    if (i >= 1) throw std::runtime_error("modifier failed at iteration " + std::to_string(i));
  };
  for (int jobs : {1, 2, 3}) {
    plan.jobs = jobs;
    std::atomic<std::size_t> finished{0};
    try {
      (void)run_experiment(plan, [&](std::size_t done, std::size_t) { finished = done; });
      ADD_FAILURE() << "no exception, jobs " << jobs;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "modifier failed at iteration 1") << "jobs " << jobs;
    }
    // Both runs of iteration 0 were handed out before the first failure and finished.
    EXPECT_EQ(finished.load(), 2u) << "jobs " << jobs;
  }
  // An exception from the progress callback is the caller's too.
  plan.modify = {};
  plan.iterations = 2;
  plan.jobs = 2;
  EXPECT_THROW((void)run_experiment(plan, [](std::size_t, std::size_t) { throw std::logic_error("progress"); }),
               std::logic_error);
}

// Whom the measured action serves comes from the plan and the bindings, not from the order of
// the people: a bystander listed first is not the approached person, and a binding maps the
// PDDL object to the person's id.
TEST(Experiment, ServedPersonIsTheFirstArgumentOfTheMeasuredStepBoundToAPerson) {
  MissionSpec spec = proxnav::testing::room_mission(kPi);
  simulation::PersonSpec bystander;
  bystander.id = "p0";
  bystander.pose = {0.0, -4.5, 0.0};
  bystander.activity = "standing";
  spec.world.people.insert(spec.world.people.begin(), bystander);
  {
    MissionRunner runner(spec, 1);
    ASSERT_TRUE(runner.start()) << runner.result().reason;
    const ServedPerson s = served_person(runner, "approach");
    EXPECT_EQ(s.person, "p1");
    EXPECT_EQ(s.step, "approach r1 p1 living");
    EXPECT_EQ(runner.bound_person("p1"), std::optional<std::string>("p1"));
    EXPECT_EQ(runner.bound_person("r1"), std::nullopt);
    EXPECT_EQ(runner.bound_person("home"), std::nullopt);
    const ServedPerson none = served_person(runner, "escort");  // no escort in the plan
    EXPECT_EQ(none.person, "");
    EXPECT_EQ(none.step, "");
  }
  // The PDDL p1 bound to the world's p0: the approach serves p0.
  spec.bindings["p1"] = {actions::EntityKind::kPerson, "p0"};
  MissionRunner bound(spec, 1);
  ASSERT_TRUE(bound.start()) << bound.result().reason;
  EXPECT_EQ(served_person(bound, "approach").person, "p0");
}
