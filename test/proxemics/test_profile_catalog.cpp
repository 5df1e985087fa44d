#include "proxnav/proxemics/profile_catalog.hpp"

#include <gtest/gtest.h>

#include "proxnav/geometry/angles.hpp"

using namespace proxnav::proxemics;
using proxnav::geometry::kPi;

TEST(ProfileCatalog, BuiltinsMatchSpecTable) {
  const auto c = ProfileCatalog::builtin();
  EXPECT_EQ(c.names(), (std::vector<std::string>{"cooking", "running", "standing", "bathroom",
                                                 "approaching", "following", "escorting",
                                                 "default", "concentric"}));
  const auto& cooking = *c.find("cooking");
  EXPECT_DOUBLE_EQ(cooking.sigma_front, 0.5);
  EXPECT_DOUBLE_EQ(cooking.sigma_side, 1.5);
  EXPECT_DOUBLE_EQ(cooking.sigma_rear, 0.5);
  EXPECT_FALSE(c.find("bathroom")->heading_known);
  const auto& appr = *c.find("approaching");
  EXPECT_DOUBLE_EQ(appr.sigma_front, 0.4);
  ASSERT_EQ(appr.cooperation_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(appr.cooperation_zones[0].direction, 0.0);
  EXPECT_DOUBLE_EQ(appr.cooperation_zones[0].width, 0.7853);
  EXPECT_DOUBLE_EQ(c.find("following")->cooperation_zones[0].direction, kPi);
  EXPECT_DOUBLE_EQ(c.find("following")->sigma_rear, 0.35);
  ASSERT_EQ(c.find("escorting")->cooperation_zones.size(), 2u);
  EXPECT_DOUBLE_EQ(c.find("escorting")->cooperation_zones[1].direction, -kPi / 2);
  EXPECT_DOUBLE_EQ(c.find("default")->sigma_rear, 0.6);
  EXPECT_DOUBLE_EQ(c.find("concentric")->sigma_side, 0.5);
}

TEST(ProfileCatalog, UnknownNameGivesDefault) {
  const auto c = ProfileCatalog::builtin();
  EXPECT_EQ(c.get("juggling").name, "default");
  ProfileCatalog empty;
  EXPECT_EQ(empty.get("x").name, "default");
  EXPECT_DOUBLE_EQ(empty.get("x").sigma_rear, 0.6);
}

TEST(ProfileCatalog, SetParameterValidatesAndCountsVersions) {
  auto c = ProfileCatalog::builtin();
  const auto v0 = c.version();
  EXPECT_TRUE(c.set_parameter("standing", "sigma_front", 1.5));
  EXPECT_DOUBLE_EQ(c.find("standing")->sigma_front, 1.5);
  EXPECT_EQ(c.version(), v0 + 1);
  const auto bad = c.set_parameter("standing", "sigma_side", -1.0);
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.reason, "standing: sigma_side must be in (0, 100] m");
  EXPECT_DOUBLE_EQ(c.find("standing")->sigma_side, 1.0);
  EXPECT_EQ(c.version(), v0 + 1);
  EXPECT_FALSE(c.set_parameter("nobody", "sigma_side", 1.0));
  EXPECT_FALSE(c.set_parameter("standing", "colour", 1.0));
  EXPECT_TRUE(c.set_parameter("approaching", "zone0.width", 1.0));
  EXPECT_DOUBLE_EQ(c.find("approaching")->cooperation_zones[0].width, 1.0);
  EXPECT_FALSE(c.set_parameter("approaching", "zone1.width", 1.0));
  EXPECT_TRUE(c.set_parameter("standing", "max_radius", 1.2));
  EXPECT_DOUBLE_EQ(*c.find("standing")->max_radius, 1.2);
  EXPECT_TRUE(c.set_parameter("standing", "max_radius", 0.0));
  EXPECT_FALSE(c.find("standing")->max_radius.has_value());
}

TEST(ProfileCatalog, SetInsertsOrReplaces) {
  ProfileCatalog c;
  ActivityProfile p;
  p.name = "reading";
  EXPECT_TRUE(c.set(p));
  p.sigma_side = 2.0;
  EXPECT_TRUE(c.set(p));
  EXPECT_EQ(c.profiles().size(), 1u);
  EXPECT_DOUBLE_EQ(c.find("reading")->sigma_side, 2.0);
  p.name = "";
  EXPECT_FALSE(c.set(p));
  EXPECT_TRUE(c.erase("reading"));
  EXPECT_FALSE(c.erase("reading"));
}
