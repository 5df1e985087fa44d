// ActionContext: what a social action needs from the running mission (people, waypoints,
// navigation costmap, the robot's navigator, profile switching), without seeing the simulation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/navigation/navigator.hpp"

namespace proxnav::actions {

/// A person as an action sees them.
struct PersonView {
  std::string id;
  geometry::Pose2D pose;
  geometry::Vec2 velocity{0.0, 0.0};  ///< [m/s]
  bool heading_known = true;
  std::string activity;               ///< the activity the world gives them
  /// The motion guard's keep-out disc around her [m]: the robot's centre never comes closer.
  /// The approach refuses goals inside it (SelectorParams::keep_out_radius); 0 = none.
  double keep_out_radius_m = 0.0;
};

/// A person's keep-out disc as the actions see it.
struct PersonKeepOut {
  std::string id;
  geometry::Vec2 centre{0.0, 0.0};
  double radius_m = 0.0;
};

/// The kind of world entity a PDDL object is bound to.
enum class EntityKind { kRobot, kPerson, kWaypoint };

class ActionContext {
 public:
  virtual ~ActionContext() = default;

  /// The entity a PDDL object name is bound to, if it is bound to one of that kind.
  virtual std::optional<std::string> bound(const std::string& object, EntityKind kind) const = 0;
  /// Where the mission binds `object` ("m.yaml:11:7"), "" when it binds it implicitly or unknown.
  virtual std::string binding_source(const std::string& /*object*/) const { return ""; }
  /// A person in the map (nullopt when unknown or inactive: "person lost").
  virtual std::optional<PersonView> person(const std::string& id) const = 0;
  /// Every active person's keep-out disc (PersonView::keep_out_radius_m), in scenario order.
  virtual std::vector<PersonKeepOut> keep_outs() const { return {}; }
  /// A named waypoint's pose (yaw given by the scenario, else 0).
  virtual std::optional<geometry::Pose2D> waypoint(const std::string& id) const = 0;
  /// Distance [m] within which a person counts as at the waypoint.
  virtual double waypoint_radius(const std::string& id) const = 0;

  virtual geometry::Pose2D robot_pose() const = 0;
  virtual double robot_radius() const = 0;
  /// The navigation master costmap, and a counter that grows with every update of it.
  virtual const costmap::Costmap2D& costmap() const = 0;
  virtual std::uint64_t costmap_version() const = 0;
  /// The robot's navigator (ticked by the mission after the actions; read its status here).
  virtual navigation::Navigator& navigator() = 0;
  /// What the navigator returned on its last tick (status, failure reason and text).
  virtual const navigation::NavCommand& last_nav_command() const = 0;
  /// True when a global plan from the robot to `goal` exists on the current costmap.
  virtual bool reachable(const geometry::Pose2D& goal) = 0;

  /// Pushes a profile override for a person (what the social layer draws for them); returns a
  /// token for pop_profile. The person's own activity comes back when every override is popped.
  virtual int push_profile(const std::string& person, const std::string& profile) = 0;
  virtual void pop_profile(const std::string& person, int token) = 0;
  /// The profile the social layer draws for the person now.
  virtual std::string effective_profile(const std::string& person) const = 0;
};

}  // namespace proxnav::actions
