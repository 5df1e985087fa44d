// Simulated laser (see laser.hpp).
#include "proxnav/simulation/laser.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/ray_cast.hpp"

namespace proxnav::simulation {

using geometry::Vec2;

Laser::Laser(LaserSpec spec) : spec_(spec) {
  const int n = std::max(0, spec_.beams);
  rel_angle_.resize(static_cast<std::size_t>(n));
  const double inc = n > 0 ? spec_.fov_rad / n : 0.0;
  rel_dir_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = spec_.angle_min_rad + i * inc;
    rel_angle_[static_cast<std::size_t>(i)] = a;
    rel_dir_[static_cast<std::size_t>(i)] = Vec2(std::cos(a), std::sin(a));
  }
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

  const std::size_t n = rel_angle_.size();
  std::vector<Vec2> dirs(n);  // each beam's world direction: its relative one turned by the yaw
  const double cy = std::cos(sensor.yaw), sy = std::sin(sensor.yaw);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& u = rel_dir_[i];
    dirs[i] = Vec2(cy * u.x() - sy * u.y(), sy * u.x() + cy * u.y());
  }
  std::vector<double>& best = out.ranges;  // starts at range_max
  auto keep = [&](std::size_t i, const std::optional<double>& t) {
    if (t && *t >= spec_.range_min_m && *t < best[i]) best[i] = *t;
  };
  auto try_wall = [&](std::size_t i, const geometry::Segment& w) { keep(i, geometry::ray_segment(o, dirs[i], w)); };
  // Wall by wall, only the beams whose direction lies in the angle the wall subtends (plus one
  // beam either side for rounding): a beam outside it cannot hit the wall, and the nearest hit
  // per beam is a minimum, the same in any order.
  const double inc = out.angle_increment;
  const bool uniform = n > 0 && inc > 0.0 && spec_.fov_rad <= 2.0 * geometry::kPi + 1e-12;
  const double beams_per_turn = uniform ? 2.0 * geometry::kPi / inc : 0.0;
  for (const auto* w : near_walls) {
    const Vec2 pa = w->a - o, pb = w->b - o;
    const double aa = std::atan2(pa.y(), pa.x());
    const double span = geometry::angle_diff(std::atan2(pb.y(), pb.x()), aa);  // b's angle - a's
    const bool degenerate = !uniform || std::abs(span) > geometry::kPi - 1e-6 ||
                            geometry::point_segment_distance(o, *w) < 1e-9;
    if (degenerate) {
      for (std::size_t i = 0; i < n; ++i) try_wall(i, *w);
      continue;
    }
    const double lo = span >= 0.0 ? aa : aa + span;
    // Beam index of the arc's start, in [0, beams_per_turn).
    double u_lo = std::fmod(lo - sensor.yaw - spec_.angle_min_rad, 2.0 * geometry::kPi);
    if (u_lo < 0.0) u_lo += 2.0 * geometry::kPi;
    u_lo /= inc;
    const double u_hi = u_lo + std::abs(span) / inc;
    // The arc, and the same arc one turn earlier (beam indices wrap around the full circle).
    for (const double shift : {0.0, beams_per_turn}) {
      const double from = std::floor(u_lo - shift) - 1.0, to = std::ceil(u_hi - shift) + 1.0;
      if (to < 0.0 || from >= static_cast<double>(n)) continue;
      const auto i0 = static_cast<std::size_t>(std::max(0.0, from));
      const auto i1 = static_cast<std::size_t>(std::min(static_cast<double>(n) - 1.0, to));
      for (std::size_t i = i0; i <= i1; ++i) try_wall(i, *w);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (const auto* d : near_discs) keep(i, geometry::ray_circle(o, dirs[i], d->centre, d->radius_m));
  return out;
}

}  // namespace proxnav::simulation
