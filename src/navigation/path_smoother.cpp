#include "proxnav/navigation/path_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace proxnav::navigation {

namespace {

using geometry::Vec2;

std::vector<Vec2> shortcut(const costmap::Costmap2D& map, const std::vector<Vec2>& pts,
                           const CostTable& model) {
  std::vector<Vec2> out;
  out.push_back(pts.front());
  // Each step's cost, computed once: the sub-path sums below add them in the same order as
  // before, so the sums are the same to the bit.
  std::vector<SegmentCost> step(pts.size());
  for (std::size_t j = 1; j < pts.size(); ++j) step[j] = segment_cost(map, pts[j - 1], pts[j], model);
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t best = i + 1;
    double sub_cost = 0.0;
    std::uint8_t sub_max = 0;
    // Extend while the direct segment is no worse than the sub-path; a few failures are tolerated
    // so that one awkward vertex does not end the shortcut.
    int misses = 0;
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const SegmentCost& s = step[j];
      sub_cost += s.cost;
      sub_max = std::max(sub_max, s.max_cost);
      if (j == i + 1) continue;
      const auto d = segment_cost(map, pts[i], pts[j], model);
      if (!d.blocked && d.max_cost <= sub_max && d.cost <= sub_cost + 1e-12) {
        best = j;
        misses = 0;
      } else if (++misses > 8) {
        break;
      }
    }
    out.push_back(pts[best]);
    i = best;
  }
  return out;
}

std::vector<Vec2> resample(const std::vector<Vec2>& pts, double step) {
  std::vector<Vec2> out;
  out.push_back(pts.front());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 d = pts[i] - pts[i - 1];
    const double len = d.norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step - 1e-9)));
    for (int k = 1; k <= n; ++k) out.push_back(pts[i - 1] + d * (static_cast<double>(k) / n));
  }
  return out;
}

void relax(const costmap::Costmap2D& map, std::vector<Vec2>& pts, const CostTable& model,
           const SmootherParams& p) {
  if (pts.size() < 3) return;
  const std::vector<Vec2> orig = pts;
  for (int it = 0; it < p.relax_iterations; ++it) {
    bool moved = false;
    // The cost of the segment into pts[i], carried from the previous point: it is that point's
    // outgoing segment, before or after its move.
    std::optional<SegmentCost> into;
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const Vec2 cand = pts[i] + p.w_data * (orig[i] - pts[i]) +
                        p.w_smooth * (pts[i - 1] + pts[i + 1] - 2.0 * pts[i]);
      if ((cand - pts[i]).squaredNorm() < 1e-12) {
        into.reset();
        continue;
      }
      const SegmentCost a0 = into ? *into : segment_cost(map, pts[i - 1], pts[i], model);
      const SegmentCost b0 = segment_cost(map, pts[i], pts[i + 1], model);
      into = b0;
      const auto a1 = segment_cost(map, pts[i - 1], cand, model);
      if (a1.blocked) continue;
      const auto b1 = segment_cost(map, cand, pts[i + 1], model);
      if (b1.blocked) continue;
      if (std::max(a1.max_cost, b1.max_cost) > std::max(a0.max_cost, b0.max_cost)) continue;
      if (a1.cost + b1.cost > a0.cost + b0.cost + 1e-12) continue;
      pts[i] = cand;
      into = b1;
      moved = true;
    }
    if (!moved) break;
  }
}

}  // namespace

Path smooth_path(const costmap::Costmap2D& map, const Path& path, const CostModel& model,
                 const SmootherParams& params) {
  if (path.poses.size() < 3) return path;
  std::vector<Vec2> pts;
  pts.reserve(path.poses.size());
  for (const auto& p : path.poses) pts.push_back(p.position());
  const CostTable table(model);
  if (params.shortcut) pts = shortcut(map, pts, table);
  const double step = params.resample_step_m > 0.0 ? params.resample_step_m : map.resolution();
  pts = resample(pts, step);
  relax(map, pts, table, params);

  Path out;
  out.poses.reserve(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) out.poses.push_back({pts[i].x(), pts[i].y(), 0.0});
  out.poses.front() = path.poses.front();
  out.poses.back() = path.poses.back();
  for (std::size_t i = 0; i + 1 < out.poses.size(); ++i)
    out.poses[i].yaw = std::atan2(out.poses[i + 1].y - out.poses[i].y, out.poses[i + 1].x - out.poses[i].x);
  return out;
}

}  // namespace proxnav::navigation
