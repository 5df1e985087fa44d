// End-to-end tests of `proxnav map-from-walls WALLS --out MAP.yaml [--mode M]`: the bundled
// house walls give back the bundled map, and an --out that would overwrite its own image or is
// not a file is an input error before anything is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "proxnav_test/helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace pt = proxnav::testing;

pt::CommandResult map_from_walls(const std::string& args) {
  return pt::run_command(std::string(PROXNAV_EXE) + " map-from-walls " +
                         (pt::source_dir() / "scenarios/maps/house_walls.yaml").string() + " " + args);
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(MapFromWalls, TheHouseWallsGiveTheBundledMap) {
  pt::TempDir dir;
  const auto r = map_from_walls("--out " + (dir / "m.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + (dir / "m.yaml").string() + " (400x300 cells)\n");
  EXPECT_EQ(pt::read_text(dir / "m.pgm"), pt::read_text(pt::source_dir() / "scenarios/maps/house.pgm"));
  EXPECT_EQ(pt::read_text(dir / "m.yaml").rfind("image: m.pgm\nmode: trinary\nresolution: 0.05\n", 0), 0u)
      << pt::read_text(dir / "m.yaml");
}

TEST(MapFromWalls, AnOutThatIsItsOwnImageIsRefused) {
  pt::TempDir dir;
  const auto r = map_from_walls("--out " + (dir / "m.pgm").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("error: --out " + (dir / "m.pgm").string() +
                       ": the map YAML needs another extension than an image's (.pgm), e.g. .yaml"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(entries(dir.path()), 0);
  const auto s = map_from_walls("--mode scale --out " + (dir / "m.png").string());
  EXPECT_EQ(s.exit_code, 2) << s.out;
  EXPECT_EQ(entries(dir.path()), 0);
  // Another mode's image extension too: trinary wrote YAML text into m.png (the image to m.pgm).
  for (const char* other : {"m.png", "m.PGM", "m.jpg"}) {
    const auto t = map_from_walls("--out " + (dir / other).string());
    EXPECT_EQ(t.exit_code, 2) << other << t.out;
    EXPECT_NE(t.err.find("needs another extension than an image's"), std::string::npos) << t.err;
  }
  EXPECT_EQ(entries(dir.path()), 0);
}

TEST(MapFromWalls, AnOutThatIsADirectoryLeavesNoImageBehind) {
  pt::TempDir dir;
  fs::create_directories(dir / "m.yaml");
  const auto r = map_from_walls("--out " + (dir / "m.yaml").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;  // a file that cannot be written, as for run (it was 2)
  EXPECT_NE(r.err.find((dir / "m.yaml").string() + ": cannot write: it exists and is not a regular file"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(entries(dir.path()), 1);  // only the directory
  // The image's path likewise, checked before the image or the YAML is written.
  pt::TempDir other;
  fs::create_directories(other / "m.pgm");
  const auto i = map_from_walls("--out " + (other / "m.yaml").string());
  EXPECT_EQ(i.exit_code, 1) << i.out;
  EXPECT_NE(i.err.find((other / "m.pgm").string() + ": cannot write: it exists and is not a regular file"),
            std::string::npos)
      << i.err;
  EXPECT_EQ(entries(other.path()), 1);
}

// An --out that is the walls file itself, or whose image is (walls.pgm beside walls.yaml), would
// replace the input without a word: an input error before anything is written, whatever the
// spelling (std::filesystem::equivalent: ./, a symlink).
TEST(MapFromWalls, AnOutThatOverwritesTheInputIsRefused) {
  pt::TempDir dir;
  const std::string walls = pt::read_text(pt::source_dir() / "scenarios/maps/house_walls.yaml");
  pt::write_text(dir / "w.yaml", walls);
  const std::string exe = std::string(PROXNAV_EXE) + " map-from-walls ";
  auto r = pt::run_command(exe + (dir / "w.yaml").string() + " --out " + (dir / "w.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, "error: --out " + (dir / "w.yaml").string() + " is the input file\n");
  r = pt::run_command(exe + (dir / "w.yaml").string() + " --out " + (dir / "." / "w.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  fs::create_symlink(dir / "w.yaml", dir / "link.yaml");
  r = pt::run_command(exe + (dir / "w.yaml").string() + " --out " + (dir / "link.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(pt::read_text(dir / "w.yaml"), walls);
  EXPECT_FALSE(fs::exists(dir / "w.pgm"));
  EXPECT_FALSE(fs::exists(dir / "link.pgm"));
  // The image written beside the YAML: a walls file named w2.pgm and --out w2.yaml.
  pt::write_text(dir / "w2.pgm", walls);
  r = pt::run_command(exe + (dir / "w2.pgm").string() + " --out " + (dir / "w2.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(r.err, "error: --out " + (dir / "w2.yaml").string() + ": its image " + (dir / "w2.pgm").string() +
                       " would be the input file\n");
  EXPECT_EQ(pt::read_text(dir / "w2.pgm"), walls);
  EXPECT_FALSE(fs::exists(dir / "w2.yaml"));
}

}  // namespace
