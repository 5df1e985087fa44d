#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "proxnav/io/image.hpp"
#include "proxnav_test/helpers.hpp"
#include "proxnav_test/missions.hpp"

namespace pt = proxnav::testing;

namespace {

std::string exe() { return std::string(PROXNAV_EXE); }
std::string mission(const std::string& name) {
  return (pt::source_dir() / "scenarios" / "experiments" / (name + ".yaml")).string();
}

pt::CommandResult approach(const std::string& out, int jobs, int seed, const std::string& extra = "") {
  return pt::run_command(exe() + " experiment approach --iterations 2 --conditions default,proposed --quiet" +
                         " --jobs " + std::to_string(jobs) + " --seed " + std::to_string(seed) + " --out " + out +
                         " --mission " + mission("approach") + " " + extra);
}

/// The bundled experiment NAME written to `dir`, with `p0`, a bystander standing far from the
/// robot's way, listed first among the people (its map and domain paths made absolute).
std::filesystem::path with_bystander_first(const std::filesystem::path& dir, const std::string& name) {
  std::string text = pt::read_text(mission(name));
  auto replace_all = [&](const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  replace_all("../../domains/", (pt::source_dir() / "domains").string() + "/");
  replace_all("../maps/", (pt::source_dir() / "scenarios" / "maps").string() + "/");
  replace_all("  people:\n",
              "  people:\n    - {id: p0, pose: [0.0, -6.0, 0.0], radius: 0.25, activity: standing, behaviour: standing}\n");
  const auto path = dir / (name + "_bystander_first.yaml");
  pt::write_text(path, text);
  return path;
}

/// Column `column` (by header name) of every data row of a CSV text.
std::vector<std::string> csv_column(const std::string& csv, const std::string& column) {
  std::istringstream in(csv);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::istringstream ls(l);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.emplace_back();
    return f;
  };
  std::getline(in, line);
  const auto header = split(line);
  const auto k = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  std::vector<std::string> out;
  while (std::getline(in, line)) {
    const auto f = split(line);
    out.push_back(k < f.size() ? f[k] : "<missing>");
  }
  return out;
}

}  // namespace

// The measured person is the one the measured action serves, whoever is listed first: a
// bystander p0 before p1 is neither measured (escort) nor turned (approach). Until session 24
// escort measured p0 (mean distance 5.26 m, claims NO) and approach turned p0 while p1 kept
// one heading in every iteration (proposed 24.75 s in every run instead of the bundled mission's 26.5 s).
TEST(ExperimentCli, TheMeasuredPersonIsTheOneTheMeasuredActionServes) {
  pt::TempDir tmp;
  const auto escort = with_bystander_first(tmp.path(), "escort");
  auto r = pt::run_command(exe() + " experiment escort --quiet --out " + (tmp / "e").string() + " --mission " +
                           escort.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(pt::read_text(tmp / "e" / "summary.json"));
  EXPECT_EQ(j["person"], "p1");
  EXPECT_NEAR(j["proposed"]["mean_distance_m"].get<double>(), 0.78, 0.005);
  EXPECT_NEAR(j["concentric"]["mean_distance_m"].get<double>(), 1.00, 0.005);
  for (const auto& c : j["claims"]) EXPECT_EQ(c["held"], true) << c["id"];
  // --person naming someone the escort does not serve is an input error, before any output.
  for (const char* other : {"p0", "p2"}) {
    r = pt::run_command(exe() + " experiment escort --quiet --person " + other + " --out " + (tmp / "x").string() +
                        " --mission " + escort.string());
    EXPECT_EQ(r.exit_code, 2) << other;
  }
  EXPECT_NE(r.err.find("error: --person: no person 'p2'"), std::string::npos) << r.err;
  r = pt::run_command(exe() + " experiment escort --quiet --person p0 --out " + (tmp / "x").string() +
                      " --mission " + escort.string());
  EXPECT_NE(r.err.find("error: --person p0: the mission's escort serves p1 (escort r1 p1 living_room kitchen)\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "x"));
  r = pt::run_command(exe() + " experiment escort --quiet --person p1 --out " + (tmp / "e1").string() +
                      " --mission " + escort.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;

  // Approach turns p1: the runs are the bundled mission's (p0 stands far from the robot's way).
  const auto bundled = approach((tmp / "a0").string(), 1, 1);
  ASSERT_EQ(bundled.exit_code, 0) << bundled.err;
  const auto first = pt::run_command(exe() + " experiment approach --iterations 2 --conditions default,proposed --quiet" +
                                     " --jobs 1 --seed 1 --out " + (tmp / "a1").string() + " --mission " +
                                     with_bystander_first(tmp.path(), "approach").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string a0 = pt::read_text(tmp / "a0" / "iterations.csv");
  const std::string a1 = pt::read_text(tmp / "a1" / "iterations.csv");
  EXPECT_EQ(csv_column(a1, "tau_s"), (std::vector<std::string>{"25.7", "26", "26.5", "26.5"}));
  for (const char* col : {"heading_rad", "tau_s", "d_t_m", "psi_personal_percent"})
    EXPECT_EQ(csv_column(a1, col), csv_column(a0, col)) << col;
  j = nlohmann::json::parse(pt::read_text(tmp / "a1" / "summary.json"));
  EXPECT_EQ(j["person"], "p1");
}

// p1 inactive: every run fails at once ("person lost: p1") and sees no one. The Ψ and τ / d_t
// claims are not judged (until session 24 Ψ intimate 0 and τ within 15 % held and the drop was
// NO at 0.00 points), success is NO, no collisions yes; iterations.csv leaves d_min and clearance
// empty (until session 24 "inf"), as summary.json's null.
TEST(ExperimentCli, ClaimsOnRunsThatSawNoOneAreNotJudgedAndTheCsvHasNoInf) {
  pt::TempDir tmp;
  std::string text = pt::read_text(with_bystander_first(tmp.path(), "approach"));
  text.replace(text.find("      behaviour: standing\n"), 26, "      behaviour: standing\n      active: false\n");
  text.replace(text.find("    - {id: p0,"), text.find('\n', text.find("    - {id: p0,")) - text.find("    - {id: p0,") + 1, "");
  pt::write_text(tmp / "inactive.yaml", text);
  const auto r = pt::run_command(exe() + " experiment approach --iterations 2 --quiet --jobs 1 --out " +
                                 (tmp / "a").string() + " --mission " + (tmp / "inactive.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(pt::read_text(tmp / "a" / "summary.json"));
  std::map<std::string, nlohmann::json> held;
  for (const auto& c : j["claims"]) held[c["id"].get<std::string>()] = c["held"];
  for (const char* id : {"psi_personal_drop", "d_min_closer", "d_min_band", "psi_intimate_proposed_zero",
                         "tau_within", "d_t_within"}) {
    ASSERT_EQ(held.count(id), 1u) << id;  // present, and then not judged (null)
    EXPECT_TRUE(held[id].is_null()) << id << ": " << held[id];
  }
  EXPECT_EQ(held.size(), 8u);
  EXPECT_EQ(held["success_all"], false);
  EXPECT_EQ(held["no_collisions"], true);
  EXPECT_NE(r.out.find("- **not judged** — Ψ intimate (ruler) is 0 under proposed: n/a: no person was seen under "
                       "proposed"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("- **not judged** — τ of proposed within 15 % of default: n/a: every run failed under proposed "
                       "and default (0.15 s vs 0.15 s)"),
            std::string::npos)
      << r.out;
  const std::string csv = pt::read_text(tmp / "a" / "iterations.csv");
  EXPECT_EQ(csv.find("inf"), std::string::npos) << csv;
  EXPECT_EQ(csv_column(csv, "d_min_m"), std::vector<std::string>(6, ""));
  EXPECT_EQ(csv_column(csv, "clearance_min_m"), std::vector<std::string>(6, ""));
  EXPECT_EQ(csv_column(csv, "tau_s"), std::vector<std::string>(6, "0.15"));
}

// No more workers than runs: 3 runs on 3 threads, whatever --jobs asks (until session 24: 1024).
TEST(ExperimentCli, JobsAreCappedAtTheNumberOfRuns) {
  pt::TempDir tmp;
  const auto r = pt::run_command(exe() + " experiment approach --iterations 1 --jobs 1024 --out " +
                                 (tmp / "a").string() + " --mission " + mission("approach"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("approach: 3 condition(s) x 1 iteration(s) on 3 thread(s), mission "), std::string::npos)
      << r.err;
  const auto one = pt::run_command(exe() + " experiment approach --iterations 1 --jobs 1 --quiet --out " +
                                   (tmp / "b").string() + " --mission " + mission("approach"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(pt::read_text(tmp / "a" / "iterations.csv"), pt::read_text(tmp / "b" / "iterations.csv"));
}

// `--person ''` is refused as `--out ''` is (until session 24 it measured the default).
TEST(ExperimentCli, AnEmptyPersonIsAnInputError) {
  pt::TempDir tmp;
  const auto r = pt::run_command(exe() + " experiment escort --person '' --quiet --out " + (tmp / "x").string() +
                                 " --mission " + mission("escort"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--person: expected a person's id, got an empty string"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "x"));
}

// A misspelt experiment is named, as a misspelt command is (until session 24 CLI11's "A
// subcommand is required").
TEST(ExperimentCli, AMisspeltExperimentIsNamed) {
  auto r = pt::run_command(exe() + " experiment aproach --iterations 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n') + 1),
            "error: unknown experiment 'aproach'; the experiments are approach, escort, follow\n")
      << r.err;
  r = pt::run_command(exe() + " experiment");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n') + 1), "error: expected an experiment: approach, escort, follow\n") << r.err;
  r = pt::run_command(exe() + " simluate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: unknown command 'simluate'; the commands are experiment, ", 0), 0u) << r.err;
}

TEST(ExperimentCli, ApproachIsDeterministicForAnyJobCount) {
  pt::TempDir tmp;
  const auto a = approach((tmp / "a").string(), 1, 5);
  ASSERT_EQ(a.exit_code, 0) << a.err << a.out;
  const auto b = approach((tmp / "b").string(), 2, 5);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string csv = pt::read_text(tmp / "a" / "iterations.csv");
  EXPECT_EQ(csv, pt::read_text(tmp / "b" / "iterations.csv"));
  // Header + 2 conditions x 2 iterations.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_EQ(csv.rfind("condition,iteration,heading_rad,seed,tau_s,", 0), 0u);

  // The table is printed and written; the summary has the issue-6 keys.
  EXPECT_NE(a.out.find("| metric | default | proposed | paper: ROS2 Navigation | paper: proposed |"),
            std::string::npos);
  EXPECT_NE(a.out.find("simulated s per wall s"), std::string::npos);
  EXPECT_NE(pt::read_text(tmp / "a" / "table.md").find("| τ (s) |"), std::string::npos);
  const auto j = nlohmann::json::parse(pt::read_text(tmp / "a" / "summary.json"));
  EXPECT_EQ(j["iterations"], 2);
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["complete"], true);
  EXPECT_TRUE(j["wall_seconds"].is_number());
  for (const char* c : {"default", "proposed"}) {
    ASSERT_TRUE(j.contains(c)) << c;
    EXPECT_EQ(j[c]["runs"], 2);
    for (const char* k : {"tau", "d_t", "d_min", "psi_personal", "psi_intimate", "psi_personal_geometric",
                          "psi_intimate_geometric", "success_rate", "collisions"}) {
      EXPECT_TRUE(j[c][k]["mean"].is_number()) << c << "." << k;
      EXPECT_TRUE(j[c][k]["std"].is_number()) << c << "." << k;
    }
  }
  EXPECT_EQ(proxnav::io::png_size(tmp / "a" / "dist_psi_personal.png"), (std::array<int, 2>{1000, 600}));
  EXPECT_GT(proxnav::io::png_size(tmp / "a" / "paths_proposed.png")[0], 0);
  EXPECT_GT(proxnav::io::png_size(tmp / "a" / "paths_default.png")[0], 0);

  // Another seed draws other headings.
  const auto c = approach((tmp / "c").string(), 2, 6);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(pt::read_text(tmp / "c" / "iterations.csv"), csv);
}

TEST(ExperimentCli, RerunIntoADirectoryReplacesTheEarlierRunsOutputsAsOneResult) {
  pt::TempDir tmp;
  const auto out = tmp / "e";
  ASSERT_EQ(approach(out.string(), 2, 5).exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(out / "paths_default.png"));
  // A run with fewer conditions leaves none of the earlier run's pictures behind.
  const auto one = pt::run_command(exe() + " experiment approach --iterations 1 --conditions proposed --quiet --out " +
                                   out.string() + " --mission " + mission("approach"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_FALSE(std::filesystem::exists(out / "paths_default.png"));
  EXPECT_TRUE(std::filesystem::exists(out / "paths_proposed.png"));
  const std::string csv = pt::read_text(out / "iterations.csv");
  const std::string summary = pt::read_text(out / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(summary)["iterations"], 1);
  // A target in the way is found before anything is written: the earlier result stays whole.
  std::filesystem::remove(out / "table.md");
  std::filesystem::create_directory(out / "table.md");
  const auto blocked = approach(out.string(), 2, 6);
  EXPECT_EQ(blocked.exit_code, 1);
  EXPECT_NE(blocked.err.find("table.md: cannot write: it exists and is not a regular file"), std::string::npos)
      << blocked.err;
  EXPECT_EQ(blocked.out.find("simulated s per wall s"), std::string::npos);  // refused before the runs
  EXPECT_EQ(pt::read_text(out / "iterations.csv"), csv);
  EXPECT_EQ(pt::read_text(out / "summary.json"), summary);
  // Another experiment into the same directory removes the approach's files too.
  std::filesystem::remove(out / "table.md");
  const auto escort = pt::run_command(exe() + " experiment escort --quiet --out " + out.string() + " --mission " +
                                      mission("escort"));
  ASSERT_EQ(escort.exit_code, 0) << escort.err;
  EXPECT_TRUE(std::filesystem::exists(out / "series.csv"));
  for (const char* stale : {"iterations.csv", "paths_proposed.png", "dist_psi_personal.png"})
    EXPECT_FALSE(std::filesystem::exists(out / stale)) << stale;
}

TEST(ExperimentCli, InputErrorsExitTwo) {
  pt::TempDir tmp;
  auto r = pt::run_command(exe() + " experiment approach --conditions default,fast --quiet --out " +
                           (tmp / "x").string() + " --mission " + mission("approach"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--conditions: expected default, concentric or proposed, got 'fast'"), std::string::npos);
  r = pt::run_command(exe() + " experiment approach --quiet --mission " + (tmp / "none.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  r = pt::run_command(exe() + " experiment approach --quiet --person nobody --mission " + mission("approach"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--person: no person 'nobody'"), std::string::npos);
  r = pt::run_command(exe() + " experiment");
  EXPECT_EQ(r.exit_code, 2);
  // A bad --doorway is found before the runs, and leaves no output directory behind.
  r = pt::run_command(exe() + " experiment escort --doorway 6,0,5,1 --quiet --out " + (tmp / "x").string() +
                      " --mission " + mission("escort"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--doorway: expected xmin,ymin,xmax,ymax"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp / "x"));
  // An --out that cannot be a directory fails before the runs too.
  pt::write_text(tmp / "file", "keep\n");
  r = approach((tmp / "file").string(), 1, 1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((tmp / "file").string() + ": cannot create the output directory: Not a directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(pt::read_text(tmp / "file"), "keep\n");
  // So does one that exists but takes no files (the runs would be lost).
  r = approach("/proc/self", 1, 1);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error: /proc/self: cannot write into the output directory: "), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// The mission file called table.md in --out would be replaced by the experiment's table.
TEST(ExperimentCli, AnOutputNameThatIsAnInputIsRefused) {
  pt::TempDir tmp;
  std::string text = pt::read_text(mission("approach"));
  const std::string dir = (pt::source_dir() / "scenarios" / "experiments").string() + "/";
  // Its relative paths made absolute, so it loads from the temporary directory.
  for (std::size_t at = text.find(": ../"); at != std::string::npos; at = text.find(": ../", at))
    text.replace(at, 2, ": " + dir);
  pt::write_text(tmp / "table.md", text);
  const auto r = pt::run_command(exe() + " experiment approach --iterations 1 --quiet --out " + tmp.path().string() +
                                 " --mission " + (tmp / "table.md").string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "error: " + (tmp / "table.md").string() +
                       " is the mission file; the run would replace it (give another --out)\n");
  EXPECT_EQ(pt::read_text(tmp / "table.md"), text);
}

// A mission whose plan lacks the action the experiment measures is an input error before any
// run (it measured the whole run and judged the paper's claims on it), naming the plan's steps.
TEST(ExperimentCli, AMissionWithoutTheMeasuredActionIsAnInputError) {
  pt::TempDir tmp;
  auto r = pt::run_command(exe() + " experiment escort --iterations 1 --quiet --out " + (tmp / "e").string() +
                           " --mission " + mission("approach"));
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_EQ(r.err, "error: " + mission("approach") +
                       ": experiment escort measures the mission's escort, and its plan has no escort: "
                       "(approach r1 p1 living_room), (return_home r1 living_room home)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(std::filesystem::exists(tmp / "e"));
  r = pt::run_command(exe() + " experiment follow --quiet --out " + (tmp / "f").string() + " --mission " +
                      mission("escort"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(": experiment follow measures the mission's follow, and its plan has no follow: "
                       "(escort r1 p1 living_room kitchen)\n"),
            std::string::npos)
      << r.err;
  // approach needs an approach and a return home after it: the reference mission has no return.
  r = pt::run_command(exe() + " experiment approach --iterations 1 --quiet --out " + (tmp / "a").string() +
                      " --mission " + (pt::source_dir() / "scenarios/missions/reference_approach.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(": experiment approach measures the mission's approach and then return_home, and its plan "
                       "has no return_home after its approach: (approach r2d2 person1)\n"),
            std::string::npos)
      << r.err;
}

// A binding of the wrong kind (p1, a PDDL person, bound to a waypoint) leaves the plan's approach
// with no person: the mission cannot run as written. `run` and `experiment` exit 2 with the
// reason; until session 24 `run` exited 1 as for a mission that failed on its way, and
// `experiment` ran every iteration to the same failure and exited 0.
TEST(ExperimentCli, AMissionWhoseBindingsDoNotFitItsPlanIsAnInputError) {
  pt::TempDir tmp;
  const auto m = tmp / "m.yaml";
  pt::write_text(m, pt::house_mission("mission_approach_and_return", "", false) +
                        "bindings: {living_room: {waypoint: home}, p1: {waypoint: home}}\n");
  const std::string why =
      ": the mission cannot run as written: no plan: the planner's plan cannot run with the mission's bindings: "
      "step 1: no argument of (approach r1 p1 living_room) is bound to a person (r1: the robot (its type robot), "
      "p1: waypoint home (" + m.string() + ":4:43), living_room: waypoint home (" + m.string() + ":4:12))\n";
  auto r = pt::run_command(exe() + " experiment approach --iterations 2 --quiet --out " + (tmp / "e").string() +
                           " --mission " + m.string());
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_EQ(r.err, "error: " + m.string() + why);
  EXPECT_FALSE(std::filesystem::exists(tmp / "e"));
  r = pt::run_command(exe() + " run " + m.string() + " --quiet --out " + (tmp / "r").string());
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_EQ(r.err, "error: " + m.string() + why);
}

TEST(ExperimentCli, CtrlCWritesPartialResultsAndExits130) {
  pt::TempDir tmp;
  // A long experiment interrupted after 2 s: partial outputs, "complete": false, exit 130.
  const auto r = pt::run_command("timeout --preserve-status -s INT 2 " + exe() +
                                 " experiment approach --iterations 1000 --jobs 2 --quiet --out " +
                                 (tmp / "p").string() + " --mission " + mission("approach"));
  EXPECT_EQ(r.exit_code, 130) << r.err;
  const auto j = nlohmann::json::parse(pt::read_text(tmp / "p" / "summary.json"));
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["planned_runs"], 3000);
  EXPECT_LT(j["finished_runs"].get<int>(), 3000);
  const std::string table = pt::read_text(tmp / "p" / "table.md");
  EXPECT_NE(table.find("INCOMPLETE"), std::string::npos);
  EXPECT_EQ(table.find("nan"), std::string::npos) << table;
  // Runs go iteration by iteration: the started runs are a prefix of that order (counts within
  // one of each other), and the stop cancels those in flight, at most one per job (2), so the
  // conditions' finished runs are within 3; once every condition has a run every claim is
  // judged on them (none "not run"). How many finish in 2 s depends on the machine's load.
  int fewest = 1 << 30, most = 0;
  for (const char* c : {"default", "concentric", "proposed"}) {
    fewest = std::min(fewest, j[c]["runs"].get<int>());
    most = std::max(most, j[c]["runs"].get<int>());
  }
  EXPECT_LE(most - fewest, 3);
  if (fewest > 0) {
    for (const auto& c : j["claims"]) EXPECT_FALSE(c["held"].is_null()) << c.dump();
  }
}

TEST(ExperimentCli, EscortWritesSeriesAndSummary) {
  pt::TempDir tmp;
  const auto r = pt::run_command(exe() + " experiment escort --quiet --jobs 2 --out " + (tmp / "e").string() +
                                 " --mission " + mission("escort"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const std::string csv = pt::read_text(tmp / "e" / "series.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "condition,iteration,time_s,distance_m,bearing_rad,zone,in_doorway");
  EXPECT_NE(csv.find("\nproposed,0,"), std::string::npos);
  EXPECT_NE(csv.find("\nconcentric,0,"), std::string::npos);
  EXPECT_NE(csv.find(",true\n"), std::string::npos);  // p1 passes the doorway
  const auto j = nlohmann::json::parse(pt::read_text(tmp / "e" / "summary.json"));
  EXPECT_EQ(j["complete"], true);
  for (const char* c : {"proposed", "concentric"}) {
    EXPECT_EQ(j[c]["runs"], 1) << c;
    EXPECT_TRUE(j[c]["beside_share_open"].is_number()) << c;
    EXPECT_TRUE(j[c]["doorway"]["behind_s"].is_number()) << c;
  }
  EXPECT_EQ(proxnav::io::png_size(tmp / "e" / "distance.png"), (std::array<int, 2>{1000, 600}));
  EXPECT_GT(proxnav::io::png_size(tmp / "e" / "paths.png")[0], 0);
  EXPECT_NE(r.out.find("open space: beside"), std::string::npos);
}

// The documented Table 1 figures, 100 iterations at seed 1 (README section 1), under the SPEC's
// instrument and under the reconstruction of the paper's. `concentric` is left out: it changes
// neither. The SPEC protocol misses the Ψ-personal bar (3.85 points against 25); the paper-era
// reconstruction (σ = var, the `default` ruler without the switch, the 252 disc) holds every
// claim, with the paper's 32-point drop. Until session 24 the 252 disc failed 37 of its 100
// proposed runs ("stuck" in front of a goal at r_i that the motion guard never let it reach).
TEST(ExperimentCli, TheDocumentedTable1FiguresUnderBothInstruments) {
  pt::TempDir tmp;
  auto run = [&](const std::string& name) {
    const auto out = (tmp / name).string();
    const auto r = pt::run_command(exe() + " experiment approach --iterations 100 --conditions default,proposed"
                                   " --quiet --jobs 2 --seed 1 --out " + out + " --mission " + mission(name));
    EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
    return nlohmann::json::parse(pt::read_text(tmp / name / "summary.json"));
  };
  auto held = [](const nlohmann::json& j) {
    std::map<std::string, bool> m;
    for (const auto& c : j["claims"]) m[c["id"].get<std::string>()] = c["held"].get<bool>();
    return m;
  };
  const auto spec = run("approach");
  EXPECT_NEAR(spec["default"]["psi_personal"]["mean"].get<double>(), 13.41, 0.005);
  EXPECT_NEAR(spec["proposed"]["psi_personal"]["mean"].get<double>(), 9.56, 0.005);
  EXPECT_NEAR(spec["default"]["psi_intimate"]["mean"].get<double>(), 2.06, 0.005);
  EXPECT_NEAR(spec["proposed"]["d_min"]["mean"].get<double>(), 0.649, 0.0005);
  EXPECT_NEAR(spec["default"]["d_min"]["mean"].get<double>(), 0.724, 0.0005);
  const std::map<std::string, bool> spec_claims{
      {"psi_personal_drop", false}, {"d_min_closer", true}, {"d_min_band", true}, {"psi_intimate_proposed_zero", true},
      {"tau_within", true},         {"d_t_within", true},   {"success_all", true}, {"no_collisions", true}};
  EXPECT_EQ(held(spec), spec_claims);

  const auto era = run("approach_paper_era");
  EXPECT_NEAR(era["default"]["psi_personal"]["mean"].get<double>(), 40.52, 0.005);  // paper 39.86
  EXPECT_NEAR(era["proposed"]["psi_personal"]["mean"].get<double>(), 8.26, 0.005);   // paper 7.83
  EXPECT_DOUBLE_EQ(era["default"]["psi_intimate"]["mean"].get<double>(), 0.0);       // paper 0
  EXPECT_NEAR(era["proposed"]["d_min"]["mean"].get<double>(), 0.641, 0.0005);
  EXPECT_NEAR(era["proposed"]["d_t"]["mean"].get<double>(), 7.72, 0.005);            // paper 7.71
  EXPECT_DOUBLE_EQ(era["proposed"]["success_rate"]["mean"].get<double>(), 1.0);
  for (const auto& [id, ok] : held(era)) EXPECT_TRUE(ok) << id;
  EXPECT_EQ(held(era).size(), 8u);
}
