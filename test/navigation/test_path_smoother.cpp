#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/astar_planner.hpp"
#include "proxnav/navigation/cost_model.hpp"
#include "proxnav/navigation/path_smoother.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;

TEST(SegmentCost, LineIntegralAndMax) {
  Costmap2D m(4, 1, 1.0, 0.0, 0.0);
  m.set_cost(1, 0, 126);  // per metre 2
  m.set_cost(2, 0, 252);  // per metre 3
  const CostModel model{1.0, 2.0, false};  // Smac 2D weights
  const auto s = segment_cost(m, {0.5, 0.5}, {3.5, 0.5}, model);
  EXPECT_FALSE(s.blocked);
  EXPECT_EQ(s.max_cost, 252);
  EXPECT_NEAR(s.cost, 0.5 * 1 + 2 + 3 + 0.5 * 1, 1e-12);
  m.set_cost(3, 0, 253);
  EXPECT_TRUE(segment_cost(m, {0.5, 0.5}, {3.5, 0.5}, model).blocked);
  EXPECT_TRUE(segment_cost(m, {0.5, 0.5}, {4.5, 0.5}, model).blocked);  // off the map
}

TEST(SegmentCost, ExactCornerSkipsSideCellsUnlessBlocked) {
  Costmap2D m(2, 2, 1.0, 0.0, 0.0);
  m.set_cost(1, 0, 200);
  const CostModel model;
  const auto s = segment_cost(m, {0.5, 0.5}, {1.5, 1.5}, model);
  EXPECT_EQ(s.max_cost, 0);
  EXPECT_NEAR(s.cost, std::sqrt(2.0), 1e-12);
  m.set_cost(1, 0, 254);
  EXPECT_TRUE(segment_cost(m, {0.5, 0.5}, {1.5, 1.5}, model).blocked);
  // A segment clipping a cell's corner region charges it.
  EXPECT_TRUE(segment_cost(m, {0.5, 0.3}, {1.5, 1.2}, model).blocked);
}

// The table the smoother and OMPL use gives the model's results to the bit, unknown cells
// included both ways (allow_unknown false: blocked; true: costs like 252).
TEST(SegmentCost, TableEqualsModelToTheBit) {
  std::mt19937 rng(5);
  Costmap2D m(40, 30, 0.05, -1.0, -0.75);
  std::uniform_int_distribution<int> cost(0, 255);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) m.set_cost(x, y, static_cast<std::uint8_t>(cost(rng) < 200 ? cost(rng) % 120 : cost(rng)));
  std::uniform_real_distribution<double> ux(-1.1, 1.1), uy(-0.85, 0.85);
  int blocked = 0;
  for (const bool unknown_ok : {false, true}) {
    const CostModel model{1.0, 4.032, unknown_ok};
    const CostTable table(model);
    for (int k = 0; k < 2000; ++k) {
      const geometry::Vec2 a{ux(rng), uy(rng)}, b{ux(rng), uy(rng)};
      const SegmentCost sm = segment_cost(m, a, b, model), st = segment_cost(m, a, b, table);
      ASSERT_EQ(sm.blocked, st.blocked) << k;
      ASSERT_EQ(sm.max_cost, st.max_cost) << k;
      ASSERT_EQ(sm.cost, st.cost) << k;  // exact, not near
      blocked += sm.blocked;
    }
  }
  EXPECT_GT(blocked, 100);
  EXPECT_LT(blocked, 3900);
}

TEST(PathSmoother, StraightensAFreeSpaceGridPath) {
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  AStarPlanner a;
  const auto r = a.plan(m, {0.5, 0.5, 0}, {9.5, 3.5, 1.0});
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.path.length(), 6 + 3 * std::sqrt(2.0), 1e-9);
  const auto s = smooth_path(m, r.path, a.params().cost);
  EXPECT_NEAR(s.length(), std::hypot(9.0, 3.0), 1e-9);
  EXPECT_EQ(s.size(), 11u);  // resampled at 1 cell: ceil(9.49) = 10 segments
  EXPECT_DOUBLE_EQ(s.poses.front().x, 0.5);
  EXPECT_DOUBLE_EQ(s.poses.back().yaw, 1.0);
  EXPECT_NEAR(s.poses[4].yaw, std::atan2(3.0, 9.0), 1e-12);
}

void expect_not_worse(const Costmap2D& m, const Path& in, const Path& out, const CostModel& model,
                      const std::string& what) {
  const auto a = path_cost(m, in, model), b = path_cost(m, out, model);
  EXPECT_FALSE(b.blocked) << what;
  EXPECT_LE(b.max_cost, a.max_cost) << what;
  EXPECT_LE(b.cost, a.cost + 1e-9) << what;
  EXPECT_EQ(out.poses.front().position(), in.poses.front().position()) << what;
  EXPECT_EQ(out.poses.back(), in.poses.back()) << what;
}

TEST(PathSmoother, NeverRaisesCostOnRandomInflatedMaps) {
  int planned = 0;
  for (unsigned seed = 1; seed <= 25; ++seed) {
    std::mt19937_64 rng(seed);
    Costmap2D m(60, 40, 0.05, 0.0, 0.0);
    std::uniform_int_distribution<int> px(0, 59), py(0, 39);
    for (int k = 0; k < 12; ++k) m.set_cost(px(rng), py(rng), 254);
    test::inflate(m);
    test::blob(m, 1.5, 1.0, 0.25, 200.0);
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) m.set_cost(x, y, 0), m.set_cost(59 - x, 39 - y, 0);
    AStarPlanner a;
    const auto r = a.plan(m, {0.05, 0.05, 0}, {2.95, 1.95, 0});
    if (!r.ok) continue;
    ++planned;
    const auto s = smooth_path(m, r.path, a.params().cost);
    expect_not_worse(m, r.path, s, a.params().cost, "seed " + std::to_string(seed));
    EXPECT_LT(path_cost(m, s, a.params().cost).cost, r.cost + 1e-9);
  }
  EXPECT_GE(planned, 15);  // 19 of 25 seeds leave a path
}

TEST(PathSmoother, KeepsOffThePersonZoneCore) {
  Costmap2D m(40, 30, 0.1, 0.0, 0.0);
  test::blob(m, 2.0, 1.5, 0.3, 250.0);
  AStarPlanner a;
  const auto r = a.plan(m, {0.25, 1.55, 0}, {3.75, 1.55, 0});
  ASSERT_TRUE(r.ok);
  const auto s = smooth_path(m, r.path, a.params().cost);
  expect_not_worse(m, r.path, s, a.params().cost, "zone");
  EXPECT_LT(s.size(), r.path.size() + 20);
}

}  // namespace
}  // namespace proxnav::navigation
