// Facts, knowledge base, conditions, effects, registry and plan text.
#include <gtest/gtest.h>

#include <unordered_set>

#include "fake_executor.hpp"
#include "proxnav/execution/condition.hpp"
#include "proxnav/execution/executor_registry.hpp"
#include "proxnav/execution/fact.hpp"
#include "proxnav/execution/knowledge_base.hpp"
#include "proxnav/execution/plan_step.hpp"

namespace proxnav::execution {
namespace {

Fact F(std::string p, std::vector<std::string> a = {}) { return Fact{std::move(p), std::move(a)}; }

TEST(Fact, ToStringAndParseRoundTrip) {
  const Fact f = F("robot_at", {"r1", "home"});
  EXPECT_EQ(f.to_string(), "(robot_at r1 home)");
  EXPECT_EQ(F("ready").to_string(), "(ready)");
  auto p = Fact::parse("  ( Robot_At   R1 home )\n");
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(*p, f);
  auto q = Fact::parse("(ready)");
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->predicate, "ready");
  EXPECT_TRUE(q->args.empty());
}

TEST(Fact, ParseErrors) {
  std::string err;
  EXPECT_FALSE(Fact::parse("robot_at r1", &err));
  EXPECT_EQ(err, "expected '(' at 0");
  EXPECT_FALSE(Fact::parse("(robot_at r1", &err));
  EXPECT_EQ(err, "expected ')' at 12");
  EXPECT_FALSE(Fact::parse("(robot_at (r1))", &err));
  EXPECT_EQ(err, "unexpected '(' at 10");
  EXPECT_FALSE(Fact::parse("(a) b", &err));
  EXPECT_EQ(err, "unexpected text after ')' at 4");
  EXPECT_FALSE(Fact::parse("( )", &err));
  EXPECT_EQ(err, "missing predicate name");
}

TEST(Fact, OrderingAndHash) {
  EXPECT_LT(F("a", {"x"}), F("a", {"y"}));
  EXPECT_LT(F("a", {"z"}), F("b"));
  std::unordered_set<Fact, FactHash> set{F("a", {"x"}), F("a", {"x"}), F("a", {"y"})};
  EXPECT_EQ(set.size(), 2u);
}

TEST(KnowledgeBase, AddRemoveContainsVersion) {
  KnowledgeBase kb;
  EXPECT_EQ(kb.version(), 0u);
  EXPECT_TRUE(kb.add(F("robot_at", {"r1", "home"})));
  EXPECT_FALSE(kb.add(F("robot_at", {"r1", "home"})));
  EXPECT_EQ(kb.version(), 1u);
  EXPECT_TRUE(kb.contains(F("robot_at", {"r1", "home"})));
  EXPECT_FALSE(kb.remove(F("robot_at", {"r1", "kitchen"})));
  EXPECT_EQ(kb.version(), 1u);
  EXPECT_TRUE(kb.remove(F("robot_at", {"r1", "home"})));
  EXPECT_EQ(kb.version(), 2u);
  EXPECT_EQ(kb.size(), 0u);
}

TEST(KnowledgeBase, FactsAreSorted) {
  KnowledgeBase kb;
  kb.add(F("robot_at", {"r1", "home"}));
  kb.add(F("connected", {"kitchen", "home"}));
  kb.add(F("connected", {"home", "kitchen"}));
  std::vector<std::string> s;
  for (const auto& f : kb.facts()) s.push_back(f.to_string());
  EXPECT_EQ(s, (std::vector<std::string>{"(connected home kitchen)", "(connected kitchen home)",
                                         "(robot_at r1 home)"}));
  ASSERT_EQ(kb.facts_of("connected").size(), 2u);
  EXPECT_EQ(kb.facts_of("robot_at").front().to_string(), "(robot_at r1 home)");
  EXPECT_TRUE(kb.facts_of("approached").empty());
}

TEST(KnowledgeBase, ApplyDeletesThenAddsAndReverts) {
  KnowledgeBase kb;
  kb.add(F("robot_at", {"r1", "home"}));
  kb.add(F("busy", {"r1"}));
  // PDDL: delete first, then add; a fact both deleted and added ends up true.
  Effects e{{F("robot_at", {"r1", "kitchen"}), F("busy", {"r1"})},
            {F("robot_at", {"r1", "home"}), F("busy", {"r1"})}};
  const Effects net = kb.apply(e);
  EXPECT_TRUE(kb.contains(F("robot_at", {"r1", "kitchen"})));
  EXPECT_FALSE(kb.contains(F("robot_at", {"r1", "home"})));
  EXPECT_TRUE(kb.contains(F("busy", {"r1"})));
  ASSERT_EQ(net.add.size(), 1u);
  EXPECT_EQ(net.add[0].to_string(), "(robot_at r1 kitchen)");
  ASSERT_EQ(net.del.size(), 1u);
  EXPECT_EQ(net.del[0].to_string(), "(robot_at r1 home)");
  kb.revert(net);
  EXPECT_TRUE(kb.contains(F("robot_at", {"r1", "home"})));
  EXPECT_FALSE(kb.contains(F("robot_at", {"r1", "kitchen"})));
  EXPECT_TRUE(kb.contains(F("busy", {"r1"})));
}

TEST(KnowledgeBase, ObjectsAndGoal) {
  KnowledgeBase kb;
  kb.set_object("r1", "robot");
  kb.set_object("home", "waypoint");
  EXPECT_EQ(kb.object_type("r1"), "robot");
  EXPECT_FALSE(kb.object_type("p9").has_value());
  EXPECT_EQ(kb.objects().begin()->first, "home");
  EXPECT_TRUE(kb.goal().holds(kb));
  kb.set_goal(Condition::fact("approached", {"p1"}));
  EXPECT_FALSE(kb.goal().holds(kb));
}

TEST(Condition, HoldsAndFirstUnmet) {
  KnowledgeBase kb;
  kb.add(F("robot_at", {"r1", "home"}));
  kb.add(F("door_open", {"d1"}));
  const Condition at_home = Condition::fact("robot_at", {"r1", "home"});
  const Condition at_kitchen = Condition::fact("robot_at", {"r1", "kitchen"});
  EXPECT_TRUE(Condition().holds(kb));
  EXPECT_EQ(Condition().first_unmet(kb), "");
  EXPECT_FALSE(Condition::falsity().holds(kb));
  EXPECT_EQ(Condition::falsity().first_unmet(kb), "false");
  EXPECT_EQ(at_kitchen.first_unmet(kb), "(robot_at r1 kitchen) is false");

  const Condition c = Condition::all(
      {at_home, Condition::negation(Condition::fact("door_open", {"d1"})), at_kitchen});
  EXPECT_FALSE(c.holds(kb));
  EXPECT_EQ(c.first_unmet(kb), "(door_open d1) is true");
  EXPECT_EQ(c.to_string(),
            "(and (robot_at r1 home) (not (door_open d1)) (robot_at r1 kitchen))");

  const Condition o = Condition::any({at_kitchen, Condition::fact("robot_at", {"r1", "hall"})});
  EXPECT_FALSE(o.holds(kb));
  EXPECT_EQ(o.first_unmet(kb), "(or (robot_at r1 kitchen) (robot_at r1 hall)) is false");
  EXPECT_TRUE(Condition::any({at_kitchen, at_home}).holds(kb));
  EXPECT_TRUE(Condition::all({}).is_trivially_true());
  EXPECT_FALSE(Condition::any({}).holds(kb));
  EXPECT_EQ(Condition::negation(Condition::all({at_home})).first_unmet(kb),
            "(and (robot_at r1 home)) is true");
}

TEST(ExecutorRegistry, CaseInsensitiveByNameAndArity) {
  testing::FakeWorld world;
  ExecutorRegistry reg;
  testing::add_fake(reg, world, "Move", 3);
  EXPECT_TRUE(reg.contains("move", 3));
  EXPECT_TRUE(reg.contains("MOVE", 3));
  EXPECT_FALSE(reg.contains("move", 2));
  std::string why;
  EXPECT_NE(reg.create("mOvE", 3, &why), nullptr);
  EXPECT_EQ(reg.create("dance", 2, &why), nullptr);
  EXPECT_EQ(why, "no executor for action 'dance' with 2 arguments");
  EXPECT_EQ(reg.create("move", 2, &why), nullptr);
  EXPECT_EQ(why, "no executor for action 'move' with 2 arguments (registered with 3)");
  EXPECT_EQ(reg.create("wave", 1, &why), nullptr);
  EXPECT_EQ(why, "no executor for action 'wave' with 1 argument");
  ASSERT_EQ(reg.entries().size(), 1u);
  EXPECT_EQ(reg.entries()[0].first, "move");
}

TEST(TimedPlan, SortAndPopfText) {
  TimedPlan plan;
  PlanStep a;
  a.id = 1;
  a.action = "move";
  a.args = {"r1", "p1", "home"};
  a.start_s = 5.001;
  a.duration_s = 10.0;
  PlanStep b;
  b.id = 0;
  b.action = "approach";
  b.args = {"r1", "p1"};
  b.duration_s = 5.0;
  plan.steps = {a, b};
  plan.sort();
  EXPECT_EQ(plan.steps[0].id, 0u);
  EXPECT_EQ(plan.steps[1].label(), "move r1 p1 home");
  EXPECT_DOUBLE_EQ(plan.steps[1].end_s(), 15.001);
  EXPECT_EQ(plan.to_string(),
            "0.000: (approach r1 p1)  [5.000]\n5.001: (move r1 p1 home)  [10.000]\n");
}

}  // namespace
}  // namespace proxnav::execution
