// Ray and distance primitives against segments and discs: ray-segment, ray-circle, point- and
// disc-segment distance. Used by the simulated laser, collision checks and the social force.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include "proxnav/geometry/pose.hpp"

namespace proxnav::geometry {

/// Closest point of segment s to point p [m].
inline Vec2 closest_point_on_segment(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return s.a;
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return s.a + t * d;
}

/// Distance from point p to segment s [m].
inline double point_segment_distance(const Vec2& p, const Segment& s) {
  return (p - closest_point_on_segment(s, p)).norm();
}

/// True when a disc (centre c, radius r [m]) touches or overlaps segment s.
inline bool disc_hits_segment(const Vec2& c, double r, const Segment& s) {
  return point_segment_distance(c, s) < r;
}

/// Distance t >= 0 along a ray (origin o, unit direction d) to segment s, or nullopt when the
/// ray misses. Parallel (collinear) overlaps return the nearest end point on the ray.
inline std::optional<double> ray_segment(const Vec2& o, const Vec2& d, const Segment& s) {
  const Vec2 e = s.b - s.a;
  const double denom = d.x() * e.y() - d.y() * e.x();  // cross(d, e)
  const Vec2 w = s.a - o;
  if (std::abs(denom) < 1e-12) {
    // Parallel: a hit only when collinear; take the closest end point ahead of the origin.
    if (std::abs(w.x() * d.y() - w.y() * d.x()) > 1e-12) return std::nullopt;
    const double ta = w.dot(d), tb = (s.b - o).dot(d);
    if (ta < 0.0 && tb < 0.0) return std::nullopt;
    if (ta <= 0.0 || tb <= 0.0) return 0.0;  // origin lies on the segment
    return std::min(ta, tb);
  }
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;  // along the ray
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;  // along the segment, [0, 1]
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

/// Distance t >= 0 along a ray (origin o, unit direction d) to the first point of a circle
/// (centre c, radius r), or nullopt when it misses. An origin inside the circle gives 0.
inline std::optional<double> ray_circle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 m = o - c;
  const double b = m.dot(d);
  const double cc = m.squaredNorm() - r * r;
  if (cc <= 0.0) return 0.0;
  if (b > 0.0) return std::nullopt;  // origin outside and pointing away
  const double disc = b * b - cc;
  if (disc < 0.0) return std::nullopt;
  return -b - std::sqrt(disc);
}

/// True when the segments p and q intersect (touching counts).
inline bool segments_intersect(const Segment& p, const Segment& q) {
  auto cross = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  const Vec2 r = p.b - p.a, s = q.b - q.a;
  const double denom = cross(r, s);
  const Vec2 w = q.a - p.a;
  if (std::abs(denom) < 1e-12) {
    if (std::abs(cross(w, r)) > 1e-12) return false;  // parallel, not collinear
    const double rr = r.squaredNorm();
    if (rr <= 0.0) return point_segment_distance(p.a, q) <= 1e-12;
    const double t0 = w.dot(r) / rr, t1 = (q.b - p.a).dot(r) / rr;
    return std::max(t0, t1) >= 0.0 && std::min(t0, t1) <= 1.0;
  }
  const double t = cross(w, s) / denom, u = cross(w, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

}  // namespace proxnav::geometry
