// Simulated laser (see laser.hpp).
#include "proxnav/simulation/laser.hpp"

#include <algorithm>
#include <cmath>

#include "proxnav/geometry/ray_cast.hpp"

namespace proxnav::simulation {

using geometry::Vec2;

Laser::Laser(LaserSpec spec) : spec_(spec) {
  const int n = std::max(0, spec_.beams);
  rel_angle_.resize(static_cast<std::size_t>(n));
  const double inc = n > 0 ? spec_.fov_rad / n : 0.0;
  for (int i = 0; i < n; ++i) rel_angle_[static_cast<std::size_t>(i)] = spec_.angle_min_rad + i * inc;
}

geometry::LaserScan Laser::scan(const geometry::Pose2D& sensor,
                                std::span<const geometry::Segment> walls,
                                std::span<const Disc> discs) const {
  geometry::LaserScan out;
  out.sensor = sensor;
  out.angle_min = spec_.angle_min_rad;
  out.angle_increment = spec_.beams > 0 ? spec_.fov_rad / spec_.beams : 0.0;
  out.range_min = spec_.range_min_m;
  out.range_max = spec_.range_max_m;
  out.ranges.assign(rel_angle_.size(), spec_.range_max_m);

  // Cull what cannot be within range once per scan, so large wall sets stay cheap.
  const Vec2 o = sensor.position();
  std::vector<const geometry::Segment*> near_walls;
  near_walls.reserve(walls.size());
  for (const auto& w : walls)
    if (geometry::point_segment_distance(o, w) <= spec_.range_max_m) near_walls.push_back(&w);
  std::vector<const Disc*> near_discs;
  for (const auto& d : discs)
    if ((d.centre - o).norm() - d.radius_m <= spec_.range_max_m) near_discs.push_back(&d);

  for (std::size_t i = 0; i < rel_angle_.size(); ++i) {
    const double a = sensor.yaw + rel_angle_[i];
    const Vec2 dir(std::cos(a), std::sin(a));
    double best = spec_.range_max_m;
    for (const auto* w : near_walls) {
      const auto t = geometry::ray_segment(o, dir, *w);
      if (t && *t >= spec_.range_min_m && *t < best) best = *t;
    }
    for (const auto* d : near_discs) {
      const auto t = geometry::ray_circle(o, dir, d->centre, d->radius_m);
      if (t && *t >= spec_.range_min_m && *t < best) best = *t;
    }
    out.ranges[i] = best;
  }
  return out;
}

}  // namespace proxnav::simulation
