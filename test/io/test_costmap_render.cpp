// Costmap pictures: the legend is never cut off, padding beside a narrow map is not free-space
// white, and labels stay inside the map.
#include <gtest/gtest.h>

#include <algorithm>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/costmap_csv.hpp"
#include "proxnav/io/costmap_render.hpp"
#include "proxnav/proxemics/social_layer.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::io {
namespace {

/// The rightmost column in rows [y0, y1) whose pixel differs from `background`, or -1.
int rightmost_ink(const RgbImage& img, int y0, int y1, Rgb background) {
  int right = -1;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) != background) right = std::max(right, x);
  return right;
}

// A 2 x 2 m area at scale 1 is 40 px wide; the legend was drawn on a fixed 520 px canvas and its
// last key ("unknown 255") ended off the picture, as did a long title.
TEST(CostmapRender, TheLegendAndTitleAreNeverCut) {
  const costmap::Costmap2D grid(40, 40, 0.05, 0.0, 0.0, 0);
  RenderOptions o;
  o.scale = 1;
  RgbImage img = render_costmap(grid, {}, o);
  EXPECT_EQ(img.height, 40 + 46);
  const Rgb strip{245, 245, 245};
  const int keys = rightmost_ink(img, 40 + 20, 40 + 46, strip);
  EXPECT_GT(keys, 520);                 // beyond the old canvas: the last key was cut
  EXPECT_LT(keys, img.width - 2);       // now all of it is inside
  EXPECT_GT(img.width, 520);
  EXPECT_LT(img.width, keys + 20);      // and the picture is not wider than it needs

  o.title = std::string(90, 'W');       // wider than the keys
  img = render_costmap(grid, {}, o);
  const int title = rightmost_ink(img, 40, 40 + 20, strip);
  EXPECT_GT(title, keys + 100);
  EXPECT_LT(title, img.width - 2);

  // A map wider than the legend sets the width alone, as before.
  const costmap::Costmap2D wide(400, 20, 0.05, 0.0, 0.0, 0);
  o.title.clear();
  o.scale = 2;
  EXPECT_EQ(render_costmap(wide, {}, o).width, 800);
}

// Beside a map narrower than the legend the canvas is grey, not the white of free cells.
TEST(CostmapRender, PaddingBesideANarrowMapIsNotFreeSpace) {
  const costmap::Costmap2D grid(40, 40, 0.05, 0.0, 0.0, 0);
  RenderOptions o;
  o.scale = 1;
  const RgbImage img = render_costmap(grid, {}, o);
  EXPECT_EQ(img.at(20, 20), (Rgb{255, 255, 255}));   // a free cell
  EXPECT_EQ(img.at(100, 20), (Rgb{204, 204, 204}));  // beside the map
  EXPECT_EQ(img.at(img.width - 1, 0), (Rgb{204, 204, 204}));
}

// A person by the top edge: her label went above the picture and was cut. The label's pixels
// (where the picture with labels differs from the one without) now start inside it and hold the
// whole line of text.
TEST(CostmapRender, LabelsStayInsideTheMap) {
  const costmap::Costmap2D grid(60, 60, 0.05, 0.0, 0.0, 0);
  costmap::TrackedPerson p;
  p.id = "p1";
  p.activity = "standing";
  p.pose = {1.5, 2.85, 0.0};  // 0.15 m below the top edge
  RenderOptions o;
  o.scale = 4;
  o.legend = false;
  const RgbImage with = render_costmap(grid, {p}, o);
  o.labels = false;
  const RgbImage without = render_costmap(grid, {p}, o);
  int top = with.height, bottom = -1, left = with.width, right = -1;
  for (int y = 0; y < with.height; ++y)
    for (int x = 0; x < with.width; ++x)
      if (with.at(x, y) != without.at(x, y)) {
        top = std::min(top, y);
        bottom = std::max(bottom, y);
        left = std::min(left, x);
        right = std::max(right, x);
      }
  ASSERT_GE(bottom, 0);
  EXPECT_GE(top, 1);
  EXPECT_GE(bottom - top, 9);   // the font's 10..18 px: a whole line, ascenders to descenders
  EXPECT_GT(right - left, 40);  // "standing"
  EXPECT_LT(right, with.width - 1);

  // Beside the left edge the label is moved in, not cut.
  p.pose = {0.05, 1.5, 0.0};
  o.labels = true;
  const RgbImage side = render_costmap(grid, {p}, o);
  o.labels = false;
  const RgbImage side_without = render_costmap(grid, {p}, o);
  int side_left = side.width;
  for (int y = 0; y < side.height; ++y)
    for (int x = 0; x < side.width; ++x)
      if (side.at(x, y) != side_without.at(x, y)) side_left = std::min(side_left, x);
  EXPECT_GE(side_left, 1);
}

std::string config_error(const std::filesystem::path& path) {
  return proxnav::testing::load_error_of([&] { load_render_config(path); });
}

const proxemics::SocialLayer::Params& social_params(const RenderJob& job) {
  for (const auto& l : job.costmap.layers)
    if (const auto* sp = std::get_if<proxemics::SocialLayer::Params>(&l.params)) return *sp;
  throw std::logic_error("no social layer");
}

// nav2_params gives the radii a config's own social layer block leaves out; one written in the
// block wins (both were overwritten by the import, its defaults included).
TEST(CostmapRender, AConfigsOwnSocialRadiiWinOverNav2Params) {
  proxnav::testing::TempDir tmp;
  proxnav::testing::write_text(tmp / "p.yaml", "s:\n  intimate_z_radius: 0.45\n  personal_z_radius: 1.2\n"
                                               "  action_names: [approaching]\n");
  proxnav::testing::write_text(tmp / "r.yaml", "area: {size: [4, 4]}\nnav2_params: p.yaml\n"
                                               "costmap: {plugins: [social_layer], social_layer: {plugin: social,"
                                               " intimate_radius: 0.2, personal_radius: 2.0}}\n");
  auto sp = social_params(load_render_config(tmp / "r.yaml"));
  EXPECT_DOUBLE_EQ(sp.intimate_radius, 0.2);
  EXPECT_DOUBLE_EQ(sp.personal_radius, 2.0);
  proxnav::testing::write_text(tmp / "r2.yaml", "area: {size: [4, 4]}\nnav2_params: p.yaml\n"
                                                "costmap: {plugins: [social_layer], social_layer: {plugin: social,"
                                                " personal_radius: 2.0}}\n");
  sp = social_params(load_render_config(tmp / "r2.yaml"));
  EXPECT_DOUBLE_EQ(sp.intimate_radius, 0.45);  // from the import
  EXPECT_DOUBLE_EQ(sp.personal_radius, 2.0);
  // The two together must still leave a personal band.
  proxnav::testing::write_text(tmp / "p3.yaml", "s:\n  intimate_z_radius: 0.6\n  personal_z_radius: 1.2\n"
                                                "  action_names: [approaching]\n");
  proxnav::testing::write_text(tmp / "r3.yaml", "area: {size: [4, 4]}\nnav2_params: p3.yaml\n"
                                                "costmap: {plugins: [social_layer], social_layer: {plugin: social,"
                                                " personal_radius: 0.5}}\n");
  EXPECT_EQ(config_error(tmp / "r3.yaml"),
            (tmp / "r3.yaml").string() + ":3:50: costmap.social_layer: personal radius 0.5 m is not beyond the "
                                         "intimate radius 0.6 m (one from nav2_params, one from the block)");
}

// nav2_key alone was ignored (the CLI refuses --key without --params); a person's speed is a
// speed along her yaw, 0..10 m/s like a scenario's (-1 and 1e300 rendered).
TEST(CostmapRender, ConfigChecksNav2KeyAndSpeeds) {
  proxnav::testing::TempDir tmp;
  proxnav::testing::write_text(tmp / "k.yaml", "area: {size: [4, 4]}\nnav2_key: a.b\n");
  EXPECT_EQ(config_error(tmp / "k.yaml"), (tmp / "k.yaml").string() +
                                              ":2:11: nav2_key: needs nav2_params (the Nav2 parameters file to read "
                                              "the block from)");
  for (const char* bad : {"-1", "1e300", "10.5"}) {
    proxnav::testing::write_text(tmp / "s.yaml", std::string("area: {size: [4, 4]}\npeople:\n  - {x: 1, y: 1, speed: ") +
                                                     bad + "}\n");
    EXPECT_EQ(config_error(tmp / "s.yaml"), (tmp / "s.yaml").string() + ":3:25: people[0].speed: expected a speed "
                                                                         "from 0 to 10 m/s (along yaw), got " + bad);
  }
  proxnav::testing::write_text(tmp / "s.yaml", "area: {size: [4, 4]}\npeople:\n  - {x: 1, y: 1, speed: 0}\n");
  EXPECT_EQ(config_error(tmp / "s.yaml"), "no error");
}

// A person or the robot off the drawn area was drawn nowhere without a word (swapped x and y);
// refused as a scenario refuses a person off its map.
TEST(CostmapRender, PeopleAndTheRobotOffTheAreaAreRefused) {
  proxnav::testing::TempDir tmp;
  proxnav::testing::write_text(tmp / "p.yaml", "area: {size: [4, 2]}\npeople:\n  - {id: a, x: 1, y: 3}\n");
  EXPECT_EQ(config_error(tmp / "p.yaml"),
            (tmp / "p.yaml").string() + ":3:5: people[0]: (1, 3) is off the map, which covers x 0..4, y 0..2 m");
  proxnav::testing::write_text(tmp / "r.yaml", "area: {size: [4, 2]}\nrobot: {x: -0.5, y: 1}\n");
  EXPECT_EQ(config_error(tmp / "r.yaml"),
            (tmp / "r.yaml").string() + ":2:8: robot: (-0.5, 1) is off the map, which covers x 0..4, y 0..2 m");
  proxnav::testing::write_text(tmp / "ok.yaml", "area: {size: [4, 2]}\nrobot: {x: 3.9, y: 0}\npeople: [{x: 0, y: 1.99}]\n");
  EXPECT_EQ(config_error(tmp / "ok.yaml"), "no error");
}

TEST(CostmapCsv, OneRowPerCellFromTheOrigin) {
  costmap::Costmap2D grid(2, 2, 0.5, -1.0, 2.0, 0);
  grid.set_cost(1, 0, 254);
  grid.set_cost(0, 1, 37);
  EXPECT_EQ(costmap_csv(grid).text(),
            "mx,my,x_m,y_m,cost\n"
            "0,0,-0.75,2.25,0\n"
            "1,0,-0.25,2.25,254\n"
            "0,1,-0.75,2.75,37\n"
            "1,1,-0.25,2.75,0\n");
}

}  // namespace
}  // namespace proxnav::io
