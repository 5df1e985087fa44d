// Scenario loading: a proxnav scenario YAML or a PedSim scenario XML into a WorldSpec plus the
// map, walls file and costmap configuration it names. The format is documented in the README.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/proxemics/costmap_config.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::io {

struct Scenario {
  std::string name;                                  ///< `name:` or the file's stem
  std::filesystem::path source;                      ///< the file it came from
  simulation::WorldSpec world;
  std::optional<std::filesystem::path> map_yaml;     ///< map_server YAML for the static layer
  std::optional<std::filesystem::path> walls_file;   ///< walls file the segments came from
  std::optional<std::filesystem::path> map_image;    ///< the image `map_yaml` names, once read
  std::optional<proxemics::CostmapConfig> costmap;   ///< `costmap:` section (absent: defaults)
  /// `rates.planner` [Hz]: the navigator's replan rate (mission_from_scenario applies it; a
  /// mission's navigation.replan_frequency overrides it). Absent: the navigator's 1 Hz.
  std::optional<double> planner_hz;
  /// Things the file asked for that proxnav does not simulate, e.g. "queue info_desk".
  std::vector<std::string> unsupported;
  /// Where the file names an activity (people, regions): checked by check_activities once the
  /// run's profile catalog is known (a mission may add profiles).
  struct ActivityMention {
    std::string activity;
    int line = 0, column = 0;  ///< 1-based, in `source`
    std::string key_path;      ///< e.g. "people[0].activity"
  };
  std::vector<ActivityMention> activity_mentions;  ///< located in `source`
  /// Where the file places what must lie on the map (robot start, waypoints, active people: a
  /// scripted person's first script row, where the script puts her from the first tick): checked
  /// by check_on_map once the map is read.
  struct PlaceMention {
    double x = 0.0, y = 0.0;  ///< [m]
    int line = 0, column = 0;  ///< 1-based, in `source`
    std::string key_path;      ///< e.g. "waypoints[3]"
    bool robot_start = false;  ///< the robot's start (check_robot_start checks its disc too)
  };
  std::vector<PlaceMention> place_mentions;
  /// The grid of `map_yaml`, once read (load_scenario, a mission's inline scenario; absent after
  /// parse_scenario_yaml alone, and mission_from_scenario then reads it).
  std::optional<costmap::Costmap2D> static_map;
};

/// The files `scenario` was read from, each with what it is: the scenario file, its walls file,
/// map YAML and map image ("the map image s.yaml reads"). Outputs are checked against them.
std::vector<std::pair<std::filesystem::path, std::string>> scenario_inputs(const Scenario& scenario);

/// Throws LoadError at the first activity the scenario names that `catalog` has no profile for
/// ("unknown activity 'x' (profiles: ...)"): the social layer would silently draw "default".
void check_activities(const Scenario& scenario, const proxemics::ProfileCatalog& catalog);

/// "(x, y) is off the map, which covers x a..b, y c..d m", numbers in shortest round-trip form
/// (-0 as 0), or "" when the point lies on `map` (its cells span [origin, origin + size)).
std::string off_map_text(double x, double y, const costmap::Costmap2D& map);

/// Throws LoadError at the first place the scenario puts off `map` ("robot.start: " +
/// off_map_text): the run would fail at its first plan, or never see the person.
void check_on_map(const Scenario& scenario, const costmap::Costmap2D& map);

/// "puts the robot (radius 0.22 m) on an occupied map cell at (4.975, -4.975)" (or "on the wall
/// segment ...", "on person p1 ..."), or "" when the robot's disc at its start overlaps nothing:
/// no lethal cell of `map` (cost 254, the costmap's occupied cells; an inflated cost near a wall
/// is not one), no segment of the world's walls, no active person's disc where she stands from
/// the first tick. A start that does overlap one would record a collision the robot never made.
/// `map` null: the walls and the people only (a scenario without a map: its walls are the
/// truth, and the cells rasterised from them reach up to a cell beyond them).
std::string robot_start_blocked_text(const simulation::WorldSpec& world, const costmap::Costmap2D* map);

/// Throws LoadError at the scenario's robot start when robot_start_blocked_text finds it blocked
/// ("robot.start: (5, -5) puts the robot (radius 0.22 m) on ..."); nothing without a given start.
/// `map` null for a scenario without a map (walls-only YAML, PedSim).
void check_robot_start(const Scenario& scenario, const costmap::Costmap2D* map);

/// Reads the map_server map a scenario names into static_map, derives the walls from its occupied
/// cells when the scenario gives none, and runs check_on_map and check_robot_start. Nothing to do
/// without `map_yaml`.
void read_scenario_map(Scenario& scenario);

/// Loads a scenario by extension: ".xml" is PedSim XML (agents spread with `seed`), anything
/// else scenario YAML. Throws LoadError (file:line:col, key path) on any problem. A map the
/// scenario names is read (read_scenario_map).
Scenario load_scenario(const std::filesystem::path& path, std::uint64_t seed = 0);

/// Parses scenario YAML text; `file` labels errors, relative paths resolve against base_dir.
/// map: and walls: files are checked to exist, and a walls file is read; the map itself is read
/// only by read_scenario_map (load_scenario calls it). `key_root` is the key path of
/// the scenario inside a larger file ("scenario" in a mission): messages name keys below it.
Scenario parse_scenario_yaml(const std::string& text, const std::string& file,
                             const std::filesystem::path& base_dir, const std::string& key_root = "");

/// Wall segments from a grid's cells with cost >= threshold: horizontal runs of such cells are
/// merged, runs with the same columns in consecutive rows merged into boxes, 4 edges per box
/// (io::box_edges order).
std::vector<geometry::Segment> segments_from_occupied_cells(const costmap::Costmap2D& map,
                                                            std::uint8_t threshold = 254);

/// Limits checked before anything is allocated.
inline constexpr std::size_t kMaxScenarioPeople = 10000;
inline constexpr std::size_t kMaxScenarioWaypoints = 100000;
inline constexpr std::size_t kMaxScenarioWalls = 1000000;
inline constexpr std::size_t kMaxScenarioListItems = 100000;  ///< route, script, polygon lengths

/// The map of a scenario that names no map_server map (mission_from_scenario): its walls
/// rasterised with cells of kWallsMapResolution over everything plus a kWallsMapMargin border.
inline constexpr double kWallsMapResolution = 0.05;  ///< [m/cell]
inline constexpr double kWallsMapMargin = 1.0;       ///< [m]

/// The grid of such a map: size_x x size_y cells, its origin snapped to the resolution [m].
struct WallsMapGrid {
  int size_x = 0, size_y = 0;
  double origin_x = 0.0, origin_y = 0.0;
};

/// What that map must cover (the walls, robot start, people and waypoints), grown point by point
/// as a loader reads the scenario, so the loader can name the element that takes it past the
/// map_server size limits (kMaxMapSide cells a side, kMaxMapCells in all); rasterise_walls sizes
/// its grid with it.
class WallsMapExtent {
 public:
  void grow(double x, double y);
  /// The grid over what was grown plus `margin_m` on every side; std::nullopt when nothing was
  /// grown or the grid would exceed the size limits.
  std::optional<WallsMapGrid> grid(double resolution_m = kWallsMapResolution,
                                   double margin_m = kWallsMapMargin) const;
  /// True while nothing was grown or the default grid (kWallsMapResolution, kWallsMapMargin)
  /// keeps within the limits.
  bool fits() const;
  /// "the scenario span W x H m: more than the map size limit (its walls are rasterised at ...:
  /// 998 m a side at most)"; "" while it fits.
  std::string span_error() const;

 private:
  bool empty() const { return x0_ > x1_; }
  double x0_ = 1.0, y0_ = 1.0, x1_ = 0.0, y1_ = 0.0;  // empty until the first grow()
};

}  // namespace proxnav::io
