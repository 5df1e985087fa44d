#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "proxnav/costmap/layered_costmap.hpp"
#include "proxnav/proxemics/social_cost.hpp"
#include "proxnav/proxemics/social_layer.hpp"

using namespace proxnav;
using namespace proxnav::proxemics;

namespace {
/// Cells of `m` whose cost differs from social_cost_at at the cell's centre.
int mismatches_at_cell_centres(const costmap::Costmap2D& m, const std::vector<costmap::TrackedPerson>& people,
                               const ProfileCatalog& catalog, const SocialLayer::Params& params,
                               const costmap::Costmap2D* occluders = nullptr) {
  int n = 0;
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      const auto c = m.map_to_world(x, y);
      n += social_cost_at(c.x(), c.y(), people, catalog, params, occluders) != m.cost(x, y);
    }
  return n;
}
}  // namespace

TEST(SocialCostAt, EqualsTheLayerAtEveryCellCentre) {
  const auto catalog = ProfileCatalog::builtin();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(-1.5, 1.5), ua(-3.14, 3.14);
  const std::vector<std::string> activities{"cooking", "running", "standing", "bathroom",
                                            "approaching", "following", "escorting", "concentric"};
  for (int trial = 0; trial < 16; ++trial) {
    SocialLayer::Params params;
    params.intimate_radius = trial % 2 ? 0.4 : 0.45;
    params.intimate_cost = trial % 5 == 4 ? 252 : 254;
    params.speed_adaptive = trial % 3 == 0;
    costmap::LayeredCostmap lc(costmap::Costmap2D(80, 60, 0.05, -2.0, -1.5));
    lc.add_layer(std::make_unique<SocialLayer>("social", params, catalog));
    costmap::UpdateInput in;
    for (int k = 0; k < 3; ++k) {
      costmap::TrackedPerson p;
      p.id = std::string("p").append(std::to_string(k));
      p.pose = {ux(rng), ux(rng) * 0.7, ua(rng)};
      p.velocity = {0.6 * (k % 2), 0.0};
      p.heading_known = (trial + k) % 4 != 0;
      p.activity = activities[static_cast<std::size_t>(trial + k) % activities.size()];
      in.people.push_back(p);
    }
    lc.update(in);
    EXPECT_EQ(mismatches_at_cell_centres(lc.master(), in.people, catalog, params), 0) << "trial " << trial;
  }
}

TEST(SocialCostAt, ExactPointNotCellRounding) {
  SocialLayer::Params params;
  params.intimate_radius = 0.4;
  costmap::TrackedPerson p;
  p.pose = {0, 0, 0};
  p.activity = "approaching";
  const auto catalog = ProfileCatalog::builtin();
  EXPECT_EQ(social_cost_at(0.30, 0.0, {p}, catalog, params), 254);
  EXPECT_EQ(social_cost_at(0.619, 0.0, {p}, catalog, params), 253);
  EXPECT_EQ(social_cost_at(0.621, 0.0, {p}, catalog, params), 0);   // front cooperation sector
  EXPECT_EQ(social_cost_at(0.0, 0.621, {p}, catalog, params), 117);  // side: 254 exp(-0.621²/0.5)
  EXPECT_EQ(social_cost_at(5.0, 5.0, {p}, catalog, params), 0);
  EXPECT_EQ(social_cost_at(0.0, 0.7, {}, catalog, params), 0);
}

// Under line_of_sight with walls on the map, the point rule and the layer agree at every cell
// centre (the same occluders), and walls hide a substantial part of the zones.
TEST(SocialCostAt, EqualsTheLayerBehindWallsUnderLineOfSight) {
  const auto catalog = ProfileCatalog::builtin();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> ux(-1.5, 1.5), ua(-3.14, 3.14);
  int hidden = 0;
  for (int trial = 0; trial < 6; ++trial) {
    auto walls = std::make_shared<costmap::Costmap2D>(80, 60, 0.05, -2.0, -1.5, costmap::kFreeSpace);
    for (int k = 0; k < 6; ++k) {  // wall pieces, one cell thick, horizontal or vertical
      const int x = static_cast<int>(rng() % 80), y = static_cast<int>(rng() % 60);
      const int len = 5 + static_cast<int>(rng() % 20);
      for (int i = 0; i < len; ++i) {
        const int cx = k % 2 ? x + i : x, cy = k % 2 ? y : y + i;
        if (cx < 80 && cy < 60) walls->set_cost(cx, cy, costmap::kLethalObstacle);
      }
    }
    SocialLayer::Params params;
    params.intimate_radius = 0.4;
    params.line_of_sight = true;
    costmap::LayeredCostmap lc(costmap::Costmap2D(80, 60, 0.05, -2.0, -1.5));
    auto& layer = static_cast<SocialLayer&>(lc.add_layer(std::make_unique<SocialLayer>("social", params, catalog)));
    layer.set_occluders(walls);
    costmap::UpdateInput in;
    for (int k = 0; k < 2; ++k) {
      costmap::TrackedPerson p;
      p.id = std::string("p").append(std::to_string(k));
      p.pose = {ux(rng), ux(rng) * 0.7, ua(rng)};
      p.activity = k ? "cooking" : "standing";
      in.people.push_back(p);
    }
    lc.update(in);
    const auto& m = lc.master();
    EXPECT_EQ(mismatches_at_cell_centres(m, in.people, catalog, params, walls.get()), 0) << "trial " << trial;
    for (int y = 0; y < m.size_y(); ++y)
      for (int x = 0; x < m.size_x(); ++x) {
        const auto c = m.map_to_world(x, y);
        hidden += m.cost(x, y) < social_cost_at(c.x(), c.y(), in.people, catalog, params);  // no occluders
      }
  }
  EXPECT_GT(hidden, 500);
}
