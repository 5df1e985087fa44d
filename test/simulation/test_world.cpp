#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "proxnav/simulation/world.hpp"

using namespace proxnav;
using namespace proxnav::simulation;
using geometry::Pose2D;
using geometry::Vec2;

namespace {
PersonSpec walker(const std::string& id, Pose2D pose, std::vector<std::string> route, bool cycle,
                  std::optional<double> speed = std::nullopt) {
  PersonSpec p;
  p.id = id;
  p.pose = pose;
  p.behaviour.kind = BehaviourKind::kWalking;
  p.behaviour.route = {std::move(route), cycle};
  p.behaviour.speed_mps = speed;
  return p;
}
// A 10 x 4 m corridor-free field, robot parked far away.
WorldSpec open_field() {
  WorldSpec w;
  w.robot.start = {0.0, 10.0, 0.0};
  w.waypoints = {{"west", 0.0, 0.0, 0.3}, {"east", 8.0, 0.0, 0.3}};
  return w;
}
void run(World& w, double seconds, geometry::Twist2D cmd = {}) {
  const int ticks = static_cast<int>(std::lround(seconds * 20.0));
  for (int i = 0; i < ticks; ++i) w.step(0.05, cmd);
}
}  // namespace

TEST(SocialForce, HeadOnWalkersPassAndArrive) {
  WorldSpec spec = open_field();
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east"}, false, 1.0));
  spec.people.push_back(walker("b", {8.0, 0.0, geometry::kPi}, {"west"}, false, 1.0));
  World w(spec, 1);
  double closest = 1e9;
  for (int i = 0; i < 400; ++i) {
    w.step(0.05, {});
    const auto& a = w.people()[0];
    const auto& b = w.people()[1];
    closest = std::min(closest, (a.pose.position() - b.pose.position()).norm());
  }
  EXPECT_GT(closest, 0.5);  // never touched (radii 0.25 each)
  EXPECT_TRUE(w.people()[0].route_finished);
  EXPECT_TRUE(w.people()[1].route_finished);
  EXPECT_LT((w.people()[0].pose.position() - Vec2(8.0, 0.0)).norm(), 0.5);
  EXPECT_LT((w.people()[1].pose.position() - Vec2(0.0, 0.0)).norm(), 0.5);
  EXPECT_TRUE(w.collisions().empty());
}

TEST(SocialForce, WalkerCyclesItsRouteAndFacesItsVelocity) {
  WorldSpec spec = open_field();
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east", "west"}, true, 1.0));
  World w(spec, 1);
  run(w, 4.0);
  const auto* a = w.person("a");
  ASSERT_NE(a, nullptr);
  EXPECT_GT(a->pose.x, 2.5);  // heading east at about 1 m/s
  EXPECT_NEAR(a->pose.yaw, 0.0, 0.05);
  EXPECT_NEAR(a->velocity.norm(), 1.0, 0.02);
  run(w, 6.0);  // reached east (~8 s), now walking back west
  EXPECT_LT(a->velocity.x(), -0.5);
  EXPECT_NEAR(std::abs(a->pose.yaw), geometry::kPi, 0.05);
  run(w, 10.0);  // back at west and on to east again
  EXPECT_FALSE(a->route_finished);
  EXPECT_GT(a->velocity.x(), 0.5);
}

TEST(SocialForce, WalkerStaysOffWalls) {
  WorldSpec spec = open_field();
  // A wall right across the straight line; the walker must not pass through it.
  spec.walls.push_back({{4.0, -1.0}, {4.0, 1.0}});
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east"}, false, 1.0));
  World w(spec, 1);
  for (int i = 0; i < 400; ++i) {
    w.step(0.05, {});
    ASSERT_FALSE(w.people()[0].pose.x > 4.0 && std::abs(w.people()[0].pose.y) < 1.0);
  }
}

// PedSim's forces at a 1.0 m door (walls along y = 0, gap x in [5.5, 6.5]), walker radius 0.25 m:
// walking straight down its centre line, only the closest wall point counts, a jamb end, and its
// push back up is 10·exp(−(√(0.25 + y²) − 0.25)/0.2)·y/√(0.25 + y²), at most 0.973 m/s² (at
// y = 0.294 m). From a standstill the drive is k·v0/τ = 2·k·v0. So with PedSim's factor k = 1 a
// walker slower than 0.487 m/s stops in front of the door, at the y where the two balance
// (0.689 m for 0.2 m/s); a stronger drive (the safety campaign's k = 1.34/v0) takes her through.
TEST(SocialForce, SlowWalkerStopsInFrontOfADoorUnlessHerDriveOutweighsTheJambs) {
  auto door_world = [](double speed, double drive) {
    WorldSpec spec = open_field();
    spec.walls.push_back({{0.0, 0.0}, {5.5, 0.0}});
    spec.walls.push_back({{6.5, 0.0}, {12.0, 0.0}});
    spec.waypoints.push_back({"south", 6.0, -2.0, 0.3});
    spec.people.push_back(walker("a", {6.0, 2.0, -geometry::kPi / 2}, {"south"}, false, speed));
    spec.social_force.desired_factor = drive;
    return spec;
  };
  {
    World w(door_world(0.2, 1.0), 1);
    run(w, 40.0);
    const auto& a = w.people()[0];
    EXPECT_NEAR(a.pose.y, 0.689, 0.01);
    EXPECT_NEAR(a.pose.x, 6.0, 0.01);
    EXPECT_LT(a.velocity.norm(), 0.01);
    EXPECT_FALSE(a.route_finished);
  }
  for (const auto& [speed, drive] : {std::pair{0.2, 1.34 / 0.2}, std::pair{0.15, 1.34 / 0.15},
                                     std::pair{0.55, 1.0}}) {
    World w(door_world(speed, drive), 1);
    run(w, 40.0);
    EXPECT_TRUE(w.people()[0].route_finished) << speed << " m/s, drive " << drive;
    EXPECT_LT(w.people()[0].pose.y, -1.6) << speed << " m/s, drive " << drive;
  }
}

TEST(World, RegionsSetAndRestoreActivity) {
  WorldSpec spec = open_field();
  spec.regions.push_back({"bath", box_polygon(3.0, -1.0, 5.0, 1.0), "bathroom", false});
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east"}, false, 1.0));
  spec.people.back().activity = "walking";
  World w(spec, 1);
  EXPECT_EQ(w.person("a")->activity, "walking");
  EXPECT_TRUE(w.person("a")->heading_known);
  run(w, 4.0);  // x ≈ 3.8
  EXPECT_EQ(w.person("a")->region, "bath");
  EXPECT_EQ(w.person("a")->activity, "bathroom");
  EXPECT_FALSE(w.person("a")->heading_known);
  run(w, 4.0);  // x ≈ 7.8
  EXPECT_EQ(w.person("a")->region, "");
  EXPECT_EQ(w.person("a")->activity, "walking");
  EXPECT_TRUE(w.person("a")->heading_known);
  EXPECT_TRUE(w.set_activity("a", "cooking"));
  EXPECT_EQ(w.person("a")->activity, "cooking");
  EXPECT_FALSE(w.set_activity("nobody", "cooking"));
}

TEST(World, RobotIntoWallStopsAndRecords) {
  WorldSpec spec;
  spec.robot.start = {0.0, 0.0, 0.0};
  spec.walls.push_back({{1.0, -2.0}, {1.0, 2.0}});
  World w(spec, 1);
  run(w, 10.0, {0.3, 0.0});
  ASSERT_EQ(w.collisions().size(), 1u);
  const Collision& c = w.collisions()[0];
  EXPECT_EQ(c.kind, CollisionKind::kWall);
  EXPECT_EQ(c.what, "wall 0");
  EXPECT_GT(c.time_s, 2.4);  // 0.78 m at 0.3 m/s (plus the ramp-up)
  EXPECT_LT(c.time_s, 2.8);
  EXPECT_LT(w.robot().pose.x, 0.78);
  EXPECT_GT(w.robot().pose.x, 0.75);
  EXPECT_DOUBLE_EQ(w.robot().velocity.v, 0.0);
  // Backing off is allowed.
  run(w, 1.0, {-0.3, 0.0});
  EXPECT_LT(w.robot().pose.x, 0.6);
  EXPECT_EQ(w.collisions().size(), 1u);
}

TEST(World, RobotIntoPersonRecordsPersonCollision) {
  WorldSpec spec;
  spec.robot.start = {0.0, 0.0, 0.0};
  PersonSpec p;
  p.id = "p1";
  p.pose = {2.0, 0.0, geometry::kPi};
  spec.people.push_back(p);
  World w(spec, 1);
  run(w, 10.0, {0.3, 0.0});
  ASSERT_EQ(w.collisions().size(), 1u);
  EXPECT_EQ(w.collisions()[0].kind, CollisionKind::kPerson);
  EXPECT_EQ(w.collisions()[0].what, "p1");
  EXPECT_LT(w.robot().pose.x, 2.0 - 0.47);
  EXPECT_GT(w.robot().pose.x, 2.0 - 0.50);
  // The laser sees the person straight ahead at the gap.
  const auto scan = w.scan();
  EXPECT_NEAR(scan.ranges[180], 2.0 - 0.25 - w.robot().pose.x, 1e-12);
}

TEST(World, SameSeedSameTrajectoriesBitForBit) {
  WorldSpec spec = open_field();
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east", "west"}, true));
  spec.people.push_back(walker("b", {8.0, 0.2, geometry::kPi}, {"west", "east"}, true));
  auto trace = [&](std::uint64_t seed) {
    World w(spec, seed);
    std::vector<double> out;
    for (int i = 0; i < 300; ++i) {
      w.step(0.05, {0.2, 0.3});
      for (const auto& p : w.people()) out.insert(out.end(), {p.pose.x, p.pose.y, p.pose.yaw});
      out.insert(out.end(), {w.robot().pose.x, w.robot().pose.y, w.robot().pose.yaw});
    }
    return out;
  };
  const auto a = trace(42), b = trace(42), c = trace(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(a, c);  // other desired speeds
  World w1(spec, 42), w2(spec, 43);
  EXPECT_NE(w1.person("a")->desired_speed_mps, w2.person("a")->desired_speed_mps);
  EXPECT_GE(w1.person("a")->desired_speed_mps, 0.3);
  EXPECT_LE(w1.person("a")->desired_speed_mps, 1.742);
}

TEST(World, RotatingAndScriptedPeople) {
  WorldSpec spec;
  spec.robot.start = {0.0, 0.0, 0.0};
  PersonSpec r;
  r.id = "r";
  r.pose = {3.0, 0.0, 0.0};
  r.behaviour.kind = BehaviourKind::kRotating;
  r.behaviour.target_yaw = geometry::kPi / 2;
  r.behaviour.rate_radps = 0.5;
  PersonSpec s;
  s.id = "s";
  s.pose = {0.0, 3.0, 0.0};
  s.behaviour.kind = BehaviourKind::kScripted;
  s.behaviour.script = {{1.0, {0.0, 3.0, 0.0}}, {3.0, {2.0, 3.0, 0.0}}};
  spec.people = {r, s};
  World w(spec, 1);
  run(w, 2.0);
  EXPECT_NEAR(w.person("r")->pose.yaw, 1.0, 1e-9);
  EXPECT_NEAR(w.person("s")->pose.x, 1.0, 1e-9);
  EXPECT_NEAR(w.person("s")->velocity.x(), 1.0, 1e-9);
  run(w, 2.0);
  EXPECT_NEAR(w.person("r")->pose.yaw, geometry::kPi / 2, 1e-12);
  EXPECT_NEAR(w.person("s")->pose.x, 2.0, 1e-12);
}

// A scripted person stands at her first script row from t = 0, whatever `pose` says (the loader
// checks that row; until session 23 the world put her at `pose` for the first tick, 0.1 m from
// the robot's centre in the review's scenario, and t = 0's d_min and Ψ were measured there).
TEST(World, AScriptedPersonStartsAtHerFirstScriptRow) {
  WorldSpec spec;
  spec.robot.start = {-2.0, 0.0, 0.0};
  PersonSpec s;
  s.id = "s";
  s.pose = {-2.0, 0.1, 0.0};
  s.behaviour.kind = BehaviourKind::kScripted;
  s.behaviour.script = {{0.0, {2.0, 2.0, 0.5}}, {5.0, {3.0, 2.0, 0.5}}};
  spec.people = {s};
  const World w(spec, 1);
  EXPECT_EQ(w.person("s")->pose, (geometry::Pose2D{2.0, 2.0, 0.5}));
}

TEST(World, StartRouteAndInactivePeople) {
  WorldSpec spec = open_field();
  PersonSpec p;
  p.id = "p";
  p.pose = {0.0, 0.0, 0.0};
  spec.people.push_back(p);
  World w(spec, 1);
  EXPECT_FALSE(w.start_route("p", {{"nowhere"}, false}));
  EXPECT_TRUE(w.start_route("p", {{"east"}, false}, 1.0));
  EXPECT_EQ(w.person("p")->behaviour, BehaviourKind::kWalking);
  run(w, 10.0);
  EXPECT_TRUE(w.person("p")->route_finished);
  EXPECT_NEAR(w.person("p")->pose.x, 8.0, 0.4);
  EXPECT_TRUE(w.set_person_active("p", false));
  const auto before = w.person("p")->pose;
  run(w, 1.0);
  EXPECT_EQ(w.person("p")->pose, before);
}

TEST(World, InvalidSpecThrows) {
  WorldSpec spec = open_field();
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"missing"}, true));
  EXPECT_EQ(validate(spec), "person 'a' route uses unknown waypoint 'missing'");
  EXPECT_THROW(World(spec, 1), std::invalid_argument);
  // A social-force step below 1 ms asked for millions of substeps a tick.
  WorldSpec fine = open_field();
  fine.social_force.step_s = 1e-9;
  EXPECT_EQ(validate(fine), "social_force.step must be >= 0.001 s");
  WorldSpec far = open_field();
  far.walls.push_back({{-1e308, 2.5}, {1e308, 2.5}});
  EXPECT_EQ(validate(far), "wall " + std::to_string(far.walls.size() - 1) + " lies beyond 1e9 m from the origin");
}

TEST(SocialForce, WalkerAvoidsTheStandingRobot) {
  WorldSpec spec = open_field();
  spec.robot.start = {4.0, 0.0, 0.0};  // right on the walker's straight line
  spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east"}, false, 1.0));
  World w(spec, 1);
  double closest = 1e9;
  for (int i = 0; i < 300; ++i) {
    w.step(0.05, {});
    closest = std::min(closest, (w.people()[0].pose.position() - Vec2(4.0, 0.0)).norm());
  }
  EXPECT_GT(closest, 0.22 + 0.25);
  EXPECT_TRUE(w.collisions().empty());
  EXPECT_TRUE(w.people()[0].route_finished);
}

// A slow walker (the social force barely deflects it) aimed straight at the standing robot: it
// slides around the robot's 0.22 + 0.4 m keep-out instead of walking into it, and arrives.
TEST(World, WalkersKeepTheRobotOutOfTheirIntimateZone) {
  for (const double limit : {0.4, 0.2, 0.0}) {
    WorldSpec spec = open_field();
    spec.robot.start = {4.0, 0.01, 0.0};
    spec.social_force.social_factor = 0.0;  // no social force from the robot: only the rule
    spec.social_force.keep_robot_out_m = limit;
    spec.people.push_back(walker("a", {0.0, 0.0, 0.0}, {"east"}, false, 0.3));
    World w(spec, 1);
    double closest = 1e9;
    for (int i = 0; i < 1200; ++i) {
      w.step(0.05, {});
      closest = std::min(closest, (w.people()[0].pose.position() - Vec2(4.0, 0.01)).norm());
    }
    if (limit > 0.0) {
      // A limit below her own radius (r_i 0.2 < 0.25) still keeps the bodies apart: until
      // session 24 she walked 0.42 m up to the robot's centre, into its body (a collision).
      const double kept = std::max(limit, 0.25);
      EXPECT_GE(closest, 0.22 + kept - 1e-9) << limit;
      EXPECT_LT(closest, 0.22 + kept + 0.05) << limit;  // it really came to the boundary
      EXPECT_TRUE(w.people()[0].route_finished);
      EXPECT_TRUE(w.collisions().empty());
    } else {
      EXPECT_LT(closest, 0.22 + 0.25);  // off: it walks into the robot
    }
  }
}
