// Nav2 map_server maps: YAML metadata + PGM/PNG image, loaded into and saved from a Costmap2D.
// Used by the static layer (scenario maps), `proxnav map-info` and `proxnav map-from-walls`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "proxnav/costmap/costmap_2d.hpp"

namespace proxnav::io {

/// How image pixels become costs (Nav2 `mode`).
enum class MapMode { kTrinary, kScale, kRaw };

std::string to_string(MapMode m);

/// The YAML's content (Nav2 keys). The image path is resolved against the YAML's directory.
struct MapMetadata {
  std::filesystem::path image;    ///< resolved path of the PGM/PNG
  double resolution = 0.05;       ///< [m/cell]
  double origin_x = 0.0;          ///< [m] world position of the lower-left corner
  double origin_y = 0.0;          ///< [m]
  double origin_yaw = 0.0;        ///< [rad] kept for completeness; like Nav2, not applied
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

struct LoadedMap {
  costmap::Costmap2D map;
  MapMetadata meta;
};

/// Size limits checked before any allocation.
inline constexpr int kMaxMapSide = 20000;             ///< [cells]
inline constexpr long long kMaxMapCells = 100000000;  ///< [cells]
/// Cell sizes every map (map_server, walls file, render area) must lie in [m/cell]: the layers'
/// kernels are sized in cells (a 1.2 m personal zone at 1 µm per cell asked for terabytes).
inline constexpr double kMinResolution = 0.001;
inline constexpr double kMaxResolution = 100.0;
/// |origin x| and |origin y| [m]: the walls' bound (simulation::kMaxWallCoordinateM), UTM fits.
inline constexpr double kMaxOriginM = 1e9;

/// Loads a map_server YAML and its image. First image row = top of the map.
///   p = (255 - v) / 255 (p = v / 255 if negate); alpha < 255 in scale mode -> 255 (unknown)
///   trinary: p > occupied_thresh -> 254, p < free_thresh -> 0, else 255
///   scale:   as trinary at both ends, else q = rint(100 (p - free) / (occ - free)) and
///            cost = (uint8)(254 q / 100) (q = 100 -> 254), the Nav2 map_io + StaticLayer chain
///   raw:     cost = v (negate ignored, as Nav2)
/// Throws LoadError (file:line:col of the YAML node, or the image and the header position).
LoadedMap load_map_server_file(const std::filesystem::path& yaml);
/// Same, only the grid.
costmap::Costmap2D load_map_server(const std::filesystem::path& yaml);
/// Same from memory: `yaml_text` is labelled `file` in messages, `image_bytes` is the PGM/PNG the
/// YAML's `image:` names (resolved against `base_dir` for meta.image and messages; not opened).
LoadedMap parse_map_server(const std::string& yaml_text, const std::string& file,
                           const std::string& image_bytes, const std::filesystem::path& base_dir = {});

/// Cost of a pixel of brightness `shade` (0 black .. 1 white; Nav2 map_io's mean of the colour
/// quanta, with alpha averaged in under trinary when the image has an alpha channel), as Nav2's
/// map_io makes it an OccupancyGrid value and StaticLayer::interpretValue a cost (unknown kept
/// as 255, lethal threshold 100, trinary_costmap false):
/// - trinary: occupancy (1 − shade, or shade with negate) above occupied_thresh → 254, below
///   free_thresh → 0, else 255;
/// - scale: the same, but a pixel that is not opaque is 255, and occupancies between the
///   thresholds are graded: q = rint(100 (occ − free) / (occupied − free)), cost ⌊q/100 · 254⌋;
/// - raw: q = round(255 · shade) is the OccupancyGrid value itself: 100 → 254, 0..99 →
///   ⌊q/100 · 254⌋, above 100 → 255 (so a black pixel is free, pixel 100 lethal).
std::uint8_t shade_to_cost(double shade, bool opaque, const MapMetadata& meta);
/// shade_to_cost of an 8-bit grey pixel `v` (shade v/255) of an image without alpha channel in
/// trinary and raw modes; `alpha` (0..255) only decides opacity in scale mode.
std::uint8_t pixel_to_cost(std::uint8_t v, std::uint8_t alpha, const MapMetadata& meta);

struct SaveOptions {
  MapMode mode = MapMode::kTrinary;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  double origin_yaw = 0.0;  ///< [rad] written into the YAML
};

/// The image save_map_server writes beside `yaml`: the same stem, .png in scale mode (grey +
/// alpha), else .pgm.
std::filesystem::path map_image_path(const std::filesystem::path& yaml, MapMode mode);

/// Writes `<yaml>` and its image beside it (same stem; .pgm P5 for trinary and raw, .png grey +
/// alpha for scale, since PGM cannot hold unknown cells), both atomically.
/// Pixels are chosen so that loading the result gives back the same grid wherever the mode can
/// express the cost: trinary writes 254 -> 0 (black), 0 -> 254 (white), 255 -> 205 (grey), and
/// 253 -> black, 1..252 -> white; scale writes the pixel that loads back to the nearest cost; raw
/// writes the OccupancyGrid value (0..100, 255 unknown) that loads back to the nearest cost, as
/// Nav2's map_saver does (raw keeps 101 levels: 0, 2, 5, ..., 251, 254 and 255). Throws std::runtime_error on I/O failure, std::invalid_argument
/// on bad thresholds.
void save_map_server(const costmap::Costmap2D& map, const std::filesystem::path& yaml,
                     const SaveOptions& options = {});

}  // namespace proxnav::io
