// Mission outputs: plan.txt, events.jsonl, metrics.json, trajectory.csv and mission.png of a run.
// Written by `proxnav run` and `proxnav simulate`, for failed and cancelled missions too.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "proxnav/metrics/recorder.hpp"
#include "proxnav/mission/mission_runner.hpp"

namespace proxnav::io {

struct MissionOutputOptions {
  std::uint64_t seed = 0;  ///< written into metrics.json
  bool plan = true;        ///< DIR/plan.txt
  bool events = true;      ///< DIR/events.jsonl
  bool metrics = true;     ///< DIR/metrics.json
  bool trajectory = true;  ///< DIR/trajectory.csv
  bool picture = true;     ///< DIR/mission.png
};

/// Every file name `run` and `simulate` write into their directory.
std::vector<std::string> mission_output_names();

/// Writes the selected files into `dir` (created if missing), each atomically, as one result
/// (write_output_set): a target that exists and is not a regular file fails the call before any
/// file is written or removed; then an earlier run's metrics.json is removed, and every
/// mission_output_names() file this call does not write (a run's plan.txt and events.jsonl
/// under simulate's outputs), and metrics.json is written last. So a write that fails leaves no
/// metrics.json, and a metrics.json on disk vouches for the files beside it.
/// Returns the paths written. Throws std::runtime_error on I/O failure.
std::vector<std::filesystem::path> write_mission_outputs(const mission::MissionResult& result,
                                                         const mission::MissionRunner& runner,
                                                         const std::filesystem::path& dir,
                                                         const MissionOutputOptions& options = {});

/// Every plan in popf text, the plans after the first each preceded by a "; replan N" line.
std::string mission_plan_text(const mission::MissionResult& result);

/// One JSON object per line: {"time_s", "source", "kind", "action", "progress", "text"}.
std::string mission_events_jsonl(const mission::MissionResult& result);

/// {"mission", "condition", "seed", "success", "cancelled", "reason", "sim_time_s", "ticks",
///  "plans", "actions": [{"label", "plan_index", "start_s", "end_s", "outcome", "reason",
///  "person", "profile"}], "metrics": <io::run_metrics_to_json: whole mission + segments>}.
nlohmann::ordered_json mission_metrics_json(const mission::MissionResult& result,
                                            const mission::MissionSpec& spec, std::uint64_t seed);

/// The recorder's segment marks, rebuilt from the result's metrics segments (each segment's last
/// sample time and tick count), so trajectory.csv labels every sample with its action.
std::vector<metrics::Mark> marks_from_segments(const mission::MissionResult& result);

/// The walls add_wall events put up during the run (the world's walls beyond the mission's
/// own), which the static map does not show.
std::vector<geometry::Segment> walls_added_during_run(const mission::MissionRunner& runner);

/// PNG bytes of the mission picture: static map, social zones at the end, walls added during the
/// run (magenta), the robot's path (one colour per action), people's paths, action start/end
/// markers with numbers, a legend as wide as its longest line.
std::string render_mission_png(const mission::MissionResult& result,
                               const mission::MissionRunner& runner);

}  // namespace proxnav::io
