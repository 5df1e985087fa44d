// World: the running headless 2-D simulation (robot, people, walls, regions, laser, time).
// Built from a WorldSpec and a seed; step(dt, command) advances everything by one tick.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "proxnav/geometry/laser_scan.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/laser.hpp"
#include "proxnav/simulation/pedestrian_model.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::simulation {

struct RobotState {
  geometry::Pose2D pose;      ///< [m, rad]
  geometry::Twist2D velocity; ///< the twist actually driven in the last step [m/s, rad/s]
  double radius_m = 0.22;
  bool in_contact = false;    ///< touching a wall or a person now
};

/// A person as everyone else sees them (the mission runner turns this into the costmap's
/// TrackedPerson).
struct PersonState {
  std::string id;
  PersonType type = PersonType::kAdult;
  geometry::Pose2D pose;               ///< [m, rad]; yaw follows the velocity when walking
  geometry::Vec2 velocity{0.0, 0.0};   ///< [m/s]
  double radius_m = 0.25;
  std::string activity;                ///< current activity (a region's while inside it)
  bool heading_known = true;
  bool active = true;                  ///< in the map; inactive people are invisible and inert
  BehaviourKind behaviour = BehaviourKind::kStanding;
  bool route_finished = false;         ///< a non-cycling route reached its last waypoint
  std::string region;                  ///< id of the region the person is in ("" none)
  double desired_speed_mps = 0.0;      ///< walking speed drawn or given (0 when not walking)
};

enum class CollisionKind { kWall, kPerson };

/// "wall", "person".
inline const char* to_string(CollisionKind k) { return k == CollisionKind::kWall ? "wall" : "person"; }

/// One contact of the robot with a wall or a person, recorded when it begins.
struct Collision {
  double time_s = 0.0;
  CollisionKind kind = CollisionKind::kWall;
  std::string what;           ///< "wall <index>" or the person's id
  geometry::Pose2D robot;     ///< robot pose at the contact
};

class World {
 public:
  /// Builds the world; throws std::invalid_argument when validate(spec) fails (loaders
  /// validate first and report located errors). The seed draws walkers' desired speeds.
  World(WorldSpec spec, std::uint64_t seed);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Advances dt [s]: people move (social-force substeps of at most 1/25 s), then the robot
  /// drives the limited command along an exact arc; a move that would hit a wall or a person is
  /// refused (the robot stops) and the contact recorded; then regions update activities. A
  /// non-finite command component counts as 0; a non-positive or non-finite dt does nothing.
  void step(double dt_s, const geometry::Twist2D& command);

  double time_s() const { return time_s_; }
  const RobotState& robot() const { return robot_; }
  const std::vector<PersonState>& people() const { return people_; }
  const PersonState* person(const std::string& id) const;
  const std::vector<Collision>& collisions() const { return collisions_; }
  const WorldSpec& spec() const { return spec_; }
  const std::vector<geometry::Segment>& walls() const { return spec_.walls; }
  std::optional<Waypoint> waypoint(const std::string& id) const;

  /// A laser scan from the robot's current pose (walls and active people).
  geometry::LaserScan scan() const;

  // --- changes made by missions and events; each returns false for an unknown id ---
  /// Sets a person's own activity (shown now; a region's activity applies again on entry).
  bool set_activity(const std::string& id, const std::string& activity);
  bool set_heading_known(const std::string& id, bool known);
  /// Starts walking a route of waypoint ids (false also when a waypoint is unknown or empty).
  bool start_route(const std::string& id, const Route& route,
                   std::optional<double> speed_mps = std::nullopt);
  /// Replaces the behaviour (standing, rotating, walking, scripted; scripts use world time).
  /// False (nothing changes) for an empty or unknown route, a non-finite or non-positive speed or
  /// turn rate, a non-finite heading, an empty script, a non-finite script entry or script times
  /// that decrease.
  bool set_behaviour(const std::string& id, const Behaviour& behaviour);
  /// Teleports a person (velocity zero); behaviour unchanged. False (nothing changes) for a
  /// non-finite pose.
  bool set_person_pose(const std::string& id, const geometry::Pose2D& pose);
  bool set_person_active(const std::string& id, bool active);
  /// Adds a wall segment (e.g. a door closes); the laser and collisions see it from now on.
  /// False for a degenerate or non-finite segment.
  bool add_wall(const geometry::Segment& wall);
  /// Teleports the robot (velocity zero, contacts cleared); used between mission iterations.
  /// False (nothing changes) for a non-finite pose.
  bool reset_robot(const geometry::Pose2D& pose);

 private:
  struct PersonRuntime;
  std::size_t index_of(const std::string& id) const;  // npos if unknown
  std::unique_ptr<PedestrianModel> make_model(const Behaviour& b, double& speed_out);
  double draw_speed();
  void update_regions();
  void check_contacts(bool record);
  /// Drops the part of a walker's step from `from` that brings it inside keep_robot_out_m (at
  /// least her own radius_m: the bodies stay apart) of the robot's body at `robot_at` (and the
  /// matching part of its velocity). keep_robot_out_m 0 switches it off.
  void keep_robot_out(const geometry::Vec2& from, PedestrianMotion& next, const geometry::Vec2& robot_at,
                      double radius_m) const;

  WorldSpec spec_;
  std::mt19937_64 rng_;
  Laser laser_;
  double time_s_ = 0.0;
  RobotState robot_;
  std::vector<PersonState> people_;
  std::vector<PersonRuntime> runtime_;
  std::vector<Collision> collisions_;
  std::set<std::string> contacts_;  ///< current contacts ("wall 3", "person p1")
};

}  // namespace proxnav::simulation
