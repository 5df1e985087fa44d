// Shared fixture of the mission tests: a small room mission built in code (no files but the
// bundled social_nav domain), so the mission module is tested without the io module.
#pragma once

#include <cmath>

#include "proxnav/mission/mission_spec.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav_test/helpers.hpp"

namespace proxnav::testing {

using geometry::Segment;
using geometry::Vec2;


// An 8 m x 4 m room: x in [-3, 5], y in [-5, -1]. Robot home (-1, -3); p1 stands at (2.5, -3).
inline mission::MissionSpec room_mission(double person_yaw, const std::string& goal = "(and (approached p1) (robot_at r1 home))") {
  mission::MissionSpec m;
  m.name = "room";
  auto& w = m.world;
  const std::vector<Vec2> c{{-3, -5}, {5, -5}, {5, -1}, {-3, -1}};
  for (int i = 0; i < 4; ++i) w.walls.push_back(Segment{c[i], c[(i + 1) % 4]});
  w.robot.start = {-1, -3, 0};
  w.robot.start_given = true;
  simulation::PersonSpec p;
  p.id = "p1";
  p.pose = {2.5, -3, person_yaw};
  p.activity = "standing";
  w.people.push_back(p);
  w.waypoints.push_back({"home", -1, -3, 0.3});
  w.waypoints.push_back({"living", -1, -3, 0.3});

  // Static map: 10 m x 6 m at 0.05 m, walls 0.1 m thick.
  m.static_map = costmap::Costmap2D(200, 120, 0.05, -4.0, -6.0);
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 200; ++x) {
      const Vec2 q = m.static_map.map_to_world(x, y);
      for (const auto& s : w.walls) {
        const Vec2 d = s.b - s.a;
        const double t = std::clamp((q - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((s.a + t * d - q).norm() <= 0.05) m.static_map.set_cost(x, y, 254);
      }
      if (q.x() < -3 || q.x() > 5 || q.y() < -5 || q.y() > -1) m.static_map.set_cost(x, y, 254);
    }
  for (auto& l : m.costmap.layers) {
    if (auto* sp = std::get_if<proxemics::SocialLayer::Params>(&l.params)) sp->intimate_radius = 0.4;
  }
  m.actions.approach.selector.intimate_radius = 0.4;

  auto domain = std::make_shared<pddl::Domain>(
      pddl::read_domain_file((source_dir() / "domains/social_nav.pddl").string()));
  const std::string problem_text =
      "(define (problem room) (:domain social_nav)"
      " (:objects r1 - robot p1 - person home living - waypoint)"
      " (:init (robot_at r1 living) (home r1 home) (person_at p1 living))"
      " (:goal " + goal + "))";
  m.problem = std::make_shared<pddl::Problem>(pddl::parse_problem(*domain, problem_text));
  m.domain = domain;
  m.bindings["r1"] = {actions::EntityKind::kRobot, "robot"};
  m.limits.max_time_s = 200;
  return m;
}

}  // namespace proxnav::testing
