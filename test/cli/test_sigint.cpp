// Ctrl-C in the middle of `proxnav run` and `proxnav experiment` (issue 7): the binary is spawned,
// interrupted with SIGINT once it reports progress, and must exit 130 with every output written
// atomically, parseable and marked incomplete, and no temporary file left behind. SIGTERM (kill,
// timeout(1), a job scheduler) does the same with exit 143.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "proxnav_test/helpers.hpp"
#include "proxnav_test/missions.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using proxnav::testing::endless_follow_mission;
using proxnav::testing::kRunOutputs;
using proxnav::testing::read_text;
using proxnav::testing::source_dir;
using proxnav::testing::TempDir;
using proxnav::testing::write_text;

/// The binary, running with stdout and stderr redirected to files.
class Spawned {
 public:
  Spawned(const std::vector<std::string>& args, const fs::path& out, const fs::path& err)
      : out_(out), err_(err) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    // The child starts with SIGINT at its default disposition (gtest may run under a shell that
    // ignores it; an ignored signal stays ignored across exec).
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t def;
    sigemptyset(&def);
    sigaddset(&def, SIGINT);
    sigaddset(&def, SIGTERM);
    posix_spawnattr_setsigdefault(&attr, &def);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
    spawned_ = posix_spawn(&pid_, argv[0], &fa, &attr, argv.data(), environ) == 0;
    posix_spawnattr_destroy(&attr);
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Spawned() {
    if (spawned_ && !reaped_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  bool ok() const { return spawned_; }
  /// True once the child has exited (then exit_code() is valid).
  bool exited() {
    if (reaped_) return true;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      reaped_ = true;
      status_ = st;
    }
    return reaped_;
  }
  void interrupt() { ::kill(pid_, SIGINT); }
  void send(int sig) { ::kill(pid_, sig); }
  /// Waits for the exit (at most `limit`); -1 when it did not exit or was killed by a signal.
  int wait(std::chrono::seconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!exited() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!reaped_) return -1;
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  std::string out() const { return read_text(out_); }
  std::string err() const { return read_text(err_); }

 private:
  fs::path out_, err_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  bool reaped_ = false;
  int status_ = 0;
};

/// Polls `ready` every 20 ms for at most `limit` (generous: the machine may be loaded).
bool wait_for(const std::function<bool()>& ready, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ready();
}

/// Files in `dir` whose name contains ".tmp." (a write that was never committed).
std::vector<std::string> temp_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) out.push_back(e.path().string());
  return out;
}

int count_lines(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.empty() ? 0 : 1;
  return n;
}

/// Starts `proxnav run` on a follow that never ends (writing to dir/out) and waits until the
/// mission loop runs; nullptr with the reason in `why` when it does not get there.
std::unique_ptr<Spawned> start_endless_run(const fs::path& dir, std::string& why) {
  const fs::path m = dir / "endless.yaml";
  write_text(m, endless_follow_mission());
  auto child = std::make_unique<Spawned>(std::vector<std::string>{PROXNAV_EXE, "run", m.string(), "--out",
                                                                  (dir / "out").string()},
                                         dir / "stdout.txt", dir / "stderr.txt");
  if (!child->ok()) {
    why = "could not spawn " PROXNAV_EXE;
    return nullptr;
  }
  // Running: the live status names the follow action (printed from inside the mission loop,
  // after the SIGINT handler is installed).
  const bool running = wait_for(
      [&] { return child->err().find("follow r1 p1") != std::string::npos || child->exited(); },
      std::chrono::seconds(120));
  if (!running || child->exited()) {
    why = "not running before the signal:\n" + child->out() + child->err();
    return nullptr;
  }
  return child;
}

/// Starts `proxnav experiment approach` (20 iterations x 3 conditions on one worker, so a signal
/// arrives in the middle) writing to `out`, and waits for its first progress line; nullptr with
/// the reason in `why` when it does not get there.
std::unique_ptr<Spawned> start_experiment(const fs::path& dir, const fs::path& out, std::string& why) {
  auto child = std::make_unique<Spawned>(
      std::vector<std::string>{PROXNAV_EXE, "experiment", "approach", "--iterations", "20", "--jobs", "1", "--mission",
                               (source_dir() / "scenarios/experiments/approach.yaml").string(), "--out", out.string()},
      dir / "stdout.txt", dir / "stderr.txt");
  if (!child->ok()) {
    why = "could not spawn " PROXNAV_EXE;
    return nullptr;
  }
  // Running: the first progress line ("approach: 1/60 runs (1%), ...") comes after the first run.
  const bool running = wait_for(
      [&] { return child->err().find("/60 runs") != std::string::npos || child->exited(); }, std::chrono::seconds(120));
  if (!running || child->exited()) {
    why = "not running before the signal:\n" + child->out() + child->err();
    return nullptr;
  }
  return child;
}

TEST(Sigint, RunIsCancelledWithEveryOutputWritten) {
  TempDir dir;
  const fs::path out = dir / "out";
  std::string why;
  const auto started = start_endless_run(dir.path(), why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  child.interrupt();
  const int code = child.wait(std::chrono::seconds(120));
  EXPECT_EQ(code, 130) << child.out() << child.err();
  EXPECT_NE(child.out().find("result: CANCELLED (cancelled by the user (SIGINT))"), std::string::npos) << child.out();

  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();

  const auto j = nlohmann::json::parse(read_text(out / "metrics.json"));
  EXPECT_EQ(j["success"], false);
  EXPECT_EQ(j["cancelled"], true);
  EXPECT_EQ(j["reason"], "cancelled by the user (SIGINT)");
  ASSERT_EQ(j["actions"].size(), 1u);
  EXPECT_EQ(j["actions"][0]["outcome"], "cancelled");
  EXPECT_GT(j["sim_time_s"].get<double>(), 0.0);

  // Every line of the log parses; it ends with the cancellation.
  std::istringstream events(read_text(out / "events.jsonl"));
  std::string line, last_kind;
  bool action_cancelled = false;
  while (std::getline(events, line)) {
    const auto e = nlohmann::json::parse(line);
    last_kind = e["kind"];
    if (e["kind"] == "action_cancelled") action_cancelled = true;
  }
  EXPECT_TRUE(action_cancelled);
  EXPECT_EQ(last_kind, "mission_cancelled");

  // The trajectory has one row per recorded sample and ends with the robot standing still.
  const std::string traj = read_text(out / "trajectory.csv");
  EXPECT_EQ(traj.rfind("time_s,", 0), 0u);
  EXPECT_GT(count_lines(traj), 2);
  std::istringstream rows(traj);
  std::string header, row, last;
  std::getline(rows, header);
  while (std::getline(rows, row))
    if (!row.empty()) last = row;
  std::vector<std::string> names, values;
  for (std::istringstream h(header); std::getline(h, row, ',');) names.push_back(row);
  for (std::istringstream v(last); std::getline(v, row, ',');) values.push_back(row);
  int checked = 0;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) {
    if (names[i] == "robot_v_mps" || names[i] == "robot_w_radps") {
      EXPECT_EQ(std::stod(values[i]), 0.0) << names[i];
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(Sigint, ExperimentWritesPartialResultsMarkedIncomplete) {
  TempDir dir;
  const fs::path out = dir / "exp";
  std::string why;
  const auto started = start_experiment(dir.path(), out, why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  child.interrupt();
  const int code = child.wait(std::chrono::seconds(120));
  EXPECT_EQ(code, 130) << child.out() << child.err();
  EXPECT_NE(child.out().find("(partial: stopped by Ctrl-C)"), std::string::npos) << child.out();

  for (const char* f : {"iterations.csv", "summary.json", "table.md"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();

  const auto s = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(s["complete"], false);
  EXPECT_EQ(s["planned_runs"], 60);
  const int finished = s["finished_runs"].get<int>();
  EXPECT_GE(finished, 1);
  EXPECT_LT(finished, 60);
  // iterations.csv: a header and one row per finished run.
  EXPECT_EQ(count_lines(read_text(out / "iterations.csv")), 1 + finished);
  EXPECT_NE(read_text(out / "table.md").find("INCOMPLETE"), std::string::npos);
}

// Users press Ctrl-C more than once: further signals while the results are being written are
// ignored, so every output is still there and complete.
TEST(Sigint, RepeatedCtrlCStillWritesEveryOutput) {
  TempDir dir;
  const fs::path out = dir / "exp";
  std::string why;
  const auto started = start_experiment(dir.path(), out, why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  for (int i = 0; i < 40 && !child.exited(); ++i) {
    child.interrupt();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(child.wait(std::chrono::seconds(120)), 130) << child.out() << child.err();
  std::vector<std::string> expected{"iterations.csv", "summary.json", "table.md"};
  for (const auto& f : expected) EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["complete"], false);
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(out)) pngs += e.path().extension() == ".png";
  EXPECT_GE(pngs, 4u);  // dist_<metric>.png and paths_<condition>.png
}

TEST(Sigint, RepeatedCtrlCDuringARunStillWritesEveryOutput) {
  TempDir dir;
  const fs::path out = dir / "out";
  std::string why;
  const auto started = start_endless_run(dir.path(), why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  for (int i = 0; i < 40 && !child.exited(); ++i) {
    child.interrupt();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(child.wait(std::chrono::seconds(120)), 130) << child.out() << child.err();
  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "metrics.json"))["cancelled"], true);
}

// SIGTERM stops a run as Ctrl-C does (exit 143, the reason names it); before, it killed the
// process and no output was written. Further signals of either kind while the outputs are
// written are ignored, and the exit code stays the first signal's.
TEST(Sigint, SigtermCancelsARunAndFurtherSignalsAreIgnored) {
  TempDir dir;
  const fs::path out = dir / "out";
  std::string why;
  const auto started = start_endless_run(dir.path(), why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  for (int i = 0; i < 40 && !child.exited(); ++i) {
    child.send(i % 2 == 0 ? SIGTERM : SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(child.wait(std::chrono::seconds(120)), 143) << child.out() << child.err();
  EXPECT_NE(child.out().find("result: CANCELLED (cancelled by SIGTERM)"), std::string::npos) << child.out();
  for (const char* f : kRunOutputs)
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();
  const auto j = nlohmann::json::parse(read_text(out / "metrics.json"));
  EXPECT_EQ(j["cancelled"], true);
  EXPECT_EQ(j["reason"], "cancelled by SIGTERM");
}

TEST(Sigint, SigtermStopsAnExperimentWithPartialResults) {
  TempDir dir;
  const fs::path out = dir / "exp";
  std::string why;
  const auto started = start_experiment(dir.path(), out, why);
  ASSERT_TRUE(started) << why;
  Spawned& child = *started;
  child.send(SIGTERM);
  EXPECT_EQ(child.wait(std::chrono::seconds(120)), 143) << child.out() << child.err();
  EXPECT_NE(child.out().find("(partial: stopped by SIGTERM)"), std::string::npos) << child.out();
  for (const char* f : {"iterations.csv", "summary.json", "table.md"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(temp_files(out).empty()) << temp_files(out).front();
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "summary.json"))["complete"], false);
}

}  // namespace
