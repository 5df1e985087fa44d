#include "proxnav/mission/mission_spec.hpp"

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

}  // namespace proxnav::mission
