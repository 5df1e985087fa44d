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

long AStarPlanner::flood_region_without(const costmap::Costmap2D& map, std::int32_t start,
                                        std::int32_t goal, const double* per_m,
                                        const std::atomic<bool>* stop) {
  const int nx = map.size_x(), ny = map.size_y();
  const std::uint8_t* cost = map.data().data();
  if (++flood_epoch_ == 0) {  // wrapped after 2^32 floods: clear the marks once
    std::fill(flood_seen_.begin(), flood_seen_.end(), 0u);
    flood_epoch_ = 1;
  }
  const std::uint32_t seen = flood_epoch_;
  // Locals only in the loop: it may run on the helper, and writes to this object's members
  // would share cache lines with the search's.
  std::uint32_t* mark = flood_seen_.data();
  std::int32_t* queue = flood_.data();  // sized to the map: every cell enters at most once
  std::size_t tail = 0;
  queue[tail++] = start;
  mark[start] = seen;
  for (std::size_t head = 0; head < tail; ++head) {
    if (stop != nullptr && (head & 255) == 0 && stop->load(std::memory_order_relaxed)) return -1;
    const std::int32_t cur = queue[head];
    if (cur == goal) return 0;
    const int cx = cur % nx, cy = cur / nx;
    const std::int32_t nbs[4] = {cx + 1 < nx ? cur + 1 : -1, cx > 0 ? cur - 1 : -1,
                                 cy + 1 < ny ? cur + nx : -1, cy > 0 ? cur - nx : -1};
    for (const std::int32_t nb : nbs) {
      if (nb < 0 || mark[nb] == seen || per_m[cost[nb]] < 0.0) continue;
      mark[nb] = seen;
      queue[tail++] = nb;
    }
  }
  return static_cast<long>(tail);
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
  last_was_flood_ = false;
  const bool flood_first = last_no_path_;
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
    flood_seen_.assign(n, 0u);
    flood_epoch_ = 0;
    flood_.assign(n, 0);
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

  if (flood_first) {
    // A full search that finds no path expands exactly the start's region; answer from the
    // flood unless the expansion limit would have stopped that search first.
    const long region = flood_region_without(map, start_idx, goal_idx, per_m.data(), nullptr);
    if (region > 0 && (params_.max_iterations <= 0 || region <= params_.max_iterations)) {
      last_expansions_ = region;
      last_was_flood_ = true;
      last_no_path_ = true;
      return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");
    }
  }

  // Otherwise, with a helper, race the flood against the search. `region` is written once: the
  // region's size when the goal is not in it, 0 when it is (or after a flood just done), -1 while
  // unknown. The guard stops the flood and waits for it on every way out of this function.
  std::atomic<long> region{flood_first ? 0 : -1};
  std::atomic<bool> stop_flood{false};
  auto flood_task = [&] {
    region.store(flood_region_without(map, start_idx, goal_idx, per_m.data(), &stop_flood),
                 std::memory_order_release);
  };
  struct Race {
    common::HelperThread* helper;
    std::atomic<bool>& stop;
    ~Race() {  // a flood the helper has not begun is withdrawn, not waited for
      if (helper == nullptr) return;
      stop.store(true, std::memory_order_relaxed);
      if (!helper->try_cancel()) helper->wait();
    }
  } race{!flood_first ? helper_ : nullptr, stop_flood};
  if (race.helper != nullptr) race.helper->start(flood_task);
  // The search's answer when the flood shows the goal outside a region the search would have
  // expanded completely (a search stopped by max_iterations first gives kTimeout instead).
  auto flood_says_no_path = [&] {
    const long r = region.load(std::memory_order_acquire);
    return r > 0 && (params_.max_iterations <= 0 || r <= params_.max_iterations);
  };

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
      return PlanResult::failure(PlanFailure::kTimeout, "A* stopped after " +
                                                            std::to_string(last_expansions_) +
                                                            " expansions (max_iterations)");
    }
    ++last_expansions_;
    if (race.helper != nullptr && (last_expansions_ & 1023) == 0 && flood_says_no_path()) {
      last_expansions_ = region.load(std::memory_order_relaxed);
      last_no_path_ = true;
      return PlanResult::failure(PlanFailure::kNoPath, "no path from start to goal");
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
