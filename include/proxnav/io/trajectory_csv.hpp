// trajectory.csv: the raw per-tick samples of a run (robot, people, costs, collisions, segment).
// Written by `proxnav simulate` and the missions; read back by plots and tests.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "proxnav/metrics/recorder.hpp"
#include "proxnav/metrics/sample.hpp"

namespace proxnav::io {

/// CSV text, one row per sample. Fixed columns:
///   time_s, robot_x_m, robot_y_m, robot_yaw_rad, robot_v_mps, robot_w_radps, robot_radius_m,
///   ruler_cost, master_cost, collision, collision_with, segment, nearest_person_id,
///   nearest_distance_m
/// then per person (in order of first appearance) `<id>.x_m, <id>.y_m, <id>.yaw_rad`, empty
/// where that person is absent from a sample. `segment` is the label of the mark the sample
/// belongs to ("" outside segments). Doubles are shortest round-trip (format_double).
std::string trajectory_csv(std::span<const metrics::Sample> samples,
                           std::span<const metrics::Mark> marks = {});

/// Writes trajectory_csv() atomically.
void write_trajectory_csv(const std::filesystem::path& path,
                          std::span<const metrics::Sample> samples,
                          std::span<const metrics::Mark> marks = {});

}  // namespace proxnav::io
