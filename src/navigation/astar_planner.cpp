#include "proxnav/navigation/astar_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace proxnav::navigation {

std::string_view to_string(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone: return "none";
    case PlanFailure::kNoPath: return "no_path";
    case PlanFailure::kStartBlocked: return "start_blocked";
    case PlanFailure::kGoalBlocked: return "goal_blocked";
    case PlanFailure::kStartOffMap: return "start_off_map";
    case PlanFailure::kGoalOffMap: return "goal_off_map";
    case PlanFailure::kTimeout: return "timeout";
  }
  return "unknown";
}

PlanResult AStarPlanner::plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                              const geometry::Pose2D& goal) {
  last_expansions_ = 0;
  const auto sc = map.world_to_map(start.x, start.y);
  if (!sc) return PlanResult::failure(PlanFailure::kStartOffMap, "start is off the map");
  const auto gc = map.world_to_map(goal.x, goal.y);
  if (!gc) return PlanResult::failure(PlanFailure::kGoalOffMap, "goal is off the map");
  const CostModel& model = params_.cost;
  if (map.cost(sc->x, sc->y) == costmap::kLethalObstacle)
    return PlanResult::failure(PlanFailure::kStartBlocked, "start cell is lethal");
  if (!model.traversable(map.cost(gc->x, gc->y)))
    return PlanResult::failure(PlanFailure::kGoalBlocked,
                               "goal cell has cost " + std::to_string(map.cost(gc->x, gc->y)));

  const int nx = map.size_x(), ny = map.size_y();
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  if (g_.size() != n) {
    g_.assign(n, 0.0);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    closed_.assign(n, 0);
    epoch_ = 0;
  }
  if (++epoch_ == 0) {  // wrapped: clear stamps once every 2^32 calls
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 1;
  }
  // Cost per metre for each cost value; negative = blocked.
  std::array<double, 256> per_m{};
  for (int c = 0; c < 256; ++c)
    per_m[c] = model.traversable(static_cast<std::uint8_t>(c)) ? model.per_metre(static_cast<std::uint8_t>(c)) : -1.0;

  const double res = map.resolution();
  const double h_straight = res * model.neutral_cost;
  const double h_diag_extra = (std::sqrt(2.0) - 1.0) * res * model.neutral_cost;
  const int gx = gc->x, gy = gc->y;
  auto heuristic = [&](int x, int y) {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return h_straight * std::max(dx, dy) + h_diag_extra * std::min(dx, dy);
  };
  const std::uint8_t* cost = map.data().data();
  const auto start_idx = static_cast<std::int32_t>(map.index(sc->x, sc->y));
  const auto goal_idx = static_cast<std::int32_t>(map.index(gx, gy));

  heap_.clear();
  auto greater = std::greater<std::pair<double, std::int32_t>>();
  g_[start_idx] = 0.0;
  parent_[start_idx] = -1;
  stamp_[start_idx] = epoch_;
  closed_[start_idx] = 0;
  heap_.emplace_back(heuristic(sc->x, sc->y), start_idx);

  // Neighbour k: offsets and step lengths; 0-3 orthogonal (E, W, N, S), 4-7 diagonal (NE, SE,
  // NW, SW), each diagonal allowed only when both orthogonal cells beside it are traversable.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr int kSideA[4] = {0, 0, 1, 1};  // the x-side (E or W) of diagonal 4 + j
  static constexpr int kSideB[4] = {2, 3, 2, 3};  // the y-side (N or S)
  const std::int32_t offset[8] = {1, -1, nx, -nx, nx + 1, -nx + 1, nx - 1, -nx - 1};
  const double step_len[8] = {res, res, res, res, res * std::sqrt(2.0), res * std::sqrt(2.0),
                              res * std::sqrt(2.0), res * std::sqrt(2.0)};
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    const std::int32_t cur = heap_.back().second;
    heap_.pop_back();
    if (closed_[cur]) continue;  // stale heap entry
    closed_[cur] = 1;
    if (cur == goal_idx) {
      found = true;
      break;
    }
    if (params_.max_iterations > 0 && last_expansions_ >= params_.max_iterations) {
      return PlanResult::failure(PlanFailure::kTimeout, "A* stopped after " +
                                                            std::to_string(last_expansions_) +
                                                            " expansions (max_iterations)");
    }
    ++last_expansions_;
    const int cx = cur % nx, cy = cur / nx;
    const double gcur = g_[cur];
    // Off-grid neighbours count as blocked; inside the border no bounds check is needed.
    const bool interior = cx > 0 && cy > 0 && cx + 1 < nx && cy + 1 < ny;
    double pm[8];
    for (int k = 0; k < 4; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      pm[k] = interior || (x >= 0 && y >= 0 && x < nx && y < ny) ? per_m[cost[cur + offset[k]]] : -1.0;
    }
    for (int j = 0; j < 4; ++j) {
      const int k = 4 + j;
      const int x = cx + kDx[k], y = cy + kDy[k];
      pm[k] = pm[kSideA[j]] >= 0.0 && pm[kSideB[j]] >= 0.0 &&
                      (interior || (x >= 0 && y >= 0 && x < nx && y < ny))
                  ? per_m[cost[cur + offset[k]]]
                  : -1.0;
    }
    for (int k = 0; k < 8; ++k) {
      if (pm[k] < 0.0) continue;
      const std::int32_t nb = cur + offset[k];
      const double g_new = gcur + step_len[k] * pm[k];
      if (stamp_[nb] == epoch_) {
        if (closed_[nb] || g_new >= g_[nb]) continue;
      } else {
        stamp_[nb] = epoch_;
        closed_[nb] = 0;
      }
      g_[nb] = g_new;
      parent_[nb] = cur;
      heap_.emplace_back(g_new + heuristic(cx + kDx[k], cy + kDy[k]), nb);
      std::push_heap(heap_.begin(), heap_.end(), greater);
    }
  }
  if (!found) return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");

  PlanResult r;
  r.ok = true;
  r.cost = g_[goal_idx];
  std::vector<std::int32_t> cells;
  for (std::int32_t c = goal_idx; c != -1; c = parent_[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  auto& poses = r.path.poses;
  poses.reserve(cells.size() + 2);
  poses.push_back(start);
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    const auto w = map.map_to_world(cells[i] % nx, cells[i] / nx);
    poses.push_back({w.x(), w.y(), 0.0});
  }
  poses.push_back(goal);
  for (std::size_t i = 0; i + 1 < poses.size(); ++i)
    poses[i].yaw = std::atan2(poses[i + 1].y - poses[i].y, poses[i + 1].x - poses[i].x);
  if (poses.size() >= 2 && geometry::distance(poses.front(), poses[1]) < 1e-9) poses.front().yaw = start.yaw;
  return r;
}

}  // namespace proxnav::navigation
