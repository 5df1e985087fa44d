// `proxnav run MISSION`: loads a mission file, plans, executes it in the simulated world with a
// live status on stderr, prints a summary and writes plan, events, metrics, trajectory, picture.
// Exit codes: 0 every goal achieved, 1 mission failed, 2 input error, 130 cancelled by SIGINT,
// 143 by SIGTERM.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include "command_registry.hpp"
#include "mission_cli.hpp"
#include "number_options.hpp"
#include "path_options.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/io/mission_output.hpp"
#include "proxnav/io/mission_yaml.hpp"

namespace proxnav::cli {
namespace {

struct RunArgs {
  std::string mission;
  std::string out;
  std::uint64_t seed = 1;
  int threads = 1;  // set by add_threads_option
  std::string condition;
  bool quiet = false;
  bool json = false;
};

int run_mission(const RunArgs& a) {
  mission::MissionSpec spec = io::load_mission(a.mission, a.seed);
  if (!a.condition.empty()) {
    const auto c = mission::condition_from_string(a.condition);
    if (!c) {
      std::cerr << "error: --condition: expected proposed, default or concentric, got '" << a.condition << "'\n";
      return kExitInputError;
    }
    spec.condition = *c;
  }
  const std::filesystem::path out = a.out.empty() ? default_output_dir(spec.name) : std::filesystem::path(a.out);
  const auto inputs = spec.inputs;
  std::unique_ptr<mission::MissionRunner> runner;
  try {
    runner = std::make_unique<mission::MissionRunner>(std::move(spec), a.seed, run_options(a.threads));
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << a.mission << ": " << e.what() << "\n";
    return kExitInputError;
  }
  if (!prepare_output_dir(out, io::mission_output_names(), inputs)) return kExitInputError;
  const mission::MissionResult result = run_with_status(*runner, a.quiet);
  io::MissionOutputOptions options;
  options.seed = a.seed;
  io::write_mission_outputs(result, *runner, out, options);
  if (a.json) {
    std::cout << io::json_text(io::mission_metrics_json(result, runner->spec(), a.seed)) << "\n";
  } else {
    print_mission_summary(std::cout, result, runner->spec(), a.seed, out.string());
  }
  if (result.input_error) {
    std::cerr << "error: " << a.mission << ": the mission cannot run as written: " << result.reason << "\n";
  } else if (!result.success && !a.quiet) {
    std::cerr << "mission " << (result.cancelled ? "cancelled" : "failed") << ": " << result.reason << "\n";
  }
  return mission_exit_code(result);
}

void register_run(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<RunArgs>();
  auto* s = app.add_subcommand("run", "Run a mission file: plan, execute in simulation, write the outputs");
  s->add_option("MISSION", args->mission, "Mission YAML file")->required()->check(CLI::ExistingFile);
  s->add_option("--out", args->out, "Output directory (default: out/<mission name>)")->check(kNonEmptyPath);
  add_seed_option(*s, args->seed, "Random seed of the world (people's speeds, ...)");
  add_threads_option(*s, args->threads);
  s->add_option("--condition", args->condition, "Override the mission's condition: proposed|default|concentric")
      ->check(CLI::IsMember({"proposed", "default", "concentric"}));
  s->add_flag("--quiet", args->quiet, "No live status on stderr");
  s->add_flag("--json", args->json, "Print metrics.json on stdout instead of the summary");
  s->footer(
      "Writes DIR/plan.txt, DIR/events.jsonl, DIR/metrics.json, DIR/trajectory.csv, DIR/mission.png "
      "(also for failed and cancelled missions).\nExit: 0 every goal achieved, 1 mission failed, "
      "2 input error (also a mission whose first plan cannot run with its bindings), 130 cancelled by Ctrl-C "
      "(SIGINT), 143 by SIGTERM.");
  s->callback([&ctx, args] { ctx.exit_code = run_mission(*args); });
}

const RegisterCommand kReg(&register_run);

}  // namespace
}  // namespace proxnav::cli
