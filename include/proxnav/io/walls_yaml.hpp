// Wall-segment map files: a house drawn as wall segments and filled furniture boxes, in metres.
// Rasterised into a map (map-from-walls) and read by the simulated laser as plain segments.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::io {

/// Filled axis-aligned box [m] (furniture).
struct Box {
  geometry::Vec2 min{0, 0};
  geometry::Vec2 max{0, 0};
};

/// Content of a walls file. Example:
///   resolution: 0.05        # [m/cell] of the generated map
///   origin: [-6.0, -8.0]    # [m] lower-left corner of the map
///   size: [20.0, 15.0]      # [m]
///   wall_thickness: 0.10    # [m]
///   walls:                  # [x1, y1, x2, y2] [m]
///     - [-5, -7, 13, -7]
///   boxes:                  # [xmin, ymin, xmax, ymax] [m], filled
///     - [-4.0, -6.0, -3.0, -5.0]
struct WallsFile {
  double resolution = 0.05;                ///< [m/cell]
  geometry::Vec2 origin{0, 0};             ///< [m]
  geometry::Vec2 size{0, 0};               ///< [m]
  double wall_thickness = 0.10;            ///< [m]
  std::vector<geometry::Segment> walls;    ///< wall centre lines [m]
  std::vector<Box> boxes;                  ///< furniture [m]
};

/// Limits checked while loading.
inline constexpr std::size_t kMaxWallElements = 100000;
/// Most cells rasterising may visit, summed over every wall's and box's box on the map (ten
/// times the largest map; about 2 s): a few KB of thick, map-wide walls ran for hours.
inline constexpr long long kMaxRasterVisits = 1000000000;

/// Reads a walls file. Throws LoadError (file:line:col and what was expected). `for_raster`:
/// it will be rasterised (map-from-walls), so the raster budget (kMaxRasterVisits) applies; a
/// scenario's walls file is read for its segments only, where wall_thickness plays no part.
WallsFile load_walls(const std::filesystem::path& path, bool for_raster = true);
/// Parses walls YAML text; `file` names it in errors.
WallsFile parse_walls(const std::string& text, const std::string& file, bool for_raster = true);

/// The four edges of a box, counter-clockwise from (min.x, min.y).
std::vector<geometry::Segment> box_edges(const Box& b);
/// Every obstacle outline as segments: the walls, then the edges of every box (for the laser).
std::vector<geometry::Segment> all_segments(const WallsFile& w);

/// Rasterises into a grid of round(size / resolution) cells: walls (full width wall_thickness)
/// and boxes lethal (254), everything else free (0).
costmap::Costmap2D rasterise_walls(const WallsFile& w);

}  // namespace proxnav::io
