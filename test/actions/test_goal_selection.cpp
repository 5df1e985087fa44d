#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "proxnav/actions/goal_selection.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::actions;
using costmap::Costmap2D;
using geometry::kPi;
using geometry::Pose2D;

namespace {
// 3 m x 3 m at 0.05 m, origin (-1.5, -1.5): the person stands at the centre.
Costmap2D open_map() { return Costmap2D(60, 60, 0.05, -1.5, -1.5); }

// Paints the intimate zone the way the social layer does: lethal for centre distance < r_i,
// inscribed for < r_i + r_robot.
void paint_intimate(Costmap2D& m, const Pose2D& p, double ri, double rr) {
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      const auto c = m.map_to_world(x, y);
      const double d = std::hypot(c.x() - p.x, c.y() - p.y);
      if (d < ri) m.set_cost(x, y, 254);
      else if (d < ri + rr) m.set_cost(x, y, 253);
    }
}

void paint_box(Costmap2D& m, double x0, double y0, double x1, double y1, std::uint8_t v) {
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      const auto c = m.map_to_world(x, y);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) m.set_cost(x, y, v);
    }
}
}  // namespace

TEST(ApproachSelector, FirstCandidateOnFreeMapFacesThePerson) {
  const auto m = open_map();
  const Selection s = select_approach_goal(m, {0, 0, 0}, SelectorParams{});
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.candidates.size(), 3u);
  EXPECT_EQ(*s.chosen, 0u);
  EXPECT_NEAR(s.best().pose.x, 0.40, 1e-12);
  EXPECT_NEAR(s.best().pose.y, 0.0, 1e-12);
  EXPECT_NEAR(s.best().pose.yaw, kPi, 1e-12);
  EXPECT_EQ(s.candidates[1].verdict, Verdict::kNotTried);
  EXPECT_NEAR(s.candidates[2].pose.x, 0.84, 1e-12);
}

TEST(ApproachSelector, IntimateRingPushesToRiPlusRobotRadius) {
  auto m = open_map();
  const Pose2D person{0, 0, 0};
  paint_intimate(m, person, 0.4, 0.22);
  const Selection s = select_approach_goal(m, person, SelectorParams{});
  ASSERT_TRUE(s.ok()) << s.explain();
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kOccupied);
  EXPECT_EQ(s.candidates[0].cost, 254);
  EXPECT_EQ(*s.chosen, 1u);
  // (0.62, 0) lies in the cell centred at (0.625, 0.025): 0.6255 m from the person, outside.
  EXPECT_NEAR(s.best().pose.x, 0.62, 1e-12);
  EXPECT_DOUBLE_EQ(s.best().nudged_by_m, 0.0);
  EXPECT_EQ(s.best().cost, 0);
}

TEST(ApproachSelector, GridRoundingOfTheRingIsNudgedOutwardByLessThanACell) {
  auto m = open_map();
  // Person heading +y at (0, 0.01): the point 0.62 m ahead is (0, 0.63), in the cell centred at
  // (0.025, 0.625), 0.6155 m from the person: inside the ring by rounding only. A quarter-cell
  // step (0.6425) is still in that cell; two steps (0.655) reach the cell centred at 0.675.
  const Pose2D person{0.0, 0.01, kPi / 2};
  paint_intimate(m, person, 0.4, 0.22);
  const Selection s = select_approach_goal(m, person, SelectorParams{});
  ASSERT_TRUE(s.ok()) << s.explain();
  EXPECT_EQ(*s.chosen, 1u);
  EXPECT_NEAR(s.best().nudged_by_m, 0.025, 1e-9);
  EXPECT_NEAR(s.best().pose.y, 0.655, 1e-9);
  EXPECT_NEAR(s.best().pose.yaw, -kPi / 2, 1e-12);
  EXPECT_LT(s.best().cost, 253);
}

TEST(ApproachSelector, BlockedSecondFallsBackToThird) {
  auto m = open_map();
  const Pose2D person{0, 0, kPi};  // facing -x: candidates at x = -0.40, -0.62, -0.84
  paint_intimate(m, person, 0.4, 0.22);
  paint_box(m, -0.75, -0.1, -0.6, 0.1, 120);  // a costly blob on the second point
  const Selection s = select_approach_goal(m, person, SelectorParams{});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.candidates[1].verdict, Verdict::kTooCostly);
  EXPECT_EQ(s.candidates[1].cost, 120);
  EXPECT_EQ(*s.chosen, 2u);
  EXPECT_NEAR(s.best().pose.x, -0.84, 1e-12);
  EXPECT_NEAR(s.best().pose.yaw, 0.0, 1e-12);
}

TEST(ApproachSelector, AllBlockedGivesTheReason) {
  auto m = open_map();
  paint_box(m, -1.5, -1.5, 1.5, 1.5, 254);
  SelectorParams no_nudge;
  no_nudge.max_nudge_m = 0.0;
  const Selection s = select_approach_goal(m, {0, 0, 0}, no_nudge);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.explain(),
            "no free candidate: front r_i 0.40: occupied (254); front r_i+r_robot 0.62: occupied "
            "(254); front r_i+2r_robot 0.84: occupied (254)");
  EXPECT_THROW((void)s.best(), std::bad_optional_access);  // not candidate 0
}

TEST(ApproachSelector, OffMapAndUnreachableAreReported) {
  const auto m = open_map();
  int calls = 0;
  const ReachabilityCheck only_far = [&](const Pose2D& g) {
    ++calls;
    return g.x > 0.8;
  };
  const Selection s = select_approach_goal(m, {1.3, 0, 0}, SelectorParams{}, only_far);
  // 1.70 and 1.92 and 2.14 are all beyond x = 1.5: off the map.
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kOffMap);
  const Selection s2 = select_approach_goal(m, {0.0, 0, 0}, SelectorParams{}, only_far);
  ASSERT_TRUE(s2.ok());
  EXPECT_EQ(s2.candidates[0].verdict, Verdict::kUnreachable);
  EXPECT_EQ(s2.candidates[1].verdict, Verdict::kUnreachable);
  EXPECT_EQ(*s2.chosen, 2u);
  EXPECT_EQ(calls, 3);
}

TEST(EscortSelector, OpenSpaceChoosesTheRightSide) {
  auto m = open_map();
  const Pose2D person{0, 0, 0};
  paint_intimate(m, person, 0.4, 0.22);
  const Selection s = select_escort_goal(m, person, EscortParams{});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s.chosen, 0u);
  EXPECT_EQ(s.best().label, "side (0.22, -0.62)");
  EXPECT_NEAR(s.best().pose.x, 0.22, 1e-12);
  EXPECT_NEAR(s.best().pose.y, -0.62, 1e-12);
  EXPECT_NEAR(s.best().pose.yaw, 0.0, 1e-12);
}

TEST(EscortSelector, DoorwaySwitchesToBehindAndBackAfterIt) {
  // A 0.8 m wide gap in a wall at x in [0.4, 0.6]: walls (with inflation) fill y < -0.4 and
  // y > 0.4 there. A person in the gap heading +x has no room on the right.
  auto m = open_map();
  paint_box(m, 0.0, -1.5, 0.6, -0.4, 254);
  paint_box(m, 0.0, 0.4, 0.6, 1.5, 254);
  paint_box(m, -0.2, -1.5, 0.8, -0.25, 253);  // inscribed inflation around the gap's walls
  const Pose2D in_door{0.1, 0.0, 0.0};
  const Selection s = select_escort_goal(m, in_door, EscortParams{});
  ASSERT_TRUE(s.ok()) << s.explain();
  EXPECT_EQ(s.best().label, "behind (-0.62, 0.00)");
  EXPECT_NEAR(s.best().pose.x, 0.1 - 0.62, 1e-12);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(s.candidates[i].verdict, Verdict::kOccupied);
  // Past the door the side is free again.
  const Pose2D after{1.2, 0.2, 0.0};
  const Selection s2 = select_escort_goal(m, after, EscortParams{});
  ASSERT_TRUE(s2.ok());
  EXPECT_EQ(*s2.chosen, 0u);
  EXPECT_NEAR(s2.best().pose.y, 0.2 - 0.62, 1e-12);
}

TEST(EscortSelector, FallbackBehindAcceptsPersonalZoneCostButNotInscribed) {
  auto m = open_map();
  paint_box(m, -1.5, -1.5, 1.5, -0.2, 254);         // right side blocked
  paint_box(m, -0.7, -0.1, -0.5, 0.1, 150);         // rear lobe cost behind the person
  Selection s = select_escort_goal(m, {0, 0, 0}, EscortParams{});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s.chosen, 3u);
  EXPECT_EQ(s.best().cost, 150);
  paint_box(m, -0.7, -0.1, -0.5, 0.1, 253);
  s = select_escort_goal(m, {0, 0, 0}, EscortParams{});
  EXPECT_FALSE(s.ok());
}

TEST(FollowSelector, ChoosesBehindFacingTheHeading) {
  auto m = open_map();
  const Pose2D person{0, 0, kPi / 2};
  paint_intimate(m, person, 0.4, 0.22);
  const Selection s = select_follow_goal(m, person, FollowParams{});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.best().label, "behind 0.62");
  EXPECT_NEAR(s.best().pose.x, 0.0, 1e-12);
  EXPECT_NEAR(s.best().pose.y, -0.62, 1e-12);
  EXPECT_NEAR(s.best().pose.yaw, kPi / 2, 1e-12);
}

TEST(ApproachSelector, NoCandidateBelowThresholdTakesTheCheapestStandableOne) {
  // Concentric baseline: every frontal point lies in the circular personal zone.
  auto m = open_map();
  const Pose2D person{0, 0, 0};
  paint_intimate(m, person, 0.4, 0.22);
  paint_box(m, 0.55, -0.1, 0.75, 0.1, 101);  // around 0.62
  paint_box(m, 0.76, -0.1, 0.95, 0.1, 62);   // around 0.84
  Selection s = select_approach_goal(m, person, SelectorParams{});
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s.relaxed);
  EXPECT_EQ(*s.chosen, 2u);
  EXPECT_EQ(s.best().cost, 62);
  EXPECT_EQ(s.candidates[1].verdict, Verdict::kTooCostly);
  EXPECT_EQ(s.explain(),
            "chose front r_i+2r_robot 0.84 (cheapest; none below its threshold): front r_i 0.40: "
            "occupied (254); front r_i+r_robot 0.62: too costly (101); front r_i+2r_robot 0.84: "
            "accepted (62)");
  SelectorParams strict;
  strict.accept_cheapest = false;
  s = select_approach_goal(m, person, strict);
  EXPECT_FALSE(s.ok());
  EXPECT_FALSE(s.relaxed);
}

TEST(ApproachSelector, CheapestFallbackSkipsUnreachablePoints) {
  auto m = open_map();
  paint_box(m, 0.3, -0.1, 0.5, 0.1, 30);
  paint_box(m, 0.55, -0.1, 0.75, 0.1, 40);
  paint_box(m, 0.76, -0.1, 0.95, 0.1, 50);
  const ReachabilityCheck not_first = [](const Pose2D& g) { return g.x > 0.5; };
  const Selection s = select_approach_goal(m, {0, 0, 0}, SelectorParams{}, not_first);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s.relaxed);
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kUnreachable);
  EXPECT_EQ(*s.chosen, 1u);
}

// The reference's passable intimate disc (252) draws no ring: a point at r_i looks cheap, yet the
// motion guard keeps the robot's centre at least keep_out_radius from her. Until session 24 the
// approach chose "front r_i 0.40" there and the robot stalled at 0.62 m until the action failed
// ("stuck"; 37 of 100 approach runs with intimate_cost 252).
TEST(ApproachSelector, APointInsideThePersonsKeepOutIsRejectedHoweverCheapItsCell) {
  auto m = open_map();
  const Pose2D person{0, 0, 0};
  paint_box(m, -0.35, -0.35, 0.35, 0.35, 252);  // the disc as 252 paints it; (0.40, 0) stays free
  SelectorParams p;
  EXPECT_EQ(select_approach_goal(m, person, p).best().label, "front r_i 0.40");  // no keep-out
  p.keep_out_radius = 0.62;  // r_i + r_robot
  const Selection s = select_approach_goal(m, person, p);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kInKeepOut);
  EXPECT_EQ(*s.chosen, 1u);
  // 0.62 is the keep-out's edge, computed as the keep-out is: on it is outside.
  EXPECT_NEAR(s.best().pose.x, 0.62, 1e-12);
  EXPECT_EQ(s.explain(),
            "chose front r_i+r_robot 0.62: front r_i 0.40: inside a person's keep-out (0); front "
            "r_i+r_robot 0.62: accepted (0); front r_i+2r_robot 0.84: not tried (0)");
  // The follow and escort selectors take a keep-out too (their actions pass none): follow's third
  // point (0.40 behind) and escort's (0.22, -0.40), 0.458 m away, are refused.
  FollowParams f;
  f.behind_distances = {0.40, 0.62};
  f.keep_out_radius = 0.62;
  EXPECT_EQ(select_follow_goal(m, {0, 0, kPi}, f).best().label, "behind 0.62");
  EscortParams e;
  e.side_points = {{0.22, -0.40}, {0.22, -0.62}};
  e.keep_out_radius = 0.62;
  const Selection es = select_escort_goal(m, {0, 0, 0}, e);
  EXPECT_EQ(es.candidates[0].verdict, Verdict::kInKeepOut);
  EXPECT_EQ(es.best().label, "side (0.22, -0.62)");
}

// A bystander's keep-out counts too: p2 stands 0.42 m from the point 0.62 m in front of p1, in
// p1's free cooperation sector (found by review: the robot drove onto p2 until "stuck").
TEST(ApproachSelector, APointOnABystanderIsRejected) {
  const auto m = open_map();
  SelectorParams p;
  p.keep_out_radius = 0.47;
  p.other_keep_outs = {{{0.62, 0.42}, 0.47}};
  const Selection s = select_approach_goal(m, {0, 0, 0}, p);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kInKeepOut);  // p1's own
  EXPECT_EQ(s.candidates[1].verdict, Verdict::kInKeepOut);  // p2's: 0.42 < 0.47
  EXPECT_EQ(s.best().label, "front r_i+2r_robot 0.84");      // 0.47 from p2: on the edge
}

TEST(ApproachSelector, TheCheapestFallbackNeverTakesAPointInsideTheKeepOut) {
  auto m = open_map();
  paint_box(m, 0.3, -0.1, 0.5, 0.1, 30);     // front r_i: the cheapest, but inside
  paint_box(m, 0.55, -0.1, 0.75, 0.1, 40);
  paint_box(m, 0.76, -0.1, 0.95, 0.1, 50);
  SelectorParams p;
  p.keep_out_radius = 0.47;  // body 0.25 + robot 0.22
  Selection s = select_approach_goal(m, {0, 0, 0}, p);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(s.relaxed);
  EXPECT_EQ(s.candidates[0].verdict, Verdict::kInKeepOut);
  EXPECT_EQ(*s.chosen, 1u);
  EXPECT_EQ(s.best().cost, 40);
  p.keep_out_radius = 1.0;  // every point inside: none, and the reason says so
  s = select_approach_goal(m, {0, 0, 0}, p);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.explain(),
            "no free candidate: front r_i 0.40: inside a person's keep-out (30); front r_i+r_robot "
            "0.62: inside a person's keep-out (40); front r_i+2r_robot 0.84: inside a person's "
            "keep-out (50)");
}

// The nudge compensates grid rounding of the intimate ring (inscribed cells) only.
TEST(NudgeSelector, ACandidateInAWallIsNotMovedToItsFarSide) {
  // A wall one cell thick at x in [0.60, 0.65) on a free map; the person at the origin faces -x,
  // so "behind 0.62" lies in the wall. Until session 23 it was moved to (0.6575, 0), beyond it.
  Costmap2D m(100, 100, 0.05, -2.5, -2.5);
  const int wall_x = m.world_to_map(0.61, 0.0)->x;
  ASSERT_EQ(wall_x, 62);
  for (int y = 0; y < 100; ++y) m.set_cost(wall_x, y, costmap::kLethalObstacle);
  FollowParams p;
  p.behind_distances = {0.62};
  p.accept_cheapest = false;
  const Selection s = select_follow_goal(m, {0.0, 0.0, kPi}, p);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.explain(), "no free candidate: behind 0.62: occupied (254)");
  EXPECT_DOUBLE_EQ(s.candidates[0].nudged_by_m, 0.0);
  EXPECT_NEAR(s.candidates[0].pose.x, 0.62, 1e-12);
}

TEST(NudgeSelector, TheWalkOffAnInscribedCellStopsAtAWall) {
  // Inscribed inflation (253) in the cell before the same wall: walking outward meets the wall
  // after two quarter cells and gives up; it does not come out at x 0.655 behind it.
  Costmap2D m(100, 100, 0.05, -2.5, -2.5);
  for (int y = 0; y < 100; ++y) {
    m.set_cost(61, y, costmap::kInscribedInflatedObstacle);  // x 0.55..0.60
    m.set_cost(62, y, costmap::kLethalObstacle);             // x 0.60..0.65
  }
  FollowParams p;
  p.behind_distances = {0.58};
  p.accept_cheapest = false;
  p.max_nudge_m = 0.1;
  const Selection s = select_follow_goal(m, {0.0, 0.0, kPi}, p);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.explain(), "no free candidate: behind 0.58: occupied (253)");
  EXPECT_DOUBLE_EQ(s.candidates[0].nudged_by_m, 0.0);
  EXPECT_NEAR(s.candidates[0].pose.x, 0.58, 1e-12);
}

TEST(NudgeSelector, TheWalkDoesNotSlipThroughTheCornerOfADiagonalWall) {
  // An inscribed cell (9, 9) behind a diagonal wall of two lethal cells (10, 9) and (9, 10)
  // that touch at the corner (0.5, 0.5). The diagonal walk's quarter-cell samples go from
  // (9, 9) straight to the free cell (10, 10), but the segment clips (9, 10) just above the
  // corner: no nudge (until session 23 it was moved 0.0375 m into (10, 10)).
  Costmap2D m(40, 40, 0.05, 0.0, 0.0);
  m.set_cost(9, 9, costmap::kInscribedInflatedObstacle);
  m.set_cost(10, 9, costmap::kLethalObstacle);
  m.set_cost(9, 10, costmap::kLethalObstacle);
  Candidate c;
  c.label = "corner";
  c.pose = {0.48, 0.4805, 0.0};
  c.nudge_direction = geometry::Vec2(1.0, 1.0).normalized();
  const Selection s = evaluate_candidates(m, {c}, -1.0, false, {});
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.explain(), "no free candidate: corner: occupied (253)");
  EXPECT_DOUBLE_EQ(s.candidates[0].nudged_by_m, 0.0);
  // The same cell with the wall gone: the ring-rounding nudge still takes it out, 3 steps.
  m.set_cost(9, 10, costmap::kFreeSpace);
  m.set_cost(10, 9, costmap::kFreeSpace);
  const Selection t = evaluate_candidates(m, {c}, -1.0, false, {});
  ASSERT_TRUE(t.ok()) << t.explain();
  EXPECT_NEAR(t.best().nudged_by_m, 0.0375, 1e-12);
  EXPECT_EQ(t.best().cost, 0);
}

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using proxnav::testing::invalid_argument_of;
}  // namespace

TEST(SelectorParamsValidation, AnInfiniteOrLargeNudgeIsRefusedBeforeTheWalk) {
  // Everything inscribed: until session 23 +inf walked forever, 1e6 took 1.9 s.
  const Costmap2D m(100, 100, 0.05, -2.5, -2.5, 253);
  SelectorParams p;
  p.max_nudge_m = kInf;
  EXPECT_EQ(invalid_argument_of([&] { (void)select_approach_goal(m, {0, 0, 0}, p); }),
            "SelectorParams: max_nudge_m must be a finite number <= 1 m (negative: one cell diagonal), got inf");
  p.max_nudge_m = 1e6;
  EXPECT_EQ(invalid_argument_of([&] { (void)select_approach_goal(m, {0, 0, 0}, p); }),
            "SelectorParams: max_nudge_m must be a finite number <= 1 m (negative: one cell diagonal), got 1e+06");
  EXPECT_EQ(validate(p), "SelectorParams: max_nudge_m must be a finite number <= 1 m (negative: one cell diagonal), got 1e+06");
  EXPECT_EQ(invalid_argument_of([&] { (void)evaluate_candidates(m, {}, kNaN, true, {}); }),
            "evaluate_candidates: max_nudge_m must be a finite number <= 1 m (negative: one cell diagonal), got nan");
  p.max_nudge_m = kMaxNudgeM;  // the largest: 80 quarter cells, then no free candidate
  EXPECT_EQ(validate(p), "");
  const Selection s = select_approach_goal(m, {0, 0, 0}, p);
  EXPECT_EQ(s.explain(),
            "no free candidate: front r_i 0.40: occupied (253); front r_i+r_robot 0.62: occupied (253); "
            "front r_i+2r_robot 0.84: occupied (253)");
}

TEST(SelectorParamsValidation, TheNudgeWalkEndsAfterKMaxNudgeSteps) {
  // 0.1 mm cells: a 1 m nudge would be 40 000 quarter-cell steps; the walk stops after 4096
  // (0.1024 m), before the free cells that begin 0.25 m out.
  Costmap2D m(12000, 1, 0.0001, 0.0, 0.0, 253);
  for (int x = 3500; x < 12000; ++x) m.set_cost(x, 0, 0);
  Candidate c;
  c.label = "fine";
  c.pose = {0.1, 0.00005, 0.0};
  c.nudge_direction = {1.0, 0.0};
  const Selection s = evaluate_candidates(m, {c}, kMaxNudgeM, false, {});
  EXPECT_EQ(s.explain(), "no free candidate: fine: occupied (253)");
  // Within the step budget the same walk finds them: free from 0.19 m (0.09 m, 3600 steps).
  for (int x = 1900; x < 3500; ++x) m.set_cost(x, 0, 0);
  const Selection t = evaluate_candidates(m, {c}, kMaxNudgeM, false, {});
  ASSERT_TRUE(t.ok()) << t.explain();
  // (the first quarter-cell step in the cell at 0.19; the summed steps round to just past it)
  EXPECT_NEAR(t.best().nudged_by_m, 0.090025, 1e-9);
  EXPECT_NEAR(t.best().pose.x, 0.190025, 1e-9);
}

TEST(SelectorParamsValidation, RadiiThresholdsAndPointsAreChecked) {
  const auto m = open_map();
  SelectorParams p;
  p.robot_radius = -1;
  p.intimate_radius = -1;  // until session 23: "front r_i -1.00", behind the person, accepted
  EXPECT_EQ(invalid_argument_of([&] { (void)select_approach_goal(m, {0, 0, 0}, p); }),
            "SelectorParams: robot_radius must be a finite number >= 0 m, got -1");
  p.robot_radius = 0.22;
  EXPECT_EQ(validate(p), "SelectorParams: intimate_radius must be a finite number >= 0 m, got -1");
  p.intimate_radius = kNaN;
  EXPECT_EQ(validate(p), "SelectorParams: intimate_radius must be a finite number >= 0 m, got nan");
  p.intimate_radius = 0.0;  // the mission takes r_i from a social layer, which may have 0
  EXPECT_EQ(validate(p), "");
  p.cost_threshold = 0;
  EXPECT_EQ(validate(p), "SelectorParams: cost_threshold must be 1..255, got 0");
  p.cost_threshold = 20;
  p.keep_out_radius = kNaN;
  EXPECT_EQ(validate(p), "SelectorParams: keep_out_radius must be a finite number >= 0 m, got nan");
  p.keep_out_radius = -0.1;
  EXPECT_EQ(validate(p), "SelectorParams: keep_out_radius must be a finite number >= 0 m, got -0.1");
  p.keep_out_radius = 0.0;
  p.other_keep_outs = {{{1.0, 2.0}, 0.47}, {{1.0, 2.0}, -1.0}};
  EXPECT_EQ(validate(p), "SelectorParams: other_keep_outs[1] must be finite with a radius >= 0 m, got centre (1, 2), "
                         "radius -1");
  p.other_keep_outs.clear();

  EscortParams e;
  EXPECT_EQ(validate(e), "");
  e.side_points[1] = {kNaN, 0.0};
  EXPECT_EQ(invalid_argument_of([&] { (void)select_escort_goal(m, {0, 0, 0}, e); }),
            "EscortParams: side_points[1] must be finite, got (nan, 0)");
  e = EscortParams{};
  e.fallback_points = {{-0.62, kInf}};
  EXPECT_EQ(validate(e), "EscortParams: fallback_points[0] must be finite, got (-0.62, inf)");
  e = EscortParams{};
  e.side_points.clear();
  EXPECT_EQ(validate(e), "EscortParams: side_points must hold at least one point");
  e = EscortParams{};
  e.fallback_cost_threshold = 0;
  EXPECT_EQ(validate(e), "EscortParams: fallback_cost_threshold must be 1..255, got 0");
  e = EscortParams{};
  e.max_nudge_m = kInf;  // the base's checks apply to the derived structs
  EXPECT_EQ(validate(e), "SelectorParams: max_nudge_m must be a finite number <= 1 m (negative: one cell diagonal), got inf");

  FollowParams f;
  EXPECT_EQ(validate(f), "");
  f.behind_distances = {0.62, 0.0};
  EXPECT_EQ(invalid_argument_of([&] { (void)select_follow_goal(m, {0, 0, 0}, f); }),
            "FollowParams: behind_distances[1] must be a finite number > 0 m, got 0");
  f.behind_distances.clear();
  EXPECT_EQ(validate(f), "FollowParams: behind_distances must hold at least one distance");
}

TEST(SelectorParamsValidation, ANonFinitePersonPoseIsAnInputErrorNotOffMap) {
  // Until session 23: ok = false, every candidate "off map (0)".
  const auto m = open_map();
  EXPECT_EQ(invalid_argument_of([&] { (void)select_approach_goal(m, {kNaN, 0, 0}, SelectorParams{}); }),
            "select_approach_goal: person pose is not finite: (nan, 0, 0)");
  EXPECT_EQ(invalid_argument_of([&] { (void)select_escort_goal(m, {0, 0, kNaN}, EscortParams{}); }),
            "select_escort_goal: person pose is not finite: (0, 0, nan)");
  EXPECT_EQ(invalid_argument_of([&] { (void)select_follow_goal(m, {0.5, -kInf, 1}, FollowParams{}); }),
            "select_follow_goal: person pose is not finite: (0.5, -inf, 1)");
  Candidate c;
  c.label = "x";
  c.pose = {kNaN, 0.0, 0.0};
  EXPECT_EQ(invalid_argument_of([&] { (void)evaluate_candidates(m, {c}, -1.0, true, {}); }),
            "evaluate_candidates: candidate 'x' is not finite: pose (nan, 0, 0), nudge direction (0, 0)");
  c.pose = {0.5, 0.0, 0.0};
  const std::vector<KeepOutDisc> bad{{{0.0, 0.0}, 0.6}, {{kNaN, 0.0}, 0.6}};
  EXPECT_EQ(invalid_argument_of([&] { (void)evaluate_candidates(m, {c}, -1.0, true, {}, bad); }),
            "evaluate_candidates: keep-out must be finite with a radius >= 0 m, got centre (nan, 0), radius 0.6");
}
