#include "proxnav/proxemics/people_filter_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "proxnav/costmap/inflation_layer.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/costmap/obstacle_layer.hpp"
#include "proxnav/costmap/static_layer.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::costmap;
using proxemics::PeopleFilterLayer;
using geometry::Pose2D;

namespace {
// 40 x 40 cells at 0.1 m, origin (0, 0). A wall along column x = 20 (world x 2.0..2.1).
Costmap2D wall_map() {
  Costmap2D m(40, 40, 0.1, 0.0, 0.0);
  for (int y = 0; y < 40; ++y) m.set_cost(20, y, kLethalObstacle);
  return m;
}

/// A 360-beam scan from `sensor` that hits a disc (person) of radius r at (px, py) or the wall.
LaserScan scan_of(Pose2D sensor, double px, double py, double r) {
  LaserScan s;
  s.sensor = sensor;
  s.angle_min = -geometry::kPi;
  s.angle_increment = 2 * geometry::kPi / 720;
  s.range_max = 6.0;
  for (int i = 0; i < 720; ++i) {
    const double a = sensor.yaw + s.angle_min + i * s.angle_increment;
    const double c = std::cos(a), d = std::sin(a);
    double best = 1e9;
    // disc
    const double ox = sensor.x - px, oy = sensor.y - py;
    const double b = ox * c + oy * d, q = ox * ox + oy * oy - r * r, disc = b * b - q;
    if (disc >= 0) {
      const double t = -b - std::sqrt(disc);
      if (t > 0) best = t;
    }
    // wall plane x = 2.05 (centre of column 20)
    if (c > 1e-9) best = std::min(best, (2.05 - sensor.x) / c);
    s.ranges.push_back(best > s.range_max ? s.range_max + 1.0 : best);
  }
  return s;
}

UpdateInput input_with_person(double px, double py) {
  UpdateInput in;
  in.robot = {0.5, 2.0, 0.0};
  in.scans.push_back(scan_of(in.robot, px, py, 0.25));
  TrackedPerson p;
  p.id = "p";
  p.pose = {px, py, 0.0};
  p.activity = "standing";
  in.people.push_back(p);
  return in;
}
}  // namespace

TEST(PeopleFilterLayer, PersonMarksVanishWallStays) {
  for (bool with_filter : {false, true}) {
    LayeredCostmap lc(Costmap2D(40, 40, 0.1, 0.0, 0.0));
    lc.add_layer(std::make_unique<StaticLayer>("static", wall_map()));
    lc.add_layer(std::make_unique<ObstacleLayer>("obstacle"));
    if (with_filter) lc.add_layer(std::make_unique<PeopleFilterLayer>("filter", PeopleFilterLayer::Params{}));
    // Person touching the wall: centre 0.3 m left of it.
    lc.update(input_with_person(1.75, 2.0));
    int person_marks = 0;
    for (int y = 0; y < 40; ++y) {
      for (int x = 0; x < 20; ++x) person_marks += lc.master().cost(x, y) == kLethalObstacle;
      ASSERT_EQ(lc.master().cost(20, y), kLethalObstacle) << "wall cell cleared at y=" << y;
    }
    if (with_filter) EXPECT_EQ(person_marks, 0) << proxnav::testing::ascii(lc.master());
    else EXPECT_GT(person_marks, 5);
  }
}

TEST(PeopleFilterLayer, WithoutStaticLayerCellsBecomeFree) {
  LayeredCostmap lc(Costmap2D(40, 40, 0.1, 0.0, 0.0));
  lc.add_layer(std::make_unique<ObstacleLayer>("obstacle"));
  lc.add_layer(std::make_unique<PeopleFilterLayer>("filter", PeopleFilterLayer::Params{0.45}));
  lc.update(input_with_person(1.0, 2.0));
  // The person's marks (around x 0.75..1.0) are gone; the wall marks at x = 2.0 remain.
  for (int x = 0; x < 15; ++x) EXPECT_EQ(lc.master().cost(x, 20), kFreeSpace) << x;
  int wall = 0;
  for (int y = 0; y < 40; ++y) wall += lc.master().cost(20, y) == kLethalObstacle;
  EXPECT_GT(wall, 20);
}

TEST(PeopleFilterLayer, BeforeInflationPeopleAreNotInflated) {
  auto run = [](bool filter) {
    proxemics::CostmapConfig cfg = proxemics::CostmapConfig::defaults();
    cfg.find("people_filter")->enabled = filter;
    cfg.find("social_layer")->enabled = false;
    auto lc = proxemics::build_costmap(cfg, wall_map(), proxemics::ProfileCatalog::builtin());
    lc->update(input_with_person(1.0, 2.0));
    return lc->master();
  };
  const Costmap2D filtered = run(true);
  const Costmap2D raw = run(false);
  // Cell 0.45 m in front of the robot-side edge of the person: x = 0.45 (cell 4), y = 2.0.
  // Without the filter the person is an obstacle and gets inflated; with it nothing is there.
  EXPECT_EQ(filtered.cost(5, 20), kFreeSpace);
  EXPECT_GT(raw.cost(5, 20), 0);
  EXPECT_EQ(raw.cost(7, 20), kLethalObstacle);
  // The wall is inflated in both (one cell left of it is inscribed).
  EXPECT_EQ(filtered.cost(19, 30), kInscribedInflatedObstacle);
  EXPECT_EQ(raw.cost(19, 30), kInscribedInflatedObstacle);
}

TEST(PeopleFilterLayer, MovingPersonOldPlaceIsRecomputed) {
  proxemics::CostmapConfig cfg = proxemics::CostmapConfig::defaults();
  auto lc = proxemics::build_costmap(cfg, wall_map(), proxemics::ProfileCatalog::builtin());
  lc->update(input_with_person(1.0, 2.0));
  lc->update(input_with_person(1.0, 3.0));
  auto fresh = proxemics::build_costmap(cfg, wall_map(), proxemics::ProfileCatalog::builtin());
  fresh->update(input_with_person(1.0, 3.0));
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      EXPECT_EQ(lc->master().cost(x, y), fresh->master().cost(x, y)) << x << "," << y;
  EXPECT_EQ(lc->master().data(), fresh->master().data()) << proxnav::testing::ascii(lc->master());
}
