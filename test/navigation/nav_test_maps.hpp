// Small maps and a unicycle integrator shared by the navigation tests.
// Maps are drawn by hand (walls, discs of graded cost) and inflated with the SPEC §2 formula.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::navigation::test {

/// Marks the cells [x0, x1] x [y0, y1] (inclusive) lethal.
inline void wall(costmap::Costmap2D& m, int x0, int y0, int x1, int y1) {
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (m.contains(x, y)) m.set_cost(x, y, costmap::kLethalObstacle);
}

/// Brute-force inflation (SPEC §2): 253 within inscribed, 252 exp(-k (d - inscribed)) to radius.
inline void inflate(costmap::Costmap2D& m, double inscribed = 0.22, double radius = 0.55, double k = 3.0) {
  const costmap::Costmap2D src = m;
  const double res = m.resolution();
  const int r_cells = static_cast<int>(std::ceil(radius / res)) + 1;
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      if (src.cost(x, y) == costmap::kLethalObstacle) continue;
      double best = 1e9;
      for (int yy = std::max(0, y - r_cells); yy <= std::min(m.size_y() - 1, y + r_cells); ++yy)
        for (int xx = std::max(0, x - r_cells); xx <= std::min(m.size_x() - 1, x + r_cells); ++xx)
          if (src.cost(xx, yy) == costmap::kLethalObstacle)
            best = std::min(best, std::hypot(xx - x, yy - y) * res);
      std::uint8_t c = src.cost(x, y);
      if (best <= inscribed) c = costmap::kInscribedInflatedObstacle;
      else if (best <= radius)
        c = std::max<std::uint8_t>(c, static_cast<std::uint8_t>(252.0 * std::exp(-k * (best - inscribed))));
      m.set_cost(x, y, c);
    }
}

/// Adds a Gaussian "person zone": peak * exp(-r^2 / (2 sigma^2)) [cost], max-combined, capped 252.
inline void blob(costmap::Costmap2D& m, double cx, double cy, double sigma, double peak) {
  for (int y = 0; y < m.size_y(); ++y)
    for (int x = 0; x < m.size_x(); ++x) {
      const auto w = m.map_to_world(x, y);
      const double r2 = (w.x() - cx) * (w.x() - cx) + (w.y() - cy) * (w.y() - cy);
      const double c = std::min(252.0, peak * std::exp(-r2 / (2 * sigma * sigma)));
      if (m.cost(x, y) < costmap::kInscribedInflatedObstacle)
        m.set_cost(x, y, std::max<std::uint8_t>(m.cost(x, y), static_cast<std::uint8_t>(c)));
    }
}

/// Exact-arc unicycle step.
inline geometry::Pose2D integrate(const geometry::Pose2D& p, const geometry::Twist2D& u, double dt) {
  geometry::Pose2D q = p;
  if (std::abs(u.w) < 1e-9) {
    q.x += u.v * std::cos(p.yaw) * dt;
    q.y += u.v * std::sin(p.yaw) * dt;
  } else {
    const double r = u.v / u.w, th = p.yaw + u.w * dt;
    q.x += r * (std::sin(th) - std::sin(p.yaw));
    q.y -= r * (std::cos(th) - std::cos(p.yaw));
    q.yaw = geometry::normalize_angle(th);
  }
  return q;
}

}  // namespace proxnav::navigation::test
