// End-to-end tests of `proxnav simulate SCENARIO --goal X Y [YAW]`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>

#include "proxnav_test/helpers.hpp"

namespace {

namespace fs = std::filesystem;
using proxnav::testing::read_text;
using proxnav::testing::run_command;
using proxnav::testing::source_dir;
using proxnav::testing::TempDir;
using proxnav::testing::write_text;

std::string simulate(const std::string& args) {
  return std::string(PROXNAV_EXE) + " simulate " + (source_dir() / "scenarios/house.yaml").string() +
         " --quiet " + args;
}

TEST(SimulateCommand, ReachesAGoal) {
  TempDir dir;
  // From home (-1, -3) to (-1, -5.5) in the living room, away from p1.
  const auto r = run_command(simulate("--goal -1 -5.5 --out " + dir.path().string()));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* f : {"metrics.json", "trajectory.csv", "mission.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "plan.txt"));
  const auto j = nlohmann::json::parse(read_text(dir / "metrics.json"));
  EXPECT_EQ(j["success"], true);
  const double d_t = j["metrics"]["d_t_m"].get<double>();
  EXPECT_GT(d_t, 2.2);  // at least the straight 2.5 m minus the goal tolerance
  EXPECT_LT(d_t, 4.0);
}

/// The last row's robot yaw [rad] of a trajectory.csv.
double final_yaw(const fs::path& csv) {
  std::istringstream in(read_text(csv));
  std::string line, last;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("time_s,robot_x_m,robot_y_m,robot_yaw_rad,", 0), 0u) << line;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::istringstream row(last);
  std::string cell;
  for (int i = 0; i < 4; ++i) std::getline(row, cell, ',');
  return std::stod(cell);
}

// A third --goal value is the yaw the robot turns to at the goal (within the move action's
// 0.4 rad); without it the goal is a position and the robot stops facing where it drove.
TEST(SimulateCommand, AGivenYawIsReachedAtTheGoal) {
  TempDir with, without;
  // From home (-1, -3) south to (-1, -5.5): it arrives facing about -pi/2.
  const auto a = run_command(simulate("--goal -1 -5.5 --out " + without.path().string()));
  const auto b = run_command(simulate("--goal -1 -5.5 1.5708 --out " + with.path().string()));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NEAR(final_yaw(without / "trajectory.csv"), -1.5708, 0.4);
  EXPECT_NEAR(final_yaw(with / "trajectory.csv"), 1.5708, 0.4);
  const auto ja = nlohmann::json::parse(read_text(without / "metrics.json"));
  const auto jb = nlohmann::json::parse(read_text(with / "metrics.json"));
  // Turning about pi in place takes time and no distance.
  EXPECT_GT(jb["metrics"]["tau_s"].get<double>(), ja["metrics"]["tau_s"].get<double>() + 1.0);
  EXPECT_NEAR(jb["metrics"]["d_t_m"].get<double>(), ja["metrics"]["d_t_m"].get<double>(), 0.05);
}

TEST(SimulateCommand, AGoalOffTheMapIsAnInputErrorBeforeTheRun) {
  TempDir dir;
  // (20, 20) lies outside the house map (x -6..14, y -8..7): refused before anything runs (it
  // ran 60 s to "no_path (goal_off_map: goal is off the map)" until session 21).
  const auto r = run_command(simulate("--goal 20 20 --max-time 60 --out " + (dir / "out").string()));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "error: --goal: (20, 20) is off the map, which covers x -6..14, y -8..7 m\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SimulateCommand, GoalInsideAWallFails) {
  TempDir dir;
  // (5, -5) is on the wall between living room and kitchen.
  const auto r = run_command(simulate("--goal 5 -5 0 --max-time 60 --out " + dir.path().string()));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("not reached"), std::string::npos) << r.err;
}

// The walkers scenario to the kitchen (it has no-path replans behind a walker): one thread and a
// helper thread write the same files byte for byte; a third thread is refused.
TEST(SimulateCommand, ThreadsChangeNothingButTheWallTime) {
  TempDir one, two;
  const std::string walkers =
      std::string(PROXNAV_EXE) + " simulate " + (source_dir() / "scenarios/house_walkers.yaml").string() +
      " --quiet --goal 9 -3 ";
  const auto a = run_command(walkers + "--threads 1 --out " + one.path().string());
  const auto b = run_command(walkers + "--threads 2 --out " + two.path().string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  for (const char* f : {"metrics.json", "trajectory.csv", "mission.png"})
    EXPECT_EQ(read_text(one / f), read_text(two / f)) << f;
  const auto bad = run_command(walkers + "--threads 3 --out " + one.path().string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--threads"), std::string::npos) << bad.err;
}

TEST(SimulateCommand, UnusableOutputDirectoryIsAnInputErrorBeforeTheRun) {
  TempDir dir;
  write_text(dir / "file", "not a directory\n");
  const auto r = run_command(simulate("--goal 1 -3 --out " + (dir / "file" / "out").string()));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "file" / "out").string() + ": cannot create the output directory: Not a directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(read_text(dir / "file"), "not a directory\n");
}

// simulate into a directory a run used: the run's plan.txt and events.jsonl, which simulate does
// not write, are removed, so the new metrics.json stands beside its own outputs only.
TEST(SimulateCommand, AnEarlierRunsPlanAndEventsAreRemoved) {
  TempDir dir;
  const auto run = run_command(std::string(PROXNAV_EXE) + " run " +
                               (source_dir() / "scenarios/missions/approach_and_return.yaml").string() +
                               " --quiet --out " + dir.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "plan.txt"));
  ASSERT_TRUE(fs::is_regular_file(dir / "events.jsonl"));
  const auto r = run_command(simulate("--goal -1 -5.5 --out " + dir.path().string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plan.txt"));
  EXPECT_FALSE(fs::exists(dir / "events.jsonl"));
  for (const char* f : {"metrics.json", "trajectory.csv", "mission.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "metrics.json"))["mission"], "simulate_house");
}

// A scenario file called events.jsonl in --out: simulate removes an earlier run's events.jsonl,
// so it would have deleted its own input. Refused before the run.
TEST(SimulateCommand, AnOutputNameThatIsAnInputIsRefused) {
  TempDir dir;
  const std::string scenario = "map: " + (source_dir() / "scenarios/maps/house.yaml").string() +
                               "\nrobot: {start: [-1, -3, 0]}\n";
  write_text(dir / "events.jsonl", scenario);
  const auto r = run_command(std::string(PROXNAV_EXE) + " simulate " + (dir / "events.jsonl").string() +
                             " --goal -1 -5.5 --quiet --out " + dir.path().string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "error: " + (dir / "events.jsonl").string() +
                       " is the scenario file; the run would replace it (give another --out)\n");
  EXPECT_EQ(read_text(dir / "events.jsonl"), scenario);
}

// --navigation takes the keys of a mission's navigation: block (simulate had no way to set the
// planner or controller): half the speed, twice the time over the same path.
TEST(SimulateCommand, ANavigationFileSetsTheNavigator) {
  TempDir dir;
  write_text(dir / "nav.yaml", "m:\n  navigation:\n    controller: {desired_linear_vel: 0.15}\n");
  const auto base = run_command(simulate("--goal -1 -5.5 --out " + (dir / "a").string()));
  const auto slow = run_command(simulate("--goal -1 -5.5 --out " + (dir / "b").string() + " --navigation " +
                                         (dir / "nav.yaml").string() + " --navigation-key m.navigation"));
  ASSERT_EQ(base.exit_code, 0) << base.err;
  ASSERT_EQ(slow.exit_code, 0) << slow.err;
  EXPECT_NE(base.out.find("tau 9.90 s   d_t 2.37 m"), std::string::npos) << base.out;
  EXPECT_NE(slow.out.find("tau 18.75 s   d_t 2.37 m"), std::string::npos) << slow.out;
  write_text(dir / "bad.yaml", "controller: {desired_linear_vel: fast}\n");
  auto r = run_command(simulate("--goal -1 -5.5 --out " + (dir / "c").string() + " --navigation " +
                                (dir / "bad.yaml").string()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "bad.yaml").string() + ":1:34: controller.desired_linear_vel: expected a number, got 'fast'"),
            std::string::npos) << r.err;
  r = run_command(simulate("--goal -1 -5.5 --out " + (dir / "c").string() + " --navigation " +
                           (dir / "nav.yaml").string() + " --navigation-key navigation"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((dir / "nav.yaml").string() + ": navigation: missing"), std::string::npos) << r.err;
}

// An activity with no profile is an input error at its place in the scenario, before the run.
TEST(SimulateCommand, AnUnknownActivityIsAnInputError) {
  TempDir dir;
  write_text(dir / "s.yaml",
             "walls: [[0, 0, 4, 0]]\nrobot: {start: [1, 1, 0]}\npeople:\n  - {id: p1, pose: [3, 1, 0], activity: juggling}\n");
  const auto r = run_command(std::string(PROXNAV_EXE) + " simulate " + (dir / "s.yaml").string() +
                             " --quiet --goal 2 1 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "s.yaml").string() + ":4:41: people[0].activity: unknown activity 'juggling'"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A robot start inside a wall is an input error at its place, before the run (it failed at
// 0.10 s with a collision the robot never made).
TEST(SimulateCommand, ARobotStartInsideAWallIsAnInputError) {
  TempDir dir;
  const fs::path maps = source_dir() / "scenarios/maps";
  write_text(dir / "s.yaml", "map: " + (maps / "house.yaml").string() + "\nwalls: " + (maps / "house_walls.yaml").string() +
                                 "\nrobot: {start: [5.0, -5.0, 0], radius: 0.22}\n");
  const auto r = run_command(std::string(PROXNAV_EXE) + " simulate " + (dir / "s.yaml").string() +
                             " --quiet --goal 9 -3 --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "error: " + (dir / "s.yaml").string() +
                       ":3:16: robot.start: (5, -5) puts the robot (radius 0.22 m) on an occupied map cell at "
                       "(4.975, -5.025)\n");
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SimulateCommand, MissingGoalIsAUsageError) {
  const auto r = run_command(simulate(""));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // The scenario after --goal's two numbers is taken as its yaw: the message says what to do.
  const std::string scenario = (source_dir() / "scenarios/house.yaml").string();
  const auto after = run_command(std::string(PROXNAV_EXE) + " simulate --goal -1 -5.5 " + scenario + " --quiet");
  EXPECT_EQ(after.exit_code, 2);
  EXPECT_NE(after.err.find("--goal: expected a finite number, got '" + scenario +
                           "' (a file: put it before the option, or end the option's numbers with --)"),
            std::string::npos) << after.err;
}

}  // namespace
