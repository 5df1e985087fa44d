#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "proxnav/metrics/recorder.hpp"

using namespace proxnav::metrics;
using proxnav::geometry::kPi;
using proxnav::geometry::Pose2D;

namespace {

Sample at(double t, double x, double yaw, std::uint8_t ruler) {
  Sample s;
  s.time_s = t;
  s.robot = Pose2D{x, 0.0, yaw};
  s.robot_radius = 0.22;
  s.people = {PersonSample{"p1", Pose2D{0.4, 0.0, kPi}, 0.25},
              PersonSample{"p2", Pose2D{5.0, 5.0, 0.0}, 0.3}};
  s.ruler_cost = ruler;
  return s;
}

// Six ticks of 0.05 s towards p1 at (0.4, 0):
//   x      -1.0  -0.5  -0.25 -0.25  0.0   0.125
//   d(p1)   1.4   0.9   0.65  0.65  0.4   0.275   (0.4 exactly = r_i → personal band)
//   ruler   0     0     100   252   253   254
//   yaw     0     0     0.5   0.5   0.5   0.5
std::vector<Sample> hand_trajectory() {
  return {at(0.00, -1.0, 0.0, 0),    at(0.05, -0.5, 0.0, 0),   at(0.10, -0.25, 0.5, 100),
          at(0.15, -0.25, 0.5, 252), at(0.20, 0.0, 0.5, 253),  at(0.25, 0.125, 0.5, 254)};
}

}  // namespace

TEST(Recorder, EveryMetricOnHandComputedTrajectory) {
  Recorder rec;  // r_i 0.4, personal 1.2, every tick
  for (const Sample& s : hand_trajectory()) rec.add(s);
  const RunMetrics m = rec.finish(true);

  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.failure_reason, "");
  EXPECT_DOUBLE_EQ(m.start_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.end_time_s, 0.25);
  EXPECT_DOUBLE_EQ(m.tau_s, 0.25);
  EXPECT_DOUBLE_EQ(m.path_length_m, 0.5 + 0.25 + 0.0 + 0.25 + 0.125);  // 1.125
  EXPECT_NEAR(m.d_min_m, 0.275, 1e-12);
  EXPECT_NEAR(m.clearance_min_m, 0.275 - 0.22 - 0.25, 1e-12);
  EXPECT_EQ(m.closest_person_id, "p1");
  EXPECT_DOUBLE_EQ(m.d_min_time_s, 0.25);
  EXPECT_EQ(m.ticks, 6u);
  EXPECT_EQ(m.psi_samples, 6u);
  // Ruler: (0,253) → 100, 252; ≥253 → 253, 254.
  EXPECT_DOUBLE_EQ(m.psi_personal_percent, 100.0 * 2 / 6);
  EXPECT_DOUBLE_EQ(m.psi_intimate_percent, 100.0 * 2 / 6);
  // Geometric: 0.9, 0.65, 0.65, 0.4 personal; 0.275 intimate; 1.4 neither.
  EXPECT_DOUBLE_EQ(m.psi_personal_geometric_percent, 100.0 * 4 / 6);
  EXPECT_DOUBLE_EQ(m.psi_intimate_geometric_percent, 100.0 * 1 / 6);
  EXPECT_DOUBLE_EQ(m.mean_speed_mps, 1.125 / 0.25);
  EXPECT_DOUBLE_EQ(m.heading_change_rad, 0.5);
  EXPECT_NEAR(m.stalled_s, 0.05, 1e-12);  // 0.10 → 0.15 did not move
  EXPECT_EQ(m.wall_collisions, 0);
  EXPECT_EQ(m.people_collisions, 0);
  EXPECT_DOUBLE_EQ(m.intimate_radius_m, 0.4);
  EXPECT_DOUBLE_EQ(m.personal_radius_m, 1.2);
  EXPECT_DOUBLE_EQ(m.sample_rate_hz, 0.0);
  EXPECT_TRUE(m.segments.empty());
  EXPECT_EQ(rec.samples().size(), 6u);
}

TEST(Recorder, BandEdgesExactlyAtRadii) {
  // d = r_i exactly → personal; d = personal radius exactly → outside both bands.
  RecorderParams p;
  Recorder rec(p);
  Sample a;
  a.people = {PersonSample{"p", Pose2D{0.4, 0.0, 0.0}, 0.25}};
  Sample b = a;
  b.time_s = 0.05;
  b.people[0].pose.x = 1.2;
  rec.add(a);
  rec.add(b);
  const RunMetrics m = rec.finish(true);
  EXPECT_DOUBLE_EQ(m.psi_personal_geometric_percent, 50.0);
  EXPECT_DOUBLE_EQ(m.psi_intimate_geometric_percent, 0.0);
}

TEST(Recorder, FailureReasonAndNoPeople) {
  Recorder rec;
  Sample s;
  s.ruler_cost = 0;
  rec.add(s);
  const RunMetrics m = rec.finish(false, "stuck");
  EXPECT_FALSE(m.success);
  EXPECT_EQ(m.failure_reason, "stuck");
  EXPECT_TRUE(std::isinf(m.d_min_m));
  EXPECT_TRUE(std::isinf(m.clearance_min_m));
  EXPECT_EQ(m.closest_person_id, "");
  EXPECT_DOUBLE_EQ(m.tau_s, 0.0);
  EXPECT_DOUBLE_EQ(m.mean_speed_mps, 0.0);
  EXPECT_DOUBLE_EQ(m.psi_personal_geometric_percent, 0.0);
}

TEST(Recorder, EmptyRunGivesDefaults) {
  Recorder rec;
  const RunMetrics m = rec.finish(false, "cancelled");
  EXPECT_EQ(m.ticks, 0u);
  EXPECT_EQ(m.psi_samples, 0u);
  EXPECT_DOUBLE_EQ(m.psi_personal_percent, 0.0);
  EXPECT_TRUE(std::isinf(m.d_min_m));
}

TEST(Sampling, OneHertzPicksFirstTickOfEachSecond) {
  std::vector<Sample> ticks;
  for (int k = 0; k <= 60; ++k) {
    Sample s;
    s.time_s = 0.05 * k;
    ticks.push_back(s);
  }
  const auto sel = select_psi_samples(ticks, 1.0);
  std::vector<int> picked;
  for (int k = 0; k <= 60; ++k) {
    if (sel[static_cast<std::size_t>(k)]) picked.push_back(k);
  }
  EXPECT_EQ(picked, (std::vector<int>{0, 20, 40, 60}));

  std::vector<Sample> coarse;
  for (int k = 0; k <= 10; ++k) {
    Sample s;
    s.time_s = 10.0 + 0.3 * k;  // 10.0, 10.3, ..., 13.0: seconds counted from the first sample
    coarse.push_back(s);
  }
  const auto sel2 = select_psi_samples(coarse, 1.0);
  picked.clear();
  for (int k = 0; k <= 10; ++k) {
    if (sel2[static_cast<std::size_t>(k)]) picked.push_back(k);
  }
  EXPECT_EQ(picked, (std::vector<int>{0, 4, 7, 10}));  // 10.0, 11.2, 12.1, 13.0

  const auto all = select_psi_samples(coarse, 0.0);
  EXPECT_EQ(std::count(all.begin(), all.end(), true), 11);
}

TEST(Sampling, PsiUsesOnlySubsampledTicksButDminUsesAll) {
  RecorderParams p;
  p.sample_rate_hz = 1.0;
  Recorder rec(p);
  for (int k = 0; k <= 60; ++k) {
    Sample s;
    s.time_s = 0.05 * k;
    s.robot.x = 0.01 * k;
    s.ruler_cost = (k == 20 || k == 40 || k == 41) ? 100 : 0;  // 41 is not a 1 Hz sample
    s.people = {PersonSample{"p", Pose2D{2.0, 0.0, 0.0}, 0.25}};
    rec.add(s);
  }
  const RunMetrics m = rec.finish(true);
  EXPECT_EQ(m.psi_samples, 4u);
  EXPECT_EQ(m.ticks, 61u);
  EXPECT_DOUBLE_EQ(m.psi_personal_percent, 50.0);  // samples 20 and 40 of {0, 20, 40, 60}
  EXPECT_DOUBLE_EQ(m.sample_rate_hz, 1.0);
  // Geometric at 1 Hz: d = 2.0, 1.8, 1.6, 1.4 → all outside 1.2.
  EXPECT_DOUBLE_EQ(m.psi_personal_geometric_percent, 0.0);
  EXPECT_NEAR(m.d_min_m, 2.0 - 0.6, 1e-12);  // tick 60, every tick
}

TEST(Recorder, StalledTimeCountsSlowIntervals) {
  RecorderParams p;  // stall below 0.02 m/s
  Recorder rec(p);
  const double xs[] = {0.0, 0.015, 0.0155, 0.0160, 0.0310};  // 0.3, 0.01, 0.01, 0.3 m/s
  for (int k = 0; k < 5; ++k) {
    Sample s;
    s.time_s = 0.05 * k;
    s.robot.x = xs[k];
    rec.add(s);
  }
  const RunMetrics m = rec.finish(true);
  EXPECT_NEAR(m.stalled_s, 0.10, 1e-12);
  EXPECT_NEAR(m.path_length_m, 0.031, 1e-12);
}

TEST(Recorder, HeadingChangeWrapsAroundPi) {
  Recorder rec;
  const double yaws[] = {3.0, -3.0, 3.1, 3.1};  // +0.283 across π, then −0.183 back across π
  for (int k = 0; k < 4; ++k) {
    Sample s;
    s.time_s = 0.05 * k;
    s.robot.yaw = yaws[k];
    rec.add(s);
  }
  const RunMetrics m = rec.finish(true);
  EXPECT_NEAR(m.heading_change_rad, (2 * kPi - 6.0) + (2 * kPi - 6.1), 1e-12);
  EXPECT_NEAR(m.stalled_s, 0.15, 1e-12);  // turning in place counts as stalled
}

TEST(Recorder, CollisionEventsSplitWallsAndPeople) {
  Recorder rec;
  struct C { bool on; const char* with; };
  const C seq[] = {{false, ""}, {true, "wall"}, {true, "wall"}, {false, ""}, {true, "p1"},
                   {true, "p1"}, {true, "p2"}, {false, ""}, {true, ""}};
  int k = 0;
  for (const C& c : seq) {
    Sample s;
    s.time_s = 0.05 * k++;
    s.people = {PersonSample{"p1", Pose2D{3, 0, 0}, 0.25}, PersonSample{"p2", Pose2D{0, 3, 0}, 0.25}};
    s.collision = c.on;
    s.collision_with = c.with;
    rec.add(s);
  }
  const RunMetrics m = rec.finish(false, "collision");
  EXPECT_EQ(m.wall_collisions, 2);    // "wall" once (two ticks), "" once
  EXPECT_EQ(m.people_collisions, 2);  // p1 (two ticks), then p2
  EXPECT_EQ(m.collisions(), 4);
}

TEST(Recorder, SegmentsBetweenMarksPartitionTheRun) {
  const auto tr = hand_trajectory();
  Recorder rec;
  rec.mark("approach");
  rec.add(tr[0]);
  rec.add(tr[1]);
  rec.add(tr[2]);
  rec.mark("return");
  rec.add(tr[3]);
  rec.add(tr[4]);
  rec.end_segment();
  rec.add(tr[5]);
  const RunMetrics m = rec.finish(true);
  ASSERT_EQ(m.segments.size(), 2u);

  const SegmentMetrics& a = m.segments[0];
  EXPECT_EQ(a.label, "approach");
  EXPECT_EQ(a.ticks, 3u);
  EXPECT_DOUBLE_EQ(a.start_time_s, 0.0);
  EXPECT_DOUBLE_EQ(a.end_time_s, 0.10);
  EXPECT_DOUBLE_EQ(a.path_length_m, 0.75);
  EXPECT_NEAR(a.d_min_m, 0.65, 1e-12);
  EXPECT_DOUBLE_EQ(a.psi_personal_percent, 100.0 / 3);  // ruler 0, 0, 100
  EXPECT_DOUBLE_EQ(a.heading_change_rad, 0.5);

  const SegmentMetrics& r = m.segments[1];
  EXPECT_EQ(r.label, "return");
  EXPECT_EQ(r.ticks, 2u);
  EXPECT_DOUBLE_EQ(r.start_time_s, 0.10);  // the mark was made after the tick at 0.10 s
  EXPECT_DOUBLE_EQ(r.end_time_s, 0.20);
  EXPECT_NEAR(r.tau_s, 0.10, 1e-12);
  EXPECT_DOUBLE_EQ(r.path_length_m, 0.25);  // 0.10→0.15 still, 0.15→0.20 0.25 m
  EXPECT_NEAR(r.stalled_s, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(r.d_min_m, 0.4);
  EXPECT_DOUBLE_EQ(r.psi_personal_percent, 50.0);  // 252
  EXPECT_DOUBLE_EQ(r.psi_intimate_percent, 50.0);  // 253
  EXPECT_DOUBLE_EQ(r.psi_personal_geometric_percent, 100.0);  // 0.65, 0.4

  EXPECT_DOUBLE_EQ(m.path_length_m, 1.125);  // the whole run is unaffected by marks
}

TEST(Recorder, BackToBackMarksAndEmptySegment) {
  Recorder rec;
  Sample s;
  rec.add(s);
  rec.mark("a");
  rec.mark("b");  // "a" gets no samples
  s.time_s = 1.0;
  s.robot.x = 0.5;
  rec.add(s);
  const RunMetrics m = rec.finish(true);
  ASSERT_EQ(m.segments.size(), 2u);
  EXPECT_EQ(m.segments[0].ticks, 0u);
  EXPECT_DOUBLE_EQ(m.segments[0].tau_s, 0.0);
  EXPECT_EQ(m.segments[1].ticks, 1u);
  EXPECT_DOUBLE_EQ(m.segments[1].tau_s, 1.0);
  EXPECT_DOUBLE_EQ(m.segments[1].path_length_m, 0.5);
}

TEST(Recorder, KeepSamplesFalseFreesThem) {
  RecorderParams p;
  p.keep_samples = false;
  Recorder rec(p);
  rec.add(Sample{});
  const RunMetrics m = rec.finish(true);
  EXPECT_EQ(m.ticks, 1u);
  EXPECT_TRUE(rec.samples().empty());
}
