// PDDL bridge: knowledge base from a problem, timed plans from solved plans, the PDDL replanner,
// and a whole plan executed with fakes on the reference and the social_nav domains.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fake_executor.hpp"
#include "proxnav/execution/pddl_bridge.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav/pddl/solve.hpp"

namespace proxnav::execution {
namespace {

using testing::Behaviour;
using testing::FakeWorld;
using Lines = std::vector<std::string>;

const std::string kSrc = PROXNAV_SOURCE_DIR;

struct Model {
  std::shared_ptr<const pddl::Domain> domain;
  std::shared_ptr<const pddl::Problem> problem;
};

Model load(const std::string& domain_file, const std::string& problem_file) {
  auto d = std::make_shared<const pddl::Domain>(pddl::read_domain_file(kSrc + "/" + domain_file));
  auto p = std::make_shared<const pddl::Problem>(
      pddl::read_problem_file(*d, kSrc + "/" + problem_file));
  return {d, p};
}

Model reference_approach() {
  return load("domains/reference/social_navigation.pddl",
              "domains/reference/problems/approach.pddl");
}

Model social_approach_return() {
  return load("domains/social_nav.pddl", "domains/problems/approach_return_home.pddl");
}

Lines fact_strings(const KnowledgeBase& kb) {
  Lines out;
  for (const auto& f : kb.facts()) out.push_back(f.to_string());
  return out;
}

TEST(PddlBridge, KnowledgeFromProblem) {
  const Model m = reference_approach();
  const KnowledgeBase kb = knowledge_from_problem(*m.domain, *m.problem);
  EXPECT_EQ(fact_strings(kb), (Lines{"(connected home person_wp)", "(connected person_wp home)",
                                     "(robot_at r2d2 home)"}));
  EXPECT_EQ(kb.object_type("r2d2"), "robot");
  EXPECT_EQ(kb.object_type("person1"), "agent_id");
  EXPECT_EQ(kb.object_type("person_wp"), "waypoint");
  EXPECT_EQ(kb.goal().to_string(), "(and (approached person1) (robot_at r2d2 home))");
  EXPECT_FALSE(kb.goal().holds(kb));
}

TEST(PddlBridge, TimedPlanCarriesGroundConditionsAndEffects) {
  const Model m = social_approach_return();
  const pddl::SolveResult r = pddl::solve(m.domain, m.problem);
  ASSERT_EQ(r.status, pddl::SearchStatus::Solved) << r.reason;
  const TimedPlan plan = to_timed_plan(r.plan, *r.task);
  ASSERT_EQ(plan.steps.size(), r.plan.steps.size());
  EXPECT_EQ(plan.to_string(),
            "0.000: (move r1 home hall)  [10.000]\n"
            "10.001: (move r1 hall living_room)  [10.000]\n"
            "20.002: (approach r1 p1 living_room)  [5.000]\n"
            "25.003: (return_home r1 living_room home)  [15.000]\n");
  EXPECT_EQ(";;;; Solution Found\n" + plan.to_string(), pddl::format_popf(r.plan));
  const PlanStep& first = plan.steps.front();
  EXPECT_EQ(first.label(), "move r1 home hall");
  EXPECT_EQ(first.id, 0u);
  // (not (= ?from ?to)) is folded away; the static (connected home hall) stays.
  EXPECT_EQ(first.at_start.to_string(), "(and (robot_at r1 home) (connected home hall))");
  EXPECT_TRUE(first.over_all.is_trivially_true());
  ASSERT_EQ(first.start_effects.del.size(), 1u);
  EXPECT_EQ(first.start_effects.del[0].to_string(), "(robot_at r1 home)");
  ASSERT_EQ(first.end_effects.add.size(), 1u);
  EXPECT_EQ(first.end_effects.add[0].to_string(), "(robot_at r1 hall)");
  bool saw_approach = false;
  for (const auto& s : plan.steps) {
    if (s.action != "approach") continue;
    saw_approach = true;
    EXPECT_EQ(s.label(), "approach r1 p1 living_room");
    EXPECT_EQ(s.over_all.to_string(), "(robot_at r1 living_room)");
    EXPECT_EQ(s.end_effects.add[0].to_string(), "(approached p1)");
  }
  EXPECT_TRUE(saw_approach);
}

TEST(PddlBridge, ProblemFromKnowledgeRejectsUnknownObjects) {
  const Model m = reference_approach();
  KnowledgeBase kb = knowledge_from_problem(*m.domain, *m.problem);
  kb.add(Fact{"person_visible", {"person1"}});  // world-only predicate: skipped
  std::string why;
  auto p = problem_from_knowledge(*m.domain, *m.problem, kb, &why);
  ASSERT_TRUE(p.has_value()) << why;
  EXPECT_EQ(p->init.size(), 3u);
  kb.add(Fact{"robot_at", {"r9", "home"}});
  EXPECT_FALSE(problem_from_knowledge(*m.domain, *m.problem, kb, &why).has_value());
  EXPECT_EQ(why, "fact (robot_at r9 home): unknown object 'r9'");
  kb.remove(Fact{"robot_at", {"r9", "home"}});
  kb.add(Fact{"approached", {"person1", "home"}});
  EXPECT_FALSE(problem_from_knowledge(*m.domain, *m.problem, kb, &why).has_value());
  EXPECT_EQ(why, "fact (approached person1 home): 'approached' takes 1 arguments");
}

/// Registers fakes for every action of the social_nav and reference domains.
void add_fakes(ExecutorRegistry& reg, FakeWorld& world) {
  for (const char* a : {"approach", "escort", "follow"}) testing::add_fake(reg, world, a, 2);
  testing::add_fake(reg, world, "approach", 3);
  testing::add_fake(reg, world, "follow", 3);
  testing::add_fake(reg, world, "escort", 4);
  testing::add_fake(reg, world, "move", 3);
  testing::add_fake(reg, world, "return_home", 3);
}

TEST(PddlBridge, ReferenceProblemRunsToTheGoal) {
  const Model m = reference_approach();
  KnowledgeBase kb = knowledge_from_problem(*m.domain, *m.problem);
  FakeWorld world;
  ExecutorRegistry reg;
  add_fakes(reg, world);
  const pddl::SolveResult r = pddl::solve(m.domain, m.problem);
  ASSERT_EQ(r.status, pddl::SearchStatus::Solved) << r.reason;
  PlanExecutor ex(reg, kb, make_pddl_replanner(m.domain, m.problem));
  ex.start(to_timed_plan(r.plan, *r.task), 0.0);
  int k = 0;
  while (k < 1000 && ex.tick(k / 20.0) == ExecutionStatus::Running) ++k;
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded) << ex.failure_reason();
  EXPECT_TRUE(kb.contains(Fact{"approached", {"person1"}}));
  EXPECT_TRUE(kb.contains(Fact{"robot_at", {"r2d2", "home"}}));
}

TEST(PddlBridge, ReplansFromTheCurrentKnowledgeAfterAFailure) {
  const Model m = social_approach_return();
  KnowledgeBase kb = knowledge_from_problem(*m.domain, *m.problem);
  FakeWorld world;
  world.behaviours["approach r1 p1 living_room"] = {{Behaviour::FailAfter, 2, "no free candidate"},
                                                    {Behaviour::SucceedAfter, 1}};
  ExecutorRegistry reg;
  add_fakes(reg, world);
  const pddl::SolveResult r = pddl::solve(m.domain, m.problem);
  ASSERT_EQ(r.status, pddl::SearchStatus::Solved) << r.reason;
  PlanExecutor ex(reg, kb, make_pddl_replanner(m.domain, m.problem));
  ex.start(to_timed_plan(r.plan, *r.task), 0.0);
  Lines replan_plans;
  int k = 0;
  while (k < 1000 && ex.tick(k / 20.0) == ExecutionStatus::Running) {
    for (const auto& e : ex.events())
      if (e.kind == EventKind::PlanStarted && e.plan_index > 0) {
        std::string labels;
        for (const auto& s : ex.steps()) labels += s.step.to_string();
        replan_plans.push_back(labels);
      }
    ++k;
  }
  EXPECT_EQ(ex.status(), ExecutionStatus::Succeeded) << ex.failure_reason();
  EXPECT_EQ(ex.replans(), 1);
  // The replan starts at the living room: approach again, then go home.
  ASSERT_EQ(replan_plans.size(), 1u);
  EXPECT_EQ(replan_plans[0].rfind("(approach r1 p1 living_room)", 0), 0u) << replan_plans[0];
  EXPECT_TRUE(kb.contains(Fact{"approached", {"p1"}}));
  EXPECT_TRUE(kb.contains(Fact{"robot_at", {"r1", "home"}}));
}

TEST(PddlBridge, ReplannerReportsUnsolvable) {
  const Model m = social_approach_return();
  KnowledgeBase kb = knowledge_from_problem(*m.domain, *m.problem);
  kb.remove(Fact{"connected", {"home", "hall"}});  // the door closed
  std::string why;
  const Replanner replan = make_pddl_replanner(m.domain, m.problem);
  EXPECT_FALSE(replan(kb, &why).has_value());
  EXPECT_EQ(why.rfind("unsolvable", 0), 0u) << why;
}

}  // namespace
}  // namespace proxnav::execution
