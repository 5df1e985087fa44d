// `proxnav simulate SCENARIO --goal X Y [YAW]`: drives the robot of a scenario to one pose with the
// full navigation stack (no PDDL) and writes DIR/metrics.json, DIR/trajectory.csv, DIR/mission.png.
// Exit codes: 0 goal reached, 1 not reached (the reason on stderr), 2 input error, 130 cancelled
// by SIGINT, 143 by SIGTERM.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "mission_cli.hpp"
#include "number_options.hpp"
#include "path_options.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/io/mission_output.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/navigation_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"

namespace proxnav::cli {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::vector<double> goal;
  std::string out;
  std::uint64_t seed = 1;
  int threads = 1;  // set by add_threads_option
  std::string condition = "proposed";
  double max_time_s = 600.0;
  std::string navigation;      // a YAML file with a mission's navigation: keys
  std::string navigation_key;  // where in it ("" = its root)
  bool quiet = false;
  bool json = false;
};

int simulate(const SimulateArgs& a) {
  const io::Scenario scenario = io::load_scenario(a.scenario, a.seed);
  mission::MissionSpec spec;
  try {
    spec = io::mission_from_scenario(scenario);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << a.scenario << ": " << e.what() << "\n";
    return kExitInputError;
  }
  io::check_activities(scenario, spec.profiles);
  spec.name = "simulate_" + scenario.name;
  spec.condition = *mission::condition_from_string(a.condition);
  spec.limits.max_time_s = a.max_time_s;
  if (!a.navigation.empty()) {
    // On top of the scenario's (its rates.planner stays the replan rate unless the file sets
    // replan_frequency), as a mission's navigation: block is.
    spec.navigation = io::parse_navigator_params_text(
        read_file_limited(a.navigation, kMaxTextFileBytes, "navigation file"), a.navigation, a.navigation_key,
        spec.navigation);
    spec.inputs.emplace_back(a.navigation, "the navigation file");
  } else if (!a.navigation_key.empty()) {
    std::cerr << "error: --navigation-key needs --navigation FILE\n";
    return kExitInputError;
  }
  if (const std::string off = io::off_map_text(a.goal[0], a.goal[1], spec.static_map); !off.empty()) {
    std::cerr << "error: --goal: " << off << "\n";
    return kExitInputError;
  }
  spec.goto_goal = geometry::Pose2D{a.goal[0], a.goal[1], a.goal.size() > 2 ? geometry::normalize_angle(a.goal[2]) : 0.0};
  // With a yaw the robot turns in place at the goal until it is within the move action's yaw
  // tolerance; without one the goal is a position.
  spec.actions.move.tolerance.check_yaw = a.goal.size() > 2;
  const std::filesystem::path out = a.out.empty() ? default_output_dir(spec.name) : std::filesystem::path(a.out);
  const auto inputs = spec.inputs;
  std::unique_ptr<mission::MissionRunner> runner;
  try {
    runner = std::make_unique<mission::MissionRunner>(std::move(spec), a.seed, run_options(a.threads));
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << a.scenario << ": " << e.what() << "\n";
    return kExitInputError;
  }
  if (!prepare_output_dir(out, io::mission_output_names(), inputs)) return kExitInputError;
  const mission::MissionResult result = run_with_status(*runner, a.quiet);
  io::MissionOutputOptions options;
  options.seed = a.seed;
  options.plan = false;
  options.events = false;
  io::write_mission_outputs(result, *runner, out, options);
  if (a.json) {
    std::cout << io::json_text(io::mission_metrics_json(result, runner->spec(), a.seed)) << "\n";
  } else {
    print_mission_summary(std::cout, result, runner->spec(), a.seed, out.string());
  }
  if (!result.success) {
    std::cerr << "error: goal (" << a.goal[0] << ", " << a.goal[1] << ") not reached: " << result.reason << "\n";
  }
  return mission_exit_code(result);
}

void register_simulate(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<SimulateArgs>();
  auto* s = app.add_subcommand("simulate", "Drive the scenario's robot to a goal pose and measure the run");
  s->add_option("SCENARIO", args->scenario, "Scenario file (YAML or PedSim XML)")->required()->check(CLI::ExistingFile);
  s->add_option("--goal", args->goal,
                "Goal X Y, or X Y YAW (2 or 3 values) [m, m, rad]; with YAW the robot turns to it at the goal")
      ->required()
      ->expected(1, 3)  // 2 or 3, checked below: with (2, 3) the help read "FLOAT x 2"
      ->type_name("X Y [YAW]")
      ->check(kFiniteNumber);
  s->add_option("--out", args->out, "Output directory (default: out/simulate_<scenario name>)")->check(kNonEmptyPath);
  add_seed_option(*s, args->seed, "Random seed");
  add_threads_option(*s, args->threads);
  s->add_option("--condition", args->condition, "proposed|default|concentric")
      ->check(CLI::IsMember({"proposed", "default", "concentric"}))
      ->capture_default_str();
  s->add_option("--max-time", args->max_time_s, "Simulated time limit [s], at most 86400 (one day)")
      ->check(positive_up_to(mission::kMaxMissionTime))
      ->capture_default_str();
  s->add_option("--navigation", args->navigation,
                 "YAML file with the keys of a mission's navigation: block (planner, controller, goal_checker, ...)")
      ->check(CLI::ExistingFile);
  s->add_option("--navigation-key", args->navigation_key,
                "Dot-separated path of the block in that file, e.g. navigation (default: its root)");
  s->add_flag("--quiet", args->quiet, "No live status on stderr");
  s->add_flag("--json", args->json, "Print metrics.json on stdout instead of the summary");
  s->footer("Writes DIR/metrics.json, DIR/trajectory.csv and DIR/mission.png.\n"
            "Exit: 0 goal reached, 1 not reached (reason on stderr), 2 input error, 130 cancelled by Ctrl-C "
            "(SIGINT), 143 by SIGTERM.");
  s->callback([&ctx, args] {
    if (args->goal.size() < 2) throw CLI::ValidationError("--goal", "expected X Y or X Y YAW, got 1 value");
    ctx.exit_code = simulate(*args);
  });
}

const RegisterCommand kReg(&register_simulate);

}  // namespace
}  // namespace proxnav::cli
