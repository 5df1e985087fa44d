// `proxnav experiment approach|escort|follow`: the paper's experiments (issue 6) run as many
// missions over conditions x iterations in parallel; writes tables, summaries, series and plots.
// Exit codes: 0 every run completed (failed missions included), 1 error, 2 input error, 130 Ctrl-C
// (SIGINT), 143 SIGTERM.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command_registry.hpp"
#include "mission_cli.hpp"
#include "number_options.hpp"
#include "path_options.hpp"
#include "stop_signals.hpp"
#include "proxnav/common/join.hpp"
#include "proxnav/io/experiment_output.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/metrics/experiment_table.hpp"
#include "proxnav/metrics/paper_claims.hpp"
#include "proxnav/mission/experiment.hpp"

namespace proxnav::cli {
namespace {

namespace fs = std::filesystem;

/// --person: a person's id, not the empty text (which named nobody and fell back to the default).
const CLI::Validator kPersonId(
    [](std::string& text) -> std::string { return text.empty() ? "expected a person's id, got an empty string" : ""; },
    "ID", "a person's id");


struct ExperimentArgs {
  std::string name;  // approach | escort | follow
  int iterations = 0;  // 0 = the experiment's default
  std::optional<std::string> conditions;  // unset: the experiment's conditions
  std::uint64_t seed = 1;
  int jobs = 0;  // 0 = hardware concurrency
  std::string out;
  std::string mission;
  std::string person;
  std::vector<double> doorway;
  bool quiet = false;
};

/// The bundled mission of an experiment: ./scenarios/experiments/NAME.yaml, else next to the
/// executable's parent (build/../scenarios/...), else <prefix>/share/proxnav/... for an installed
/// proxnav (bin/proxnav; `cmake --install`).
fs::path default_mission(const std::string& name) {
  const fs::path rel = fs::path("scenarios") / "experiments" / (name + ".yaml");
  std::vector<fs::path> candidates{rel};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    candidates.push_back(exe.parent_path().parent_path() / rel);
    candidates.push_back(exe.parent_path() / rel);
    candidates.push_back(exe.parent_path().parent_path() / "share" / "proxnav" / rel);
  }
  for (const auto& c : candidates)
    if (fs::exists(c, ec)) return c;
  return rel;
}

std::vector<mission::Condition> parse_conditions(const std::string& text, std::string& error) {
  std::vector<mission::Condition> out;
  if (text.empty()) {
    error = "--conditions: expected at least one condition";
    return {};
  }
  for (std::size_t start = 0; start <= text.size();) {  // every item, the one after a last ',' too
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, comma - start);
    start = comma + 1;
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) {
      error = "--conditions: empty name in '" + text + "' (expected names separated by commas)";
      return {};
    }
    const auto c = mission::condition_from_string(item);
    if (!c) {
      error = "--conditions: expected default, concentric or proposed, got '" + item + "'";
      return {};
    }
    if (std::find(out.begin(), out.end(), *c) != out.end()) {
      error = "--conditions: '" + item + "' is given twice";
      return {};
    }
    out.push_back(*c);
  }
  if (out.empty()) error = "--conditions: expected at least one condition";
  return out;
}

/// Progress on stderr: a bar updated in place on a terminal, else a line every 10%.
class Progress {
 public:
  Progress(bool quiet, std::string name) : quiet_(quiet), tty_(!quiet && ::isatty(STDERR_FILENO)),
                                           name_(std::move(name)), t0_(std::chrono::steady_clock::now()) {}
  void operator()(std::size_t done, std::size_t total) {
    if (quiet_ || total == 0) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const int pct = static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total));
    char buf[160];
    if (tty_) {
      constexpr int kWidth = 30;
      const int fill = static_cast<int>(kWidth * static_cast<double>(done) / static_cast<double>(total));
      std::string bar(static_cast<std::size_t>(fill), '#');
      bar.resize(kWidth, '.');
      std::snprintf(buf, sizeof buf, "\r%s [%s] %zu/%zu runs %3d%%  %.1f s", name_.c_str(), bar.c_str(),
                    done, total, pct, elapsed);
      std::cerr << buf << std::flush;
      open_ = true;
    } else if (pct / 10 > last_decile_ || done == total) {
      last_decile_ = pct / 10;
      std::snprintf(buf, sizeof buf, "%s: %zu/%zu runs (%d%%), %.1f s\n", name_.c_str(), done, total, pct, elapsed);
      std::cerr << buf << std::flush;
    }
  }
  void finish() {
    if (open_) std::cerr << "\n" << std::flush;
    open_ = false;
  }

 private:
  bool quiet_, tty_;
  std::string name_;
  std::chrono::steady_clock::time_point t0_;
  bool open_ = false;
  int last_decile_ = -1;
};

std::string speed_line(const mission::ExperimentResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%zu/%zu runs in %.2f s wall, %.0f s simulated (%.0f simulated s per wall s)",
                r.runs.size(), r.planned_runs, r.wall_seconds, r.sim_seconds,
                r.wall_seconds > 0 ? r.sim_seconds / r.wall_seconds : 0.0);
  return buf;
}

int run_experiment_command(const ExperimentArgs& a) {
  const bool approach = a.name == "approach";
  const fs::path mission_file = a.mission.empty() ? default_mission(a.name) : fs::path(a.mission);
  if (!fs::exists(mission_file)) {
    std::cerr << "error: mission file " << mission_file.string() << " not found"
              << (a.mission.empty() ? " (run from the source tree or give --mission FILE)" : " (--mission)") << "\n";
    return kExitInputError;
  }
  mission::MissionSpec base = io::load_mission(mission_file, a.seed);

  std::string err;
  const std::string cond_text =
      a.conditions ? *a.conditions : (approach ? "default,concentric,proposed" : "proposed,concentric");
  const auto conditions = parse_conditions(cond_text, err);
  if (!err.empty()) {
    std::cerr << "error: " << err << "\n";
    return kExitInputError;
  }
  const int iterations = a.iterations > 0 ? a.iterations : (approach ? 100 : 1);
  if (a.person.empty() && base.world.people.empty()) {
    std::cerr << "error: " << mission_file.string() << ": the mission has no person\n";
    return kExitInputError;
  }
  if (!a.person.empty() && std::none_of(base.world.people.begin(), base.world.people.end(),
                                        [&](const auto& p) { return p.id == a.person; })) {
    std::cerr << "error: --person: no person '" << a.person << "' in " << mission_file.string() << "\n";
    return kExitInputError;
  }
  // The measured person is the one the measured action serves (found in the plan below); until
  // session 24 it was the mission's first person, a bystander when listed before it.
  std::string person;
  // What the experiment measures: approach the whole run of an approach and the return home
  // after it, escort and follow that action's window.
  const std::vector<std::string> measured =
      approach ? std::vector<std::string>{"approach", "return_home"} : std::vector<std::string>{a.name};
  // A spec that cannot run is an input error, found before any worker thread starts; so is a
  // plan without the measured actions (planned here as every run plans: the plan depends on
  // neither the condition nor the seed). Without a plan the runs fail, and count as failures.
  try {
    mission::MissionSpec probe = base;
    probe.condition = conditions.front();
    mission::MissionRunner check(std::move(probe), 0);
    const bool planned = check.start();
    if (!planned && check.result().input_error) {
      std::cerr << "error: " << mission_file.string() << ": the mission cannot run as written: " << check.result().reason
                << "\n";
      return kExitInputError;
    }
    if (planned) {
      const std::vector<std::string> steps = check.plan_steps();
      if (const std::string missing = mission::missing_actions_text(steps, measured); !missing.empty()) {
        std::cerr << "error: " << mission_file.string() << ": experiment " << a.name << " measures the mission's "
                  << join(measured, " and then ") << ", and its plan has " << missing << ": "
                  << join(steps, ", ", [](const std::string& s) { return "(" + s + ")"; }) << "\n";
        return kExitInputError;
      }
      // Whom the measured action serves is whom the experiment measures (and approach turns).
      const mission::ServedPerson served = mission::served_person(check, measured.front());
      if (!served.person.empty()) {
        if (!a.person.empty() && a.person != served.person) {
          std::cerr << "error: --person " << a.person << ": the mission's " << measured.front() << " serves "
                    << served.person << " (" << served.step << ")\n";
          return kExitInputError;
        }
        person = served.person;
      }
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << mission_file.string() << ": " << e.what() << "\n";
    return kExitInputError;
  }

  // No plan (the runs fail and count as failures): --person, else the mission's first person.
  if (person.empty()) person = a.person.empty() ? base.world.people.front().id : a.person;

  mission::ExperimentPlan plan;
  if (approach) {
    plan = mission::approach_protocol(base, person, iterations, a.seed);
  } else {
    plan.name = a.name;
    plan.base = base;
    plan.iterations = iterations;
    plan.seed = a.seed;
    plan.keep_samples = true;
    plan.parameter_name = "";
  }
  plan.conditions = conditions;
  plan.measured_actions = measured;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  // No more workers than runs (until session 24 `--iterations 1 --jobs 1024` started 1024 threads
  // for 3 runs); the results do not depend on it.
  const std::size_t runs = conditions.size() * static_cast<std::size_t>(iterations);
  plan.jobs = static_cast<int>(std::min<std::size_t>(a.jobs > 0 ? static_cast<std::size_t>(a.jobs) : hw, runs));

  io::ExperimentInfo info;
  info.name = a.name;
  info.conditions = conditions;
  info.iterations = iterations;
  info.seed = a.seed;
  info.parameter_name = approach ? plan.parameter_name : "parameter";
  info.mission_file = mission_file.string();
  info.person = person;
  info.ruler_profiles = base.ruler_profiles;
  // Escort / follow: who and which action the series covers, and where the doorway is.
  io::AccompanyConfig cfg;
  cfg.person = person;
  cfg.action = a.name;
  if (!a.doorway.empty()) {
    if (a.doorway.size() != 4 || !(a.doorway[2] > a.doorway[0]) || !(a.doorway[3] > a.doorway[1])) {
      std::cerr << "error: --doorway: expected xmin,ymin,xmax,ymax with xmin < xmax, ymin < ymax\n";
      return kExitInputError;
    }
    cfg.doorway = {{a.doorway[0], a.doorway[1]}, {a.doorway[2], a.doorway[1]},
                   {a.doorway[2], a.doorway[3]}, {a.doorway[0], a.doorway[3]}};
  }
  const fs::path out = a.out.empty() ? fs::path("out") / ("experiment_" + a.name) : fs::path(a.out);
  if (!prepare_output_dir(out, io::experiment_output_names(), base.inputs)) return kExitInputError;
  io::check_experiment_targets(out);  // a target in the way: exit 1 now, not after the runs

  if (!a.quiet) {
    std::cerr << a.name << ": " << conditions.size() << " condition(s) x " << iterations << " iteration(s) on "
              << plan.jobs << " thread(s), mission " << mission_file.string() << ", seed " << a.seed << "\n";
  }
  // Ctrl-C or SIGTERM stops the runs; once they have stopped both are ignored (the outputs are
  // written, exit code 130 or 143).
  std::optional<StopSignals> signals;
  signals.emplace();
  Progress progress(a.quiet, a.name);
  std::mutex mu;
  const mission::ExperimentResult result = mission::run_experiment(
      plan,
      [&](std::size_t done, std::size_t total) {
        std::lock_guard<std::mutex> lock(mu);
        progress(done, total);
      },
      &stop_flag());
  progress.finish();
  signals.reset();

  if (approach) {
    io::write_approach_outputs(result, base, info, out);
    const auto summaries = io::summarise_conditions(result, conditions);
    metrics::TableOptions opt;
    opt.extended_rows = true;
    std::cout << metrics::approach_table_markdown(summaries, opt) << "\n"
              << metrics::claims_markdown(io::approach_claims(result, summaries));
  } else {
    io::write_accompany_outputs(result, base, info, cfg, out);
    const double dt = 1.0 / std::max(1e-9, base.world.rates.sim_hz);
    std::cout << io::accompany_summary_text(io::accompany_runs(result, cfg, dt), info);
  }
  std::size_t failed = 0;
  for (const auto& r : result.runs) failed += r.result.success ? 0 : 1;
  std::cout << "\n" << speed_line(result) << "\n";
  if (failed > 0) std::cout << failed << " run(s) failed their mission (see failure_reason)\n";
  std::cout << "outputs in " << out.string() << (result.complete ? "" : stop_signal() == SIGTERM ? " (partial: stopped by SIGTERM)" : " (partial: stopped by Ctrl-C)") << "\n";
  if (!result.complete) return stopped_exit_code();
  return kExitOk;
}

void register_experiment(CLI::App& app, Context& ctx) {
  auto* e = app.add_subcommand("experiment", "Run one of the paper's experiments (approach, escort, follow)");
  e->require_subcommand(1);
  struct Def {
    const char* name;
    const char* help;
  };
  for (const Def d : {Def{"approach", "Approach a standing person and return home; random heading per iteration "
                                      "(paper Table 1). Default 100 iterations, conditions default,concentric,proposed"},
                      Def{"escort", "Escort a person through the doorway to the kitchen; robot-person distance and "
                                    "zones over time. Default 1 iteration, conditions proposed,concentric"},
                      Def{"follow", "Follow a person through the doorway; robot-person distance and zones over time. "
                                    "Default 1 iteration, conditions proposed,concentric"}}) {
    auto args = std::make_shared<ExperimentArgs>();
    args->name = d.name;
    auto* s = e->add_subcommand(d.name, d.help);
    s->add_option("--iterations", args->iterations, "Iterations per condition (default: 100 approach, 1 otherwise)")
        ->check(whole_number(1, 1000000));
    s->add_option("--conditions", args->conditions, "Comma-separated: default,concentric,proposed");
    add_seed_option(*s, args->seed, "Seed of the headings and of every iteration's world");
    s->add_option("--jobs,-j", args->jobs, "Worker threads (default: hardware concurrency); results do not depend on it")
        ->check(whole_number(1, 1024));
    s->add_option("--out", args->out, std::string("Output directory (default: out/experiment_") + d.name + ")")->check(kNonEmptyPath);
    s->add_option("--mission", args->mission,
                  std::string("Mission file (default: scenarios/experiments/") + d.name + ".yaml)");
    s->add_option("--person", args->person, "The person the experiment measures: the one the measured action serves (the default; "
                  "naming another is an input error)")
        ->check(kPersonId);
    if (std::string(d.name) != "approach") {
      s->add_option("--doorway", args->doorway, "Doorway box xmin,ymin,xmax,ymax [m] (default 4.3,-3.6,5.7,-2.4)")
          ->delimiter(',')
          ->expected(4)
          ->check(kFiniteNumber);
    }
    s->add_flag("--quiet", args->quiet, "No progress on stderr");
    s->footer(std::string(d.name) == "approach"
                  ? "Writes DIR/iterations.csv, summary.json, table.md, dist_<metric>.png, psi_by_heading.png,\n"
                    "paths_<condition>.png; prints the table and the paper's claims judged on this run.\n"
                    "Exit: 0 every run completed (failed missions count as completed: see success_rate), "
                    "2 input error, 130 stopped by Ctrl-C, 143 by SIGTERM (partial results written, \"complete\": false)."
                  : "Writes DIR/series.csv, summary.json, distance.png, paths.png; escort also judges the\n"
                    "paper's escort claims.\n"
                    "Exit: 0 every run completed, 2 input error, 130 stopped by Ctrl-C, 143 by SIGTERM (partial results written).");
    s->callback([&ctx, args] { ctx.exit_code = run_experiment_command(*args); });
  }
}

const RegisterCommand kReg(&register_experiment);

}  // namespace
}  // namespace proxnav::cli
