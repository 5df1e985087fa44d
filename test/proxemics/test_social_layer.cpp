#include "proxnav/proxemics/social_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "proxnav/common/helper_thread.hpp"
#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/proxemics/asymmetric_gaussian.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/social_cost.hpp"
#include "proxnav_test/helpers.hpp"

using namespace proxnav;
using namespace proxnav::proxemics;
using costmap::LayeredCostmap;
using costmap::TrackedPerson;
using costmap::UpdateInput;
using geometry::kPi;

namespace {
// 100 x 100 cells at 0.05 m, origin (-2.5, -2.5): cell (50, 50) has its centre at (0.025, 0.025).
constexpr double kRes = 0.05;
constexpr double kC = 0.025;

struct Fixture {
  LayeredCostmap lc{costmap::Costmap2D(100, 100, kRes, -2.5, -2.5)};
  SocialLayer* social = nullptr;
  explicit Fixture(SocialLayer::Params p = {},
                   std::shared_ptr<const costmap::Costmap2D> occluders = nullptr) {
    social = static_cast<SocialLayer*>(
        &lc.add_layer(std::make_unique<SocialLayer>("social_layer", p)));
    if (occluders) social->set_occluders(std::move(occluders));
  }
  const costmap::Costmap2D& update(std::vector<TrackedPerson> people) {
    UpdateInput in;
    in.people = std::move(people);
    lc.update(in);
    return lc.master();
  }
  /// Cost of the cell offset (i, j) cells from cell (50, 50).
  int at(int i, int j) const { return lc.master().cost(50 + i, 50 + j); }
};

TrackedPerson person(std::string id, double x, double y, double yaw, std::string activity) {
  TrackedPerson p;
  p.id = std::move(id);
  p.pose = {x, y, yaw};
  p.activity = std::move(activity);
  return p;
}

int expected_graded(double dx, double dy, double yaw, const ActivityProfile& p) {
  const double g = asymmetric_gaussian(dx, dy, yaw, p.sigma_front, p.sigma_side, p.sigma_rear);
  if (g <= 20.0) return 0;
  return static_cast<int>(std::min(g, 252.0));
}
}  // namespace

TEST(SocialLayer, IntimateDiscLethalRingInscribedThenGaussian) {
  Fixture f;
  f.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(f.at(0, 0), 254);
  EXPECT_EQ(f.at(8, 0), 254);   // 0.40 m < r_i 0.45
  EXPECT_EQ(f.at(10, 0), 253);  // 0.50 m, ring 0.45..0.67
  EXPECT_EQ(f.at(0, -13), 253); // 0.65 m
  EXPECT_EQ(f.at(-13, 0), 253);
  // 0.70 m in front: standing sigma_front 0.8 -> 254 exp(-0.49/1.28) = 173.
  EXPECT_EQ(f.at(14, 0), 173);
  EXPECT_EQ(f.at(14, 0), expected_graded(0.7, 0.0, 0.0, *ProfileCatalog::builtin().find("standing")));
  // 1.0 m behind: sigma_rear 1.0 -> 254 exp(-0.5) = 154.
  EXPECT_EQ(f.at(-20, 0), 154);
}

TEST(SocialLayer, EveryCellMatchesTheFormula) {
  Fixture f;
  const double yaw = 0.7;
  f.update({person("p", kC, kC, yaw, "cooking")});
  const auto prof = *ProfileCatalog::builtin().find("cooking");
  const double ring = 0.45 + 0.22;
  int graded = 0;
  for (int j = -50; j < 50; ++j) {
    for (int i = -50; i < 50; ++i) {
      // Same arithmetic as the layer: cell centre minus person position.
      const double dx = -2.5 + (50 + i + 0.5) * kRes - kC, dy = -2.5 + (50 + j + 0.5) * kRes - kC;
      const double r2 = dx * dx + dy * dy;
      int want;
      if (r2 <= 0.45 * 0.45) want = 254;
      else if (r2 <= ring * ring) want = 253;
      else want = expected_graded(dx, dy, yaw, prof);
      ASSERT_EQ(f.at(i, j), want) << i << "," << j;
      graded += (want > 0 && want < 253);
    }
  }
  EXPECT_GT(graded, 1000);
}

TEST(SocialLayer, CooperationSectorIsFreeWithWidthAlpha) {
  Fixture f;
  f.update({person("p", kC, kC, 0.0, "approaching")});
  // Straight ahead beyond the ring, inside personal radius 1.2 m: free.
  EXPECT_EQ(f.at(14, 0), 0);
  EXPECT_EQ(f.at(20, 0), 0);
  EXPECT_EQ(f.at(23, 0), 0);
  // The ring and the intimate disc stay.
  EXPECT_EQ(f.at(12, 0), 253);
  EXPECT_EQ(f.at(8, 0), 254);
  // Beside and behind: graded cost.
  EXPECT_GT(f.at(0, 14), 0);
  EXPECT_GT(f.at(-14, 0), 0);
  // Measure the sector's width on the arc r = 0.75 m (every cell outside the sector has cost there): free bearings span alpha within a cell.
  double lo = 1e9, hi = -1e9;
  for (int j = -25; j <= 25; ++j) {
    for (int i = 0; i <= 25; ++i) {
      const double r = std::hypot(i, j) * kRes;
      if (std::abs(r - 0.75) > 0.03) continue;
      if (f.at(i, j) == 0) {
        const double b = std::atan2(j, i);
        lo = std::min(lo, b);
        hi = std::max(hi, b);
      }
    }
  }
  const double one_cell = kRes / 0.75;  // angle subtended by one cell at 0.75 m
  EXPECT_NEAR(hi - lo, 0.7853, 2 * one_cell);
  EXPECT_NEAR(hi + lo, 0.0, one_cell);
}

TEST(SocialLayer, FollowingSectorBehindEscortingAtSides) {
  Fixture f;
  f.update({person("a", kC, kC, kPi / 2, "following")});  // facing +y: behind is -y
  EXPECT_EQ(f.at(0, -16), 0);
  EXPECT_GT(f.at(0, 16), 0);
  Fixture g;
  g.update({person("b", kC, kC, 0.0, "escorting")});
  EXPECT_EQ(g.at(0, 16), 0);
  EXPECT_EQ(g.at(0, -16), 0);
  EXPECT_GT(g.at(16, 0), 0);
  EXPECT_GT(g.at(-16, 0), 0);
  // Side gap is pi/2 wide: 40 degrees off the side axis is free, 50 degrees is not.
  const auto cell = [](double deg, double r) {
    return std::pair<int, int>(std::lround(r * std::cos(deg * kPi / 180) / kRes),
                               std::lround(r * std::sin(deg * kPi / 180) / kRes));
  };
  auto [i1, j1] = cell(90 - 40, 0.9);
  EXPECT_EQ(g.at(i1, j1), 0);
  auto [i2, j2] = cell(90 - 50, 0.9);
  EXPECT_GT(g.at(i2, j2), 0);
}

TEST(SocialLayer, TwoPeopleMergeByMax) {
  Fixture both, a, b;
  const auto pa = person("a", kC - 0.6, kC, 0.0, "standing");
  const auto pb = person("b", kC + 0.6, kC, kPi, "cooking");
  both.update({pa, pb});
  a.update({pa});
  b.update({pb});
  int overlap = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      const int ca = a.lc.master().cost(x, y), cb = b.lc.master().cost(x, y);
      ASSERT_EQ(both.lc.master().cost(x, y), std::max(ca, cb)) << x << "," << y;
      overlap += (ca > 0 && cb > 0);
    }
  }
  EXPECT_GT(overlap, 100);
}

TEST(SocialLayer, MovingPeopleLeaveNoStaleCost) {
  Fixture f;
  std::vector<std::vector<TrackedPerson>> steps = {
      {person("a", -1.0, -1.0, 0.0, "running"), person("b", 1.0, 1.0, 1.0, "cooking")},
      {person("a", -0.8, -1.0, 0.2, "running"), person("b", 1.0, 1.0, 1.0, "cooking")},
      {person("a", -0.6, -0.9, 0.4, "standing"), person("b", 1.3, 0.7, 2.0, "approaching")},
      {person("b", 1.3, 0.7, 2.0, "approaching")},  // a left
      {person("c", 0.0, 0.0, -2.0, "bathroom"), person("b", 2.4, 2.4, 2.0, "following")},
      {},
  };
  for (std::size_t s = 0; s < steps.size(); ++s) {
    f.update(steps[s]);
    Fixture fresh;
    fresh.update(steps[s]);
    ASSERT_EQ(f.lc.master().data(), fresh.lc.master().data())
        << "step " << s << "\n" << proxnav::testing::ascii(f.lc.master());
  }
  // After everyone left the map is free everywhere.
  EXPECT_EQ(std::count(f.lc.master().data().begin(), f.lc.master().data().end(), 0), 10000);
}

// A fast walker's zone is long and narrow (standing at 1.5 m/s, speed-adaptive: sigma_front
// 3.0 m, sides and rear 1.0 m). Its window is the zone's extent, not the square of its 6.76 m
// radius: facing +x, the rows span the side half-width 1.0 * sqrt(2 ln(254/20)) = 2.2546 m plus
// one cell, y in [-2.2796, 2.3296] -> rows 114..206 (93 rows, not 271). Every cell still equals
// the per-point definition (social_cost_at) and an incremental update equals a fresh one.
TEST(SocialLayer, WalkerWindowHugsTheZoneAndHoldsEveryCell) {
  SocialLayer::Params params;
  params.speed_adaptive = true;
  const auto catalog = ProfileCatalog::builtin();
  auto walker = [](double x, double y, double yaw) {
    TrackedPerson p = person("w", x, y, yaw, "standing");
    p.velocity = {1.5 * std::cos(yaw), 1.5 * std::sin(yaw)};
    return p;
  };
  auto make = [&] {
    auto lc = std::make_unique<LayeredCostmap>(costmap::Costmap2D(320, 320, kRes, -8.0, -8.0));
    lc->add_layer(std::make_unique<SocialLayer>("social_layer", params, catalog));
    return lc;
  };
  auto lc = make();
  UpdateInput in;
  in.people = {walker(kC, kC, 0.0)};
  lc->update(in);
  in.people = {walker(kC + 0.1, kC, 0.0)};
  lc->update(in);
  EXPECT_EQ(lc->last_window().min_y, 114);
  EXPECT_EQ(lc->last_window().max_y, 207);
  for (int k = 0; k < 12; ++k) {
    const double yaw = -kPi + k * (2.0 * kPi / 12.0) + 0.1;
    in.people = {walker(0.3 * std::cos(3.0 * k), 0.3 * std::sin(2.0 * k), yaw)};
    lc->update(in);
    auto fresh = make();
    fresh->update(in);
    ASSERT_EQ(lc->master().data(), fresh->master().data()) << "yaw " << yaw;
    const auto& m = lc->master();
    int mismatches = 0, graded = 0;
    for (int y = 0; y < m.size_y(); ++y)
      for (int x = 0; x < m.size_x(); ++x) {
        const auto c = m.map_to_world(x, y);
        mismatches += social_cost_at(c.x(), c.y(), in.people, catalog, params) != m.cost(x, y);
        graded += m.cost(x, y) > 0 && m.cost(x, y) < 253;
      }
    EXPECT_EQ(mismatches, 0) << "yaw " << yaw;
    EXPECT_GT(graded, 10000) << "yaw " << yaw;
  }
}

// With a helper thread the layer's drawing runs beside the other layers and the owner draws
// row bands too (assist): the master must be the one-thread master at every step. Eight fast
// walkers on a 20 m x 16 m grid make the drawing long enough that the owner, which has no other
// layer to update, takes bands while the helper is still drawing; their zones overlap, leave
// cells behind and enter new ones, and one of them drops out now and then.
TEST(SocialLayer, AHelperAndTheOwnerSharingTheBandsGiveTheOneThreadMaster) {
  SocialLayer::Params params;
  params.speed_adaptive = true;
  common::HelperThread helper;
  auto make = [&] {
    auto lc = std::make_unique<LayeredCostmap>(costmap::Costmap2D(400, 320, kRes, -10.0, -8.0));
    lc->add_layer(std::make_unique<SocialLayer>("social_layer", params));
    return lc;
  };
  auto alone = make(), helped = make();
  helped->set_helper(&helper);
  const std::vector<std::string> activities{"standing", "cooking", "approaching", "following"};
  for (int step = 0; step < 20; ++step) {
    UpdateInput in;
    for (int k = 0; k < 8; ++k) {
      const double t = 0.2 * step, yaw = 0.8 * k + 0.1 * t;
      TrackedPerson p = person(std::string("p").append(std::to_string(k)), -6.0 + 1.6 * k + 0.5 * std::cos(yaw) * t,
                               -5.0 + 1.3 * k + 0.5 * std::sin(yaw) * t, yaw,
                               activities[static_cast<std::size_t>(k + step / 5) % activities.size()]);
      p.velocity = {1.4 * std::cos(yaw), 1.4 * std::sin(yaw)};
      if (!(k == step % 8 && step % 3 == 2)) in.people.push_back(p);
    }
    alone->update(in);
    helped->update(in);
    ASSERT_EQ(alone->last_windows(), helped->last_windows()) << "step " << step;
    ASSERT_EQ(alone->master().data(), helped->master().data()) << "step " << step;
  }
}

TEST(SocialLayer, UnchangedPeopleGiveAnEmptyWindow) {
  Fixture f;
  const auto p = person("a", 0.0, 0.0, 0.0, "standing");
  f.update({p});
  f.update({p});
  EXPECT_TRUE(f.lc.last_window().empty());
  auto q = p;
  q.pose.x += 0.1;
  f.update({q});
  EXPECT_FALSE(f.lc.last_window().empty());
}

TEST(SocialLayer, ProfileSwitchTakesEffectNextUpdate) {
  Fixture f;
  auto p = person("p", kC, kC, 0.0, "standing");
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);  // 0.8 m ahead, sigma_front 0.8: 254 exp(-0.5)
  p.activity = "approaching";
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 0);  // now inside the cooperation sector
  p.activity = "no-such-activity";  // falls back to "default" (0.45 / 0.45 / 0.6)
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 52);  // 254 exp(-0.64 / 0.405)
  Fixture fresh;
  fresh.update({p});
  EXPECT_EQ(f.lc.master().data(), fresh.lc.master().data());
}

TEST(SocialLayer, CatalogParameterChangeRedrawsExistingZones) {
  Fixture f;
  const auto p = person("p", kC, kC, 0.0, "standing");
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);
  EXPECT_EQ(f.at(40, 0), 0);  // 2.0 m ahead: 254 exp(-4 / 1.28) = 11, below the cut-off
  ASSERT_TRUE(f.social->catalog().set_parameter("standing", "sigma_front", 1.6));
  f.update({p});  // same person, same pose: the zone must still be redrawn
  EXPECT_EQ(f.at(16, 0), 224);  // 254 exp(-0.64 / 5.12)
  EXPECT_EQ(f.at(30, 0), 163);  // 254 exp(-2.25 / 5.12)
  EXPECT_EQ(f.at(40, 0), 116);  // 254 exp(-4 / 5.12)
  EXPECT_EQ(f.at(-16, 0), 184);  // rear unchanged: 254 exp(-0.64 / 2)
  ASSERT_TRUE(f.social->catalog().set_parameter("standing", "max_radius", 1.0));
  f.update({p});
  EXPECT_EQ(f.at(19, 0), 212);  // 0.95 m: still inside
  EXPECT_EQ(f.at(21, 0), 0);    // 1.05 m: clipped
}

TEST(SocialLayer, CompatIntimateCost252HasNoRing) {
  SocialLayer::Params prm;
  prm.intimate_cost = 252;
  Fixture f(prm);
  f.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(f.at(0, 0), 252);
  EXPECT_EQ(f.at(8, 0), 252);
  // 0.5 m ahead is the Gaussian now: 254 exp(-0.25 / 1.28) = 208.
  EXPECT_EQ(f.at(10, 0), 208);
}

TEST(SocialLayer, ForbiddenCentreRadiusIsWhatTheIntimateCostLetsThePlannersPass) {
  SocialLayer::Params prm;
  prm.intimate_radius = 0.4;
  prm.robot_radius = 0.22;
  EXPECT_DOUBLE_EQ(forbidden_centre_radius(prm), 0.62);  // 254: the disc and its inscribed ring
  prm.intimate_cost = 253;
  EXPECT_DOUBLE_EQ(forbidden_centre_radius(prm), 0.4);  // an inscribed disc, no ring
  prm.intimate_cost = 252;
  EXPECT_DOUBLE_EQ(forbidden_centre_radius(prm), 0.0);  // the reference's: passable
}

TEST(SocialLayer, IntimateRadiusIsAParameter) {
  SocialLayer::Params prm;
  prm.intimate_radius = 0.4;  // the paper's experiment
  Fixture f(prm);
  f.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(f.at(7, 0), 254);   // 0.35 m
  EXPECT_EQ(f.at(9, 0), 253);   // 0.45 m
  EXPECT_EQ(f.at(12, 0), 253);  // 0.60 <= 0.62
  EXPECT_LT(f.at(13, 0), 253);
}

TEST(SocialLayer, UnknownHeadingIsCircularWithLargestSigma) {
  Fixture f;
  auto p = person("p", kC, kC, 1.0, "standing");
  p.heading_known = false;
  f.update({p});
  // sigma = max(0.8, 1.0, 1.0) = 1.0 in every direction: 1.0 m -> 154.
  EXPECT_EQ(f.at(20, 0), 154);
  EXPECT_EQ(f.at(-20, 0), 154);
  EXPECT_EQ(f.at(0, 20), 154);
  EXPECT_EQ(f.at(0, -20), 154);
  // The bathroom profile is circular whatever the tracker says: sigma 2.5 -> at 1 m 254 exp(-0.08).
  Fixture g;
  g.update({person("q", kC, kC, 0.5, "bathroom")});
  EXPECT_EQ(g.at(20, 0), 234);
  EXPECT_EQ(g.at(0, -20), 234);
  EXPECT_EQ(g.at(-20, 0), 234);
}

TEST(SocialLayer, CutoffLeavesWeakCostsUntouched) {
  Fixture f;
  f.update({person("p", kC, kC, 0.0, "concentric")});  // sigma 0.5: cut-off radius 1.127 m
  EXPECT_EQ(f.at(22, 0), 22);  // 1.10 m: 254 exp(-2.42) = 22.6 > 20
  EXPECT_EQ(f.at(23, 0), 0);   // 1.15 m: 254 exp(-2.645) = 18.0 <= 20
}

TEST(SocialLayer, SpeedAdaptiveFrontSigma) {
  SocialLayer::Params prm;
  prm.speed_adaptive = true;
  Fixture f(prm);
  auto p = person("p", kC, kC, 0.0, "standing");
  p.velocity = {1.0, 0.0};  // 1 m/s -> sigma_front max(0.8, 2.0) = 2.0
  f.update({p});
  EXPECT_EQ(f.at(30, 0), 191);  // 1.5 m ahead: 254 exp(-2.25 / 8)
  EXPECT_EQ(f.at(-20, 0), 154); // rear unchanged
  p.velocity = {0.1, 0.0};      // slow: profile sigma wins
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);
  Fixture off;  // default: speed ignored
  p.velocity = {1.0, 0.0};
  off.update({p});
  EXPECT_EQ(off.at(30, 0), 43);  // 254 exp(-2.25 / 1.28)
}

TEST(SocialLayer, OwnGridHoldsTheZonesAndResetRedraws) {
  Fixture f;
  const auto p = person("p", kC, kC, 0.0, "standing");
  f.update({p});
  ASSERT_NE(f.social->own_grid(), nullptr);
  EXPECT_EQ(f.social->own_grid()->cost(50 + 16, 50), 154);
  f.lc.reset();
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);
  EXPECT_EQ(f.social->type(), "social");
}

namespace {
/// The Fixture's geometry with a wall: cell column 60 (x in [0.5, 0.55)), rows 40..59
/// (y in [-0.5, 0.5)); that is 0.475 m ahead of a person at (kC, kC).
std::shared_ptr<const costmap::Costmap2D> wall_grid() {
  auto g = std::make_shared<costmap::Costmap2D>(100, 100, kRes, -2.5, -2.5, costmap::kFreeSpace);
  for (int y = 40; y < 60; ++y) g->set_cost(60, y, costmap::kLethalObstacle);
  return g;
}
SocialLayer::Params sight(bool line_of_sight) {
  SocialLayer::Params prm;
  prm.line_of_sight = line_of_sight;
  return prm;
}
}  // namespace

TEST(SocialLayer, LineOfSightEndsTheZoneAtAWall) {
  const ProfileCatalog catalog = ProfileCatalog::builtin();
  const ActivityProfile& standing = catalog.get("standing");
  Fixture f(sight(true), wall_grid());
  f.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(f.at(9, 0), 253);   // 0.45 m ahead, before the wall: the ring
  EXPECT_EQ(f.at(10, 0), 253);  // the wall cell itself is seen (its own cost comes from the map)
  EXPECT_EQ(f.at(11, 0), 0);    // behind it: the ring is hidden too
  EXPECT_EQ(f.at(16, 0), 0);    // 0.8 m ahead, 154 without the wall
  EXPECT_EQ(f.at(16, 8), 0);    // the line crosses the wall at y = 0.26 m
  // Past the wall's end the line is free: the formula's value, 254 exp(-(0.64/1.28 + 1/2)) = 93.
  EXPECT_EQ(f.at(16, 20), 93);
  EXPECT_EQ(f.at(16, 20), expected_graded(0.8, 1.0, 0.0, standing));
  EXPECT_EQ(f.at(-16, 0), 184);  // behind the person, nothing in the way
  // The option off, or no occluders: zones pass through walls as the formula says (the reference).
  Fixture off(sight(false), wall_grid());
  off.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(off.at(11, 0), 253);
  EXPECT_EQ(off.at(16, 0), 154);
  Fixture blind(sight(true), nullptr);
  blind.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(blind.lc.master().data(), off.lc.master().data());
  // Occluders of another geometry are not used.
  Fixture other(sight(true), std::make_shared<costmap::Costmap2D>(50, 50, 0.1, -2.5, -2.5));
  other.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(other.lc.master().data(), off.lc.master().data());
}

// Every cell equals the point rule (social_cost_at with the same occluders) while people move
// past the wall's end, and an incremental update equals a fresh layer's (no mask left stale).
TEST(SocialLayer, LineOfSightMasksFollowMovingPeopleAndMatchThePointRule) {
  const auto catalog = ProfileCatalog::builtin();
  const auto walls = wall_grid();
  SocialLayer::Params prm;
  prm.line_of_sight = true;
  Fixture f(sight(true), walls);
  std::vector<std::vector<TrackedPerson>> steps = {
      {person("a", kC, kC, 0.0, "standing"), person("b", 1.2, -1.0, 2.5, "cooking")},
      {person("a", kC, kC, 0.0, "standing"), person("b", 1.2, -0.8, 2.5, "cooking")},  // a unchanged
      {person("a", kC, 0.4, 0.3, "standing"), person("b", 1.2, -0.8, 2.5, "cooking")},
      {person("a", kC, 0.9, 0.3, "approaching"), person("b", 0.9, -0.8, 2.0, "cooking")},
      {person("b", 0.9, -0.8, 2.0, "bathroom")},
  };
  int hidden_total = 0;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    f.update(steps[s]);
    Fixture fresh(sight(true), walls);
    fresh.update(steps[s]);
    ASSERT_EQ(f.lc.master().data(), fresh.lc.master().data()) << "step " << s;
    Fixture through(sight(false), walls);
    through.update(steps[s]);
    const auto& m = f.lc.master();
    int mismatches = 0;
    for (int y = 0; y < m.size_y(); ++y)
      for (int x = 0; x < m.size_x(); ++x) {
        const auto c = m.map_to_world(x, y);
        mismatches += social_cost_at(c.x(), c.y(), steps[s], catalog, prm, walls.get()) != m.cost(x, y);
        hidden_total += m.cost(x, y) < through.lc.master().cost(x, y);
        ASSERT_LE(m.cost(x, y), through.lc.master().cost(x, y));  // a wall only ever hides
      }
    EXPECT_EQ(mismatches, 0) << "step " << s;
  }
  EXPECT_GT(hidden_total, 1000);
}

TEST(SocialLayer, NewOccludersRedrawTheZones) {
  Fixture f(sight(true), nullptr);
  const auto p = person("p", kC, kC, 0.0, "standing");
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);
  f.social->set_occluders(wall_grid());
  f.update({p});  // same person, same pose
  EXPECT_EQ(f.at(16, 0), 0);
  f.social->set_occluders(nullptr);
  f.update({p});
  EXPECT_EQ(f.at(16, 0), 154);
}

// build_costmap hands the social layer the static map as its occluders: under line_of_sight
// the zone of a person beside a map wall stays on her side of it.
TEST(SocialLayer, BuildCostmapOccludesWithTheStaticMap) {
  costmap::Costmap2D map(100, 100, kRes, -2.5, -2.5, costmap::kFreeSpace);
  for (int y = 0; y < 100; ++y) map.set_cost(60, y, costmap::kLethalObstacle);
  for (const bool los : {false, true}) {
    auto cfg = CostmapConfig::defaults();
    const auto social_params = cfg.social_params();
    ASSERT_EQ(social_params.size(), 1u);  // the defaults have one social layer
    EXPECT_EQ(social_params[0], &std::get<SocialLayer::Params>(cfg.find("social_layer")->params));
    social_params[0]->line_of_sight = los;
    auto lc = build_costmap(cfg, map, ProfileCatalog::builtin());
    const auto* social = lc->find_as<SocialLayer>();
    ASSERT_NE(social, nullptr);
    ASSERT_NE(social->occluders(), nullptr);
    EXPECT_EQ(social->occluders()->data(), map.data());
    UpdateInput in;
    in.people = {person("p", kC, kC, 0.0, "standing")};
    lc->update(in);
    EXPECT_EQ(social->own_grid()->cost(50 + 16, 50), los ? 0 : 154) << los;
    EXPECT_EQ(social->own_grid()->cost(50 - 16, 50), 184) << los;
  }
}

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

using proxnav::testing::invalid_argument_of;

// What constructing a layer with `p` throws ("" when it is taken).
std::string refusal(const SocialLayer::Params& p) {
  return invalid_argument_of([&] { SocialLayer layer("social", p); });
}
}  // namespace

TEST(SocialLayerParams, ValuesTheCostmapYamlRefusesAreRefusedHere) {
  // Until session 23 each of these silently removed the disc, the ring or the Gaussian.
  SocialLayer::Params p;
  EXPECT_EQ(validate(p), "");
  p.intimate_radius = kNaN;
  EXPECT_EQ(refusal(p), "SocialLayer: intimate_radius must be a finite number >= 0 and <= 50 m, got nan");
  p.intimate_radius = -0.4;
  EXPECT_EQ(refusal(p), "SocialLayer: intimate_radius must be a finite number >= 0 and <= 50 m, got -0.4");
  p = {};
  p.robot_radius = kNaN;
  EXPECT_EQ(refusal(p), "SocialLayer: robot_radius must be a finite number >= 0 and <= 50 m, got nan");
  p = {};
  p.personal_radius = 60;
  EXPECT_EQ(refusal(p), "SocialLayer: personal_radius must be a finite number >= 0 and <= 50 m, got 60");
  p.personal_radius = 0.45;
  EXPECT_EQ(refusal(p), "SocialLayer: personal_radius must be greater than intimate_radius (0.45 m), got 0.45");
  p = {};
  p.amplitude = kNaN;
  EXPECT_EQ(refusal(p), "SocialLayer: amplitude must be a finite number > 0 and <= 254, got nan");
  p.amplitude = -254;
  EXPECT_EQ(refusal(p), "SocialLayer: amplitude must be a finite number > 0 and <= 254, got -254");
  p.amplitude = 1e6;
  EXPECT_EQ(refusal(p), "SocialLayer: amplitude must be a finite number > 0 and <= 254, got 1e+06");
  p = {};
  p.cutoff = kNaN;
  EXPECT_EQ(refusal(p), "SocialLayer: cutoff must be a finite number >= 0 and below amplitude (254), got nan");
  p.cutoff = 254;
  EXPECT_EQ(refusal(p), "SocialLayer: cutoff must be a finite number >= 0 and below amplitude (254), got 254");
  p = {};
  p.intimate_cost = 300;
  EXPECT_EQ(refusal(p), "SocialLayer: intimate_cost must be 1..254 (252 = reference), got 300");
  p = {};
  p.speed_gain_s = kNaN;
  EXPECT_EQ(refusal(p), "SocialLayer: speed_gain_s must be a finite number >= 0 s, got nan");
  // The YAML's edges are taken: no disc, no ring, a cut-off of 0, the full amplitude.
  p = {};
  p.intimate_radius = 0.0;
  p.robot_radius = 0.0;
  p.cutoff = 0.0;
  p.amplitude = 254.0;
  p.personal_radius = 50.0;
  EXPECT_EQ(refusal(p), "");
}

TEST(SocialLayerParams, SetParamsRefusesInvalidValuesAndKeepsTheOldOnes) {
  Fixture f;
  SocialLayer::Params bad;
  bad.intimate_radius = kNaN;
  EXPECT_EQ(invalid_argument_of([&] { f.social->set_params(bad); }),
            "SocialLayer: intimate_radius must be a finite number >= 0 and <= 50 m, got nan");
  EXPECT_EQ(f.social->params().intimate_radius, 0.45);
  f.update({person("p", kC, kC, 0.0, "standing")});
  EXPECT_EQ(f.at(8, 0), 254);  // the disc is still drawn
}

TEST(SocialLayer, APersonWithANonFinitePoseIsAnInputErrorNamingHer) {
  // Until session 23 a NaN position drew nothing, a NaN or infinite heading only the disc and ring.
  Fixture f;
  f.update({person("p", kC, kC, 0.0, "standing")});
  ASSERT_EQ(f.at(14, 0), 173);
  auto x_nan = person("p1", kNaN, kC, 0.0, "standing");
  EXPECT_EQ(invalid_argument_of([&] { f.update({person("p", kC, kC, 0.0, "standing"), x_nan}); }),
            "SocialLayer 'social_layer': person 'p1' has a non-finite position (nan, 0.025)");
  auto yaw_inf = person("p2", kC, kC, std::numeric_limits<double>::infinity(), "standing");
  EXPECT_EQ(invalid_argument_of([&] { f.update({yaw_inf}); }),
            "SocialLayer 'social_layer': person 'p2' has a non-finite heading (inf) with heading_known true (an "
            "unknown heading is heading_known false)");
  auto vel_nan = person("p3", kC, kC, 0.0, "walking");
  vel_nan.velocity = {kNaN, 0.0};
  EXPECT_EQ(invalid_argument_of([&] { f.update({vel_nan}); }),
            "SocialLayer 'social_layer': person 'p3' has a non-finite velocity (nan, 0)");
  // Refused before anything changed: the master and the layer keep the last good zone.
  EXPECT_EQ(f.at(14, 0), 173);
  EXPECT_EQ(f.at(-20, 0), 154);
  // An unknown heading is heading_known false: its yaw is not read, NaN included.
  auto unknown = person("p", kC, kC, kNaN, "standing");
  unknown.heading_known = false;
  f.update({unknown});
  EXPECT_EQ(f.at(20, 0), 154);  // circular, sigma 1.0 (as UnknownHeadingIsCircularWithLargestSigma)
  EXPECT_EQ(f.at(0, 20), 154);
  EXPECT_EQ(f.at(0, 0), 254);
}
