#include <gtest/gtest.h>

#include "proxnav/io/image.hpp"
#include "proxnav_test/helpers.hpp"

using proxnav::testing::run_command;
using proxnav::testing::source_dir;
using proxnav::testing::TempDir;

TEST(CliRender, HouseMasterAndSocialLayer) {
  TempDir tmp;
  const auto out = tmp / "house.png";
  const std::string cfg = (source_dir() / "scenarios/render/house_activities.yaml").string();
  auto r = run_command(std::string(PROXNAV_EXE) + " render " + cfg + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(proxnav::io::png_size(out), (std::array<int, 2>{800, 646}));  // 400x300 cells x 2 + legend
  r = run_command(std::string(PROXNAV_EXE) + " render " + cfg + " --layer social_layer --scale 1 --no-legend --out " +
                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(proxnav::io::png_size(out), (std::array<int, 2>{400, 300}));
}

TEST(CliRender, UnknownLayerAndBadConfigFail) {
  TempDir tmp;
  const std::string cfg = (source_dir() / "scenarios/render/activity_shapes.yaml").string();
  auto r = run_command(std::string(PROXNAV_EXE) + " render " + cfg + " --layer nope --out " + (tmp / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no layer named 'nope'"), std::string::npos) << r.err;
  proxnav::testing::write_text(tmp / "bad.yaml", "area: {size: [2, 2]}\npeople:\n  - {x: 0, why: 1}\n");
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "bad.yaml").string() + " --out " + (tmp / "y.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "y.png"));
}

// An image beyond the side limit is an input error, refused before the costmap is built: until
// session 24 a 3000 x 3000-cell area at scale 16 built it first and exited 1.
TEST(CliRender, AnImageBeyondTheLimitIsAnInputError) {
  TempDir tmp;
  proxnav::testing::write_text(tmp / "big.yaml", "area: {size: [3, 3], resolution: 0.001}\n");
  const auto r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "big.yaml").string() + " --scale 16 --out " +
                             (tmp / "big.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: image would be 48000 x 48046 pixels (limit 16384); lower the scale\n");
  EXPECT_FALSE(std::filesystem::exists(tmp / "big.png"));
}

// A person's activity must name a profile (a typo drew the "default" zone without a word),
// person ids are unique, as in scenarios, and the robot takes x, y, yaw only.
TEST(CliRender, UnknownActivityAndDuplicateIdAreLocated) {
  TempDir tmp;
  proxnav::testing::write_text(tmp / "a.yaml", "area: {size: [2, 2]}\npeople:\n  - {id: a, x: 0, y: 0, activity: cookin}\n");
  auto r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "a.yaml").string() + " --out " + (tmp / "a.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a.yaml:3:35: people[0].activity: unknown activity 'cookin' (profiles: cooking, running,"),
            std::string::npos)
      << r.err;
  proxnav::testing::write_text(tmp / "d.yaml", "area: {size: [2, 2]}\npeople:\n  - {id: a, x: 0, y: 0}\n  - {id: a, x: 1, y: 1}\n");
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "d.yaml").string() + " --out " + (tmp / "d.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("d.yaml:4:10: people[1].id: duplicate person id 'a'"), std::string::npos) << r.err;
  // The robot's keys are checked too (a radius was ignored without a word).
  proxnav::testing::write_text(tmp / "r.yaml", "area: {size: [2, 2]}\nrobot: {x: 0, y: 0, radius: 1}\n");
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "r.yaml").string() + " --out " + (tmp / "r.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("r.yaml:2:21: robot: unknown key 'radius' (x|y|yaw)"), std::string::npos) << r.err;
  // A person's radius is a body's: a disc of 1e300 m hung the drawing (cairo_arc) for minutes.
  for (const char* radius : {"1e300", "0", "-1"}) {
    proxnav::testing::write_text(tmp / "b.yaml", std::string("area: {size: [2, 2]}\npeople:\n  - {id: a, x: 0, y: 0, radius: ") +
                                                     radius + "}\n");
    r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "b.yaml").string() + " --out " + (tmp / "b.png").string());
    EXPECT_EQ(r.exit_code, 2) << radius;
    EXPECT_NE(r.err.find("b.yaml:3:33: people[0].radius: expected a radius > 0 and <= 5 [m]"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(tmp / "b.png"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "a.png"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "d.png"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "r.png"));
}

// A file the config names that is missing (or a directory) is reported at its key in the config,
// as scenarios do; the map loader alone said "maps/none.yaml: cannot open map YAML file".
TEST(CliRender, MissingFilesAreLocatedInTheConfig) {
  TempDir tmp;
  const auto render = [&](const std::string& name, const std::string& text) {
    proxnav::testing::write_text(tmp / name, text);
    return run_command(std::string(PROXNAV_EXE) + " render " + (tmp / name).string() + " --out " +
                       (tmp / "x.png").string());
  };
  auto r = render("m.yaml", "title: t\nmap: maps/none.yaml\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "m.yaml").string() + ":2:6: map: file not found: " +
                       (tmp / "maps/none.yaml").string() + "\n");
  r = render("d.yaml", "map: " + tmp.path().string() + "\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "d.yaml").string() + ":1:6: map: expected a file, found a directory: " +
                       tmp.path().string() + "\n");
  r = render("n.yaml", "area: {size: [2, 2]}\nnav2_params: none.yaml\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "n.yaml").string() + ":2:14: nav2_params: file not found: " +
                       (tmp / "none.yaml").string() + "\n");
  r = render("p.yaml", "area: {size: [2, 2]}\nprofiles_file: none.yaml\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "p.yaml").string() + ":2:16: profiles_file: file not found: " +
                       (tmp / "none.yaml").string() + "\n");
  EXPECT_FALSE(std::filesystem::exists(tmp / "x.png"));
}

// An unknown layer lists the layers there are; one named by the config's render.layer is located
// there, one named by --layer says so and names the config (both printed only the list).
TEST(CliRender, UnknownLayerIsLocatedAndListsTheLayers) {
  TempDir tmp;
  const std::string cfg = (source_dir() / "scenarios/render/activity_shapes.yaml").string();
  auto r = run_command(std::string(PROXNAV_EXE) + " render " + cfg + " --layer nope --out " + (tmp / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --layer: no layer named 'nope' in " + cfg + " (master|social_layer)\n");
  const std::string area = "area: {size: [2, 2]}\ncostmap: {plugins: [social_layer, people_filter]}\n";
  proxnav::testing::write_text(tmp / "l.yaml", area + "render: {layer: nope}\n");
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "l.yaml").string() + " --out " + (tmp / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "l.yaml").string() +
                       ":3:17: render.layer: no layer named 'nope' (master|social_layer|people_filter)\n");
  proxnav::testing::write_text(tmp / "f.yaml", area + "render: {layer: people_filter}\n");
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "f.yaml").string() + " --out " + (tmp / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: " + (tmp / "f.yaml").string() +
                       ":3:17: render.layer: layer 'people_filter' keeps no grid of its own (it edits the master in place)\n");
  // --layer overrides the config's choice, as before.
  r = run_command(std::string(PROXNAV_EXE) + " render " + (tmp / "l.yaml").string() + " --layer social_layer --out " +
                  (tmp / "x.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// An --out that is one of the render's inputs (the config itself, the map's YAML or image) would
// replace it without a word: an input error before anything is written.
TEST(CliRender, AnOutThatOverwritesAnInputIsRefused) {
  TempDir tmp;
  for (const char* f : {"house.yaml", "house.pgm"})  // a copy: a regression overwrites only it
    std::filesystem::copy_file(source_dir() / "scenarios/maps" / f, tmp / f);
  const std::string config = "map: house.yaml\npeople:\n  - {id: a, x: 0, y: -3, activity: standing}\n";
  proxnav::testing::write_text(tmp / "r.yaml", config);
  const std::string render = std::string(PROXNAV_EXE) + " render " + (tmp / "r.yaml").string() + " --out ";
  auto r = run_command(render + (tmp / "r.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, "error: --out " + (tmp / "r.yaml").string() + " is the input file\n");
  EXPECT_EQ(proxnav::testing::read_text(tmp / "r.yaml"), config);
  const std::string pgm = (tmp / "house.pgm").string();
  const std::string before = proxnav::testing::read_text(pgm);
  r = run_command(render + pgm);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, "error: --out " + pgm + " is the map image " + (tmp / "r.yaml").string() + " reads\n");
  EXPECT_EQ(proxnav::testing::read_text(pgm), before);
  r = run_command(render + (tmp / "r.png").string());  // any other file is written
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// --costs writes the drawn grid's costs as numbers: a researcher checks cells without decoding
// colours (a person's disc and arrow cover the cells under them in the picture).
TEST(CliRender, CostsCsvHoldsTheDrawnGridsCells) {
  TempDir tmp;
  proxnav::testing::write_text(tmp / "r.yaml", "area: {size: [3, 3], origin: [0, 0], resolution: 0.05}\n"
                                               "people:\n  - {id: p1, x: 1.5, y: 1.5, yaw: 0, activity: standing}\n");
  const std::string base = std::string(PROXNAV_EXE) + " render " + (tmp / "r.yaml").string() + " --out " +
                           (tmp / "r.png").string();
  auto r = run_command(base + " --layer social_layer --costs " + (tmp / "c.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(3600 cells)"), std::string::npos) << r.out;
  const std::string csv = proxnav::testing::read_text(tmp / "c.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "mx,my,x_m,y_m,cost");
  // The cell holding her centre is lethal (the intimate disc). The corner cell, 2.086 m behind
  // her on the diagonal: standing's sigma 1.0 m behind and at the side, so
  // 254 exp(-(1.475^2 + 1.475^2) / 2) = 28.8, truncated to 28.
  EXPECT_NE(csv.find("\n30,30,1.525,1.525,254\n"), std::string::npos);
  EXPECT_NE(csv.find("\n0,0,0.025,0.025,28\n"), std::string::npos);
  EXPECT_NE(csv.find("\n1,0,0.075,0.025,"), std::string::npos);  // centres to the nanometre
  // The same path for both outputs, or an input, is refused before anything is written.
  r = run_command(base + " --costs " + (tmp / "r.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --costs " + (tmp / "r.png").string() + " is the --out file\n");
  r = run_command(base + " --costs " + (tmp / "r.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "error: --costs " + (tmp / "r.yaml").string() + " is the input file\n");
}
