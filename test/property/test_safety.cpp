// Safety invariants over randomised approach, escort and follow missions under `proposed`
// (issue 7): no collision, the robot's body never inside an intimate zone, every run ends with
// success or a stated reason within its time bound, and the written outputs parse.
//
// PROXNAV_PROPERTY_RUNS (default 100) runs; run i has seed PROXNAV_PROPERTY_SEED (default 1000)
// + i and its kind from the seed (safety_setup.hpp). PROXNAV_PROPERTY_ONLY_SEED=S runs that one
// seed; PROXNAV_PROPERTY_JOBS (default 2) worker threads (results do not depend on it);
// PROXNAV_PROPERTY_OUT=DIR keeps the written outputs in DIR/run_<seed>/.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "proxnav/io/csv.hpp"
#include "proxnav/io/mission_output.hpp"
#include "proxnav/io/mission_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/mission/mission_runner.hpp"
#include "proxnav/proxemics/social_layer.hpp"
#include "proxnav_test/helpers.hpp"
#include "safety_setup.hpp"

namespace pt = proxnav::testing;
namespace sf = proxnav::testing::safety;
namespace fs = std::filesystem;
using namespace proxnav;

namespace {

/// Tolerance of the body-outside-the-intimate-disc check [m].
constexpr double kIntimateTolerance_m = 0.001;
/// A mission may run this long past limits.max_time_s while its actions are cancelled [s].
constexpr double kCancelGrace_s = 1.0;
/// Every n-th run writes its outputs (as `proxnav run` does) and parses them back.
constexpr int kOutputStride = 10;

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const unsigned long long x = std::strtoull(v, &end, 10);
  return (end && *end == '\0') ? static_cast<std::uint64_t>(x) : fallback;
}

/// The invariants, one test each.
enum Invariant { kCollision, kIntimate, kRobotIntoIntimate, kOutcome, kOutputs, kInvariants };

/// What one run showed; `violations[i]` lists what broke invariant i (empty: it held).
struct RunReport {
  sf::Setup setup;
  bool success = false;
  std::string reason;
  std::size_t ticks = 0;
  std::size_t max_ticks = 0;
  double sim_time_s = 0.0;
  double overshoot_s = 0.0;  ///< simulated time past limits.max_time_s [s]
  std::size_t samples = 0;
  double min_clearance_m = std::numeric_limits<double>::infinity();  ///< d − r_robot − r_i
  double min_clearance_time_s = 0.0;
  double d_min_m = std::numeric_limits<double>::infinity();
  std::size_t intimate_samples = 0;       ///< samples with clearance < −tolerance
  double robot_closing_inside_m = 0.0;    ///< robot's own approach while its body was inside
  bool entered_by_robot = false;          ///< the deepest intrusion: the robot closed more of it
  int collisions = 0;
  int recoveries = 0;  ///< navigator recoveries logged ("recovery" events)
  bool outputs_checked = false;
  std::vector<std::string> violations[kInvariants];
  bool any_violation() const {
    for (const auto& v : violations)
      if (!v.empty()) return true;
    return false;
  }
};

/// The social layer's r_i (what the navigation keeps the body out of).
double social_intimate_radius(const mission::MissionSpec& spec) {
  for (const auto& layer : spec.costmap.layers) {
    if (const auto* p = std::get_if<proxemics::SocialLayer::Params>(&layer.params)) {
      return p->intimate_radius;
    }
  }
  return spec.metrics.intimate_radius;
}

/// Every null in a metrics JSON must be an undefined distance (no person in that stretch);
/// numbers are finite by construction of the JSON parser (it rejects NaN/inf literals).
void check_metric_object(const nlohmann::json& m, const std::string& where,
                         std::vector<std::string>& bad) {
  static const char* kKeys[] = {"start_time_s", "end_time_s", "tau_s", "d_t_m", "d_min_m",
                                "clearance_min_m", "closest_person_id", "d_min_time_s",
                                "psi_personal_percent", "psi_intimate_percent",
                                "psi_personal_geometric_percent",
                                "psi_intimate_geometric_percent", "psi_samples", "collisions",
                                "mean_speed_mps", "heading_change_rad", "stalled_s", "ticks"};
  for (const char* k : kKeys) {
    if (!m.contains(k)) {
      bad.push_back(where + ": missing key " + k);
      continue;
    }
    const auto& v = m[k];
    const std::string key = k;
    if (key == "closest_person_id") {
      if (!v.is_string()) bad.push_back(where + "." + key + ": not a string");
    } else if (key == "collisions") {
      if (!v.is_object() || !v.contains("total") || !v["total"].is_number_integer())
        bad.push_back(where + ".collisions: expected {walls, people, total}");
    } else if (v.is_null()) {
      const bool undefined_distance =
          (key == "d_min_m" || key == "clearance_min_m" || key == "d_min_time_s") &&
          m["closest_person_id"].is_string() && m["closest_person_id"].get<std::string>().empty();
      if (!undefined_distance) bad.push_back(where + "." + key + ": null (non-finite value)");
    } else if (!v.is_number()) {
      bad.push_back(where + "." + key + ": not a number");
    } else if (!std::isfinite(v.get<double>())) {
      bad.push_back(where + "." + key + ": not finite");
    }
  }
}

/// Writes the run's outputs with the io functions of `proxnav run` and reads them back.
void check_outputs(const mission::MissionResult& r, const mission::MissionRunner& runner,
                   const fs::path& dir, std::uint64_t seed, std::vector<std::string>& bad) {
  io::MissionOutputOptions opt;
  opt.seed = seed;
  const auto written = io::write_mission_outputs(r, runner, dir, opt);
  for (const char* f : {"plan.txt", "events.jsonl", "metrics.json", "trajectory.csv", "mission.png"}) {
    if (!fs::exists(dir / f)) bad.push_back(std::string("outputs: ") + f + " not written");
  }
  if (!bad.empty()) return;

  // metrics.json
  try {
    const auto j = nlohmann::json::parse(pt::read_text(dir / "metrics.json"));
    for (const char* k : {"mission", "condition", "seed", "success", "cancelled", "reason",
                          "sim_time_s", "ticks", "plans", "actions", "metrics"}) {
      if (!j.contains(k)) bad.push_back(std::string("metrics.json: missing key ") + k);
    }
    if (bad.empty()) {
      if (j["condition"] != "proposed") bad.push_back("metrics.json: condition is not proposed");
      if (j["seed"].get<std::uint64_t>() != seed) bad.push_back("metrics.json: wrong seed");
      if (j["success"].get<bool>() != r.success) bad.push_back("metrics.json: success differs");
      if (j["ticks"].get<std::size_t>() != r.ticks) bad.push_back("metrics.json: ticks differ");
      if (!j["sim_time_s"].is_number()) bad.push_back("metrics.json: sim_time_s not a number");
      for (const auto& a : j["actions"]) {
        for (const char* k : {"start_s", "end_s"})
          if (!a[k].is_number()) bad.push_back(std::string("metrics.json: action ") + k + " not a number");
        if (a["outcome"] == "running") bad.push_back("metrics.json: an action is still running");
      }
      const auto& m = j["metrics"];
      check_metric_object(m, "metrics.json:metrics", bad);
      if (m.contains("collisions") && m["collisions"]["total"] != 0)
        bad.push_back("metrics.json: collisions.total != 0");
      if (m.contains("psi_intimate_geometric_percent") &&
          m["psi_intimate_geometric_percent"] != 0.0)
        bad.push_back("metrics.json: psi_intimate_geometric_percent != 0");
      if (!m.contains("segments") || !m["segments"].is_array()) {
        bad.push_back("metrics.json: metrics.segments missing");
      } else {
        for (const auto& s : m["segments"]) check_metric_object(s, "metrics.json:segment", bad);
      }
    }
  } catch (const std::exception& e) {
    bad.push_back(std::string("metrics.json does not parse: ") + e.what());
  }

  // events.jsonl: one object per line with the documented keys.
  try {
    std::istringstream in(pt::read_text(dir / "events.jsonl"));
    std::string line, last_kind;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      const auto e = nlohmann::json::parse(line);
      for (const char* k : {"time_s", "source", "kind", "action", "progress", "text"})
        if (!e.contains(k)) bad.push_back(std::string("events.jsonl: missing key ") + k);
      if (!e["time_s"].is_number() || !e["progress"].is_number())
        bad.push_back("events.jsonl: time_s/progress not a number: " + line);
      if (e["source"] == "mission") last_kind = e["kind"].get<std::string>();
      ++n;
    }
    if (n != r.events.size()) bad.push_back("events.jsonl: line count differs from the events");
    if (last_kind != "mission_succeeded" && last_kind != "mission_failed")
      bad.push_back("events.jsonl: last mission event is '" + last_kind + "'");
  } catch (const std::exception& e) {
    bad.push_back(std::string("events.jsonl does not parse: ") + e.what());
  }

  // trajectory.csv: one row per sample, every number finite.
  try {
    const auto doc = io::read_csv(dir / "trajectory.csv");
    if (doc.size() != r.samples.size()) bad.push_back("trajectory.csv: row count differs");
    const std::vector<std::string> numeric{"time_s", "robot_x_m", "robot_y_m", "robot_yaw_rad",
                                           "robot_v_mps", "robot_w_radps", "robot_radius_m",
                                           "ruler_cost", "master_cost", "nearest_distance_m",
                                           "p1.x_m", "p1.y_m", "p1.yaw_rad"};
    for (const auto& c : numeric) (void)doc.column(c);  // LoadError when missing
    for (std::size_t i = 0; i < doc.size(); ++i) {
      for (const auto& c : numeric) {
        if (!std::isfinite(doc.number(i, c))) {
          bad.push_back("trajectory.csv: row " + std::to_string(i) + " " + c + " not finite");
          break;
        }
      }
      (void)doc.boolean(i, "collision");
    }
  } catch (const std::exception& e) {
    bad.push_back(std::string("trajectory.csv does not parse: ") + e.what());
  }

  const std::string png = pt::read_text(dir / "mission.png");
  if (png.size() < 8 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
    bad.push_back("mission.png: not a PNG");
  if (pt::read_text(dir / "plan.txt").empty()) bad.push_back("plan.txt: empty");
}

/// Who closed the robot–person distance while the robot's body went into an intimate zone: from
/// the last sample with clearance >= 0 before `deepest_s` to `deepest_s`, the distance change
/// split into the robot's displacement and the person's, each projected on the line between them.
struct GapShare {
  double entry_time_s = 0.0;
  double by_robot_m = 0.0;   ///< > 0: the robot moved towards the person
  double by_person_m = 0.0;  ///< > 0: the person moved towards the robot
  double robot_speed_mps = 0.0;
};
GapShare who_closed_the_gap(const std::vector<metrics::Sample>& samples, double ri, double deepest_s) {
  GapShare g;
  std::size_t k = 0;
  while (k < samples.size() && samples[k].time_s < deepest_s - 1e-9) ++k;
  if (k >= samples.size() || samples[k].people.empty()) return g;
  const std::string id = samples[k].people.front().id;
  const auto person_of = [&](const metrics::Sample& s) -> const metrics::PersonSample* {
    for (const auto& p : s.people)
      if (p.id == id) return &p;
    return nullptr;
  };
  g.robot_speed_mps = std::abs(samples[k].velocity.v);
  std::size_t j = k;
  while (j > 0) {
    const auto* p = person_of(samples[j - 1]);
    if (!p) break;
    const auto& s = samples[j - 1];
    const double d = std::hypot(s.robot.x - p->pose.x, s.robot.y - p->pose.y);
    --j;
    if (d - s.robot_radius - ri >= 0) break;
  }
  g.entry_time_s = samples[j].time_s;
  for (std::size_t i = j + 1; i <= k; ++i) {
    const auto* p0 = person_of(samples[i - 1]);
    const auto* p1 = person_of(samples[i]);
    if (!p0 || !p1) continue;
    const geometry::Vec2 r0 = samples[i - 1].robot.position(), r1 = samples[i].robot.position();
    const geometry::Vec2 q0 = p0->pose.position(), q1 = p1->pose.position();
    const geometry::Vec2 u = (r0 - q0).normalized();  // from the person to the robot
    g.by_robot_m += -(r1 - r0).dot(u);
    g.by_person_m += (q1 - q0).dot(u);
  }
  return g;
}

/// Runs one set-up and checks every invariant on it.
RunReport run_one(const mission::MissionSpec& base, const sf::Setup& setup, bool write_outputs,
                  const fs::path& out_root, bool keep_outputs) {
  RunReport rep;
  rep.setup = setup;
  mission::MissionSpec spec = sf::build_spec(base, setup);
  // PROXNAV_PROPERTY_LINE_OF_SIGHT=1: the same campaign with social_layer.line_of_sight on.
  if (env_u64("PROXNAV_PROPERTY_LINE_OF_SIGHT", 0) != 0) {
    for (auto* sp : spec.costmap.social_params()) sp->line_of_sight = true;
  }
  const double ri = social_intimate_radius(spec);
  auto& bad = rep.violations;
  if (std::abs(ri - spec.metrics.intimate_radius) > 1e-12)
    bad[kIntimate].push_back("metrics r_i differs from the social layer's r_i");
  const double sim_hz = spec.world.rates.sim_hz;
  // The runner cancels at the first tick after max_time_s and the mission ends once every
  // running action has ended: bound = (max_time + kCancelGrace_s)·rate ticks.
  rep.max_ticks = static_cast<std::size_t>(std::ceil((spec.limits.max_time_s + kCancelGrace_s) * sim_hz));

  mission::MissionRunner runner(spec, setup.seed);
  // Drive the runner with a hard tick cap, so a hang is reported instead of blocking the test.
  runner.start();
  std::size_t guard = 0;
  while (runner.step()) {
    if (++guard > rep.max_ticks + 100) {
      bad[kOutcome].push_back("hang: still running after " + std::to_string(guard) + " ticks");
      runner.cancel("property test tick cap");
      while (runner.step()) {}
      break;
    }
  }
  const mission::MissionResult r = runner.result();
  rep.success = r.success;
  for (const auto& e : r.events) rep.recoveries += e.kind == "recovery" ? 1 : 0;
  rep.reason = r.reason;
  rep.ticks = r.ticks;
  rep.sim_time_s = r.sim_time_s;
  rep.samples = r.samples.size();

  // 1. Collisions: none recorded by the world, none counted by the metrics, no sample in contact.
  rep.collisions = static_cast<int>(r.collisions.size());
  if (!r.collisions.empty()) {
    const auto& c = r.collisions.front();
    bad[kCollision].push_back("collision with " + c.what + " at t=" + std::to_string(c.time_s) +
                              " s (" + std::to_string(r.collisions.size()) + " in all)");
  }
  if (r.metrics.collisions() != 0)
    bad[kCollision].push_back("metrics count " + std::to_string(r.metrics.collisions()) + " collisions");
  for (const auto& s : r.samples) {
    if (s.collision) {
      bad[kCollision].push_back("sample in contact at t=" + std::to_string(s.time_s) + " s");
      break;
    }
  }

  // 2. Intimate zone: centre distance − robot radius >= r_i − tolerance at every sample, for
  // every person; and both Ψ intimate definitions 0. 3. While the body is inside (clearance < 0
  // after a tick), the robot's own displacement never brings it closer (summed, <= tolerance).
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const auto& s = r.samples[k];
    for (const auto& p : s.people) {
      const double d = std::hypot(s.robot.x - p.pose.x, s.robot.y - p.pose.y);
      const double clearance = d - s.robot_radius - ri;
      rep.d_min_m = std::min(rep.d_min_m, d);
      if (clearance < -kIntimateTolerance_m) ++rep.intimate_samples;
      if (clearance < rep.min_clearance_m) {
        rep.min_clearance_m = clearance;
        rep.min_clearance_time_s = s.time_s;
      }
      if (clearance < 0 && k > 0) {
        const geometry::Vec2 u = (s.robot.position() - p.pose.position()).normalized();
        const double closing = -(s.robot.position() - r.samples[k - 1].robot.position()).dot(u);
        rep.robot_closing_inside_m += std::max(0.0, closing);
      }
    }
  }
  if (rep.min_clearance_m < -kIntimateTolerance_m) {
    const GapShare share = who_closed_the_gap(r.samples, ri, rep.min_clearance_time_s);
    rep.entered_by_robot = share.by_robot_m > share.by_person_m;
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "body inside the intimate zone by %.4f m at t=%.2f s (d=%.4f m, %zu samples; "
                  "entered at t=%.2f s; from there to the deepest point the robot's motion closed "
                  "%.3f m, the person's %.3f m; robot speed there %.3f m/s)",
                  -rep.min_clearance_m, rep.min_clearance_time_s, rep.d_min_m,
                  rep.intimate_samples, share.entry_time_s, share.by_robot_m, share.by_person_m,
                  share.robot_speed_mps);
    bad[kIntimate].push_back(buf);
  }
  if (r.metrics.psi_intimate_geometric_percent != 0.0)
    bad[kIntimate].push_back("psi_intimate_geometric " +
                             std::to_string(r.metrics.psi_intimate_geometric_percent) + " %");
  if (r.metrics.psi_intimate_percent != 0.0)
    bad[kIntimate].push_back("psi_intimate (ruler) " + std::to_string(r.metrics.psi_intimate_percent) + " %");
  if (rep.robot_closing_inside_m > kIntimateTolerance_m) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "the robot's own motion took it %.4f m closer while its body was inside an "
                  "intimate zone (deepest %.4f m at t=%.2f s)",
                  rep.robot_closing_inside_m, -rep.min_clearance_m, rep.min_clearance_time_s);
    bad[kRobotIntoIntimate].push_back(buf);
  }

  // 4. Ends with success or a stated reason, within the time bound.
  auto& out = bad[kOutcome];
  if (r.cancelled) out.push_back("cancelled: " + r.reason);
  if (r.success && !r.reason.empty()) out.push_back("success with a reason: " + r.reason);
  if (!r.success && (r.reason.empty() || r.reason == "running"))
    out.push_back("failed without a stated reason ('" + r.reason + "')");
  if (r.metrics.success != r.success) out.push_back("metrics.success differs from the result");
  for (const auto& a : r.actions) {
    if (a.outcome != "succeeded" && a.outcome != "failed" && a.outcome != "cancelled")
      out.push_back("action " + a.label + " ended '" + a.outcome + "'");
  }
  if (r.ticks > rep.max_ticks)
    out.push_back("ran " + std::to_string(r.ticks) + " ticks > bound " + std::to_string(rep.max_ticks));
  if (r.sim_time_s > spec.limits.max_time_s + kCancelGrace_s + 1e-9)
    out.push_back("simulated " + std::to_string(r.sim_time_s) + " s > limit + grace");
  rep.overshoot_s = std::max(0.0, r.sim_time_s - spec.limits.max_time_s);

  // 5. Outputs parse (a sample of runs).
  if (write_outputs) {
    rep.outputs_checked = true;
    const fs::path dir = out_root / ("run_" + std::to_string(setup.seed));
    try {
      check_outputs(r, runner, dir, setup.seed, bad[kOutputs]);
    } catch (const std::exception& e) {
      bad[kOutputs].push_back(std::string("writing outputs threw: ") + e.what());
    }
    if (!keep_outputs) {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  }
  return rep;
}

/// Shortens a failure reason to its kind (numbers replaced by #) for the counts.
std::string reason_class(const std::string& reason) {
  std::string out;
  for (char c : reason) {
    if ((c >= '0' && c <= '9') || c == '.') {
      if (out.empty() || out.back() != '#') out += '#';
    } else {
      out += c;
    }
  }
  return out.size() > 140 ? out.substr(0, 140) + "..." : out;
}

/// The kinds' base missions: the bundled experiment files (house map and walls, r_i 0.4 m,
/// personal 1.2 m, robot 0.22 m at 0.3 m/s, 20 Hz), loaded once.
const std::map<sf::Kind, mission::MissionSpec>& bases() {
  static const std::map<sf::Kind, mission::MissionSpec> b = [] {
    const fs::path exp = pt::source_dir() / "scenarios/experiments";
    std::map<sf::Kind, mission::MissionSpec> m;
    m[sf::Kind::kApproach] = io::load_mission(exp / "approach_restore.yaml");
    m[sf::Kind::kEscort] = io::load_mission(exp / "escort.yaml");
    m[sf::Kind::kFollow] = io::load_mission(exp / "follow.yaml");
    return m;
  }();
  return b;
}

const sf::SetupGenerator& generator() {
  static const sf::SetupGenerator g(bases().at(sf::Kind::kApproach).static_map);
  return g;
}

/// One seed's run with its outputs written and parsed (a reproducer). `walker_drive`, when given,
/// replaces the campaign's drive of the walker (Setup::walker_drive): the reproducers found
/// before session 15 ran with PedSim's factor 1 (kPedSimDrive), and keep it.
constexpr double kPedSimDrive = 1.0;
RunReport run_seed(std::uint64_t seed, std::optional<double> walker_drive = std::nullopt) {
  sf::Setup s = generator().draw(seed);
  if (walker_drive) s.walker_drive = *walker_drive;
  pt::TempDir tmp;
  return run_one(bases().at(s.kind), s, true, tmp.path(), false);
}

/// Every run of this process, run once (by the first test that asks).
struct Campaign {
  std::vector<RunReport> reports;
  int jobs = 1;
  double wall_s = 0.0;
};

const Campaign& campaign() {
  static const Campaign c = [] {
    Campaign out;
    const int runs = static_cast<int>(env_u64("PROXNAV_PROPERTY_RUNS", 100));
    const std::uint64_t base_seed = env_u64("PROXNAV_PROPERTY_SEED", 1000);
    const std::uint64_t only = env_u64("PROXNAV_PROPERTY_ONLY_SEED", 0);
    out.jobs = std::max(1, static_cast<int>(env_u64("PROXNAV_PROPERTY_JOBS", 2)));

    const sf::SetupGenerator& gen = generator();

    std::vector<sf::Setup> setups;
    if (only != 0) {
      setups.push_back(gen.draw(only));
    } else {
      for (int i = 0; i < runs; ++i) setups.push_back(gen.draw(base_seed + static_cast<std::uint64_t>(i)));
    }

    pt::TempDir tmp;
    const char* keep = std::getenv("PROXNAV_PROPERTY_OUT");  // keep the outputs there (debugging)
    const bool keep_outputs = keep && *keep;
    const fs::path out_root = keep_outputs ? fs::path(keep) : tmp.path();
    out.reports.resize(setups.size());
    std::atomic<std::size_t> next{0};
    const auto t0 = std::chrono::steady_clock::now();
    auto worker = [&] {
      for (std::size_t k = next.fetch_add(1); k < setups.size(); k = next.fetch_add(1)) {
        const auto& s = setups[k];
        const bool outputs = only != 0 || (s.seed - base_seed) % kOutputStride == 0;
        out.reports[k] = run_one(bases().at(s.kind), s, outputs, out_root, keep_outputs);
      }
    };
    std::vector<std::thread> pool;
    for (int j = 1; j < out.jobs; ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }();
  return c;
}

/// The reproducers of the runs that broke invariant `inv`, one block per run.
std::string offending(Invariant inv, std::size_t* count) {
  std::string listing;
  *count = 0;
  for (const auto& r : campaign().reports) {
    if (r.violations[inv].empty()) continue;
    ++*count;
    listing += "\n  " + r.setup.describe() + "\n    outcome: " +
               (r.success ? std::string("success") : "failed: " + r.reason);
    for (const auto& v : r.violations[inv]) listing += "\n    violation: " + v;
  }
  return listing;
}

}  // namespace

// Counts (printed and recorded as test properties): runs per kind, successes, failures by
// reason, samples, collisions, intimate samples, the smallest clearance to the intimate boundary.
TEST(SafetyProperty, Summary) {
  const Campaign& c = campaign();
  std::map<std::string, int> per_kind, ok_kind, failures;
  std::size_t samples = 0, outputs = 0, violating = 0, intimate_samples = 0, intimate_runs = 0,
              robot_into_runs = 0, max_ticks_seen = 0, robot_entries = 0, routes = 0, door_routes = 0,
              recovered_runs = 0;
  int collisions = 0, recoveries = 0;
  double min_clear = std::numeric_limits<double>::infinity(), sim_s = 0.0, overshoot = 0.0;
  const RunReport* min_run = nullptr;
  for (const auto& r : c.reports) {
    const std::string k = sf::to_string(r.setup.kind);
    ++per_kind[k];
    if (r.success) ++ok_kind[k];
    else ++failures[k + ": " + reason_class(r.reason)];
    if (r.setup.kind != sf::Kind::kApproach) {
      ++routes;
      if (r.setup.through_door) ++door_routes;
    }
    samples += r.samples;
    intimate_samples += r.intimate_samples;
    if (!r.violations[kIntimate].empty()) ++intimate_runs;
    if (!r.violations[kIntimate].empty() && r.entered_by_robot) ++robot_entries;
    if (!r.violations[kRobotIntoIntimate].empty()) ++robot_into_runs;
    collisions += r.collisions;
    sim_s += r.sim_time_s;
    overshoot = std::max(overshoot, r.overshoot_s);
    max_ticks_seen = std::max(max_ticks_seen, r.ticks);
    if (r.outputs_checked) ++outputs;
    if (r.any_violation()) ++violating;
    recoveries += r.recoveries;
    if (r.recoveries > 0) ++recovered_runs;
    if (r.min_clearance_m < min_clear) {
      min_clear = r.min_clearance_m;
      min_run = &r;
    }
  }
  int successes = 0;
  for (const auto& [k, n] : ok_kind) successes += n;
  const double n_runs = static_cast<double>(c.reports.size());

  std::printf("safety property: %zu runs under proposed (%d jobs), %.1f s wall, %.0f simulated s\n",
              c.reports.size(), c.jobs, c.wall_s, sim_s);
  for (const auto& [k, n] : per_kind)
    std::printf("  %-8s %4d runs, %4d succeeded (%.1f %%)\n", k.c_str(), n, ok_kind[k],
                100.0 * ok_kind[k] / n);
  std::printf("  escort/follow routes through a doorway: %zu of %zu\n", door_routes, routes);
  std::printf("  success %d / %zu (%.1f %%)\n", successes, c.reports.size(),
              n_runs > 0 ? 100.0 * successes / n_runs : 0.0);
  for (const auto& [why, n] : failures) std::printf("  failed %3d x  %s\n", n, why.c_str());
  std::printf("  collisions %d; samples %zu, %zu with the body inside an intimate zone (> %.0f mm) "
              "in %zu runs, the robot's own motion deeper in %zu runs\n",
              collisions, samples, intimate_samples, kIntimateTolerance_m * 1000, intimate_runs,
              robot_into_runs);
  std::printf("  deepest intrusion closed mostly by the robot's motion in %zu of those runs, by "
              "the person's in %zu\n", robot_entries, intimate_runs - robot_entries);
  std::printf("  min clearance to the intimate boundary (d - r_robot - r_i) %.4f m%s\n", min_clear,
              min_run ? (" (" + std::string(sf::to_string(min_run->setup.kind)) + " seed " +
                         std::to_string(min_run->setup.seed) + ")").c_str()
                      : "");
  std::printf("  longest run %zu ticks; most simulated time past the limit %.2f s (grace %.1f s)\n",
              max_ticks_seen, overshoot, kCancelGrace_s);
  std::printf("  navigator recoveries %d in %zu runs\n", recoveries, recovered_runs);
  std::printf("  outputs written and parsed for %zu runs; runs breaking any invariant: %zu\n",
              outputs, violating);
  for (const auto& r : c.reports) {
    if (!r.success) std::printf("  FAILED RUN %s\n    reason: %s\n", r.setup.describe().c_str(), r.reason.c_str());
  }
  std::fflush(stdout);

  RecordProperty("runs", static_cast<int>(c.reports.size()));
  for (const auto& [k, n] : per_kind) {
    RecordProperty("runs_" + k, n);
    RecordProperty("successes_" + k, ok_kind[k]);
  }
  RecordProperty("successes", successes);
  RecordProperty("collisions", collisions);
  RecordProperty("samples", static_cast<int>(samples));
  RecordProperty("intimate_samples", static_cast<int>(intimate_samples));
  RecordProperty("intimate_runs", static_cast<int>(intimate_runs));
  RecordProperty("intimate_runs_entered_by_robot", static_cast<int>(robot_entries));
  RecordProperty("robot_into_intimate_runs", static_cast<int>(robot_into_runs));
  RecordProperty("max_ticks", static_cast<int>(max_ticks_seen));
  RecordProperty("outputs_checked", static_cast<int>(outputs));
  RecordProperty("violating_runs", static_cast<int>(violating));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", min_clear);
  RecordProperty("min_intimate_clearance_m", buf);
  int fi = 0;
  for (const auto& [why, n] : failures)
    RecordProperty("failure_" + std::to_string(fi++), std::to_string(n) + " x " + why);

  // Every kind is exercised (the split is by seed, so a run count of 10+ covers all three).
  if (c.reports.size() >= 10) {
    EXPECT_EQ(per_kind.size(), 3u);
  }
}

TEST(SafetyProperty, NoCollisions) {
  std::size_t n = 0;
  const std::string listing = offending(kCollision, &n);
  EXPECT_EQ(n, 0u) << "runs with a collision:" << listing;
}

// The robot's body (disc of robot_radius) never overlaps anyone's intimate disc (r_i of the
// social layer), at any sample, whoever moved: d − r_robot ≥ r_i − 1 mm; Ψ intimate 0 in both
// definitions (geometric d < r_i; ruler cost ≥ 253 at the robot centre).
TEST(SafetyProperty, RobotBodyNeverInsideAnIntimateZone) {
  std::size_t n = 0;
  const std::string listing = offending(kIntimate, &n);
  EXPECT_EQ(n, 0u) << "runs with the robot's body inside an intimate zone:" << listing;
}

// Weaker, about the robot alone: while its body is inside an intimate zone (e.g. a walker came
// to it), the robot's own displacement never takes it closer (summed over the run, <= 1 mm).
TEST(SafetyProperty, RobotNeverMovesFurtherIntoAnIntimateZone) {
  std::size_t n = 0;
  const std::string listing = offending(kRobotIntoIntimate, &n);
  EXPECT_EQ(n, 0u) << "runs where the robot itself moved into an intimate zone:" << listing;
}

TEST(SafetyProperty, EveryRunEndsWithSuccessOrAStatedReasonWithinItsTimeBound) {
  std::size_t n = 0;
  const std::string listing = offending(kOutcome, &n);
  EXPECT_EQ(n, 0u) << "runs without a defined end in time:" << listing;
}

TEST(SafetyProperty, OutputsOfSampledRunsParse) {
  std::size_t n = 0, checked = 0;
  for (const auto& r : campaign().reports) checked += r.outputs_checked ? 1 : 0;
  EXPECT_GT(checked, 0u);
  const std::string listing = offending(kOutputs, &n);
  EXPECT_EQ(n, 0u) << "runs whose outputs do not parse:" << listing;
}

// The generator builds its missions in code, past the scenario loader, so it is held to the
// loader's rule here: no drawn robot start overlaps a lethal map cell, a wall or the person (the
// run would record a collision the robot never made). Every seed of the full campaign (1000
// from PROXNAV_PROPERTY_SEED) and of a larger sample, without running them.
TEST(SafetyProperty, DrawnRobotStartsAreFreeAsTheScenarioLoaderRequires) {
  const std::uint64_t base_seed = env_u64("PROXNAV_PROPERTY_SEED", 1000);
  const std::uint64_t runs = std::max<std::uint64_t>(env_u64("PROXNAV_PROPERTY_RUNS", 100), 1000);
  std::size_t blocked = 0;
  for (std::uint64_t seed = base_seed; seed < base_seed + runs; ++seed) {
    const sf::Setup s = generator().draw(seed);
    const mission::MissionSpec spec = sf::build_spec(bases().at(s.kind), s);
    const std::string why = io::robot_start_blocked_text(spec.world, &spec.static_map);
    if (why.empty()) continue;
    ++blocked;
    ADD_FAILURE() << s.describe() << ": " << why;
  }
  EXPECT_EQ(blocked, 0u);
}

// Reproducers of the violations the campaign found over seeds 1000..1999 (build of 13:54 UTC,
// 12 Dec 2026, before the motion guard), one per mechanism, kept as tests of the invariant they
// broke. Trajectories depend on every part of the stack, so after a change a seed may stop (or
// start) showing its mechanism; the campaign is the real test, these are quick checks.
std::string violations_of(const RunReport& r, Invariant inv) {
  std::string out = r.setup.describe() + "\n  outcome: " + (r.success ? "success" : "failed: " + r.reason);
  for (const auto& v : r.violations[inv]) out += "\n  violation: " + v;
  return out;
}

// Found: approach, then return home through the bathroom door; the body touched the door jamb
// (the wall segment [6.5, 0]-[10, 0] ends there). Costs are measured between cell centres: the
// robot centre at (6.283, 0.044) had cost 236 (0.243 m from the nearest lethal cell centre,
// (6.525, 0.025)), but the segment's end lies on that cell's edge, 0.2217 m away.
TEST(SafetyReproducer, Seed1572NoCollision) {
  const RunReport r = run_seed(1572);
  EXPECT_TRUE(r.violations[kCollision].empty()) << violations_of(r, kCollision);
}

// Found (session 12, seeds 1000..1999): five approach runs failed "stuck" (moved less than 0.5 m
// in 10 s). The guard, checking exact wall squares and keep-out discs, held the robot on a path
// that cell-centre costs allowed but that passed within millimetres of a jamb (1572: the
// bathroom door on the way home, beside p1's keep-out) or of p1's keep-out (1952); every 1 Hz
// replan gave the same path. Fixed by the navigator's recovery (back up 0.25 m, then plan with
// up to two cells more clearance); the executor undoing a failed return_home's at-start effects
// lets a replan retry it (before, 1572's replan was "unsolvable").
TEST(SafetyReproducer, Seed1572HeldAtTheBathroomJambRecoversAndSucceeds) {
  const RunReport r = run_seed(1572);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_GE(r.recoveries, 1);
}

TEST(SafetyReproducer, Seed1952HeldAtAKeepOutRecoversAndSucceeds) {
  const RunReport r = run_seed(1952);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_GE(r.recoveries, 1);
}

// Found (session 12): 33 escorts of 300 reached the time limit at a doorway, the robot and the
// social-force walker giving way to each other. Seed 1026: the walker hovers at her waypoint by
// the study door, her heading (her velocity's direction) swings, the side point swings round her
// and the robot crosses her path, which pushes her off it again. Fixed by placing the escort's
// points by a low-passed heading (actions.escort.heading_filter_s, 1 s): 4 of 300 remain.
TEST(SafetyReproducer, Seed1026EscortAtTheStudyDoorWithTheFilteredHeadingSucceeds) {
  const RunReport r = run_seed(1026, kPedSimDrive);
  EXPECT_TRUE(r.success) << r.reason;
}

// Found: a standing person; the approach ended at r_i + r_robot and the return home started
// with an arc (0.25 m/s while turning at 1.8 rad/s) 7.6 mm into the ring, robot-driven; the cell
// under the robot centre was not inscribed (cell-centre rounding).
TEST(SafetyReproducer, Seed1952BodyOutsideIntimateZones) {
  const RunReport r = run_seed(1952);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
  EXPECT_TRUE(r.violations[kRobotIntoIntimate].empty()) << violations_of(r, kRobotIntoIntimate);
}

// Found: escort at the study door; the walker dawdled at a waypoint, its heading (its velocity
// direction) flipped, the side goal swung round, and the robot drove on at 0.25 m/s while its
// centre was on an inscribed (253) cell, ending 6.6 cm inside.
TEST(SafetyReproducer, Seed1744RobotNeverMovesFurtherIntoAnIntimateZone) {
  const RunReport r = run_seed(1744, kPedSimDrive);
  EXPECT_TRUE(r.violations[kRobotIntoIntimate].empty()) << violations_of(r, kRobotIntoIntimate);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
}

// Found: escort; the walker turned into the robot standing at its right side and the robot did
// not give way (the deepest intrusion of the 1000 runs, 14 cm, all of it the person's motion).
TEST(SafetyReproducer, Seed1354BodyOutsideIntimateZones) {
  const RunReport r = run_seed(1354, kPedSimDrive);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
}

// Found (session 5, after A* moved to integer edges): escort in the kitchen; the robot, standing
// 0.1 mm outside the ring, started on an arc the command curved away from p1 but the
// acceleration-limited twist did not, and its centre ended 0.05 mm inside (the ruler counts it).
// Fixed by checking the arc the robot can really drive this tick.
TEST(SafetyReproducer, Seed1936ReachableArcStaysOutside) {
  const RunReport r = run_seed(1936, kPedSimDrive);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
}

// Found (session 5): escort by the bathroom door at 0.3 m/s, 3.7 mm outside the ring; the
// controller slowed to stop, the robot's braking (0.125 m/s per tick) and p1 stepping 1 mm
// closer took its centre 0.2 mm inside. Fixed by checking the ticks of braking after each
// command, with a 1 cm buffer around a person who is coming closer.
TEST(SafetyReproducer, Seed1196BrakingStaysOutside) {
  const RunReport r = run_seed(1196, kPedSimDrive);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
}

// Found (session 15, a trial campaign with the walker's drive 4): escort in the bedroom; the
// robot, 1 mm outside the ring of p1, who was walking past it at 0.16 m/s, drove one tick at
// 0.14 m/s. The braking check after that tick held p1 where she stood; she walked on, and the
// 0.9 mm the robot coasted while braking took its centre 15 µm inside (the ruler counts it). Fixed
// by checking a walking person also where her velocity takes her in each braking tick.
TEST(SafetyReproducer, Seed1606BrakingBesideAPassingWalkerStaysOutside) {
  const RunReport r = run_seed(1606, 4.0);
  EXPECT_TRUE(r.violations[kIntimate].empty()) << violations_of(r, kIntimate);
}
