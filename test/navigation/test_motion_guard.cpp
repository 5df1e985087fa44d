// MotionGuard: exact wall clearance against lethal cell squares, stopping arcs into walls and into
// keep-out discs, letting the robot turn and move away, and evading a person who walks into it.
#include <gtest/gtest.h>

#include <vector>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/navigation/motion_guard.hpp"

namespace proxnav::navigation {
namespace {

// 40 x 20 cells of 0.05 m from (0, 0); a wall of lethal cells in column 10 (x in [0.50, 0.55)).
costmap::Costmap2D wall_map() {
  costmap::Costmap2D m(40, 20, 0.05, 0.0, 0.0, costmap::kFreeSpace);
  for (int y = 0; y < 20; ++y) m.set_cost(10, y, costmap::kLethalObstacle);
  return m;
}

TEST(MotionGuard, WallClearanceIsExactToTheCellSquare) {
  const auto m = wall_map();
  EXPECT_NEAR(MotionGuard::wall_clearance(m, {0.275, 0.525}, 0.22), 0.005, 1e-12);
  EXPECT_NEAR(MotionGuard::wall_clearance(m, {0.23, 0.525}, 0.22), 0.05, 1e-12);
  // Beyond radius + one cell nothing is searched.
  EXPECT_EQ(MotionGuard::wall_clearance(m, {1.5, 0.5}, 0.22), std::numeric_limits<double>::infinity());
}

TEST(MotionGuard, StopsAnArcIntoAWallButLetsTheRobotTurnAndLeave) {
  const auto m = wall_map();
  MotionGuard g;
  // 5 mm from touching, 3 cm of travel in the 0.1 s horizon: stop, keep the turn rate.
  auto r = g.filter({0.275, 0.525, 0.0}, {0.3, 0.4}, &m, {});
  EXPECT_EQ(r.action, GuardAction::kStop);
  EXPECT_EQ(r.twist.v, 0.0);
  EXPECT_EQ(r.twist.w, 0.4);
  EXPECT_NE(r.why.find("wall"), std::string::npos);
  // Facing away, or turning in place: passes unchanged.
  r = g.filter({0.275, 0.525, 3.14159}, {0.3, 0.0}, &m, {});
  EXPECT_EQ(r.action, GuardAction::kPass);
  EXPECT_EQ(r.twist.v, 0.3);
  EXPECT_EQ(g.filter({0.275, 0.525, 0.0}, {0.0, 1.0}, &m, {}).action, GuardAction::kPass);
  // Already touching (clearance -0.01 m): moving further in is stopped, backing out passes.
  EXPECT_EQ(g.filter({0.29, 0.525, 0.0}, {0.1, 0.0}, &m, {}).action, GuardAction::kStop);
  EXPECT_EQ(g.filter({0.29, 0.525, 0.0}, {-0.1, 0.0}, &m, {}).action, GuardAction::kPass);
}

TEST(MotionGuard, KeepOutDiscsStopMotionTowardsTheCentreOnly) {
  MotionGuard g;
  const std::vector<KeepOut> k{{"p1", {1.0, 0.0}, 0.62}};
  // 1 cm outside the disc, 3 cm of travel towards it (checked every 1 cm): stop.
  auto r = g.filter({0.37, 0.0, 0.0}, {0.3, 0.0}, nullptr, k);
  EXPECT_EQ(r.action, GuardAction::kStop);
  EXPECT_EQ(r.why, "stopped: would enter p1's keep-out (0.610 < 0.620 m)");
  // Slow enough to stay outside within the horizon: passes.
  EXPECT_EQ(g.filter({0.37, 0.0, 0.0}, {0.05, 0.0}, nullptr, k).action, GuardAction::kPass);
  // Inside (a person came closer) and moving away: passes; moving in: stopped.
  EXPECT_EQ(g.filter({0.5, 0.0, 3.14159}, {0.3, 0.0}, nullptr, k).action, GuardAction::kPass);
  EXPECT_EQ(g.filter({0.5, 0.0, 0.0}, {0.3, 0.0}, nullptr, k).action, GuardAction::kStop);
}

TEST(MotionGuard, BacksOffFromAPersonWalkingIntoIt) {
  MotionGuard g;
  const geometry::Pose2D robot{0.5, 0.0, 0.0};
  // p1 ahead, 8 cm outside the keep-out: nothing to do (first sighting, and outside the margin).
  EXPECT_EQ(g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p1", {1.2, 0.0}, 0.62}}).action,
            GuardAction::kPass);
  // p1 walks 5 cm closer: within the 5 cm margin and closing by its own motion -> back off.
  auto r = g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p1", {1.15, 0.0}, 0.62}});
  EXPECT_EQ(r.action, GuardAction::kEvade);
  EXPECT_EQ(r.twist.v, -0.3);
  EXPECT_EQ(r.twist.w, 0.0);
  EXPECT_EQ(r.why, "evading: p1 came within 0.030 m of its keep-out");
  // Behind the robot: drive on instead.
  g.reset();
  g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p2", {-0.2, 0.0}, 0.62}});
  r = g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p2", {-0.15, 0.0}, 0.62}});
  EXPECT_EQ(r.action, GuardAction::kEvade);
  EXPECT_EQ(r.twist.v, 0.3);
  // Beside the robot (90 degrees off its axis) moving along it would not open the gap: no evasion.
  g.reset();
  g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p3", {0.5, 0.70}, 0.62}});
  EXPECT_EQ(g.filter(robot, {}, nullptr, std::vector<KeepOut>{{"p3", {0.5, 0.65}, 0.62}}).action,
            GuardAction::kPass);
  // The robot approaching a standing person is not an evasion case (the arc check handles it).
  g.reset();
  g.filter({0.4, 0.0, 0.0}, {}, nullptr, std::vector<KeepOut>{{"p4", {1.05, 0.0}, 0.62}});
  EXPECT_EQ(g.filter({0.41, 0.0, 0.0}, {}, nullptr, std::vector<KeepOut>{{"p4", {1.05, 0.0}, 0.62}}).action,
            GuardAction::kPass);
}

TEST(MotionGuard, EvasionNeverDrivesIntoAWall) {
  // A wall right behind the robot: backing off would touch it, so the robot does not evade (it
  // stands; the arc check still stops any move into the person).
  const auto m = wall_map();
  MotionGuard g;
  const geometry::Pose2D robot{0.78, 0.525, 0.0};  // 0.01 m clearance to the wall behind (x < 0.55)
  g.filter(robot, {}, &m, std::vector<KeepOut>{{"p1", {1.48, 0.525}, 0.62}});
  const std::vector<KeepOut> k{{"p1", {1.43, 0.525}, 0.62}};
  auto r = g.filter(robot, {}, &m, k);
  EXPECT_EQ(r.action, GuardAction::kPass);
  EXPECT_EQ(r.twist.v, 0.0);
  r = g.filter(robot, {0.4, 0.0}, &m, k);  // 4 cm towards a person 3 cm outside: stopped
  EXPECT_EQ(r.action, GuardAction::kStop);
}

// The check the mission runner makes on the twist the robot can reach this tick (and on its
// braking after it): stateless, over the horizon it is given.
TEST(MotionGuard, ArcConflictChecksAGivenTwistOverAGivenHorizon) {
  const MotionGuard g;
  const std::vector<KeepOut> p1{{"p1", {0.0, 0.0}, 0.62}};
  // 0.1 mm outside the ring, heading 80 degrees off the direction to the person: at 0.08 m/s for
  // one tick the centre moves 4 mm, 0.7 mm of it towards her, and ends at 0.61942 m.
  const geometry::Pose2D at{0.6201, 0.0, 1.7453};
  const std::string why = g.arc_conflict(at, {0.08, 0.0}, 0.05, nullptr, p1);
  EXPECT_EQ(why.rfind("stopped: would enter p1's keep-out", 0), 0u) << why;
  // The same heading turning hard away (w = -10 rad/s): the arc ends outside, at 0.62041 m.
  EXPECT_EQ(g.arc_conflict(at, {0.08, -10.0}, 0.05, nullptr, p1), "");
  // Straight away, or not moving at all: nothing to report.
  EXPECT_EQ(g.arc_conflict({0.6201, 0.0, 0.0}, {0.3, 0.0}, 0.05, nullptr, p1), "");
  EXPECT_EQ(g.arc_conflict(at, {0.0, 1.0}, 0.05, nullptr, p1), "");
  // A wall cell within reach of the body is reported too.
  const auto m = wall_map();
  EXPECT_NE(g.arc_conflict({0.26, 0.5, 0.0}, {0.3, 0.0}, 0.1, &m, {}), "");
}

TEST(MotionGuard, DisabledPassesEverything) {
  MotionGuardParams p;
  p.enabled = false;
  MotionGuard g(p);
  const auto m = wall_map();
  const auto r = g.filter({0.29, 0.525, 0.0}, {0.3, 0.0}, &m, std::vector<KeepOut>{{"p", {0.6, 0.525}, 0.62}});
  EXPECT_EQ(r.action, GuardAction::kPass);
  EXPECT_EQ(r.twist.v, 0.3);
}

}  // namespace
}  // namespace proxnav::navigation
