#include <gtest/gtest.h>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/astar_planner.hpp"
#include "proxnav/navigation/ompl_planner.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;

/// 3 m x 2 m room with a wall at x = 1.5 m and a 0.8 m gap at the top, inflated.
Costmap2D wall_with_gap() {
  Costmap2D m(60, 40, 0.05, 0.0, 0.0);
  test::wall(m, 29, 0, 30, 23);
  test::inflate(m);
  return m;
}

void expect_valid(const Costmap2D& m, const PlanResult& r, const CostModel& model) {
  ASSERT_TRUE(r.ok) << r.text;
  const auto pc = path_cost(m, r.path, model);
  EXPECT_FALSE(pc.blocked);
  EXPECT_LT(pc.max_cost, costmap::kInscribedInflatedObstacle);
  EXPECT_NEAR(pc.cost, r.cost, 1e-9);
  EXPECT_DOUBLE_EQ(r.path.poses.front().x, 0.5);
  EXPECT_DOUBLE_EQ(r.path.poses.back().x, 2.5);
}

TEST(OmplPlanner, RrtStarFindsAValidPath) {
  const auto m = wall_with_gap();
  OmplParams p;
  p.time_limit_s = 1.0;
  p.max_iterations = 3000;
  OmplPlanner planner(p);
  EXPECT_EQ(planner.name(), "ompl_rrtstar");
  const auto r = planner.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0});
  expect_valid(m, r, p.cost);
  // It must climb over the wall's end (y > 1.2 m) somewhere.
  double max_y = 0;
  for (const auto& q : r.path.poses) max_y = std::max(max_y, q.y);
  EXPECT_GT(max_y, 1.2);
  // Never better than the grid optimum's lower bound; A*'s cost is a fair yardstick.
  AStarPlanner a;
  const auto ar = a.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0});
  ASSERT_TRUE(ar.ok);
  EXPECT_LT(r.cost, 1.5 * ar.cost);
}

TEST(OmplPlanner, BitStarFindsAValidPath) {
  const auto m = wall_with_gap();
  OmplParams p;
  p.algorithm = "bitstar";
  p.time_limit_s = 1.0;
  p.max_iterations = 2000;
  OmplPlanner planner(p);
  expect_valid(m, planner.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0}), p.cost);
}

// NavFn's neutral_cost 50: every path costs 50 times its length or more. OMPL's path-length
// informed sampler took that cost for a length, and BIT* looped inside it for ever (past the
// time limit, deaf to Ctrl-C); the objective is now in metres of free space.
TEST(OmplPlanner, BitStarWithANeutralCostOf50FindsAValidPath) {
  const auto m = wall_with_gap();
  for (const char* algorithm : {"bitstar", "informed_rrtstar"}) {
    OmplParams p;
    p.algorithm = algorithm;
    p.cost.neutral_cost = 50.0;
    p.time_limit_s = 1.0;
    p.max_iterations = 2000;
    OmplPlanner planner(p);
    const auto r = planner.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0});
    expect_valid(m, r, p.cost);
    EXPECT_GT(r.cost, 50.0 * 2.0) << algorithm;  // in the model's units: over the wall's end, > 2 m
  }
}

TEST(OmplPlanner, PrmStarFindsAValidPath) {
  const auto m = wall_with_gap();
  OmplParams p;
  p.algorithm = "prmstar";
  p.time_limit_s = 0.3;
  OmplPlanner planner(p);
  expect_valid(m, planner.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0}), p.cost);
}

TEST(OmplPlanner, FailureReasons) {
  auto m = wall_with_gap();
  OmplParams p;
  p.time_limit_s = 0.05;
  OmplPlanner planner(p);
  EXPECT_EQ(planner.plan(m, {1.5, 0.5, 0.0}, {2.5, 0.5, 0.0}).reason, PlanFailure::kStartBlocked);
  EXPECT_EQ(planner.plan(m, {0.5, 0.5, 0.0}, {1.5, 0.3, 0.0}).reason, PlanFailure::kGoalBlocked);
  EXPECT_EQ(planner.plan(m, {0.5, 0.5, 0.0}, {3.5, 0.5, 0.0}).reason, PlanFailure::kGoalOffMap);
  test::wall(m, 29, 0, 30, 39);  // closes the gap: OMPL cannot prove it, it times out
  test::inflate(m);
  EXPECT_EQ(planner.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0}).reason, PlanFailure::kTimeout);
}

}  // namespace
}  // namespace proxnav::navigation

namespace proxnav::navigation {
namespace {

TEST(OmplPlanner, SameSeedAndIterationBudgetRepeats) {
  const auto m = wall_with_gap();
  OmplParams p;
  p.time_limit_s = 30.0;  // never reached: the iteration budget ends the search
  p.max_iterations = 1500;
  p.seed = 5;
  OmplPlanner a(p), b(p);
  const auto ra = a.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0});
  const auto rb = b.plan(m, {0.5, 0.5, 0.0}, {2.5, 0.5, 0.0});
  ASSERT_TRUE(ra.ok);
  ASSERT_TRUE(rb.ok);
  ASSERT_EQ(ra.path.size(), rb.path.size());
  for (std::size_t i = 0; i < ra.path.size(); ++i) EXPECT_EQ(ra.path.poses[i], rb.path.poses[i]);
  EXPECT_EQ(ra.cost, rb.cost);
}

}  // namespace
}  // namespace proxnav::navigation
