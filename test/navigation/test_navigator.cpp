#include <gtest/gtest.h>

#include <cmath>

#include "nav_test_maps.hpp"
#include "proxnav/navigation/clearance_margin.hpp"
#include "proxnav/navigation/navigator.hpp"

namespace proxnav::navigation {
namespace {

using costmap::Costmap2D;
using geometry::Pose2D;
using geometry::Twist2D;

struct Run {
  NavCommand last;
  Pose2D pose;
  double time_s = 0.0;
  int ticks = 0;
};

/// Ticks the navigator at 20 Hz with an exact-arc unicycle until it stops running.
/// follow = false ignores the commands (a robot that does not move).
Run drive(Navigator& nav, const Costmap2D& map, Pose2D pose, double max_s = 120.0, bool follow = true,
          double t0 = 0.0) {
  Run r;
  Twist2D vel;
  const double dt = 0.05;
  for (int k = 0; k * dt <= max_s; ++k) {
    r.time_s = t0 + k * dt;
    r.last = nav.tick(r.time_s, pose, vel, map);
    ++r.ticks;
    if (r.last.status != NavStatus::kRunning) break;
    if (follow) {
      vel = r.last.twist;
      pose = test::integrate(pose, vel, dt);
    }
  }
  r.pose = pose;
  return r;
}

Costmap2D open_room() {
  Costmap2D m(100, 60, 0.05, 0.0, 0.0);  // 5 m x 3 m
  test::wall(m, 0, 0, 99, 0);
  test::wall(m, 0, 59, 99, 59);
  test::wall(m, 0, 0, 0, 59);
  test::wall(m, 99, 0, 99, 59);
  test::inflate(m);
  return m;
}

TEST(Navigator, ReachesAStraightGoalWithItsYaw) {
  const auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, geometry::kPi / 2});
  const auto r = drive(nav, m, {1.0, 1.5, 0.0});
  EXPECT_EQ(r.last.status, NavStatus::kSucceeded) << r.last.text;
  EXPECT_LE(geometry::distance(r.pose, nav.goal()), 0.1);
  EXPECT_LE(std::abs(geometry::angle_diff(r.pose.yaw, geometry::kPi / 2)), 0.2);
  EXPECT_GT(r.time_s, 10.0);   // 3 m at <= 0.3 m/s
  EXPECT_LT(r.time_s, 16.0);
  EXPECT_EQ(nav.tick(r.time_s + 1, r.pose, {}, m).status, NavStatus::kSucceeded);  // stays done
}

TEST(Navigator, RotatesFirstForAGoalBehind) {
  const auto m = open_room();
  Navigator nav;
  nav.set_goal({1.0, 1.5, geometry::kPi});
  Twist2D vel;
  const auto first = nav.tick(0.0, {3.5, 1.5, 0.0}, vel, m);
  EXPECT_EQ(first.status, NavStatus::kRunning);
  EXPECT_DOUBLE_EQ(first.twist.v, 0.0);
  EXPECT_NE(first.twist.w, 0.0);
  Navigator nav2;
  nav2.set_goal({1.0, 1.5, geometry::kPi});
  const auto r = drive(nav2, m, {3.5, 1.5, 0.0});
  EXPECT_EQ(r.last.status, NavStatus::kSucceeded) << r.last.text;
  EXPECT_LE(geometry::distance(r.pose, nav2.goal()), 0.1);
  EXPECT_LE(std::abs(geometry::angle_diff(r.pose.yaw, geometry::kPi)), 0.2);
}

TEST(Navigator, DrivesAroundACorner) {
  // A wall from the bottom up to y = 2 m at x = 2.5 m: the robot has to go around its top.
  Costmap2D m(100, 60, 0.05, 0.0, 0.0);
  test::wall(m, 49, 0, 51, 39);
  test::inflate(m);
  Navigator nav;
  nav.set_goal({4.0, 0.5, -geometry::kPi / 2});
  Pose2D pose{1.0, 0.5, 0.0};
  Twist2D vel;
  bool hit = false;
  NavCommand c;
  for (int k = 0; k < 2400; ++k) {
    c = nav.tick(k * 0.05, pose, vel, m);
    if (c.status != NavStatus::kRunning) break;
    vel = c.twist;
    pose = test::integrate(pose, vel, 0.05);
    const auto cost = m.cost_at(pose.x, pose.y);
    if (!cost || *cost >= costmap::kInscribedInflatedObstacle) hit = true;
  }
  EXPECT_EQ(c.status, NavStatus::kSucceeded) << c.text;
  EXPECT_FALSE(hit);
  EXPECT_LE(geometry::distance(pose, nav.goal()), 0.1);
  EXPECT_LE(std::abs(geometry::angle_diff(pose.yaw, -geometry::kPi / 2)), 0.2);
}

TEST(Navigator, DrivesWithTheOmplPlanner) {
  Costmap2D m(100, 60, 0.05, 0.0, 0.0);
  test::wall(m, 49, 0, 51, 39);
  test::inflate(m);
  NavigatorParams p;
  p.planner.plugin = "ompl_informed_rrtstar";
  p.planner.ompl.max_iterations = 800;
  p.planner.ompl.time_limit_s = 5.0;
  p.replan_period_s = 5.0;
  Navigator nav(p);
  EXPECT_EQ(nav.planner().name(), "ompl_informed_rrtstar");
  nav.set_goal({4.0, 0.5, 0.0});
  const auto r = drive(nav, m, {1.0, 0.5, 0.0});
  EXPECT_EQ(r.last.status, NavStatus::kSucceeded) << r.last.text;
  EXPECT_LE(geometry::distance(r.pose, nav.goal()), 0.1);
}

TEST(Navigator, FailsWithNoPath) {
  auto m = open_room();
  test::wall(m, 60, 0, 60, 59);  // splits the room
  NavigatorParams p;
  p.max_planning_failures = 1;
  Navigator nav(p);
  nav.set_goal({4.0, 1.5, 0.0});
  const auto c = nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m);
  EXPECT_EQ(c.status, NavStatus::kFailed);
  EXPECT_EQ(c.reason, FailureReason::kNoPath);
  EXPECT_EQ(c.text, "no_path: no path from start to goal");
  // With the default 3 attempts at the 1 Hz replan rate it fails at t = 2 s.
  Navigator patient;
  patient.set_goal({4.0, 1.5, 0.0});
  const auto r = drive(patient, m, {1.0, 1.5, 0.0});
  EXPECT_EQ(r.last.reason, FailureReason::kNoPath);
  EXPECT_NEAR(r.time_s, 2.0, 1e-9);
  EXPECT_EQ(patient.plan_count(), 3);
}

TEST(Navigator, FailsWithGoalBlocked) {
  const auto m = open_room();
  NavigatorParams p;
  p.max_planning_failures = 1;
  Navigator nav(p);
  nav.set_goal({0.02, 1.5, 0.0});  // in the wall
  const auto c = nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m);
  EXPECT_EQ(c.reason, FailureReason::kGoalBlocked);
}

TEST(Navigator, FailsStuckWhenCommandsAreIgnored) {
  const auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, 0.0});
  const auto r = drive(nav, m, {1.0, 1.5, 0.0}, 60.0, /*follow=*/false);
  EXPECT_EQ(r.last.status, NavStatus::kFailed);
  EXPECT_EQ(r.last.reason, FailureReason::kStuck);
  EXPECT_NEAR(r.time_s, 10.05, 1e-9);  // first tick past the 10 s movement allowance
  // Its parameters in short form (std::to_string wrote "0.500000 m in 10.000000 s", and 300
  // digits for a radius of 1e300).
  EXPECT_EQ(r.last.text, "moved less than 0.5 m in 10 s");
}

TEST(Navigator, FailsWithTimeout) {
  const auto m = open_room();
  NavigatorParams p;
  p.goal_timeout_s = 5.0;
  Navigator nav(p);
  nav.set_goal({4.0, 1.5, 0.0});
  const auto r = drive(nav, m, {1.0, 1.5, 0.0}, 60.0, true, 100.0);
  EXPECT_EQ(r.last.reason, FailureReason::kTimeout);
  EXPECT_NEAR(r.time_s, 105.0, 1e-6);
  EXPECT_GT(r.pose.x, 2.0);  // it was driving
}

TEST(Navigator, FailsOnReportedCollision) {
  const auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, 0.0});
  EXPECT_EQ(nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m).status, NavStatus::kRunning);
  nav.report_collision();
  const auto c = nav.tick(0.05, {1.0, 1.5, 0.0}, {}, m);
  EXPECT_EQ(c.status, NavStatus::kFailed);
  EXPECT_EQ(c.reason, FailureReason::kCollision);
  EXPECT_DOUBLE_EQ(c.twist.v, 0.0);
  EXPECT_EQ(to_string(c.reason), "collision");
}

TEST(Navigator, CancelStops) {
  const auto m = open_room();
  Navigator nav;
  EXPECT_EQ(nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m).status, NavStatus::kIdle);
  nav.set_goal({4.0, 1.5, 0.0});
  EXPECT_GT(nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m).twist.v, 0.0);
  nav.cancel();
  const auto c = nav.tick(0.05, {1.0, 1.5, 0.0}, {}, m);
  EXPECT_EQ(c.status, NavStatus::kCanceled);
  EXPECT_DOUBLE_EQ(c.twist.v, 0.0);
}

TEST(Navigator, GoalUpdateMidwayChangesThePath) {
  const auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, 0.0});
  const auto first = drive(nav, m, {1.0, 1.5, 0.0}, 3.0);
  ASSERT_EQ(first.last.status, NavStatus::kRunning);
  EXPECT_NEAR(nav.path().poses.back().x, 4.0, 1e-12);
  const int plans = nav.plan_count();
  nav.update_goal({2.0, 2.5, geometry::kPi});
  const auto c = nav.tick(first.time_s + 0.05, first.pose, first.last.twist, m);
  EXPECT_EQ(c.status, NavStatus::kRunning);
  EXPECT_EQ(nav.plan_count(), plans + 1);
  EXPECT_NEAR(nav.path().poses.back().x, 2.0, 1e-12);
  EXPECT_NEAR(nav.path().poses.back().y, 2.5, 1e-12);
  const auto r = drive(nav, m, first.pose, 60.0, true, first.time_s + 0.1);
  EXPECT_EQ(r.last.status, NavStatus::kSucceeded) << r.last.text;
  EXPECT_LE(geometry::distance(r.pose, Pose2D{2.0, 2.5, 0}), 0.1);
}

TEST(Navigator, ReplansWhenThePathAheadIsBlocked) {
  auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, 0.0});
  ASSERT_EQ(nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m).status, NavStatus::kRunning);
  EXPECT_EQ(nav.plan_count(), 1);
  EXPECT_EQ(nav.tick(0.05, {1.0, 1.5, 0.0}, {}, m).status, NavStatus::kRunning);
  EXPECT_EQ(nav.plan_count(), 1);  // not yet time to replan
  // An obstacle appears on the straight path (a box, inflated): replan at once, around it.
  test::wall(m, 50, 25, 52, 35);
  test::inflate(m);
  EXPECT_EQ(nav.tick(0.10, {1.0, 1.5, 0.0}, {}, m).status, NavStatus::kRunning);
  EXPECT_EQ(nav.plan_count(), 2);
  EXPECT_FALSE(path_cost(m, nav.path(), nav.params().planner.cost).blocked);
}

TEST(Navigator, BlockedChecksAreReusedWhileTheCostmapRevisionStays) {
  auto m = open_room();
  Navigator nav;
  nav.set_goal({4.0, 1.5, 0.0});
  ASSERT_EQ(nav.tick(0.0, {1.0, 1.5, 0.0}, {}, m, 7).status, NavStatus::kRunning);
  EXPECT_EQ(nav.plan_count(), 1);
  EXPECT_EQ(nav.tick(0.05, {1.0, 1.5, 0.0}, {}, m, 7).status, NavStatus::kRunning);
  // The obstacle appears but the caller says the costmap is still revision 7: the segment checks
  // from the last tick stand, no replan (the revision is the caller's promise).
  test::wall(m, 50, 25, 52, 35);
  test::inflate(m);
  nav.tick(0.10, {1.0, 1.5, 0.0}, {}, m, 7);
  EXPECT_EQ(nav.plan_count(), 1);
  // A new revision: checked again, blocked, replanned around the box.
  nav.tick(0.15, {1.0, 1.5, 0.0}, {}, m, 8);
  EXPECT_EQ(nav.plan_count(), 2);
  EXPECT_FALSE(path_cost(m, nav.path(), nav.params().planner.cost).blocked);
  // Revision 0 means unknown: never reused.
  Navigator fresh;
  fresh.set_goal({4.0, 1.5, 0.0});
  auto clear = open_room();
  fresh.tick(0.0, {1.0, 1.5, 0.0}, {}, clear, 0);
  test::wall(clear, 50, 25, 52, 35);
  test::inflate(clear);
  fresh.tick(0.05, {1.0, 1.5, 0.0}, {}, clear, 0);
  EXPECT_EQ(fresh.plan_count(), 2);
}

/// A robot whose every forward command the guard holds back (it turns in place only), ticked at
/// 20 Hz from t = 0 until `until_s`; returns the last command.
NavCommand held(Navigator& nav, const Costmap2D& m, const Pose2D& pose, double until_s, double t0 = 0.0) {
  NavCommand c;
  for (int k = 0; t0 + k * 0.05 <= until_s + 1e-9; ++k) {
    c = nav.tick(t0 + k * 0.05, pose, {}, m);
    nav.report_guard(c.twist.v != 0.0);
  }
  return c;
}

TEST(NavigatorRecovery, AHoldOfTwoSecondsBacksUpThenPlansWithTwoCellsMoreClearance) {
  // Drawn by hand: a wall (row 0), its inscribed band (rows 1-4, y < 0.25 m), two free rows
  // (5-6, y 0.275 and 0.325) and a costly rest (200): the cheapest path runs along the band.
  Costmap2D m(100, 60, 0.05, 0.0, 0.0);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 100; ++x)
      m.set_cost(x, y, y == 0 ? costmap::kLethalObstacle : y <= 4 ? costmap::kInscribedInflatedObstacle
                                                       : y <= 6 ? 0 : 200);
  Navigator nav;
  const Pose2D start{1.0, 0.3, 0.0};  // 0.275 m from the bottom wall's cell centres: graded cost
  nav.set_goal({4.0, 0.3, 0.0});
  // Held from the first tick (t = 0): nothing happens before t = 2.0 s.
  EXPECT_GT(held(nav, m, start, 1.95).twist.v, 0.0);
  EXPECT_EQ(nav.recoveries(), 0);
  EXPECT_FALSE(nav.recovering());
  const NavCommand c = nav.tick(2.0, start, {}, m);
  EXPECT_EQ(nav.recoveries(), 1);
  EXPECT_TRUE(nav.recovering());
  EXPECT_DOUBLE_EQ(c.twist.v, -0.1);
  EXPECT_DOUBLE_EQ(c.twist.w, 0.0);
  EXPECT_EQ(c.text, "backing up");
  // Backing up ends once the robot is 0.25 m back; then the path keeps the margin.
  const Pose2D back{0.75, 0.3, 0.0};
  const NavCommand after = nav.tick(2.05, back, {}, m);
  EXPECT_GT(after.twist.v, 0.0);
  Costmap2D grown;
  const geometry::Vec2 ends[] = {back.position(), nav.goal().position()};
  grow_blocked(m, 2, CostModel{}, ends, 0.15, grown);
  ASSERT_GE(nav.path().poses.size(), 2u);
  double lowest = 1e9;
  for (const auto& p : nav.path().poses) {
    if (p.x < 1.0 || p.x > 3.75) continue;  // away from the kept start and goal discs
    lowest = std::min(lowest, p.y);
    EXPECT_LT(*grown.cost_at(p.x, p.y), costmap::kInscribedInflatedObstacle) << p.x << ", " << p.y;
  }
  // Two cells more than the band: rows 5 and 6 blocked, the path in row 7's cells (y >= 0.35;
  // the smoother may move it off the cell centres within the cells).
  EXPECT_GE(lowest, 0.35);
  // Without the hold, the same goal's path runs lower (the margin is what moved it).
  Navigator plain;
  plain.set_goal({4.0, 0.3, 0.0});
  plain.tick(0.0, back, {}, m);
  double plain_lowest = 1e9;
  for (const auto& p : plain.path().poses)
    if (p.x >= 1.0 && p.x <= 3.75) plain_lowest = std::min(plain_lowest, p.y);
  EXPECT_LT(plain_lowest, 0.33);
  // A new goal ends the recovery.
  nav.set_goal({4.0, 1.5, 0.0});
  EXPECT_FALSE(nav.recovering());
  EXPECT_EQ(nav.recoveries(), 1);
}

TEST(NavigatorRecovery, ABreakInTheHoldRestartsTheClockAndZeroDisablesIt) {
  const auto m = open_room();
  Navigator nav;
  const Pose2D start{1.0, 1.5, 0.0};
  nav.set_goal({4.0, 1.5, 0.0});
  held(nav, m, start, 1.5);
  nav.tick(1.55, start, {}, m);
  nav.report_guard(false);            // one tick passes
  held(nav, m, start, 3.5, 1.6);      // held again from 1.6 s: 1.9 s by 3.5 s
  EXPECT_EQ(nav.recoveries(), 0);
  nav.tick(3.6, start, {}, m);        // 2.0 s since 1.6 s
  EXPECT_EQ(nav.recoveries(), 1);

  NavigatorParams p;
  p.recovery_after_s = 0.0;
  Navigator never(p);
  never.set_goal({4.0, 1.5, 0.0});
  held(never, m, start, 10.0);
  EXPECT_EQ(never.recoveries(), 0);
}

TEST(NavigatorRecovery, WhereTheMarginClosesTheWayThePlanIsMadeWithoutIt) {
  // A 0.55 m gap in a wall across the room (free rows 22-32): after inflation only rows 26-28
  // (y 1.325-1.425 m) admit a centre; two cells of margin close it, one leaves row 27.
  Costmap2D m(100, 60, 0.05, 0.0, 0.0);
  test::wall(m, 0, 0, 99, 0);
  test::wall(m, 0, 59, 99, 59);
  test::wall(m, 0, 0, 0, 59);
  test::wall(m, 99, 0, 99, 59);
  test::wall(m, 50, 0, 50, 21);
  test::wall(m, 50, 33, 50, 59);  // free rows 22..32 at x = 50: 0.55 m
  test::inflate(m);
  Navigator nav;
  const Pose2D start{1.0, 1.4, 0.0};
  nav.set_goal({4.0, 1.4, 0.0});
  held(nav, m, start, 2.0);
  EXPECT_EQ(nav.recoveries(), 1);
  const auto r = drive(nav, m, {0.75, 1.4, 0.0}, 60.0, true, 2.05);
  EXPECT_EQ(r.last.status, NavStatus::kSucceeded) << r.last.text;
}

}  // namespace
}  // namespace proxnav::navigation
