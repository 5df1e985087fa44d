#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <queue>
#include <random>
#include <vector>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/astar_planner.hpp"
#include "proxnav/navigation/planner_factory.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;
using geometry::Pose2D;

/// Brute-force Dijkstra with A*'s moves (8-connected, no corner cutting); `edge(diagonal, c)`
/// prices a move into a cell of cost c. Empty when the goal is unreachable.
template <class T, class Edge>
std::optional<T> dijkstra_with(const Costmap2D& m, const CostModel& model, int sx, int sy, int gx,
                               int gy, Edge edge) {
  const int nx = m.size_x(), ny = m.size_y();
  std::vector<std::optional<T>> d(nx * ny);
  using Item = std::pair<T, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  d[sy * nx + sx] = T{0};
  q.push({T{0}, sy * nx + sx});
  auto ok = [&](int x, int y) { return m.contains(x, y) && model.traversable(m.cost(x, y)); };
  while (!q.empty()) {
    auto [dist, i] = q.top();
    q.pop();
    if (dist > *d[i]) continue;
    const int x = i % nx, y = i / nx;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((!dx && !dy) || !ok(x + dx, y + dy)) continue;
        if (dx && dy && (!ok(x + dx, y) || !ok(x, y + dy))) continue;
        const T nd = dist + edge(dx && dy, m.cost(x + dx, y + dy));
        const int j = (y + dy) * nx + x + dx;
        if (!d[j] || nd < *d[j]) {
          d[j] = nd;
          q.push({nd, j});
        }
      }
  }
  return d[gy * nx + gx];
}

/// The exact optimum of A*'s cost model (edge = step length * per_metre); -1 = unreachable.
double dijkstra(const Costmap2D& m, const CostModel& model, int sx, int sy, int gx, int gy) {
  return dijkstra_with<double>(m, model, sx, sy, gx, gy, [&](bool diagonal, std::uint8_t c) {
           return (diagonal ? std::sqrt(2.0) : 1.0) * m.resolution() * model.per_metre(c);
         }).value_or(-1.0);
}

/// A*'s integer edge: llround(units per free step * step / resolution * per_metre / neutral),
/// written as the planner documents it; -1 = blocked.
std::int64_t edge_units(const Costmap2D& m, const CostModel& model, bool diagonal, std::uint8_t c) {
  if (!model.traversable(c)) return -1;
  const double units_per_cost_m = AStarPlanner::kUnitsPerStep / (m.resolution() * model.neutral_cost);
  return std::llround((diagonal ? std::sqrt(2.0) : 1.0) * m.resolution() * model.per_metre(c) * units_per_cost_m);
}

/// The optimum on those integer edges; -1 = unreachable.
std::int64_t dijkstra_units(const Costmap2D& m, const CostModel& model, int sx, int sy, int gx, int gy) {
  return dijkstra_with<std::int64_t>(m, model, sx, sy, gx, gy, [&](bool diagonal, std::uint8_t c) {
           return edge_units(m, model, diagonal, c);
         }).value_or(-1);
}

/// The integer cost of a path through cell centres.
std::int64_t path_units(const Costmap2D& m, const CostModel& model, const Path& p) {
  std::int64_t sum = 0;
  for (std::size_t i = 1; i < p.poses.size(); ++i) {
    const auto a = m.world_to_map(p.poses[i - 1].x, p.poses[i - 1].y);
    const auto b = m.world_to_map(p.poses[i].x, p.poses[i].y);
    sum += edge_units(m, model, a->x != b->x && a->y != b->y, m.cost(b->x, b->y));
  }
  return sum;
}

Pose2D centre(const Costmap2D& m, int x, int y) {
  const auto w = m.map_to_world(x, y);
  return {w.x(), w.y(), 0.0};
}

TEST(AStarPlanner, StraightLineOnFreeGrid) {
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  AStarPlanner a;
  const auto r = a.plan(m, {0.5, 0.5, 0.0}, {9.5, 0.5, 0.3});
  ASSERT_TRUE(r.ok) << r.text;
  EXPECT_DOUBLE_EQ(r.cost, 9.0);
  ASSERT_EQ(r.path.size(), 10u);
  EXPECT_DOUBLE_EQ(r.path.length(), 9.0);
  EXPECT_DOUBLE_EQ(r.path.poses.back().yaw, 0.3);  // goal yaw kept
  EXPECT_DOUBLE_EQ(r.path.poses[3].yaw, 0.0);      // travel direction
}

TEST(AStarPlanner, DiagonalCostIsOctile) {
  Costmap2D m(10, 10, 0.5, 0.0, 0.0);
  AStarPlanner a;
  const auto r = a.plan(m, centre(m, 0, 0), centre(m, 9, 3));
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.cost, 0.5 * (6 + 3 * std::sqrt(2.0)), 1e-12);
}

TEST(AStarPlanner, GradedCostFollowsTheModel) {
  // One row, every cell cost 126: Smac weights: per metre 1 + 2 * 126/252 = 2.
  Costmap2D m(5, 1, 1.0, 0.0, 0.0, 126);
  AStarPlanner a(AStarParams{CostModel{1.0, 2.0, false}, 0});
  const auto r = a.plan(m, centre(m, 0, 0), centre(m, 4, 0));
  ASSERT_TRUE(r.ok);
  EXPECT_DOUBLE_EQ(r.cost, 8.0);
  // The default is NavFn's weighting normalised to free space: 1 + 0.016 * 126 = 3.016 per metre.
  EXPECT_NEAR(AStarPlanner().plan(m, centre(m, 0, 0), centre(m, 4, 0)).cost, 4 * 3.016, 1e-9);
  AStarPlanner b(AStarParams{CostModel{50.0, 0.8, false}, 0});  // NavFn-like weights
  EXPECT_NEAR(b.plan(m, centre(m, 0, 0), centre(m, 4, 0)).cost, 4 * (50.0 + 0.8 * 0.5), 1e-9);
}

/// 14 x 11 cells: 18 % lethal, 6 % inscribed, 26 % graded, the rest free; corners (0, 0) and
/// (13, 10) free.
Costmap2D random_grid(unsigned seed) {
  std::mt19937_64 rng(seed);
  Costmap2D m(14, 11, 0.25, -1.0, 2.0);
  std::uniform_int_distribution<int> pick(0, 99), graded(1, 252);
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      const int p = pick(rng);
      m.set_cost(x, y, p < 18 ? 254 : p < 24 ? 253 : p < 50 ? graded(rng) : 0);
    }
  m.set_cost(0, 0, 0);
  m.set_cost(13, 10, 0);
  return m;
}

TEST(AStarPlanner, MatchesDijkstraOnRandomGrids) {
  const CostModel model;
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Costmap2D m = random_grid(seed);
    AStarPlanner a;
    const auto r = a.plan(m, centre(m, 0, 0), centre(m, 13, 10));
    const double ref = dijkstra(m, model, 0, 0, 13, 10);
    if (ref < 0) {
      EXPECT_FALSE(r.ok) << "seed " << seed;
      EXPECT_EQ(r.reason, PlanFailure::kNoPath) << "seed " << seed;
      continue;
    }
    ASSERT_TRUE(r.ok) << "seed " << seed << "\n" << testing::ascii(m);
    // Optimal on the integer edges it searches ...
    EXPECT_EQ(path_units(m, model, r.path), dijkstra_units(m, model, 0, 0, 13, 10)) << "seed " << seed;
    // ... so within the rounding of the exact optimum: each edge is >= 100 units and off by at
    // most half a unit, i.e. 0.5 % either way.
    EXPECT_GE(r.cost, ref - 1e-9) << "seed " << seed;
    EXPECT_LE(r.cost, ref * 1.005 / 0.995) << "seed " << seed;
    worst = std::max(worst, r.cost / ref - 1.0);
    for (const auto& p : r.path.poses) {
      const auto c = m.cost_at(p.x, p.y);
      ASSERT_TRUE(c);
      EXPECT_LT(*c, 253) << "seed " << seed << " pose " << p.x << "," << p.y;
    }
    EXPECT_FALSE(path_cost(m, r.path, model).blocked) << "seed " << seed;
  }
  EXPECT_LT(worst, 1e-9);  // on these 40 grids the rounded search finds the exact optimum
}

TEST(AStarPlanner, ReusesBuffersAcrossCallsAndMaps) {
  Costmap2D m1(10, 10, 1.0, 0.0, 0.0), m2(20, 5, 1.0, 0.0, 0.0);
  AStarPlanner a;
  EXPECT_DOUBLE_EQ(a.plan(m1, centre(m1, 0, 0), centre(m1, 5, 0)).cost, 5.0);
  EXPECT_DOUBLE_EQ(a.plan(m1, centre(m1, 0, 0), centre(m1, 5, 0)).cost, 5.0);
  EXPECT_DOUBLE_EQ(a.plan(m2, centre(m2, 0, 0), centre(m2, 19, 0)).cost, 19.0);
}

TEST(AStarPlanner, FailureReasons) {
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  m.set_cost(0, 0, costmap::kLethalObstacle);
  m.set_cost(9, 9, costmap::kLethalObstacle);
  m.set_cost(9, 8, costmap::kInscribedInflatedObstacle);
  m.set_cost(5, 5, costmap::kNoInformation);
  AStarPlanner a;
  EXPECT_EQ(a.plan(m, {0.5, 0.5, 0}, {5.5, 0.5, 0}).reason, PlanFailure::kStartBlocked);
  EXPECT_EQ(a.plan(m, {1.5, 0.5, 0}, {9.5, 9.5, 0}).reason, PlanFailure::kGoalBlocked);
  EXPECT_EQ(a.plan(m, {1.5, 0.5, 0}, {9.5, 8.5, 0}).reason, PlanFailure::kGoalBlocked);
  EXPECT_EQ(a.plan(m, {1.5, 0.5, 0}, {5.5, 5.5, 0}).reason, PlanFailure::kGoalBlocked);
  EXPECT_EQ(a.plan(m, {1.5, 0.5, 0}, {10.5, 0.5, 0}).reason, PlanFailure::kGoalOffMap);
  EXPECT_EQ(a.plan(m, {-0.5, 0.5, 0}, {1.5, 0.5, 0}).reason, PlanFailure::kStartOffMap);
  // An inscribed start is allowed (the robot escapes from it).
  m.set_cost(2, 2, costmap::kInscribedInflatedObstacle);
  EXPECT_TRUE(a.plan(m, {2.5, 2.5, 0}, {4.5, 2.5, 0}).ok);
  // A full wall: no path.
  test::wall(m, 0, 6, 9, 6);
  const auto r = a.plan(m, {1.5, 0.5, 0}, {1.5, 9.5, 0});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, PlanFailure::kNoPath);
  EXPECT_EQ(r.text, "no path from start to goal");
  // An iteration budget too small: timeout.
  AStarPlanner small(AStarParams{CostModel{}, 3});
  EXPECT_EQ(small.plan(m, {1.5, 0.5, 0}, {8.5, 4.5, 0}).reason, PlanFailure::kTimeout);
}

TEST(AStarPlanner, AfterANoPathTheNextCallAnswersFromTheRegionLabelling) {
  // A wall across row 6 with a one-cell door at x = 4; start below, goal above.
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  test::wall(m, 0, 6, 9, 6);
  m.set_cost(3, 6, costmap::kFreeSpace);  // door open
  AStarPlanner a;
  const Pose2D start{1.5, 0.5, 0}, goal{1.5, 9.5, 0};
  const auto open = a.plan(m, start, goal);
  ASSERT_TRUE(open.ok);
  m.set_cost(3, 6, costmap::kLethalObstacle);  // door shut
  const auto full = a.plan(m, start, goal);
  EXPECT_EQ(full.reason, PlanFailure::kNoPath);
  EXPECT_FALSE(a.last_answered_before_search());
  EXPECT_EQ(a.last_expansions(), 60);  // the whole region below the wall: rows 0-5
  const auto labelled = a.plan(m, start, goal);
  EXPECT_TRUE(a.last_answered_before_search());
  EXPECT_EQ(labelled.reason, PlanFailure::kNoPath);
  EXPECT_EQ(labelled.text, full.text);
  EXPECT_EQ(a.last_expansions(), 60);
  // A cell made inscribed inside the region shrinks it; still answered by the labelling.
  m.set_cost(9, 0, costmap::kInscribedInflatedObstacle);
  EXPECT_EQ(a.plan(m, start, goal).reason, PlanFailure::kNoPath);
  EXPECT_EQ(a.last_expansions(), 59);
  // Door open again: the goal is in the region, the search runs and gives a fresh planner's path.
  m.set_cost(3, 6, costmap::kFreeSpace);
  m.set_cost(9, 0, costmap::kFreeSpace);
  const auto again = a.plan(m, start, goal);
  EXPECT_FALSE(a.last_answered_before_search());
  ASSERT_TRUE(again.ok);
  EXPECT_DOUBLE_EQ(again.cost, open.cost);
  ASSERT_EQ(again.path.poses.size(), open.path.poses.size());
  for (std::size_t i = 0; i < open.path.poses.size(); ++i) {
    EXPECT_DOUBLE_EQ(again.path.poses[i].x, open.path.poses[i].x);
    EXPECT_DOUBLE_EQ(again.path.poses[i].y, open.path.poses[i].y);
  }
}

// A search without a path stops at the region check, after 1/128 of the map's cells, with the
// answer of the exhausted search: 600 x 400 cells, a wall across row 300, the start's region is
// the 180 000 cells below it. The next call answers from the labelling alone; with a door the
// search runs as usual; an expansion limit below the region still gives a timeout.
TEST(AStarPlanner, TheRegionCheckStopsASearchWithoutAPath) {
  Costmap2D big(600, 400, 0.05, 0.0, 0.0);
  test::wall(big, 0, 300, 599, 300);
  const Pose2D start{1.0, 1.0, 0}, goal{1.0, 19.0, 0};
  EXPECT_EQ(AStarPlanner::region_check_after(600 * 400), 1875);
  AStarPlanner a;
  for (int round = 0; round < 2; ++round) {
    const auto r = a.plan(big, start, goal);
    EXPECT_EQ(r.reason, PlanFailure::kNoPath);
    EXPECT_EQ(r.text, "no path from start to goal");
    EXPECT_EQ(a.last_expansions(), 600 * 300);
    EXPECT_EQ(a.last_searched(), 1875);
    EXPECT_FALSE(a.last_answered_before_search());
    EXPECT_EQ(a.plan(big, start, goal).reason, PlanFailure::kNoPath);  // labelled first
    EXPECT_TRUE(a.last_answered_before_search());
    EXPECT_EQ(a.last_expansions(), 600 * 300);
    EXPECT_EQ(a.last_searched(), 0);
    big.set_cost(10, 300, costmap::kFreeSpace);  // a door
    const auto open = a.plan(big, start, goal);
    ASSERT_TRUE(open.ok);
    EXPECT_FALSE(a.last_answered_before_search());
    EXPECT_EQ(open.path.poses.size(), 361u);  // 360 steps: 20 diagonal, 340 straight
    const auto again = a.plan(big, start, goal);  // the goal reachable: checked at 1 875, searched on
    ASSERT_TRUE(again.ok);
    EXPECT_EQ(again.cost, open.cost);
    EXPECT_EQ(a.last_searched(), a.last_expansions());
    EXPECT_GT(a.last_expansions(), 1875);
    big.set_cost(10, 300, costmap::kLethalObstacle);
  }
  // An expansion limit below the region: the exhausted search would have timed out first, so
  // the check lets the search run into the limit.
  AStarPlanner limited(AStarParams{CostModel{}, 100000});
  EXPECT_EQ(limited.plan(big, start, goal).reason, PlanFailure::kTimeout);
  EXPECT_EQ(limited.last_expansions(), 100000);
  EXPECT_EQ(limited.last_searched(), 100000);
}

// An inscribed start (the robot escapes from it) walled in with its neighbours: the region is
// the start and its traversable 4-neighbours' regions, as the exhausted search expands them.
TEST(AStarPlanner, TheRegionOfAnInscribedStartIsItselfAndItsNeighbours) {
  Costmap2D m(20, 20, 1.0, 0.0, 0.0);
  test::wall(m, 0, 10, 19, 10);                              // the goal's side is rows 11-19
  m.set_cost(5, 5, costmap::kInscribedInflatedObstacle);    // the start
  test::wall(m, 5, 0, 5, 4);                                // a wall splits rows 0-9 under it ...
  test::wall(m, 5, 6, 5, 9);                                // ... broken only by the start
  m.set_cost(6, 5, costmap::kInscribedInflatedObstacle);    // the east side through (6, 5) is shut
  m.set_cost(5, 4, costmap::kInscribedInflatedObstacle);
  AStarPlanner a(AStarParams{CostModel{}, 0});
  const auto r = a.plan(m, centre(m, 5, 5), centre(m, 5, 15));
  EXPECT_EQ(r.reason, PlanFailure::kNoPath);
  // The start's only open neighbour is (4, 5): the start and the west side's 5 x 10 cells.
  EXPECT_EQ(a.last_expansions(), 51);
  EXPECT_EQ(a.last_searched(), AStarPlanner::region_check_after(400));  // 3
}

TEST(AStarPlanner, TheRegionCheckDefersToTheExpansionLimit) {
  // With a budget smaller than the region, a full search stops with a timeout: so must the call
  // after a no-path failure.
  Costmap2D m(10, 10, 1.0, 0.0, 0.0);
  test::wall(m, 0, 6, 9, 6);
  AStarPlanner a(AStarParams{CostModel{}, 59});
  EXPECT_EQ(a.plan(m, {1.5, 0.5, 0}, {1.5, 9.5, 0}).reason, PlanFailure::kTimeout);
  AStarPlanner b(AStarParams{CostModel{}, 60});
  EXPECT_EQ(b.plan(m, {1.5, 0.5, 0}, {1.5, 9.5, 0}).reason, PlanFailure::kNoPath);
  EXPECT_EQ(b.plan(m, {1.5, 0.5, 0}, {1.5, 9.5, 0}).reason, PlanFailure::kNoPath);
  EXPECT_TRUE(b.last_answered_before_search());
  m.set_cost(9, 0, costmap::kFreeSpace);
  AStarPlanner c(AStarParams{CostModel{}, 30});
  Costmap2D small_region = m;
  test::wall(small_region, 0, 3, 9, 3);  // region rows 0-2: 30 cells
  EXPECT_EQ(c.plan(small_region, {1.5, 0.5, 0}, {1.5, 9.5, 0}).reason, PlanFailure::kNoPath);
  EXPECT_EQ(c.last_expansions(), 30);
  EXPECT_EQ(c.plan(m, {1.5, 0.5, 0}, {1.5, 9.5, 0}).reason, PlanFailure::kTimeout);  // 60 > 30
  EXPECT_FALSE(c.last_answered_before_search());
}

TEST(AStarPlanner, EqualCostTiesResolveLastQueuedFirst) {
  // On a free grid many shortest paths exist (the diagonal step can come first, second or last).
  // From (0, 0) the east and north-east neighbours tie at f = 341 units; the one queued last
  // (north-east, neighbour 4 after east, 0) leaves first, and from (1, 1) the straight run east
  // keeps f = 341: the diagonal comes first.
  Costmap2D m(6, 4, 1.0, 0.0, 0.0);
  AStarPlanner a;
  const auto r = a.plan(m, centre(m, 0, 0), centre(m, 3, 1));
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.cost, 2.0 + std::sqrt(2.0), 1e-12);
  std::vector<std::pair<double, double>> cells;
  for (const auto& p : r.path.poses) cells.emplace_back(p.x, p.y);
  const std::vector<std::pair<double, double>> expected{{0.5, 0.5}, {1.5, 1.5}, {2.5, 1.5}, {3.5, 1.5}};
  EXPECT_EQ(cells, expected);
}

TEST(AStarPlanner, DiagonalMovesDoNotCutCorners) {
  // Two lethal cells touching at a corner: the diagonal between them is closed.
  Costmap2D m(3, 3, 1.0, 0.0, 0.0);
  m.set_cost(1, 0, 254);
  m.set_cost(0, 1, 254);
  AStarPlanner a;
  EXPECT_EQ(a.plan(m, centre(m, 0, 0), centre(m, 2, 2)).reason, PlanFailure::kNoPath);
  m.set_cost(0, 1, 0);
  const auto r = a.plan(m, centre(m, 0, 0), centre(m, 2, 2));
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.cost, 2.0 + std::sqrt(2.0), 1e-12);  // up, diagonal, right
}

TEST(AStarPlanner, UnknownIsConfigurable) {
  Costmap2D m(5, 3, 1.0, 0.0, 0.0);
  test::wall(m, 2, 0, 2, 2);
  m.set_cost(2, 1, costmap::kNoInformation);
  AStarPlanner closed;
  EXPECT_EQ(closed.plan(m, centre(m, 0, 1), centre(m, 4, 1)).reason, PlanFailure::kNoPath);
  AStarPlanner open(AStarParams{CostModel{1.0, 2.0, true}, 0});
  const auto r = open.plan(m, centre(m, 0, 1), centre(m, 4, 1));
  ASSERT_TRUE(r.ok);
  EXPECT_DOUBLE_EQ(r.cost, 3.0 + 3.0);  // three free cells + one unknown priced as 252 (x3)
}

// A person zone (Gaussian of graded costs) on the straight line between start and goal.
TEST(AStarPlanner, GoesAroundAPersonZoneWhenTheDetourIsCheap) {
  Costmap2D m(40, 30, 0.1, 0.0, 0.0);
  test::blob(m, 2.0, 1.5, 0.3, 250.0);
  AStarPlanner a;
  const auto r = a.plan(m, {0.25, 1.55, 0}, {3.75, 1.55, 0});
  ASSERT_TRUE(r.ok);
  double closest = 1e9;
  for (const auto& p : r.path.poses) closest = std::min(closest, std::hypot(p.x - 2.0, p.y - 1.5));
  EXPECT_GT(closest, 0.55);  // well outside the 1-sigma core
  EXPECT_LT(path_cost(m, r.path, a.params().cost).max_cost, 40);
}

TEST(AStarPlanner, CrossesTheFringeWhenTheDetourIsBlocked) {
  // Corridor y in [0.7, 1.3] m between walls; the zone sits off-centre at y = 1.15.
  Costmap2D m(40, 21, 0.1, 0.0, 0.0);
  test::wall(m, 0, 0, 39, 6);
  test::wall(m, 0, 14, 39, 20);
  test::blob(m, 2.0, 1.15, 0.4, 250.0);
  AStarPlanner a;
  const auto r = a.plan(m, {0.25, 1.05, 0}, {3.75, 1.05, 0});
  ASSERT_TRUE(r.ok);
  // At the zone's x the path runs along the lowest row of the corridor (y = 0.75).
  for (const auto& p : r.path.poses)
    if (std::abs(p.x - 2.05) < 1e-9) {
      EXPECT_NEAR(p.y, 0.75, 1e-9);
    }
  const auto pc = path_cost(m, r.path, a.params().cost);
  EXPECT_FALSE(pc.blocked);
  EXPECT_GT(pc.max_cost, 100);  // it had to cross graded cost
  EXPECT_LT(pc.max_cost, m.cost(20, 11));  // but not the zone's centre
}

TEST(PlannerFactory, CreatesByName) {
  PlannerParams p;
  EXPECT_EQ(make_planner(p)->name(), "astar");
  p.plugin = "ompl_rrtstar";
  EXPECT_EQ(make_planner(p)->name(), "ompl_rrtstar");
  p.plugin = "ompl_bitstar";
  EXPECT_EQ(make_planner(p)->name(), "ompl_bitstar");
  p.plugin = "dijkstra";
  EXPECT_EQ(make_planner(p), nullptr);
  EXPECT_EQ(planner_names().size(), 5u);
}

}  // namespace
}  // namespace proxnav::navigation
