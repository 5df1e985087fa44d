#include "proxnav/navigation/astar_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

void AStarPlanner::next_epoch() {
  if (++epoch_ >= (1u << 31)) {  // marks are 2 * epoch (+1): clear them once every 2^31 calls
    for (Node& nd : node_) nd.mark = 0;
    epoch_ = 1;
  }
}

PlanResult AStarPlanner::plan(const costmap::Costmap2D& map, const geometry::Pose2D& start,
                              const geometry::Pose2D& goal) {
  last_expansions_ = 0;
  last_searched_ = 0;
  const bool label_first = last_no_path_;
  last_no_path_ = false;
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
  if (node_.size() != n) {
    node_.assign(n, Node{});
    epoch_ = 0;
  }
  next_epoch();
  // Cost per metre for each cost value; negative = blocked.
  std::array<double, 256> per_m{};
  for (int c = 0; c < 256; ++c)
    per_m[c] = model.traversable(static_cast<std::uint8_t>(c)) ? model.per_metre(static_cast<std::uint8_t>(c)) : -1.0;

  const double res = map.resolution();
  // Integer edge costs: kUnitsPerStep units for a straight step through free space. Sums are
  // exact, so f never decreases along the search and equal-cost ties are real ties.
  // Fewer units per step when graded costs weigh so much that the bucket queue's span (twice
  // the largest edge) would pass kMaxEdgeUnits.
  const double heaviest = std::sqrt(2.0) * model.per_metre(costmap::kMaxNonObstacle) / model.neutral_cost;
  const double units_per_step = std::min(kUnitsPerStep, kMaxEdgeUnits / heaviest);
  const double units_per_cost_m = units_per_step / (res * model.neutral_cost);
  std::array<std::int64_t, 256> w_straight{}, w_diag{};
  for (int c = 0; c < 256; ++c) {
    w_straight[c] = per_m[c] < 0.0 ? -1 : std::llround(res * per_m[c] * units_per_cost_m);
    w_diag[c] = per_m[c] < 0.0 ? -1 : std::llround(res * std::sqrt(2.0) * per_m[c] * units_per_cost_m);
  }
  const std::int64_t h_straight = w_straight[0];
  const std::int64_t h_diag_extra = w_diag[0] - w_straight[0];
  const int gx = gc->x, gy = gc->y;
  auto heuristic = [&](int x, int y) -> std::uint64_t {
    const int dx = std::abs(x - gx), dy = std::abs(y - gy);
    return static_cast<std::uint64_t>(h_straight * std::max(dx, dy) + h_diag_extra * std::min(dx, dy));
  };
  const std::uint8_t* cost = map.data().data();
  const auto start_idx = static_cast<std::int32_t>(map.index(sc->x, sc->y));
  const auto goal_idx = static_cast<std::int32_t>(map.index(gx, gy));

  // Labels the regions. Returns the size of the start's region when the goal is outside it and
  // a search would exhaust it (answering no path); 0 when the goal is in it, or when
  // max_iterations would stop that search first (a timeout, which the search then reaches).
  auto unreachable_region = [&]() -> long {
    regions_.label(map, model);
    const GridRegions::Reach r = regions_.reach(sc->x, sc->y, gx, gy);
    if (r.contains_goal || (params_.max_iterations > 0 && r.cells > params_.max_iterations)) return 0;
    return r.cells;
  };
  // The search labels the regions once it has expanded this many nodes (-1: never, the
  // labelling before it found nothing to stop).
  long check_at = region_check_after(n);
  if (label_first) {
    if (const long region = unreachable_region(); region > 0) {
      last_expansions_ = region;
      last_no_path_ = true;
      return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");
    }
    check_at = -1;
  }

  open_.reset(static_cast<std::uint64_t>(2 * std::max<std::int64_t>(1, w_diag[costmap::kMaxNonObstacle])));
  // A node is open (or queued) this call when mark == open_mark, expanded when closed_mark.
  const std::uint32_t open_mark = 2 * epoch_, closed_mark = 2 * epoch_ + 1;
  Node* node = node_.data();
  node[start_idx] = {0, -1, open_mark};
  open_.push(heuristic(sc->x, sc->y), start_idx);

  // Neighbour k: offsets; 0-3 orthogonal (E, W, N, S), 4-7 diagonal (NE, SE,
  // NW, SW), each diagonal allowed only when both orthogonal cells beside it are traversable.
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr int kSideA[4] = {0, 0, 1, 1};  // the x-side (E or W) of diagonal 4 + j
  static constexpr int kSideB[4] = {2, 3, 2, 3};  // the y-side (N or S)
  const std::int32_t offset[8] = {1, -1, nx, -nx, nx + 1, -nx + 1, nx - 1, -nx - 1};
  bool found = false;
  while (!open_.empty()) {
    const std::int32_t cur = open_.pop();
    // A node improved after it was queued has a second, smaller entry, which left first.
    if (node[cur].mark == closed_mark) continue;
    node[cur].mark = closed_mark;
    if (cur == goal_idx) {
      found = true;
      break;
    }
    if (params_.max_iterations > 0 && last_expansions_ >= params_.max_iterations) {
      last_searched_ = last_expansions_;
      return PlanResult::failure(PlanFailure::kTimeout, "A* stopped after " +
                                                            std::to_string(last_expansions_) +
                                                            " expansions (max_iterations)");
    }
    ++last_expansions_;
    if (last_expansions_ == check_at) {
      check_at = -1;
      if (const long region = unreachable_region(); region > 0) {
        last_searched_ = last_expansions_;
        last_expansions_ = region;
        last_no_path_ = true;
        return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");
      }
    }
    const int cx = cur % nx, cy = cur / nx;
    const std::uint64_t gcur = node[cur].g;
    // Off-grid neighbours count as blocked; inside the border no bounds check is needed.
    const bool interior = cx > 0 && cy > 0 && cx + 1 < nx && cy + 1 < ny;
    std::int64_t w[8];
    for (int k = 0; k < 4; ++k) {
      const int x = cx + kDx[k], y = cy + kDy[k];
      w[k] = interior || (x >= 0 && y >= 0 && x < nx && y < ny) ? w_straight[cost[cur + offset[k]]] : -1;
    }
    for (int j = 0; j < 4; ++j) {
      const int k = 4 + j;
      const int x = cx + kDx[k], y = cy + kDy[k];
      w[k] = w[kSideA[j]] >= 0 && w[kSideB[j]] >= 0 &&
                     (interior || (x >= 0 && y >= 0 && x < nx && y < ny))
                 ? w_diag[cost[cur + offset[k]]]
                 : -1;
    }
    for (int k = 0; k < 8; ++k) {
      if (w[k] < 0) continue;
      const std::int32_t nb = cur + offset[k];
      const std::uint64_t g_new = gcur + static_cast<std::uint64_t>(w[k]);
      Node& nd = node[nb];
      if (nd.mark == closed_mark) continue;
      if (nd.mark == open_mark && g_new >= nd.g) continue;
      nd.g = g_new;
      nd.parent = cur;
      nd.mark = open_mark;
      open_.push(g_new + heuristic(cx + kDx[k], cy + kDy[k]), nb);
    }
  }
  last_searched_ = last_expansions_;
  if (!found) {
    last_no_path_ = true;
    return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");
  }

  PlanResult r;
  r.ok = true;
  std::vector<std::int32_t> cells;
  for (std::int32_t c = goal_idx; c != -1; c = node[c].parent) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  // The reported cost is the path's exact cost in metres of free space, not its integer units.
  r.cost = 0.0;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const bool diagonal = cells[i] % nx != cells[i - 1] % nx && cells[i] / nx != cells[i - 1] / nx;
    r.cost += (diagonal ? res * std::sqrt(2.0) : res) * per_m[cost[cells[i]]];
  }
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
