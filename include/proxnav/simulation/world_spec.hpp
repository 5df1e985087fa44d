// WorldSpec: the plain description of a simulated world (walls, robot, people, waypoints,
// regions, laser, rates). Filled by the scenario loaders, turned into a running World.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/pose.hpp"

namespace proxnav::simulation {

/// The largest body radius (robot, person) a loader accepts [m]: bodies are discs of a service
/// robot's or a person's size; a disc of 1e300 m hung the picture's drawing for minutes.
inline constexpr double kMaxBodyRadiusM = 5.0;
/// The smallest social-force Euler step `step_s` may ask for [s]: 50 substeps per 0.05 s tick
/// (PedSim's 0.04; a step of 1e-9 s asked for 5·10^7 substeps a tick and never finished).
inline constexpr double kMinSocialForceStepS = 1e-3;
/// Wall coordinates lie within ±kMaxWallCoordinateM [m] (a million km: UTM coordinates, about
/// 1e7 m, fit): a wall from -1e308 to 1e308 has an infinite length, its direction is NaN, and
/// neither the rasteriser nor the collision test saw it (the robot drove through). Within the
/// bound a length squared stays finite.
inline constexpr double kMaxWallCoordinateM = 1e9;

/// Diff-drive robot: start pose, body and limits (SPEC §6; acceleration defaults as Nav2's
/// controllers: 2.5 m/s², 3.2 rad/s²).
struct RobotSpec {
  geometry::Pose2D start;          ///< [m, rad]
  bool start_given = false;        ///< false when the scenario named no robot start
  double radius_m = 0.22;          ///< body disc radius [m]
  double max_v_mps = 0.3;          ///< forward speed limit [m/s]
  double max_reverse_mps = 0.3;    ///< backward speed limit [m/s] (>= 0)
  double max_w_radps = 1.8;        ///< turn-rate limit [rad/s]
  double max_acc_v_mps2 = 2.5;     ///< |dv/dt| limit [m/s²]
  double max_acc_w_radps2 = 3.2;   ///< |dw/dt| limit [rad/s²]
};

enum class PersonType { kAdult, kChild, kElder };

/// "adult", "child", "elder".
inline const char* to_string(PersonType t) {
  switch (t) {
    case PersonType::kChild: return "child";
    case PersonType::kElder: return "elder";
    default: return "adult";
  }
}

/// A named point people walk to (PedSim waypoint): reached within radius_m.
struct Waypoint {
  std::string id;
  double x = 0.0;         ///< [m]
  double y = 0.0;         ///< [m]
  double radius_m = 0.5;  ///< arrival radius [m]
};

/// A route over named waypoints; cycled (PedSim) or stopping at the last one.
struct Route {
  std::vector<std::string> waypoints;
  bool cycle = true;
};

/// One key pose of a scripted person; poses are interpolated linearly in time.
struct ScriptedPose {
  double t_s = 0.0;  ///< time since the world started [s]
  geometry::Pose2D pose;
};

enum class BehaviourKind { kStanding, kRotating, kWalking, kScripted };

/// "standing", "rotating", "walking", "scripted".
inline const char* to_string(BehaviourKind k) {
  switch (k) {
    case BehaviourKind::kRotating: return "rotating";
    case BehaviourKind::kWalking: return "walking";
    case BehaviourKind::kScripted: return "scripted";
    default: return "standing";
  }
}

/// What a person does; only the fields of its kind are used.
struct Behaviour {
  BehaviourKind kind = BehaviourKind::kStanding;
  double target_yaw = 0.0;           ///< kRotating: heading to turn to [rad]
  double rate_radps = 0.5;           ///< kRotating: turn rate [rad/s]
  Route route;                       ///< kWalking
  std::optional<double> speed_mps;   ///< kWalking: desired speed; drawn from N(1.34, 0.26) if unset
  std::vector<ScriptedPose> script;  ///< kScripted, sorted by t_s
};

struct PersonSpec {
  std::string id;
  geometry::Pose2D pose;              ///< initial pose [m, rad]
  double radius_m = 0.25;             ///< body disc [m]
  std::string activity = "standing";  ///< activity (profile) name
  bool heading_known = true;
  bool active = true;                 ///< false: not in the map (yet); invisible and inert
  PersonType type = PersonType::kAdult;
  Behaviour behaviour;
};

/// Where a person stands from the first tick: a scripted person's first script row (the script
/// places her there whatever `pose` says), anyone else's `pose`.
inline const geometry::Pose2D& first_pose(const PersonSpec& p) {
  return p.behaviour.kind == BehaviourKind::kScripted && !p.behaviour.script.empty() ? p.behaviour.script.front().pose
                                                                                     : p.pose;
}

/// A named area that sets the activity of anyone inside (e.g. a bathroom: activity "bathroom",
/// heading unknown); the person's own activity comes back when they leave.
struct Region {
  std::string id;
  std::vector<geometry::Vec2> polygon;  ///< simple polygon, either orientation [m]
  std::string activity;
  bool heading_known = true;            ///< false: people inside have an unknown heading
};

/// True when p lies inside the polygon (even-odd rule; points on an edge may go either way).
inline bool polygon_contains(const std::vector<geometry::Vec2>& poly, const geometry::Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

/// An axis-aligned box as a counter-clockwise polygon.
inline std::vector<geometry::Vec2> box_polygon(double xmin, double ymin, double xmax, double ymax) {
  return {{xmin, ymin}, {xmax, ymin}, {xmax, ymax}, {xmin, ymax}};
}

/// Simulated planar laser at the robot centre; beams spread evenly over the full circle.
struct LaserSpec {
  int beams = 360;
  double range_min_m = 0.05;
  double range_max_m = 6.0;
  double angle_min_rad = -geometry::kPi;  ///< first beam, relative to the robot's yaw
  double fov_rad = 2.0 * geometry::kPi;   ///< beam i at angle_min + i * fov / beams
};

/// Update rates [Hz]; every rate is reached by ticks of the sim clock (see Clock::due), so a
/// rate above sim_hz runs every tick. The global planner's rate is the navigator's
/// (NavigatorParams::replan_period_s; a scenario's `rates.planner` sets it).
struct Rates {
  double sim_hz = 20.0;         ///< 1..10000: a tick is at most 1 s
  double costmap_hz = 5.0;      ///< layered costmap updates
  double controller_hz = 20.0;  ///< navigator ticks (path following); the command holds between them
};

/// PedSim social force parameters (SPEC §6).
struct SocialForceParams {
  double relaxation_time_s = 0.5;  ///< τ of the desired force
  double speed_mean_mps = 1.34;    ///< desired speed ~ N(mean, std) ...
  double speed_std_mps = 0.26;
  double speed_min_mps = 0.3;      ///< ... clamped to [min, max]
  double speed_max_mps = 1.742;    ///< 1.3 × the mean
  double lambda = 2.0;             ///< Moussaïd: weight of the velocity difference
  double gamma = 0.35;             ///< Moussaïd: B = γ·|interaction vector|
  double n = 2.0;                  ///< Moussaïd: angular sharpness (angle force)
  double n_prime = 3.0;            ///< Moussaïd: angular sharpness (velocity force)
  double social_factor = 5.1;
  double obstacle_factor = 10.0;
  double obstacle_sigma_m = 0.2;
  double desired_factor = 1.0;
  double interaction_range_m = 6.0;  ///< people and the robot farther away exert no force
  double step_s = 1.0 / 25.0;        ///< largest internal Euler step [s], >= kMinSocialForceStepS
  /// proxnav extension: a walker does not step so that the robot's body comes nearer its centre
  /// than this [m] (its own intimate zone). The inward part of such a step is dropped, so the
  /// walker slides around the robot instead of walking into it. 0 = off.
  double keep_robot_out_m = 0.4;
  /// False when the scenario did not set keep_robot_out: a mission run then uses its own r_i
  /// (metrics.intimate_radius, the social layer's by default), so walkers keep the robot out of
  /// the disc the run measures as intimate.
  bool keep_robot_out_given = false;
};

struct WorldSpec {
  std::vector<geometry::Segment> walls;  ///< static geometry (walls and box edges) [m]
  RobotSpec robot;
  std::vector<PersonSpec> people;
  std::vector<Waypoint> waypoints;
  std::vector<Region> regions;
  LaserSpec laser;
  Rates rates;
  SocialForceParams social_force;
};

/// Checks a spec for consistency (unique ids, known route waypoints, finite numbers, positive
/// radii and rates). Returns an empty string when valid, else what is wrong.
std::string validate(const WorldSpec& spec);

}  // namespace proxnav::simulation
