// Randomised mission set-ups for the safety property test: from one seed, a person (pose, heading,
// activity), a walking route through the house's rooms and doorways, and a robot start.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/costmap/costmap_2d.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/mission/mission_spec.hpp"

namespace proxnav::testing::safety {

enum class Kind { kApproach, kEscort, kFollow };

inline const char* to_string(Kind k) {
  switch (k) {
    case Kind::kEscort: return "escort";
    case Kind::kFollow: return "follow";
    default: return "approach";
  }
}

/// The kind of the run with this seed: seed % 10 in 0..3 approach, 4..6 escort, 7..9 follow
/// (40/30/30 %), so a seed alone reproduces a run and any prefix of runs keeps the split.
inline Kind kind_of_seed(std::uint64_t seed) {
  const auto m = seed % 10;
  return m < 4 ? Kind::kApproach : (m < 7 ? Kind::kEscort : Kind::kFollow);
}

/// An axis-aligned room of the bundled house (scenarios/maps/house_walls.yaml) [m].
struct Room {
  const char* name;
  double xmin, ymin, xmax, ymax;
  double weight;  ///< how often a person is placed here
  bool contains(double x, double y) const { return x > xmin && x < xmax && y > ymin && y < ymax; }
};

/// A doorway: two waypoints 0.6 m either side of the door's centre, one in each room.
struct Door {
  int room_a, room_b;
  geometry::Vec2 in_a, in_b;
};

inline const std::vector<Room>& house_rooms() {
  static const std::vector<Room> rooms{
      {"living_room", -5.0, -7.0, 5.0, 0.0, 0.35}, {"kitchen", 5.0, -7.0, 13.0, 0.0, 0.25},
      {"bedroom", -5.0, 0.0, 4.0, 6.0, 0.15},      {"bathroom", 4.0, 0.0, 8.0, 6.0, 0.10},
      {"study", 8.0, 0.0, 13.0, 6.0, 0.15}};
  return rooms;
}

inline const std::vector<Door>& house_doors() {
  static const std::vector<Door> doors{{0, 1, {4.3, -3.0}, {5.7, -3.0}},
                                       {0, 2, {-2.5, -0.6}, {-2.5, 0.6}},
                                       {1, 3, {6.0, -0.6}, {6.0, 0.6}},
                                       {1, 4, {10.5, -0.6}, {10.5, 0.6}}};
  return doors;
}

/// One randomised run, everything drawn from `seed`.
struct Setup {
  std::uint64_t seed = 0;
  Kind kind = Kind::kApproach;
  geometry::Pose2D person;         ///< initial pose [m, rad]
  std::string person_room;
  std::string activity;            ///< the person's own activity (profile name)
  std::vector<geometry::Vec2> route;  ///< escort/follow: waypoints the person walks [m]
  bool through_door = false;
  double walk_speed_mps = 0.0;     ///< escort/follow: the walker's desired speed
  double walk_delay_s = 0.0;       ///< escort/follow: the walk starts this long after the action
  /// The walker's PedSim desired-force factor. The campaign sets kNominalSpeed / walk_speed_mps:
  /// she accelerates towards her route like PedSim's mean walker (1.34 m/s: 2.68 m/s² from a
  /// standstill at τ 0.5 s), capped at her own slow speed. With PedSim's factor 1 a walker below
  /// 0.487 m/s stops in front of the house's 1.0 m doors (below 0.274 m/s in front of the
  /// 1.2 m doorway), where the jambs' obstacle force outweighs her drive (test_world.cpp,
  /// SocialForce.SlowWalkerStops...); she then mostly got through only with the robot's push.
  double walker_drive = 1.0;
  geometry::Pose2D robot;          ///< robot start (also home) [m, rad]
  double max_time_s = 0.0;         ///< the mission's simulated time limit [s]

  /// One line with everything needed to recognise and rerun the case.
  std::string describe() const {
    std::ostringstream s;
    s.precision(4);
    s << "kind=" << to_string(kind) << " seed=" << seed << " person=(" << person.x << ", "
      << person.y << ") heading=" << person.yaw << " rad room=" << person_room
      << " activity=" << activity << " robot=(" << robot.x << ", " << robot.y << ", " << robot.yaw
      << ")";
    if (kind != Kind::kApproach) {
      s << " route=[";
      for (std::size_t i = 0; i < route.size(); ++i)
        s << (i ? ", " : "") << "(" << route[i].x() << ", " << route[i].y() << ")";
      s << "]" << (through_door ? " (through a door)" : "") << " speed=" << walk_speed_mps
        << " m/s drive=" << walker_drive << " delay=" << walk_delay_s << " s";
    }
    s << "  [rerun: PROXNAV_PROPERTY_ONLY_SEED=" << seed << " test_property]";
    return s.str();
  }
};

/// Draws set-ups from a seed, checking free space on the static map.
class SetupGenerator {
 public:
  explicit SetupGenerator(const costmap::Costmap2D& static_map) : map_(static_map) {}

  /// True when every map cell whose centre lies within r of (x, y) is free (below inscribed).
  bool free_disc(double x, double y, double r) const {
    const double res = map_.resolution();
    const auto c = map_.world_to_map(x, y);
    if (!c) return false;
    const int n = static_cast<int>(std::ceil(r / res)) + 1;
    for (int dy = -n; dy <= n; ++dy) {
      for (int dx = -n; dx <= n; ++dx) {
        const int mx = c->x + dx, my = c->y + dy;
        const geometry::Vec2 q = map_.map_to_world(mx, my);
        if (std::hypot(q.x() - x, q.y() - y) > r) continue;
        if (!map_.contains(mx, my)) return false;
        if (map_.cost(mx, my) >= costmap::kInscribedInflatedObstacle) return false;
      }
    }
    return true;
  }

  /// True when a disc of radius r swept from a to b stays in free space (checked every 5 cm).
  bool free_segment(const geometry::Vec2& a, const geometry::Vec2& b, double r) const {
    const double len = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    for (int i = 0; i <= steps; ++i) {
      const geometry::Vec2 p = a + (b - a) * (static_cast<double>(i) / steps);
      if (!free_disc(p.x(), p.y(), r)) return false;
    }
    return true;
  }

  Setup draw(std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    Setup s;
    s.seed = seed;
    s.kind = kind_of_seed(seed);
    const auto& rooms = house_rooms();

    // Person: a room by weight, a point at least kPersonClearance from walls and furniture.
    int room = pick_room(rng);
    geometry::Vec2 p = point_in_room(rng, room, kPersonClearance);
    s.person = {p.x(), p.y(), geometry::normalize_angle(uniform(rng, -geometry::kPi, geometry::kPi))};
    s.person_room = rooms[static_cast<std::size_t>(room)].name;

    if (s.kind == Kind::kApproach) {
      // Activities a person plausibly has while the robot comes to them.
      static const char* kActs[] = {"standing", "standing", "cooking", "running", "default",
                                    "bathroom"};
      s.activity = kActs[rng() % 6];
      // Robot: mostly in the same room, sometimes anywhere in the house; 1.5..7 m away.
      const int robot_room = uniform(rng, 0.0, 1.0) < 0.7 ? room : pick_room(rng);
      for (int t = 0;; ++t) {
        const geometry::Vec2 q = point_in_room(rng, t < 200 ? robot_room : pick_room(rng),
                                               kRobotClearance);
        const double d = (q - p).norm();
        if ((d >= 1.5 && d <= 7.0) || t > 400) {
          s.robot = {q.x(), q.y(), uniform(rng, -geometry::kPi, geometry::kPi)};
          break;
        }
      }
      s.max_time_s = 240.0;
      return s;
    }

    // Escort / follow: the person's own activity before and after the action.
    static const char* kActs[] = {"standing", "standing", "default", "running"};
    s.activity = kActs[rng() % 4];
    s.walk_speed_mps = uniform(rng, 0.15, 0.25);
    s.walker_drive = kNominalSpeed / s.walk_speed_mps;
    s.walk_delay_s = uniform(rng, 1.0, 3.0);
    draw_route(rng, s, room);
    // Robot: 0.9..1.4 m behind the person's first leg (within ±57°), in free space, with a free
    // line to the person; after many tries any bearing.
    const geometry::Vec2 first = s.route.front() - p;
    const double leg_dir = std::atan2(first.y(), first.x());
    for (int t = 0;; ++t) {
      const double spread = t < 200 ? 1.0 : geometry::kPi;
      const double b = leg_dir + geometry::kPi + uniform(rng, -spread, spread);
      const double d = uniform(rng, 0.9, 1.4);
      const geometry::Vec2 q = p + d * geometry::Vec2(std::cos(b), std::sin(b));
      if ((free_disc(q.x(), q.y(), kRobotClearance) && free_segment(p, q, 0.2)) || t > 2000) {
        s.robot = {q.x(), q.y(), geometry::normalize_angle(uniform(rng, -geometry::kPi, geometry::kPi))};
        break;
      }
    }
    s.max_time_s = 300.0;
    return s;
  }

  static constexpr double kNominalSpeed = 1.34;    ///< PedSim's mean desired speed [m/s]
  static constexpr double kPersonClearance = 0.6;  ///< person centre to walls/furniture [m]
  static constexpr double kRobotClearance = 0.45;  ///< robot centre to walls/furniture [m]
  static constexpr double kWalkClearance = 0.35;   ///< route legs: person radius + 0.1 m [m]

 private:
  /// Uniform in [a, b) from 53 random bits (std::uniform_real_distribution is
  /// implementation-defined; this is the same on every platform).
  static double uniform(std::mt19937_64& rng, double a, double b) {
    return a + (b - a) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  }

  static int pick_room(std::mt19937_64& rng) {
    const auto& rooms = house_rooms();
    double u = uniform(rng, 0.0, 1.0);
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      u -= rooms[i].weight;
      if (u < 0) return static_cast<int>(i);
    }
    return 0;
  }

  geometry::Vec2 point_in_room(std::mt19937_64& rng, int room, double clearance) const {
    const Room& r = house_rooms()[static_cast<std::size_t>(room)];
    for (int t = 0; t < 10000; ++t) {
      const geometry::Vec2 q(uniform(rng, r.xmin + clearance, r.xmax - clearance),
                             uniform(rng, r.ymin + clearance, r.ymax - clearance));
      if (free_disc(q.x(), q.y(), clearance)) return q;
    }
    return {(r.xmin + r.xmax) / 2, (r.ymin + r.ymax) / 2};
  }

  /// A point in `room` 1..5 m from `from` with a straight free walk to it, if one is found.
  std::optional<geometry::Vec2> next_point(std::mt19937_64& rng, int room,
                                           const geometry::Vec2& from) const {
    for (int t = 0; t < 300; ++t) {
      const geometry::Vec2 q = point_in_room(rng, room, 0.5);
      const double d = (q - from).norm();
      if (d >= 1.0 && d <= 5.0 && free_segment(from, q, kWalkClearance)) return q;
    }
    return std::nullopt;
  }

  /// 2..4 waypoints from the person's position, each leg a straight free walk; about a third of the
  /// routes pass a doorway (its two door waypoints) into the neighbouring room.
  void draw_route(std::mt19937_64& rng, Setup& s, int room) const {
    const geometry::Vec2 start(s.person.x, s.person.y);
    const int n = 2 + static_cast<int>(rng() % 3);
    const bool want_door = n >= 3 && uniform(rng, 0.0, 1.0) < 0.55;
    for (int attempt = 0; attempt < 60; ++attempt) {
      std::vector<geometry::Vec2> route;
      geometry::Vec2 cur = start;
      int cur_room = room;
      bool door_used = false;
      bool ok = true;
      // Points before the door (0..n-3), the door pair, then the rest in the next room.
      const int before = want_door && attempt < 40 ? static_cast<int>(rng() % (n - 2)) : n;
      while (ok && static_cast<int>(route.size()) < n) {
        const int i = static_cast<int>(route.size());
        if (!door_used && i == before) {
          std::vector<std::pair<geometry::Vec2, std::pair<geometry::Vec2, int>>> options;
          for (const auto& d : house_doors()) {
            if (d.room_a == cur_room) options.push_back({d.in_a, {d.in_b, d.room_b}});
            if (d.room_b == cur_room) options.push_back({d.in_b, {d.in_a, d.room_a}});
          }
          const auto& o = options[rng() % options.size()];
          if (!free_segment(cur, o.first, kWalkClearance) || (o.first - cur).norm() < 0.5) {
            ok = false;
            break;
          }
          route.push_back(o.first);
          route.push_back(o.second.first);
          cur = o.second.first;
          cur_room = o.second.second;
          door_used = true;
          continue;
        }
        const auto q = next_point(rng, cur_room, cur);
        if (!q) {
          ok = false;
          break;
        }
        route.push_back(*q);
        cur = *q;
      }
      if (ok && static_cast<int>(route.size()) == n) {
        s.route = std::move(route);
        s.through_door = door_used;
        return;
      }
    }
    // Fallback (not expected on the house map): one short free leg and back.
    s.route = {start + geometry::Vec2(0.5, 0.0), start};
    s.through_door = false;
  }

  const costmap::Costmap2D& map_;
};

/// The mission of a set-up: the kind's base mission (a bundled experiment file) with the person,
/// route, robot, waypoints, bindings, events and limits of `s`, under `proposed`.
inline mission::MissionSpec build_spec(const mission::MissionSpec& base, const Setup& s) {
  mission::MissionSpec spec = base;
  spec.name = std::string("property_") + to_string(s.kind) + "_" + std::to_string(s.seed);
  spec.condition = mission::Condition::kProposed;
  auto& w = spec.world;
  w.robot.start = s.robot;
  w.robot.start_given = true;
  auto& person = w.people.at(0);
  person.pose = s.person;
  person.activity = s.activity;
  person.heading_known = true;
  person.behaviour = simulation::Behaviour{};  // standing until the route starts
  w.social_force.desired_factor = s.walker_drive;
  // The bathroom region of the bundled house (scenarios/house.yaml).
  w.regions = {{"bathroom", simulation::box_polygon(4.0, 0.0, 8.0, 6.0), "bathroom", false}};
  w.waypoints.clear();
  spec.events.clear();
  if (s.kind == Kind::kApproach) {
    w.waypoints.push_back({"home", s.robot.x, s.robot.y, 0.3});
    w.waypoints.push_back({"living_room", s.robot.x, s.robot.y, 0.3});
  } else {
    w.waypoints.push_back({"start", s.robot.x, s.robot.y, 0.3});
    simulation::Route route;
    route.cycle = false;
    for (std::size_t i = 0; i < s.route.size(); ++i) {
      const bool last = i + 1 == s.route.size();
      const std::string id = "r" + std::to_string(i);
      w.waypoints.push_back({id, s.route[i].x(), s.route[i].y(), last ? 0.4 : 0.3});
      route.waypoints.push_back(id);
    }
    spec.bindings["living_room"] = {actions::EntityKind::kWaypoint, "start"};
    if (s.kind == Kind::kEscort) {
      spec.bindings["kitchen"] = {actions::EntityKind::kWaypoint, route.waypoints.back()};
    }
    mission::MissionEvent e;
    e.kind = mission::MissionEvent::Kind::kStartRoute;
    e.trigger.kind = mission::Trigger::Kind::kActionStart;
    e.trigger.action = s.kind == Kind::kEscort ? "escort" : "follow";
    e.trigger.delay_s = s.walk_delay_s;
    e.person = person.id;
    e.route = route;
    e.speed_mps = s.walk_speed_mps;
    spec.events.push_back(e);
  }
  spec.limits.max_time_s = s.max_time_s;
  return spec;
}

}  // namespace proxnav::testing::safety
