#include "proxnav/actions/goal_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/costmap/line_of_sight.hpp"

namespace proxnav::actions {

using geometry::Pose2D;
using geometry::Vec2;

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kOffMap: return "off map";
    case Verdict::kOccupied: return "occupied";
    case Verdict::kUnknown: return "unknown";
    case Verdict::kTooCostly: return "too costly";
    case Verdict::kUnreachable: return "unreachable";
    case Verdict::kInKeepOut: return "inside a person's keep-out";
    case Verdict::kNotTried: return "not tried";
  }
  return "?";
}

std::string Selection::explain() const {
  std::string s = ok() ? "chose " + best().label : std::string("no free candidate");
  if (relaxed) s += " (cheapest; none below its threshold)";
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto& c = candidates[i];
    s += i == 0 ? ": " : "; ";
    s += c.label + ": " + to_string(c.verdict) + " (" + std::to_string(c.cost) + ")";
  }
  return s;
}

namespace {
/// A number as the messages print it: %g (nan, inf, -1, 0.62).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// "" or why max_nudge_m is refused (`who`: the struct or function that names it).
std::string check_nudge(const std::string& who, double max_nudge_m) {
  if (!std::isfinite(max_nudge_m) || max_nudge_m > kMaxNudgeM)
    return who + ": max_nudge_m must be a finite number <= " + num(kMaxNudgeM) +
           " m (negative: one cell diagonal), got " + num(max_nudge_m);
  return "";
}

void throw_if(const std::string& reason) {
  if (!reason.empty()) throw std::invalid_argument(reason);
}

void check_person(const char* selector, const Pose2D& person) {
  if (std::isfinite(person.x) && std::isfinite(person.y) && std::isfinite(person.yaw)) return;
  throw std::invalid_argument(std::string(selector) + ": person pose is not finite: (" + num(person.x) + ", " +
                              num(person.y) + ", " + num(person.yaw) + ")");
}

Verdict judge(std::uint8_t cost, std::uint8_t threshold) {
  if (cost == costmap::kNoInformation) return Verdict::kUnknown;
  if (cost >= costmap::kInscribedInflatedObstacle) return Verdict::kOccupied;
  if (cost >= threshold) return Verdict::kTooCostly;
  return Verdict::kAccepted;
}
}  // namespace

bool inside(const KeepOutDisc& disc, const Vec2& point) {
  const double r = std::max(0.0, disc.radius - 1e-9);
  return disc.radius > 0.0 && (point - disc.centre).squaredNorm() < r * r;
}

Selection evaluate_candidates(const costmap::Costmap2D& map, std::vector<Candidate> candidates,
                              double max_nudge_m, bool accept_cheapest,
                              const ReachabilityCheck& reachable, std::span<const KeepOutDisc> keep_outs) {
  throw_if(check_nudge("evaluate_candidates", max_nudge_m));
  for (const KeepOutDisc& k : keep_outs) {
    if (!std::isfinite(k.centre.x()) || !std::isfinite(k.centre.y()) || !std::isfinite(k.radius) || k.radius < 0.0) {
      throw std::invalid_argument("evaluate_candidates: keep-out must be finite with a radius >= 0 m, got centre (" +
                                  num(k.centre.x()) + ", " + num(k.centre.y()) + "), radius " + num(k.radius));
    }
  }
  auto inside_keep_out = [&](const Pose2D& pose) {
    return std::any_of(keep_outs.begin(), keep_outs.end(),
                       [&](const KeepOutDisc& k) { return inside(k, pose.position()); });
  };
  for (const Candidate& c : candidates) {
    if (!std::isfinite(c.pose.x) || !std::isfinite(c.pose.y) || !std::isfinite(c.pose.yaw) ||
        !std::isfinite(c.nudge_direction.x()) || !std::isfinite(c.nudge_direction.y())) {
      throw std::invalid_argument("evaluate_candidates: candidate '" + c.label + "' is not finite: pose (" +
                                  num(c.pose.x) + ", " + num(c.pose.y) + ", " + num(c.pose.yaw) +
                                  "), nudge direction (" + num(c.nudge_direction.x()) + ", " +
                                  num(c.nudge_direction.y()) + ")");
    }
  }
  Selection sel;
  sel.candidates = std::move(candidates);
  if (max_nudge_m < 0) max_nudge_m = map.resolution() * std::sqrt(2.0);
  const double step = map.resolution() / 4.0;
  // The walk's step count, whatever the resolution (0 or tiny) makes of max_nudge_m / step.
  const double steps = std::ceil((max_nudge_m + 1e-12) / step) + 1.0;
  const int max_steps = steps < kMaxNudgeSteps ? static_cast<int>(steps) : kMaxNudgeSteps;
  for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
    Candidate& c = sel.candidates[i];
    const auto cost = map.cost_at(c.pose.x, c.pose.y);
    if (!cost) {
      c.verdict = sel.chosen ? Verdict::kNotTried : Verdict::kOffMap;
      continue;
    }
    c.cost = *cost;
    if (sel.chosen) {
      c.verdict = Verdict::kNotTried;
      continue;
    }
    c.verdict = judge(c.cost, c.cost_threshold);
    // The nudge compensates grid rounding of the intimate ring (inscribed, 253) only: a
    // candidate on a lethal cell (a wall, the intimate disc) is never moved, and the walk gives
    // up at the first lethal, unknown or off-map point, so it never comes out beyond a wall.
    if (c.verdict == Verdict::kOccupied && c.cost == costmap::kInscribedInflatedObstacle &&
        c.nudge_direction.norm() > 0 && max_nudge_m > 0) {
      // Walk outward in quarter cells until the cell is no longer occupied.
      double d = step;
      for (int k = 0; k < max_steps && d <= max_nudge_m + 1e-12; ++k, d += step) {
        const double x = c.pose.x + c.nudge_direction.x() * d;
        const double y = c.pose.y + c.nudge_direction.y() * d;
        const auto moved = map.cost_at(x, y);
        if (!moved || *moved == costmap::kLethalObstacle || *moved == costmap::kNoInformation) break;
        if (*moved >= costmap::kInscribedInflatedObstacle) continue;  // still in the ring
        // Quarter-cell samples can step over the corner of a lethal cell: the straight way
        // there must cross none.
        if (!costmap::line_of_sight(map, c.pose.position(), {x, y})) break;
        c.pose.x = x;
        c.pose.y = y;
        c.cost = *moved;
        c.nudged_by_m = d;
        c.verdict = judge(c.cost, c.cost_threshold);
        break;
      }
    }
    if ((c.verdict == Verdict::kAccepted || c.verdict == Verdict::kTooCostly) && inside_keep_out(c.pose)) {
      c.verdict = Verdict::kInKeepOut;
    }
    if (c.verdict == Verdict::kAccepted && reachable && !reachable(c.pose)) {
      c.verdict = Verdict::kUnreachable;
    }
    if (c.verdict == Verdict::kAccepted) sel.chosen = i;
  }
  if (!sel.chosen && accept_cheapest) {
    // Cheapest too-costly candidate first (ties: the earlier one), if it is reachable.
    std::vector<std::size_t> costly;
    for (std::size_t i = 0; i < sel.candidates.size(); ++i) {
      if (sel.candidates[i].verdict == Verdict::kTooCostly) costly.push_back(i);
    }
    std::stable_sort(costly.begin(), costly.end(), [&](std::size_t a, std::size_t b) {
      return sel.candidates[a].cost < sel.candidates[b].cost;
    });
    for (std::size_t i : costly) {
      Candidate& c = sel.candidates[i];
      if (reachable && !reachable(c.pose)) {
        c.verdict = Verdict::kUnreachable;
        continue;
      }
      c.verdict = Verdict::kAccepted;
      sel.chosen = i;
      sel.relaxed = true;
      break;
    }
  }
  return sel;
}

namespace {
std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

Candidate make(std::string label, const Pose2D& person, const Vec2& local, double yaw,
               std::uint8_t threshold) {
  Candidate c;
  c.label = std::move(label);
  const Vec2 w = person.to_world(local);
  c.pose = {w.x(), w.y(), geometry::normalize_angle(yaw)};
  c.cost_threshold = threshold;
  const Vec2 away = w - person.position();
  if (away.norm() > 1e-9) c.nudge_direction = away.normalized();
  return c;
}
/// The served person's keep-out, then the others'.
std::vector<KeepOutDisc> keep_outs_of(const Pose2D& person, const SelectorParams& p) {
  std::vector<KeepOutDisc> k{{person.position(), p.keep_out_radius}};
  k.insert(k.end(), p.other_keep_outs.begin(), p.other_keep_outs.end());
  return k;
}
}  // namespace

std::string validate(const SelectorParams& p) {
  const std::string who = "SelectorParams";
  if (!std::isfinite(p.robot_radius) || p.robot_radius < 0.0)
    return who + ": robot_radius must be a finite number >= 0 m, got " + num(p.robot_radius);
  if (!std::isfinite(p.intimate_radius) || p.intimate_radius < 0.0)
    return who + ": intimate_radius must be a finite number >= 0 m, got " + num(p.intimate_radius);
  if (p.cost_threshold < 1)
    return who + ": cost_threshold must be 1..255, got " + std::to_string(p.cost_threshold);
  if (!std::isfinite(p.keep_out_radius) || p.keep_out_radius < 0.0)
    return who + ": keep_out_radius must be a finite number >= 0 m, got " + num(p.keep_out_radius);
  for (std::size_t i = 0; i < p.other_keep_outs.size(); ++i) {
    const KeepOutDisc& k = p.other_keep_outs[i];
    if (!std::isfinite(k.centre.x()) || !std::isfinite(k.centre.y()) || !std::isfinite(k.radius) || k.radius < 0.0)
      return who + ": other_keep_outs[" + std::to_string(i) + "] must be finite with a radius >= 0 m, got centre (" +
             num(k.centre.x()) + ", " + num(k.centre.y()) + "), radius " + num(k.radius);
  }
  return check_nudge(who, p.max_nudge_m);
}

std::string validate(const EscortParams& p) {
  if (std::string r = validate(static_cast<const SelectorParams&>(p)); !r.empty()) return r;
  if (p.side_points.empty()) return "EscortParams: side_points must hold at least one point";
  auto point = [](const char* list, std::size_t i, const Vec2& v) -> std::string {
    if (std::isfinite(v.x()) && std::isfinite(v.y())) return "";
    return std::string("EscortParams: ") + list + "[" + std::to_string(i) + "] must be finite, got (" + num(v.x()) +
           ", " + num(v.y()) + ")";
  };
  for (std::size_t i = 0; i < p.side_points.size(); ++i)
    if (std::string r = point("side_points", i, p.side_points[i]); !r.empty()) return r;
  for (std::size_t i = 0; i < p.fallback_points.size(); ++i)
    if (std::string r = point("fallback_points", i, p.fallback_points[i]); !r.empty()) return r;
  if (p.fallback_cost_threshold < 1)
    return "EscortParams: fallback_cost_threshold must be 1..255, got " + std::to_string(p.fallback_cost_threshold);
  return "";
}

std::string validate(const FollowParams& p) {
  if (std::string r = validate(static_cast<const SelectorParams&>(p)); !r.empty()) return r;
  if (p.behind_distances.empty()) return "FollowParams: behind_distances must hold at least one distance";
  for (std::size_t i = 0; i < p.behind_distances.size(); ++i) {
    const double d = p.behind_distances[i];
    if (!std::isfinite(d) || d <= 0.0)
      return "FollowParams: behind_distances[" + std::to_string(i) + "] must be a finite number > 0 m, got " + num(d);
  }
  return "";
}

Selection select_approach_goal(const costmap::Costmap2D& map, const Pose2D& person,
                               const SelectorParams& p, const ReachabilityCheck& reachable) {
  throw_if(validate(p));
  check_person("select_approach_goal", person);
  const double ri = p.intimate_radius, rr = p.robot_radius;
  const struct {
    const char* name;
    double d;
  } points[] = {{"front r_i", ri}, {"front r_i+r_robot", ri + rr}, {"front r_i+2r_robot", ri + 2 * rr}};
  std::vector<Candidate> cands;
  for (const auto& pt : points) {
    // The robot stands on the heading ray and faces the person (yaw = heading + pi).
    cands.push_back(make(std::string(pt.name) + " " + metres(pt.d), person, {pt.d, 0.0},
                         person.yaw + geometry::kPi, p.cost_threshold));
  }
  return evaluate_candidates(map, std::move(cands), p.max_nudge_m, p.accept_cheapest, reachable,
                             keep_outs_of(person, p));
}

Selection select_escort_goal(const costmap::Costmap2D& map, const Pose2D& person,
                             const EscortParams& p, const ReachabilityCheck& reachable) {
  throw_if(validate(p));
  check_person("select_escort_goal", person);
  std::vector<Candidate> cands;
  for (const Vec2& v : p.side_points) {
    cands.push_back(make("side (" + metres(v.x()) + ", " + metres(v.y()) + ")", person, v,
                         person.yaw, p.cost_threshold));
  }
  for (const Vec2& v : p.fallback_points) {
    cands.push_back(make("behind (" + metres(v.x()) + ", " + metres(v.y()) + ")", person, v,
                         person.yaw, p.fallback_cost_threshold));
  }
  return evaluate_candidates(map, std::move(cands), p.max_nudge_m, p.accept_cheapest, reachable,
                             keep_outs_of(person, p));
}

Selection select_follow_goal(const costmap::Costmap2D& map, const Pose2D& person,
                             const FollowParams& p, const ReachabilityCheck& reachable) {
  throw_if(validate(p));
  check_person("select_follow_goal", person);
  std::vector<Candidate> cands;
  for (double d : p.behind_distances) {
    cands.push_back(make("behind " + metres(d), person, {-d, 0.0}, person.yaw, p.cost_threshold));
  }
  return evaluate_candidates(map, std::move(cands), p.max_nudge_m, p.accept_cheapest, reachable,
                             keep_outs_of(person, p));
}

}  // namespace proxnav::actions
