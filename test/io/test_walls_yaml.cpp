// Walls files: parsing, located errors, box edges, rasterisation, and the bundled house layout.
#include <gtest/gtest.h>

#include "proxnav/common/load_error.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/walls_yaml.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::io {
namespace {

const char* kSmall = R"(resolution: 0.1
origin: [0.0, 0.0]
size: [2.0, 1.0]
wall_thickness: 0.2
walls:
  - [0.0, 0.5, 2.0, 0.5]
boxes:
  - [0.2, 0.0, 0.4, 0.2]
)";

std::string error_of(const std::string& text) {
  try {
    parse_walls(text, "w.yaml");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

TEST(WallsYaml, ParsesAndRasterises) {
  const WallsFile w = parse_walls(kSmall, "w.yaml");
  ASSERT_EQ(w.walls.size(), 1u);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_DOUBLE_EQ(w.walls[0].b.x(), 2.0);
  EXPECT_DOUBLE_EQ(w.boxes[0].max.y(), 0.2);
  EXPECT_EQ(all_segments(w).size(), 5u);
  const auto e = box_edges(w.boxes[0]);
  EXPECT_DOUBLE_EQ(e[1].a.x(), 0.4);
  EXPECT_DOUBLE_EQ(e[1].b.y(), 0.2);

  const costmap::Costmap2D m = rasterise_walls(w);
  EXPECT_EQ(m.size_x(), 20);
  EXPECT_EQ(m.size_y(), 10);
  // Wall y = 0.5, 0.2 thick: rows with centres 0.45 and 0.55 (rows 4, 5), full width.
  int lethal = 0;
  for (auto v : m.data()) lethal += v == costmap::kLethalObstacle;
  EXPECT_EQ(lethal, 40 + 4);  // wall + 2x2 box
  EXPECT_EQ(m.cost(0, 4), 254);
  EXPECT_EQ(m.cost(19, 5), 254);
  EXPECT_EQ(m.cost(0, 3), 0);
  EXPECT_EQ(m.cost(2, 0), 254);
  EXPECT_EQ(m.cost(3, 1), 254);
  EXPECT_EQ(m.cost(4, 1), 0);
}

TEST(WallsYaml, Errors) {
  // A wall from -1e308 to 1e308 has an infinite length: it was never drawn (0 occupied cells).
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\nwalls:\n  - [-1e308, 0.5, 1e308, 0.5]\n"),
            "w.yaml:5:6: wall: expected a coordinate within ±1e9 m of the origin");
  // A second document was dropped without a word (its boxes missing from the map).
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\n---\nboxes:\n  - [0, 0, 1, 1]\n"),
            "w.yaml:4:1: a second YAML document (a walls file holds one; the first would be read and this one ignored)");
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\nwalls:\n  - [0, 0, 1]\n"),
            "w.yaml:5:5: wall: expected [x1, y1, x2, y2] in metres");
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\nboxes:\n  - [1, 0, 0, 1]\n"),
            "w.yaml:5:5: box: expected xmin <= xmax and ymin <= ymax");
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\nwalls:\n  - [0, 0, a, 1]\n"),
            "w.yaml:5:12: wall: expected a number, found 'a'");
  EXPECT_EQ(error_of("resolution: 0\norigin: [0, 0]\nsize: [1, 1]\n"),
            "w.yaml:1:13: 'resolution': expected a number from 0.001 to 100 [m/cell]");
  EXPECT_EQ(error_of("resolution: 1e300\norigin: [0, 0]\nsize: [1, 1]\n"),
            "w.yaml:1:13: 'resolution': expected a number from 0.001 to 100 [m/cell]");
  EXPECT_EQ(error_of("resolution: 0.001\norigin: [0, 0]\nsize: [100, 100]\n"),
            "w.yaml:3:7: 'size': a map of 100000x100000 cells is outside the limits (1..20000 per side, "
            "100000000 cells)");
  // Counted in floating point (a cast to an integer printed -9223372036854775808), and located.
  EXPECT_EQ(error_of("resolution: 0.05\norigin: [0, 0]\nsize: [1e308, 2]\n"),
            "w.yaml:3:7: 'size': a map of over 1e15x40 cells is outside the limits (1..20000 per side, "
            "100000000 cells)");
  // Sides within the limit, the cell count beyond it: the message names the count.
  EXPECT_EQ(error_of("resolution: 0.05\norigin: [0, 0]\nsize: [1000, 1000]\n"),
            "w.yaml:3:7: 'size': a map of 20000x20000 cells is outside the limits (400000000 cells, more than "
            "100000000)");
  // Rasterising cost: 10 walls 2000 m thick over a 10^8-cell map visit 10^9 cells (23 s for
  // 100 such walls until session 24); the eleventh is refused, at its place.
  std::string thick = "resolution: 0.1\norigin: [0, 0]\nsize: [1000, 1000]\nwall_thickness: 2000\nwalls:\n";
  for (int i = 0; i < 11; ++i) thick += "  - [0, " + std::to_string(5 * i) + ", 1000, " + std::to_string(1000 - 5 * i) + "]\n";
  EXPECT_EQ(error_of(thick),
            "w.yaml:16:5: wall: the walls and boxes up to here cover more than 1000000000 cells of the map in all "
            "(thick or map-wide ones overlap); use fewer, thinner or smaller ones");
  // Read for its segments only (a scenario's walls file), thickness plays no part: no budget.
  EXPECT_EQ(parse_walls(thick, "w.yaml", /*for_raster=*/false).walls.size(), 11u);
  EXPECT_EQ(error_of("origin: [0, 0]\nsize: [1, 1]\n"), "w.yaml: resolution: missing required key [m/cell]");
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0]\nsize: [1, 1]\ndoors: []\n"),
            "w.yaml:4:1: unknown key 'doors' (expected resolution, origin, size, wall_thickness, walls, boxes)");
  EXPECT_EQ(error_of("resolution: 0.1\norigin: [0, 0\n").substr(0, 9), "w.yaml:3:");
  EXPECT_EQ(error_of("- 1\n"), "w.yaml:1:1: expected a mapping with resolution, origin, size, walls");
}

// The bundled house: the layout every helper relies on (robot home, standing person, doorway).
TEST(WallsYaml, BundledHouse) {
  const auto dir = proxnav::testing::source_dir() / "scenarios/maps";
  const WallsFile w = load_walls(dir / "house_walls.yaml");
  const costmap::Costmap2D m = rasterise_walls(w);
  EXPECT_EQ(m.size_x(), 400);
  EXPECT_EQ(m.size_y(), 300);
  // The committed house.yaml/pgm is exactly the rasterised walls file.
  const costmap::Costmap2D saved = load_map_server(dir / "house.yaml");
  EXPECT_TRUE(saved.same_geometry(m));
  EXPECT_EQ(saved.data(), m.data());

  auto free_disc = [&](double cx, double cy, double r) {
    for (double y = cy - r; y <= cy + r; y += 0.025)
      for (double x = cx - r; x <= cx + r; x += 0.025)
        if (std::hypot(x - cx, y - cy) <= r && *m.cost_at(x, y) != 0) return false;
    return true;
  };
  EXPECT_TRUE(free_disc(-1.0, -3.0, 1.5));  // robot home
  EXPECT_TRUE(free_disc(2.5, -3.0, 1.5));   // standing person
  for (double x = -1.0; x <= 2.5; x += 0.025) EXPECT_EQ(*m.cost_at(x, -3.0), 0);
  // Doorway living room -> kitchen: 1.2 m of free cells at x = 5, walls just outside it.
  int free_cells = 0;
  for (double y = -3.575; y < -2.4; y += 0.05) free_cells += *m.cost_at(5.0, y) == 0;
  EXPECT_EQ(free_cells, 24);
  EXPECT_EQ(*m.cost_at(5.0, -3.625), 254);
  EXPECT_EQ(*m.cost_at(5.0, -2.375), 254);
  // Doors in the y = 0 wall and the walls around them.
  EXPECT_EQ(*m.cost_at(-2.5, 0.0), 0);
  EXPECT_EQ(*m.cost_at(6.0, 0.0), 0);
  EXPECT_EQ(*m.cost_at(10.5, 0.0), 0);
  EXPECT_EQ(*m.cost_at(0.0, 0.0), 254);
  EXPECT_EQ(*m.cost_at(-5.0, 2.0), 254);
  EXPECT_EQ(*m.cost_at(8.0, 3.0), 254);
  EXPECT_EQ(*m.cost_at(-3.5, -5.7), 254);  // table
  EXPECT_EQ(*m.cost_at(12.6, -3.0), 254);  // kitchen counter
  EXPECT_EQ(*m.cost_at(-3.8, 4.5), 254);   // bed
  EXPECT_EQ(*m.cost_at(9.0, -3.0), 0);     // kitchen floor
}

}  // namespace
}  // namespace proxnav::io
