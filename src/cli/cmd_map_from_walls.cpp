// `proxnav map-from-walls WALLS.yaml --out MAP.yaml [--mode trinary|scale|raw]`: rasterises a
// wall-segment file and saves it in Nav2 map_server format.
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "command_registry.hpp"
#include "input_outputs.hpp"
#include "path_options.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/walls_yaml.hpp"

namespace proxnav::cli {
namespace {
struct MapFromWallsOptions {
  std::string walls;
  std::string out;
  std::string mode = "trinary";
};

void register_map_from_walls(CLI::App& app, Context& ctx) {
  auto* sub = app.add_subcommand("map-from-walls", "Rasterise a walls file into a map_server YAML + image");
  auto o = std::make_shared<MapFromWallsOptions>();
  sub->add_option("walls", o->walls, "walls YAML file")->required();
  sub->add_option("--out", o->out, "output map YAML (the image is written beside it)")->required()->check(kNonEmptyPath);
  sub->add_option("--mode", o->mode, "trinary|scale|raw")
      ->check(CLI::IsMember({"trinary", "scale", "raw"}))
      ->capture_default_str();
  sub->callback([&ctx, o] {
    const io::WallsFile w = io::load_walls(o->walls);
    const costmap::Costmap2D map = io::rasterise_walls(w);
    io::SaveOptions so;
    so.mode = o->mode == "scale" ? io::MapMode::kScale : o->mode == "raw" ? io::MapMode::kRaw : io::MapMode::kTrinary;
    // Neither the YAML nor the image beside it may replace the walls file.
    const std::vector<std::pair<std::filesystem::path, std::string>> inputs{{o->walls, "the input file"}};
    const std::filesystem::path image = io::map_image_path(o->out, so.mode);
    for (const auto& [target, text] : {std::pair{std::filesystem::path(o->out), std::string()},
                                       std::pair{image, ": its image " + image.string()}}) {
      if (const auto what = overwritten_input(target, inputs)) {
        std::cerr << "error: --out " << o->out << text << (text.empty() ? " is " : " would be ") << *what << "\n";
        ctx.exit_code = kExitInputError;
        return;
      }
    }
    try {
      io::save_map_server(map, o->out, so);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: --out " << e.what() << "\n";
      ctx.exit_code = kExitInputError;
      return;
    }
    std::cout << "wrote " << o->out << " (" << map.size_x() << "x" << map.size_y() << " cells)\n";
    ctx.exit_code = kExitOk;
  });
}
const RegisterCommand kReg(&register_map_from_walls);
}  // namespace
}  // namespace proxnav::cli
