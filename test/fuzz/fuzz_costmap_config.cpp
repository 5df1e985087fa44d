// Fuzz target: a costmap block (plugins, layer parameters). It must parse or give a LoadError;
// a parsed block must then build a layered costmap and run two updates (a laser scan and a
// person, who then moves) without crashing, whatever parameters it accepted.
#include <cmath>

#include "fuzz_common.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/io/costmap_config_yaml.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"

namespace {
proxnav::costmap::UpdateInput input(double person_x) {
  proxnav::costmap::UpdateInput in;
  in.time_s = person_x;
  in.robot = {1.0, 1.5, 0.0};
  proxnav::geometry::LaserScan scan;
  scan.sensor = in.robot;
  scan.angle_min = -3.0;
  scan.angle_increment = 0.5;
  for (int i = 0; i < 13; ++i) scan.ranges.push_back(0.5 + 0.2 * i);
  in.scans.push_back(scan);
  proxnav::costmap::TrackedPerson p;
  p.id = "p1";
  p.pose = {person_x, 1.5, 0.3};
  p.activity = "standing";
  in.people.push_back(p);
  return in;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] {
    const auto config = proxnav::io::parse_costmap_config_text(text, "fuzz_costmap.yaml");
    // 4 m x 3 m at 0.1 m with a wall along the top.
    proxnav::costmap::Costmap2D map(40, 30, 0.1, 0.0, 0.0, proxnav::costmap::kFreeSpace);
    for (int x = 0; x < 40; ++x) map.set_cost(x, 29, proxnav::costmap::kLethalObstacle);
    auto lc = proxnav::proxemics::build_costmap(config, map, proxnav::proxemics::ProfileCatalog::builtin());
    lc->update(input(2.5));
    lc->update(input(2.7));
  });
  return 0;
}
