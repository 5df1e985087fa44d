// trajectory.csv writer.
#include "proxnav/io/trajectory_csv.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "proxnav/common/atomic_file.hpp"
#include "proxnav/io/csv.hpp"

namespace proxnav::io {

std::string trajectory_csv(std::span<const metrics::Sample> samples,
                           std::span<const metrics::Mark> marks) {
  std::vector<std::string> ids;
  std::unordered_map<std::string, std::size_t> slot;
  for (const auto& s : samples) {
    for (const auto& p : s.people) {
      if (slot.emplace(p.id, ids.size()).second) ids.push_back(p.id);
    }
  }
  std::vector<std::string> header = {
      "time_s",         "robot_x_m",   "robot_y_m",      "robot_yaw_rad", "robot_v_mps",
      "robot_w_radps",  "robot_radius_m", "ruler_cost",  "master_cost",   "collision",
      "collision_with", "segment",     "nearest_person_id", "nearest_distance_m"};
  for (const auto& id : ids) {
    header.push_back(id + ".x_m");
    header.push_back(id + ".y_m");
    header.push_back(id + ".yaw_rad");
  }
  CsvWriter w(std::move(header));

  std::size_t next_mark = 0;
  std::string segment;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    while (next_mark < marks.size() && marks[next_mark].first_sample <= k) {
      segment = marks[next_mark].label;
      ++next_mark;
    }
    const auto& s = samples[k];
    std::string nearest_id;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : s.people) {
      const double d = geometry::distance(s.robot, p.pose);
      if (d < nearest) {
        nearest = d;
        nearest_id = p.id;
      }
    }
    CsvRow row;
    row.add(s.time_s).add(s.robot.x).add(s.robot.y).add(s.robot.yaw).add(s.velocity.v)
        .add(s.velocity.w).add(s.robot_radius).add(static_cast<int>(s.ruler_cost))
        .add(static_cast<int>(s.master_cost)).add(s.collision).add(s.collision_with)
        .add(segment).add(nearest_id);
    if (s.people.empty()) {
      row.empty();
    } else {
      row.add(nearest);
    }
    std::vector<const metrics::PersonSample*> present(ids.size(), nullptr);
    for (const auto& p : s.people) present[slot.at(p.id)] = &p;
    for (const auto* p : present) {
      if (p) {
        row.add(p->pose.x).add(p->pose.y).add(p->pose.yaw);
      } else {
        row.empty().empty().empty();
      }
    }
    w.add_row(row);
  }
  return w.text();
}

void write_trajectory_csv(const std::filesystem::path& path,
                          std::span<const metrics::Sample> samples,
                          std::span<const metrics::Mark> marks) {
  write_file_atomic(path, trajectory_csv(samples, marks));
}

}  // namespace proxnav::io
