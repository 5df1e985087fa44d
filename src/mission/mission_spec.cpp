#include "proxnav/mission/mission_spec.hpp"

#include <cmath>
#include <cstdio>

namespace proxnav::mission {

const char* to_string(Condition c) {
  switch (c) {
    case Condition::kProposed: return "proposed";
    case Condition::kDefault: return "default";
    case Condition::kConcentric: return "concentric";
  }
  return "proposed";
}

std::optional<Condition> condition_from_string(const std::string& s) {
  if (s == "proposed") return Condition::kProposed;
  if (s == "default") return Condition::kDefault;
  if (s == "concentric") return Condition::kConcentric;
  return std::nullopt;
}

std::string MissionEvent::description() const {
  char buf[160];
  switch (kind) {
    case Kind::kSetActivity: return "set_activity " + person + " " + activity;
    case Kind::kStartRoute: {
      std::string s = "start_route " + person;
      for (const auto& w : route.waypoints) s += " " + w;
      return s;
    }
    case Kind::kSetBehaviour:
      return "set_behaviour " + person + " " + simulation::to_string(behaviour.kind);
    case Kind::kSetPose:
      std::snprintf(buf, sizeof buf, "set_pose %s (%.3f, %.3f, %.3f)", person.c_str(), pose.x,
                    pose.y, pose.yaw);
      return buf;
    case Kind::kSetActive: return "set_active " + person + (active ? " true" : " false");
    case Kind::kSetProfileParam:
      std::snprintf(buf, sizeof buf, "set_profile_param %s.%s = %g", profile.c_str(),
                    param.c_str(), value);
      return buf;
    case Kind::kNewGoal: return "new_goal " + goal;
    case Kind::kAddWall:
      std::snprintf(buf, sizeof buf, "add_wall (%.3f, %.3f)-(%.3f, %.3f)", wall.a.x(), wall.a.y(),
                    wall.b.x(), wall.b.y());
      return buf;
  }
  return "event";
}

namespace {
bool finite(double v) { return std::isfinite(v); }
bool finite_pose(const geometry::Pose2D& p) { return finite(p.x) && finite(p.y) && finite(p.yaw); }
bool non_negative(double v) { return finite(v) && v >= 0.0; }

/// What is wrong with one event's numbers ("" when nothing).
std::string event_problem(const MissionEvent& e) {
  const Trigger& t = e.trigger;
  if (t.kind == Trigger::Kind::kTime && !non_negative(t.time_s)) return "time must be finite and >= 0";
  if (t.kind != Trigger::Kind::kTime && !non_negative(t.delay_s)) return "delay must be finite and >= 0";
  switch (e.kind) {
    case MissionEvent::Kind::kStartRoute:
      if (e.speed_mps && !(finite(*e.speed_mps) && *e.speed_mps > 0.0)) return "speed must be finite and > 0";
      break;
    case MissionEvent::Kind::kSetBehaviour: {
      const auto& b = e.behaviour;
      if (b.speed_mps && !(finite(*b.speed_mps) && *b.speed_mps > 0.0)) return "speed must be finite and > 0";
      if (b.kind == simulation::BehaviourKind::kRotating &&
          !(finite(b.target_yaw) && finite(b.rate_radps) && b.rate_radps > 0.0))
        return "heading and turn rate must be finite (rate > 0)";
      for (const auto& s : b.script)
        if (!finite(s.t_s) || !finite_pose(s.pose)) return "a script pose is not finite";
      break;
    }
    case MissionEvent::Kind::kSetPose:
      if (!finite_pose(e.pose)) return "pose is not finite";
      break;
    case MissionEvent::Kind::kSetProfileParam:
      if (!finite(e.value)) return "value is not finite";
      break;
    case MissionEvent::Kind::kAddWall:
      if (!e.wall.a.allFinite() || !e.wall.b.allFinite()) return "wall is not finite";
      break;
    default:
      break;
  }
  return {};
}
}  // namespace

std::string validate(const MissionSpec& spec) {
  for (std::size_t i = 0; i < spec.events.size(); ++i) {
    const std::string why = event_problem(spec.events[i]);
    if (!why.empty()) {
      return "event " + std::to_string(i) + " (" + spec.events[i].description() + "): " + why;
    }
  }
  const MissionLimits& l = spec.limits;
  if (!(finite(l.max_time_s) && l.max_time_s > 0.0 && l.max_time_s <= kMaxMissionTime))
    return "limits.max_time_s must be > 0 and <= " + std::to_string(static_cast<int>(kMaxMissionTime)) + " s";
  if (l.max_replans < 0) return "limits.max_replans must be >= 0";
  if (!non_negative(l.at_start_timeout_s) || !non_negative(l.planner_timeout_s) ||
      !non_negative(l.replan_delay_s))
    return "limits: timeouts and the replan delay must be finite and >= 0";
  const auto& a = spec.actions;
  for (double t : {a.approach.timeout_s, a.escort.timeout_s, a.follow.timeout_s, a.move.timeout_s,
                   a.follow.max_duration_s}) {
    if (!non_negative(t)) return "action timeouts must be finite and >= 0";
  }
  if (spec.goto_goal && !finite_pose(*spec.goto_goal)) return "the goal pose is not finite";
  for (const auto& [condition, profile] : spec.ruler_profiles) {
    if (!spec.profiles.contains(profile))
      return std::string("ruler profile '") + profile + "' for condition " + to_string(condition) + " is not in the catalog";
  }
  return {};
}

}  // namespace proxnav::mission
