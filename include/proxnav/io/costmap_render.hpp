// Pictures of costmaps: Nav2-like colours, people as discs with heading arrows, labels, legend.
// Also the render config file behind `proxnav render` (map or empty area + people + costmap).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/costmap/observations.hpp"
#include "proxnav/io/image.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"

namespace proxnav::io {

/// Colour of one cost: 0 white, 1..252 a pale-yellow -> orange -> crimson ramp, 253 (inscribed)
/// blue, 254 (lethal) black, 255 (unknown) grey.
Rgb cost_colour(std::uint8_t cost);

struct RenderOptions {
  int scale = 2;          ///< pixels per cell (1..16)
  bool labels = true;     ///< activity (or id) above each person
  double label_offset = 0.45;  ///< [m] from the person's disc edge up to the label's baseline
  bool legend = true;     ///< colour legend strip under the map
  std::string title;      ///< printed in the legend strip
  std::optional<geometry::Pose2D> robot;  ///< drawn as a ring with a heading tick
  double robot_radius = 0.22;             ///< [m]
};

/// "" when a grid of cells_x x cells_y renders within the image limit at opt's scale (with its
/// legend), else the reason ("image would be W x H pixels (limit 16384); lower the scale").
std::string image_size_error(int cells_x, int cells_y, const RenderOptions& opt);

/// Renders `grid` (master or one layer's own grid), top of the image = largest y, with `people`
/// on top (disc of their radius, heading arrow unless heading unknown, label = activity).
RgbImage render_costmap(const costmap::Costmap2D& grid, const std::vector<costmap::TrackedPerson>& people,
                        const RenderOptions& options = {});

/// A render config file (format in the README, "Render configs"):
///   title: "Activities in the house"
///   map: ../maps/house.yaml             # map_server YAML (relative to this file), or
///   area: {size: [20, 8], origin: [-10, -4], resolution: 0.05}   # empty free space
///   robot: {x: -1, y: -3, yaw: 0}        # optional
///   people:
///     - {id: cook, x: 11.8, y: -4, yaw: 0, activity: cooking}
///     - {id: guest, x: 6, y: 3, activity: bathroom, heading_known: false}
///     - {id: jogger, x: -2, y: -5.5, yaw: 0, activity: running, speed: 1.5}  # speed [m/s] along yaw
///   profiles: {cooking: {sigma_side: 1.2}}   # optional overrides (profile file format)
///   profiles_file: my_profiles.yaml          # optional, applied before `profiles`
///   nav2_params: params.yaml                 # optional: profiles and radii from a Nav2 file
///   costmap: {...}                           # layers (parse_costmap_config); default: all five
///   render: {scale: 2, layer: master, labels: true, legend: true, label_offset: 0.45}
struct RenderJob {
  std::string file;
  std::string title;
  costmap::Costmap2D map;
  std::vector<costmap::TrackedPerson> people;
  proxemics::CostmapConfig costmap;
  proxemics::ProfileCatalog catalog;
  RenderOptions options;
  std::string layer = "master";
  int layer_line = 0, layer_column = 0;  ///< where `render.layer` is written in `file` (0: it is not)
  /// Every file the job was read from, with what it is: the config ("the input file"), its map
  /// YAML and image, nav2_params, profiles_file; an output must not overwrite one of them.
  std::vector<std::pair<std::filesystem::path, std::string>> inputs;
};

/// Reads a render config. Throws LoadError.
RenderJob load_render_config(const std::filesystem::path& path);

/// Result of rendering a job, or why it could not be (e.g. no layer of that name).
struct RenderResult {
  bool ok = false;
  std::string reason;
  RgbImage image;
  costmap::Costmap2D grid;  ///< the grid drawn (the master or the layer's own), its costs as numbers
};

/// Builds the job's costmap, runs one update with its people, and renders `layer` ("master" or a
/// layer name; empty = the job's own choice). A reason about the job's own choice is located where
/// `render.layer` is written ("FILE:L:C: render.layer: ..."); an unknown `layer` names the file.
RenderResult render_job(const RenderJob& job, const std::string& layer = "");

}  // namespace proxnav::io
