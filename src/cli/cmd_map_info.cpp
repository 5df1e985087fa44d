// `proxnav map-info MAP.yaml`: size, resolution, origin and free/occupied/unknown/other counts as JSON.
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "proxnav/io/map_server.hpp"

namespace proxnav::cli {
namespace {
void register_map_info(CLI::App& app, Context& ctx) {
  auto* sub = app.add_subcommand("map-info", "Print a map_server map's size, origin and cell counts as JSON");
  auto path = std::make_shared<std::string>();
  sub->add_option("map", *path, "map_server YAML file")->required();
  sub->callback([&ctx, path] {
    const io::LoadedMap m = io::load_map_server_file(*path);
    // `other`: graded costs 1..253 (scale and raw maps), so the four counts add up to width x height.
    long long free = 0, occupied = 0, unknown = 0, other = 0;
    for (const std::uint8_t c : m.map.data()) {
      if (c == costmap::kNoInformation) ++unknown;
      else if (c == costmap::kLethalObstacle) ++occupied;
      else if (c == costmap::kFreeSpace) ++free;
      else ++other;
    }
    nlohmann::ordered_json j;
    j["width"] = m.map.size_x();
    j["height"] = m.map.size_y();
    j["resolution"] = m.map.resolution();
    j["origin"] = {m.meta.origin_x, m.meta.origin_y, m.meta.origin_yaw};
    j["free"] = free;
    j["occupied"] = occupied;
    j["unknown"] = unknown;
    j["other"] = other;
    std::cout << j.dump() << "\n";
    ctx.exit_code = kExitOk;
  });
}
const RegisterCommand kReg(&register_map_info);
}  // namespace
}  // namespace proxnav::cli
