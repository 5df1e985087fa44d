// Plan executor: ordering, overlap, at-start wait/timeout, effects timing, over-all, at-end,
// replanning, retries exhausted, cancel, unknown actions, feedback on change, determinism.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fake_executor.hpp"
#include "proxnav/execution/plan_executor.hpp"

namespace proxnav::execution {
namespace {

using testing::Behaviour;
using testing::FakeWorld;

Fact F(std::string p, std::vector<std::string> a = {}) { return Fact{std::move(p), std::move(a)}; }
Condition C(std::string p, std::vector<std::string> a = {}) {
  return Condition::fact(std::move(p), std::move(a));
}

PlanStep step(std::size_t id, std::string action, std::vector<std::string> args, double start_s,
              double duration_s) {
  PlanStep s;
  s.id = id;
  s.action = std::move(action);
  s.args = std::move(args);
  s.start_s = start_s;
  s.duration_s = duration_s;
  return s;
}

/// The reference domain's move: at start (connected from to) (robot_at r from), at start
/// (not (robot_at r from)), at end (robot_at r to).
PlanStep move(std::size_t id, std::string from, std::string to, double start_s) {
  PlanStep s = step(id, "move", {"r1", from, to}, start_s, 10.0);
  s.at_start = Condition::all({C("connected", {from, to}), C("robot_at", {"r1", from})});
  s.start_effects.del = {F("robot_at", {"r1", from})};
  s.end_effects.add = {F("robot_at", {"r1", to})};
  return s;
}

/// The reference domain's approach: no condition, at end (approached id).
PlanStep approach(std::size_t id, std::string person, double start_s) {
  PlanStep s = step(id, "approach", {"r1", person}, start_s, 5.0);
  s.end_effects.add = {F("approached", {person})};
  return s;
}

/// Simulated time of tick k at 20 Hz [s].
double T(int k) { return k / 20.0; }

/// A registry with fakes for the reference actions, a knowledge base and a world of fakes.
struct Fixture {
  FakeWorld world;
  ExecutorRegistry reg;
  KnowledgeBase kb;
  std::vector<std::string> described;  ///< every event, described, in order

  Fixture() {
    testing::add_fake(reg, world, "approach", 2);
    testing::add_fake(reg, world, "escort", 2);
    testing::add_fake(reg, world, "follow", 2);
    testing::add_fake(reg, world, "move", 3);
    kb.add(F("robot_at", {"r1", "home"}));
    kb.add(F("connected", {"home", "kitchen"}));
    kb.add(F("connected", {"kitchen", "home"}));
  }
  void drain(PlanExecutor& ex) {
    for (const auto& e : ex.events()) described.push_back(e.describe());
  }
  /// Ticks k = from, from+1, ... until the execution ends or k reaches `to`; `before(k)` runs
  /// before each tick (the world changing the knowledge base). Returns the last tick index.
  int run(PlanExecutor& ex, int from, int to, const std::function<void(int)>& before = {}) {
    drain(ex);
    int k = from;
    for (; k < to; ++k) {
      if (before) before(k);
      const ExecutionStatus s = ex.tick(T(k));
      drain(ex);
      if (s != ExecutionStatus::Running) break;
    }
    return k;
  }
};

using Lines = std::vector<std::string>;

TEST(PlanExecutor, SequentialStepsRunInOrder) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::SucceedAfter, 2}};
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 2}};
  fx.kb.set_goal(Condition::all({C("approached", {"p1"}), C("robot_at", {"r1", "kitchen"})}));
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{approach(0, "p1", 0.0), move(1, "home", "kitchen", 5.001)}}, T(0));
  EXPECT_EQ(fx.run(ex, 0, 100), 4);
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_EQ(fx.described, (Lines{
                              "0.000 plan_started: 2 steps",
                              "0.000 action_started #0 (approach r1 p1) 0%",
                              "0.050 action_feedback #0 (approach r1 p1) 50%",
                              "0.100 action_succeeded #0 (approach r1 p1) 100%",
                              "0.100 action_started #1 (move r1 home kitchen) 0%",
                              "0.150 action_feedback #1 (move r1 home kitchen) 50%",
                              "0.200 action_succeeded #1 (move r1 home kitchen) 100%",
                              "0.200 plan_succeeded",
                          }));
  EXPECT_EQ(fx.world.log, (Lines{"start approach r1 p1 @0.00", "tick approach r1 p1 @0.05",
                                 "tick approach r1 p1 @0.10", "start move r1 home kitchen @0.10",
                                 "tick move r1 home kitchen @0.15",
                                 "tick move r1 home kitchen @0.20"}));
  EXPECT_EQ(ex.steps()[1].phase, StepPhase::Succeeded);
  EXPECT_DOUBLE_EQ(ex.steps()[1].started_s, 0.10);
  EXPECT_DOUBLE_EQ(ex.steps()[1].ended_s, 0.20);
}

TEST(PlanExecutor, ParallelStepsOverlapAndJoinWithinEpsilon) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::SucceedAfter, 3}};
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::SucceedAfter, 1}};
  fx.world.behaviours["escort r1 p3"] = {{Behaviour::SucceedAfter, 1}};
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 1}};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  // approach and follow in parallel; escort starts at 2.0 (nothing ends before it: it overlaps);
  // move starts at 5.001 and waits for approach, follow (end 5.000) and escort (end 4.000).
  ex.start(TimedPlan{{approach(0, "p1", 0.0), step(1, "follow", {"r1", "p2"}, 0.0, 5.0),
                      step(2, "escort", {"r1", "p3"}, 2.0, 2.0),
                      move(3, "home", "kitchen", 5.001)}},
           T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_EQ(fx.world.log,
            (Lines{"start approach r1 p1 @0.00", "start follow r1 p2 @0.00",
                   "start escort r1 p3 @0.00", "tick approach r1 p1 @0.05",
                   "tick follow r1 p2 @0.05", "tick escort r1 p3 @0.05",
                   "tick approach r1 p1 @0.10", "tick approach r1 p1 @0.15",
                   "start move r1 home kitchen @0.15", "tick move r1 home kitchen @0.20"}));
}

TEST(PlanExecutor, StepWaitsForItsScheduledPredecessorOnly) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::SucceedAfter, 3}};
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::SucceedAfter, 1}};
  fx.world.behaviours["escort r1 p2"] = {{Behaviour::SucceedAfter, 1}};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  // escort (start 1.001) waits for follow (end 1.000) but not for approach (end 5.000).
  ex.start(TimedPlan{{approach(0, "p1", 0.0), step(1, "follow", {"r1", "p2"}, 0.0, 1.0),
                      step(2, "escort", {"r1", "p2"}, 1.001, 1.0)}},
           T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(fx.world.log,
            (Lines{"start approach r1 p1 @0.00", "start follow r1 p2 @0.00",
                   "tick approach r1 p1 @0.05", "tick follow r1 p2 @0.05",
                   "start escort r1 p2 @0.05", "tick approach r1 p1 @0.10",
                   "tick escort r1 p2 @0.10", "tick approach r1 p1 @0.15"}));
}

TEST(PlanExecutor, AtStartWaitsUntilTheFactAppears) {
  Fixture fx;
  fx.kb.remove(F("robot_at", {"r1", "home"}));
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 1}};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0)}}, T(0));
  fx.run(ex, 0, 200, [&](int k) {
    if (k == 10) fx.kb.add(F("robot_at", {"r1", "home"}));
  });
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_EQ(fx.described, (Lines{
                              "0.000 plan_started: 1 step",
                              "0.000 action_waiting #0 (move r1 home kitchen) 0%: "
                              "(robot_at r1 home) is false",
                              "0.500 action_started #0 (move r1 home kitchen) 0%",
                              "0.550 action_succeeded #0 (move r1 home kitchen) 100%",
                              "0.550 plan_succeeded",
                          }));
  EXPECT_EQ(fx.world.log.front(), "start move r1 home kitchen @0.50");
  EXPECT_TRUE(fx.kb.contains(F("robot_at", {"r1", "kitchen"})));
  EXPECT_FALSE(fx.kb.contains(F("robot_at", {"r1", "home"})));
}

TEST(PlanExecutor, AtStartTimeoutFailsWithTheReason) {
  Fixture fx;
  fx.kb.remove(F("robot_at", {"r1", "home"}));
  ExecutorParams params;
  params.at_start_timeout_s = 1.0;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0)}}, T(0));
  EXPECT_EQ(fx.run(ex, 0, 200), 20);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(fx.described, (Lines{
                              "0.000 plan_started: 1 step",
                              "0.000 action_waiting #0 (move r1 home kitchen) 0%: "
                              "(robot_at r1 home) is false",
                              "1.000 action_failed #0 (move r1 home kitchen) 0%: "
                              "at start condition not met: (robot_at r1 home) is false",
                              "1.000 mission_failed: move r1 home kitchen: "
                              "at start condition not met: (robot_at r1 home) is false",
                          }));
  EXPECT_TRUE(fx.world.log.empty());
  EXPECT_EQ(ex.failure_reason(),
            "move r1 home kitchen: at start condition not met: (robot_at r1 home) is false");
}

TEST(PlanExecutor, AtStartEffectsBeforeStartAtEndEffectsOnlyAfterSuccess) {
  Fixture fx;
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 3}};
  std::vector<bool> home_at_start;
  fx.world.on_start = [&](const PlanStep&) {
    home_at_start.push_back(fx.kb.contains(F("robot_at", {"r1", "home"})));
  };
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0)}}, T(0));
  EXPECT_TRUE(fx.kb.contains(F("robot_at", {"r1", "home"})));  // nothing happens before a tick
  std::vector<std::string> at_tick;
  for (int k = 0; k < 5; ++k) {
    ex.tick(T(k));
    at_tick.push_back(std::string(fx.kb.contains(F("robot_at", {"r1", "home"})) ? "H" : "-") +
                      (fx.kb.contains(F("robot_at", {"r1", "kitchen"})) ? "K" : "-"));
  }
  EXPECT_EQ(home_at_start, std::vector<bool>{false});
  EXPECT_EQ(at_tick, (Lines{"--", "--", "--", "-K", "-K"}));
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
}

TEST(PlanExecutor, OverAllViolationCancelsTheExecutorAndFails) {
  Fixture fx;
  fx.kb.add(F("person_visible", {"p1"}));
  fx.world.behaviours["escort r1 p1"] = {{Behaviour::Never}};
  PlanStep escort = step(0, "escort", {"r1", "p1"}, 0.0, 5.0);
  escort.over_all = C("person_visible", {"p1"});
  escort.end_effects.add = {F("accompanied", {"p1"})};
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{escort}}, T(0));
  fx.run(ex, 0, 100, [&](int k) {
    if (k == 5) fx.kb.remove(F("person_visible", {"p1"}));
  });
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(fx.described, (Lines{
                              "0.000 plan_started: 1 step",
                              "0.000 action_started #0 (escort r1 p1) 0%",
                              "0.250 overall_violated #0 (escort r1 p1) 0%: over all condition "
                              "violated: (person_visible p1) is false",
                              "0.250 action_failed #0 (escort r1 p1) 0%: over all condition "
                              "violated: (person_visible p1) is false",
                              "0.250 mission_failed: escort r1 p1: over all condition violated: "
                              "(person_visible p1) is false",
                          }));
  EXPECT_EQ(fx.world.log.back(), "cancel escort r1 p1 @0.25");
  EXPECT_EQ(fx.world.log.size(), 6u);  // start, 4 ticks, cancel
  EXPECT_FALSE(fx.kb.contains(F("accompanied", {"p1"})));
}

// PlanSys2's WaitAtStartReq: a step starts only when its over-all condition holds too, before
// its at-start effects; it waits for it like for the at-start one, with the same timeout.
TEST(PlanExecutor, OverAllConditionIsWaitedForBeforeTheStart) {
  for (const bool appears : {true, false}) {
    Fixture fx;
    fx.world.behaviours["escort r1 p1"] = {{Behaviour::SucceedAfter, 1}};
    PlanStep escort = step(0, "escort", {"r1", "p1"}, 0.0, 5.0);
    escort.over_all = C("person_visible", {"p1"});
    escort.start_effects.add = {F("escorting", {"p1"})};
    escort.end_effects.add = {F("accompanied", {"p1"})};
    ExecutorParams params;
    params.at_start_timeout_s = 1.0;
    params.max_replans = 0;
    PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
    ex.start(TimedPlan{{escort}}, T(0));
    fx.run(ex, 0, 100, [&](int k) {
      if (k == 10 && appears) fx.kb.add(F("person_visible", {"p1"}));
    });
    const std::string waiting = "0.000 action_waiting #0 (escort r1 p1) 0%: (person_visible p1) is false";
    if (appears) {
      EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
      EXPECT_EQ(fx.described, (Lines{"0.000 plan_started: 1 step", waiting,
                                     "0.500 action_started #0 (escort r1 p1) 0%",
                                     "0.550 action_succeeded #0 (escort r1 p1) 100%", "0.550 plan_succeeded"}));
      EXPECT_EQ(fx.world.log.front(), "start escort r1 p1 @0.50");
    } else {
      EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
      EXPECT_EQ(ex.failure_reason(), "escort r1 p1: over all condition not met at the start: (person_visible p1) is false");
      EXPECT_TRUE(fx.world.log.empty());                // never started
      EXPECT_FALSE(fx.kb.contains(F("escorting", {"p1"})));  // its at-start effects never applied
    }
  }
}

TEST(PlanExecutor, AtEndUnmetFailsAndSkipsAtEndEffects) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::SucceedAfter, 1}};
  PlanStep a = approach(0, "p1", 0.0);
  a.at_end = C("person_standing", {"p1"});
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{a}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 1 step",
                "0.000 action_started #0 (approach r1 p1) 0%",
                "0.050 at_end_failed #0 (approach r1 p1) 0%: at end condition not met: "
                "(person_standing p1) is false",
                "0.050 action_failed #0 (approach r1 p1) 0%: at end condition not met: "
                "(person_standing p1) is false",
                "0.050 mission_failed: approach r1 p1: at end condition not met: "
                "(person_standing p1) is false",
            }));
  EXPECT_FALSE(fx.kb.contains(F("approached", {"p1"})));
}

/// The replanning scenario: approach fails ("no free candidate"), the replanner moves the robot
/// to the kitchen first, then approaches again, which succeeds.
struct ReplanRun {
  Lines described, log;
  std::vector<ExecutorEvent> events;
  std::vector<std::vector<Fact>> kb_at_replan;
  ExecutionStatus status = ExecutionStatus::Idle;
  int replans = 0;
};

ReplanRun run_replanning_scenario() {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 2, "no free candidate"},
                                           {Behaviour::SucceedAfter, 1}};
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 1}};
  fx.kb.set_goal(C("approached", {"p1"}));
  ReplanRun out;
  Replanner replanner = [&out](const KnowledgeBase& kb,
                               std::string*) -> std::optional<TimedPlan> {
    out.kb_at_replan.push_back(kb.facts());
    return TimedPlan{{move(0, "home", "kitchen", 0.0), approach(1, "p1", 10.001)}};
  };
  PlanExecutor ex(fx.reg, fx.kb, replanner);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  std::vector<ExecutorEvent> all = ex.events();
  for (int k = 0; k < 100 && ex.tick(T(k)) == ExecutionStatus::Running; ++k) {
    auto ev = ex.events();
    all.insert(all.end(), ev.begin(), ev.end());
  }
  auto ev = ex.events();
  all.insert(all.end(), ev.begin(), ev.end());
  for (const auto& e : all) out.described.push_back(e.describe());
  out.events = all;
  out.log = fx.world.log;
  out.status = ex.status();
  out.replans = ex.replans();
  return out;
}

TEST(PlanExecutor, ReplansAfterAFailureAndSucceeds) {
  const ReplanRun r = run_replanning_scenario();
  EXPECT_EQ(r.status, ExecutionStatus::Succeeded);
  EXPECT_EQ(r.replans, 1);
  EXPECT_EQ(r.described, (Lines{
                             "0.000 plan_started: 1 step",
                             "0.000 action_started #0 (approach r1 p1) 0%",
                             "0.050 action_feedback #0 (approach r1 p1) 50%",
                             "0.100 action_failed #0 (approach r1 p1) 50%: no free candidate",
                             "0.100 replanning: approach r1 p1: no free candidate",
                             "0.100 plan_started: 2 steps",
                             "0.150 action_started #0 (move r1 home kitchen) 0%",
                             "0.200 action_succeeded #0 (move r1 home kitchen) 100%",
                             "0.200 action_started #1 (approach r1 p1) 0%",
                             "0.250 action_succeeded #1 (approach r1 p1) 100%",
                             "0.250 plan_succeeded",
                         }));
  ASSERT_EQ(r.kb_at_replan.size(), 1u);  // called once, with the current knowledge base
  EXPECT_EQ(r.kb_at_replan[0].size(), 3u);
  EXPECT_EQ(r.events[4].plan_index, 0);
  EXPECT_EQ(r.events[5].plan_index, 1);
  EXPECT_EQ(r.events[9].plan_index, 1);
}

TEST(PlanExecutor, RetriesExhaustedFailsWithTheChainOfReasons) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 1, "no free candidate"}};
  fx.world.behaviours["move r1 home kitchen"] = {
      {Behaviour::FailAfter, 2, "navigation failed: no path"}};
  int calls = 0;
  Replanner replanner = [&calls](const KnowledgeBase&, std::string*) -> std::optional<TimedPlan> {
    ++calls;
    return TimedPlan{{step(0, "move", {"r1", "home", "kitchen"}, 0.0, 10.0)}};
  };
  ExecutorParams params;
  params.max_replans = 2;
  PlanExecutor ex(fx.reg, fx.kb, replanner, params);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(ex.replans(), 2);
  const std::string chain =
      "approach r1 p1: no free candidate; "
      "replan 1: move r1 home kitchen: navigation failed: no path; "
      "replan 2: move r1 home kitchen: navigation failed: no path";
  EXPECT_EQ(ex.failure_reason(), chain);
  EXPECT_EQ(fx.described.back(), "0.350 mission_failed: " + chain);
}

TEST(PlanExecutor, ReplannerWithoutPlanFailsTheMission) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 1, "no free candidate"}};
  Replanner replanner = [](const KnowledgeBase&, std::string* why) -> std::optional<TimedPlan> {
    *why = "goal unreachable";
    return std::nullopt;
  };
  PlanExecutor ex(fx.reg, fx.kb, replanner);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 1 step",
                "0.000 action_started #0 (approach r1 p1) 0%",
                "0.050 action_failed #0 (approach r1 p1) 0%: no free candidate",
                "0.050 replanning: approach r1 p1: no free candidate",
                "0.050 replan_failed: goal unreachable",
                "0.050 mission_failed: approach r1 p1: no free candidate; "
                "replan 1: no plan: goal unreachable",
            }));
}

TEST(PlanExecutor, FailureCancelsTheOtherRunningSteps) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 2, "no free candidate"}};
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::Never}};
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{approach(0, "p1", 0.0), step(1, "follow", {"r1", "p2"}, 0.0, 5.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 2 steps",
                "0.000 action_started #0 (approach r1 p1) 0%",
                "0.000 action_started #1 (follow r1 p2) 0%",
                "0.050 action_feedback #0 (approach r1 p1) 50%",
                "0.100 action_failed #0 (approach r1 p1) 50%: no free candidate",
                "0.100 action_cancelled #1 (follow r1 p2) 0%: another step failed",
                "0.100 mission_failed: approach r1 p1: no free candidate",
            }));
  // The failing tick stops at the failure: follow is not ticked at 0.10, only cancelled.
  EXPECT_EQ(fx.world.log.back(), "cancel follow r1 p2 @0.10");
  EXPECT_EQ(fx.world.log[fx.world.log.size() - 2], "tick approach r1 p1 @0.10");
}

TEST(PlanExecutor, CancelWhileTwoActionsRunEndsBothCancelled) {
  Fixture fx;
  fx.kb.remove(F("robot_at", {"r1", "home"}));
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::Never}};
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::Never}};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{approach(0, "p1", 0.0), step(1, "follow", {"r1", "p2"}, 0.0, 5.0),
                      move(2, "home", "kitchen", 0.0)}},
           T(0));
  fx.run(ex, 0, 3);
  ex.cancel(T(3));
  fx.drain(ex);
  EXPECT_EQ(ex.status(), ExecutionStatus::Cancelled);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 3 steps",
                "0.000 action_started #0 (approach r1 p1) 0%",
                "0.000 action_started #1 (follow r1 p2) 0%",
                "0.000 action_waiting #2 (move r1 home kitchen) 0%: (robot_at r1 home) is false",
                "0.150 action_cancelled #0 (approach r1 p1) 0%: cancelled",
                "0.150 action_cancelled #1 (follow r1 p2) 0%: cancelled",
                "0.150 action_cancelled #2 (move r1 home kitchen) 0%: cancelled",
                "0.150 cancelled: cancelled",
            }));
  EXPECT_EQ(fx.world.log[fx.world.log.size() - 2], "cancel approach r1 p1 @0.15");
  EXPECT_EQ(fx.world.log.back(), "cancel follow r1 p2 @0.15");
  for (const auto& s : ex.steps()) EXPECT_EQ(s.phase, StepPhase::Cancelled);
  // Cancelled is final: ticking or cancelling again does nothing.
  EXPECT_EQ(ex.tick(T(4)), ExecutionStatus::Cancelled);
  ex.cancel(T(5));
  EXPECT_TRUE(ex.events().empty());
}

TEST(PlanExecutor, UnknownActionFailsBeforeItStarts) {
  Fixture fx;
  PlanStep dance = step(0, "dance", {"r1", "p1"}, 0.0, 3.0);
  dance.start_effects.del = {F("robot_at", {"r1", "home"})};
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{dance}}, T(0));
  const std::uint64_t version = fx.kb.version();
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 1 step",
                "0.000 action_failed #0 (dance r1 p1) 0%: no executor for action 'dance' with 2 "
                "arguments",
                "0.000 mission_failed: dance r1 p1: no executor for action 'dance' with 2 "
                "arguments",
            }));
  EXPECT_EQ(fx.kb.version(), version);
  EXPECT_TRUE(fx.world.log.empty());
}

TEST(PlanExecutor, FailedStartRevertsAtStartEffects) {
  Fixture fx;
  fx.world.behaviours["move r1 home kitchen"] = {
      {Behaviour::FailStart, 0, "cannot bind 'kitchen' to a waypoint"}};
  std::vector<bool> home_at_start;
  fx.world.on_start = [&](const PlanStep&) {
    home_at_start.push_back(fx.kb.contains(F("robot_at", {"r1", "home"})));
  };
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(home_at_start, std::vector<bool>{false});
  EXPECT_TRUE(fx.kb.contains(F("robot_at", {"r1", "home"})));
  EXPECT_EQ(ex.failure_reason(), "move r1 home kitchen: cannot bind 'kitchen' to a waypoint");
}

TEST(PlanExecutor, FeedbackOnlyWhenProgressOrTextChanges) {
  Fixture fx;
  Behaviour b{Behaviour::SucceedAfter, 6};
  b.report_text = true;
  b.progress_every = 2;
  fx.world.behaviours["follow r1 p1"] = {b};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{step(0, "follow", {"r1", "p1"}, 0.0, 5.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(fx.described, (Lines{
                              "0.000 plan_started: 1 step",
                              "0.000 action_started #0 (follow r1 p1) 0%",
                              "0.050 action_feedback #0 (follow r1 p1) 0%: step 0/6",
                              "0.100 action_feedback #0 (follow r1 p1) 33%: step 2/6",
                              "0.200 action_feedback #0 (follow r1 p1) 67%: step 4/6",
                              "0.300 action_succeeded #0 (follow r1 p1) 100%",
                              "0.300 plan_succeeded",
                          }));
}

TEST(PlanExecutor, GoalNotAchievedFailsTheMission) {
  Fixture fx;
  fx.world.behaviours["follow r1 p1"] = {{Behaviour::SucceedAfter, 1}};
  fx.kb.set_goal(C("followed", {"p1"}));
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{step(0, "follow", {"r1", "p1"}, 0.0, 5.0)}}, T(0));  // no at-end effect
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(ex.failure_reason(), "goal not achieved: (followed p1) is false");
}

TEST(PlanExecutor, EmptyPlanSucceedsWhenTheGoalHolds) {
  Fixture fx;
  fx.kb.set_goal(C("robot_at", {"r1", "home"}));
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{}, T(0));
  EXPECT_EQ(ex.tick(T(0)), ExecutionStatus::Succeeded);
  fx.drain(ex);
  EXPECT_EQ(fx.described, (Lines{"0.000 plan_started: 0 steps", "0.000 plan_succeeded"}));
}

TEST(PlanExecutor, RequestedReplanDoesNotCountAsAFailure) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::Never}};
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::SucceedAfter, 1}};
  Replanner replanner = [](const KnowledgeBase& kb, std::string*) -> std::optional<TimedPlan> {
    PlanStep f = step(0, "follow", {"r1", "p2"}, 0.0, 5.0);
    f.end_effects.add = {F("followed", {"p2"})};
    EXPECT_EQ(kb.goal().to_string(), "(followed p2)");
    return TimedPlan{{f}};
  };
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, replanner, params);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  fx.run(ex, 0, 2);
  fx.kb.set_goal(C("followed", {"p2"}));
  ex.replan(T(2), "new goal (followed p2)");
  fx.run(ex, 3, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_EQ(ex.replans(), 0);
  EXPECT_EQ(ex.plan_index(), 1);
  EXPECT_EQ(fx.described,
            (Lines{
                "0.000 plan_started: 1 step",
                "0.000 action_started #0 (approach r1 p1) 0%",
                "0.100 action_cancelled #0 (approach r1 p1) 0%: replanning: new goal (followed p2)",
                "0.100 replanning: new goal (followed p2)",
                "0.100 plan_started: 1 step",
                "0.150 action_started #0 (follow r1 p2) 0%",
                "0.200 action_succeeded #0 (follow r1 p2) 100%",
                "0.200 plan_succeeded",
            }));
}

// A requested replan is in the reason chain, so "replan 1" is explained when no step failed.
TEST(PlanExecutor, RequestedReplanWithoutAPlanNamesTheRequest) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::Never}};
  Replanner replanner = [](const KnowledgeBase&, std::string* why) -> std::optional<TimedPlan> {
    *why = "goal unreachable";
    return std::nullopt;
  };
  PlanExecutor ex(fx.reg, fx.kb, replanner);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  fx.run(ex, 0, 2);
  ex.replan(T(2), "new goal (followed p2)");
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(ex.replans(), 0);
  EXPECT_EQ(ex.plan_index(), 1);
  EXPECT_EQ(ex.failure_reason(), "replan 1 requested: new goal (followed p2); replan 1: no plan: goal unreachable");
}

TEST(PlanExecutor, NewGoalAfterSuccessResumesExecution) {
  Fixture fx;
  fx.world.behaviours["follow r1 p2"] = {{Behaviour::SucceedAfter, 1}};
  Replanner replanner = [](const KnowledgeBase&, std::string*) -> std::optional<TimedPlan> {
    PlanStep f = step(0, "follow", {"r1", "p2"}, 0.0, 5.0);
    f.end_effects.add = {F("followed", {"p2"})};
    return TimedPlan{{f}};
  };
  PlanExecutor ex(fx.reg, fx.kb, replanner);
  ex.start(TimedPlan{}, T(0));
  EXPECT_EQ(ex.tick(T(0)), ExecutionStatus::Succeeded);
  fx.kb.set_goal(C("followed", {"p2"}));
  ex.replan(T(1), "new goal (followed p2)");
  EXPECT_EQ(ex.status(), ExecutionStatus::Running);
  fx.run(ex, 2, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_EQ(fx.described.back(), "0.150 plan_succeeded");
  EXPECT_TRUE(fx.kb.contains(F("followed", {"p2"})));
}

class ThrowingExecutor : public ActionExecutor {
 public:
  StartResult start(const PlanStep&, double) override { return StartResult::success(); }
  ActionFeedback tick(double) override { throw std::runtime_error("boom"); }
  void cancel(double) override {}
};

TEST(PlanExecutor, ThrowingExecutorFailsItsStep) {
  Fixture fx;
  fx.reg.add("wave", 1, [] { return std::make_unique<ThrowingExecutor>(); });
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{step(0, "wave", {"r1"}, 0.0, 1.0)}}, T(0));
  fx.run(ex, 0, 10);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_EQ(ex.failure_reason(), "wave r1: exception: boom");
}

TEST(PlanExecutor, SameInputsGiveIdenticalEvents) {
  const ReplanRun a = run_replanning_scenario();
  const ReplanRun b = run_replanning_scenario();
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].time_s, b.events[i].time_s);
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].plan_index, b.events[i].plan_index);
    EXPECT_EQ(a.events[i].step_id, b.events[i].step_id);
    EXPECT_EQ(a.events[i].args, b.events[i].args);
    EXPECT_EQ(a.events[i].progress, b.events[i].progress);
    EXPECT_EQ(a.events[i].text, b.events[i].text);
  }
  EXPECT_EQ(a.log, b.log);
}

TEST(ExecutorEvent, KindNamesAndDescribe) {
  EXPECT_STREQ(to_string(EventKind::OverallViolated), "overall_violated");
  EXPECT_STREQ(to_string(EventKind::AtEndFailed), "at_end_failed");
  EXPECT_STREQ(to_string(EventKind::MissionFailed), "mission_failed");
  EXPECT_STREQ(to_string(ExecutionStatus::Cancelled), "cancelled");
  EXPECT_STREQ(to_string(StepPhase::Waiting), "waiting");
  ExecutorEvent e;
  e.time_s = 12.35;
  e.kind = EventKind::ActionFailed;
  e.step_id = 1;
  e.action = "move";
  e.args = {"r1", "home", "kitchen"};
  e.progress = 0.4;
  e.text = "navigation failed";
  EXPECT_EQ(e.describe(), "12.350 action_failed #1 (move r1 home kitchen) 40%: navigation failed");
}

}  // namespace

TEST(PlanExecutor, ReplanDelayWaitsBeforeReplanning) {
  Fixture fx;
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 1, "no free candidate"},
                                           {Behaviour::SucceedAfter, 1, ""}};
  int calls = 0;
  Replanner replanner = [&calls](const KnowledgeBase&, std::string*) -> std::optional<TimedPlan> {
    ++calls;
    return TimedPlan{{approach(0, "p1", 0.0)}};
  };
  ExecutorParams params;
  params.replan_delay_s = 1.0;
  PlanExecutor ex(fx.reg, fx.kb, replanner, params);
  ex.start(TimedPlan{{approach(0, "p1", 0.0)}}, T(0));
  fx.run(ex, 0, 10);  // up to 0.5 s: failed at 0.05, replan due at 1.05
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(ex.status(), ExecutionStatus::Running);
  fx.run(ex, 10, 60);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded);
  EXPECT_NE(std::find(fx.described.begin(), fx.described.end(),
                      "1.050 replanning: approach r1 p1: no free candidate"),
            fx.described.end());
}

/// A move that gets stuck half-way: the replanner is handed the knowledge base it is given.
/// Returns the facts it saw at its first call (the replanned plan is the same move again).
std::vector<std::string> facts_seen_after_stuck_move(bool revert) {
  Fixture fx;
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::FailAfter, 3, "navigation failed: stuck"},
                                                 {Behaviour::SucceedAfter, 1}};
  fx.kb.set_goal(C("robot_at", {"r1", "kitchen"}));
  std::vector<std::string> seen;
  Replanner replanner = [&seen](const KnowledgeBase& kb, std::string* why) -> std::optional<TimedPlan> {
    if (!seen.empty()) return std::nullopt;
    for (const auto& f : kb.facts()) seen.push_back(f.to_string());
    if (!kb.contains(F("robot_at", {"r1", "home"}))) {
      *why = "unsolvable: the robot is at no waypoint";
      return std::nullopt;
    }
    return TimedPlan{{move(0, "home", "kitchen", 0.0)}};
  };
  ExecutorParams params;
  params.revert_unfinished_steps = revert;
  PlanExecutor ex(fx.reg, fx.kb, replanner, params);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), revert ? ExecutionStatus::Succeeded : ExecutionStatus::Failed);
  if (revert) {
    EXPECT_TRUE(fx.kb.contains(F("robot_at", {"r1", "kitchen"})));
    EXPECT_FALSE(fx.kb.contains(F("robot_at", {"r1", "home"})));
  } else {
    EXPECT_EQ(ex.failure_reason(),
              "move r1 home kitchen: navigation failed: stuck; "
              "replan 1: no plan: unsolvable: the robot is at no waypoint");
  }
  return seen;
}

TEST(PlanExecutor, FailedRunningStepRevertsItsAtStartEffectsSoTheReplanCanStartFromThere) {
  // The move's at-start deleted (robot_at r1 home); it failed, so the deletion is undone and the
  // second plan (the same move) runs and succeeds.
  EXPECT_EQ(facts_seen_after_stuck_move(true),
            (std::vector<std::string>{"(connected home kitchen)", "(connected kitchen home)",
                                      "(robot_at r1 home)"}));
}

TEST(PlanExecutor, KeepingTheEffectsOfFailedStepsIsPlanSys2sBehaviour) {
  EXPECT_EQ(facts_seen_after_stuck_move(false),
            (std::vector<std::string>{"(connected home kitchen)", "(connected kitchen home)"}));
}

TEST(PlanExecutor, CancelledStepsRevertTheirAtStartEffectsOnlyThoseThatStillStand) {
  Fixture fx;
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::Never}};
  PlanStep m = move(0, "home", "kitchen", 0.0);
  m.start_effects.add = {F("busy", {"r1"})};
  PlanExecutor ex(fx.reg, fx.kb, nullptr);
  ex.start(TimedPlan{{m}}, T(0));
  fx.run(ex, 0, 3);
  EXPECT_FALSE(fx.kb.contains(F("robot_at", {"r1", "home"})));
  EXPECT_TRUE(fx.kb.contains(F("busy", {"r1"})));
  fx.kb.remove(F("busy", {"r1"}));  // the world took it back meanwhile: nothing to undo there
  fx.kb.add(F("door_open", {"d1"}));
  ex.cancel(T(3), "user");
  EXPECT_EQ(ex.status(), ExecutionStatus::Cancelled);
  std::vector<std::string> facts;
  for (const auto& f : fx.kb.facts()) facts.push_back(f.to_string());
  EXPECT_EQ(facts, (std::vector<std::string>{"(connected home kitchen)", "(connected kitchen home)",
                                             "(door_open d1)", "(robot_at r1 home)"}));
}

TEST(PlanExecutor, SucceededStepsKeepTheirAtStartEffectsWhenALaterStepFails) {
  Fixture fx;
  fx.world.behaviours["move r1 home kitchen"] = {{Behaviour::SucceedAfter, 1}};
  fx.world.behaviours["approach r1 p1"] = {{Behaviour::FailAfter, 1, "no free candidate"}};
  ExecutorParams params;
  params.max_replans = 0;
  PlanExecutor ex(fx.reg, fx.kb, nullptr, params);
  ex.start(TimedPlan{{move(0, "home", "kitchen", 0.0), approach(1, "p1", 10.001)}}, T(0));
  fx.run(ex, 0, 100);
  EXPECT_EQ(ex.status(), ExecutionStatus::Failed);
  EXPECT_TRUE(fx.kb.contains(F("robot_at", {"r1", "kitchen"})));
  EXPECT_FALSE(fx.kb.contains(F("robot_at", {"r1", "home"})));
}

}  // namespace proxnav::execution
