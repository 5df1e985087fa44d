// Mission YAML loader (format in mission_yaml.hpp and the README).
#include "proxnav/io/mission_yaml.hpp"

#include "yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>

#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/geometry/angles.hpp"
#include "proxnav/geometry/raster.hpp"
#include "proxnav/io/map_server.hpp"
#include "proxnav/io/navigation_yaml.hpp"
#include "proxnav/io/profile_yaml.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/pddl/reader.hpp"

#include "yaml_text.hpp"

namespace proxnav::io {

namespace fs = std::filesystem;
namespace mi = proxnav::mission;
namespace sim = proxnav::simulation;

namespace {

constexpr std::size_t kMaxMissionListItems = 100000;
constexpr std::size_t kMaxMissionBytes = 16u << 20;

using Reader = YamlReader;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// The text of an inline scenario block with every other character of the mission blanked, so
/// the scenario loader's line:column messages point into the mission file.
std::string isolate_block(const std::string& text, const YAML::Node& root, const YAML::Node& value) {
  const YAML::Mark start = value.Mark();
  int end_line = std::numeric_limits<int>::max();  // 0-based line of the next top-level key
  for (const auto& kv : root) {
    const int l = kv.first.Mark().line;
    if (l > start.line && l < end_line) end_line = l;
  }
  std::string out;
  out.reserve(text.size());
  int line = 0;
  std::size_t col = 0;
  // A byte-order mark stays: yaml-cpp skips it and counts line 1's columns after it.
  const std::size_t bom = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  out.append(text, 0, bom);
  for (char c : std::string_view(text).substr(bom)) {
    if (c == '\n') {
      out.push_back('\n');
      ++line;
      col = 0;
      continue;
    }
    const bool keep = line >= start.line && line < end_line &&
                      (line > start.line || static_cast<int>(col) >= start.column);
    out.push_back(keep ? c : (c == '\t' ? '\t' : ' '));
    ++col;
  }
  return out;
}

// ---- sections ----

mi::Condition read_condition(const Reader& r, const YAML::Node& n) {
  const std::string c = r.text(n, "condition");
  if (auto v = mi::condition_from_string(c)) return *v;
  r.fail(n, "condition", "expected proposed, default or concentric, got '" + c + "'");
}

void read_tolerance(const Reader& r, const YAML::Node& n, const std::string& path,
                    navigation::GoalTolerance& t) {
  if (n["xy_tolerance"]) t.xy_m = r.positive(n["xy_tolerance"], path + ".xy_tolerance");
  if (n["yaw_tolerance"]) t.yaw_rad = r.positive(n["yaw_tolerance"], path + ".yaw_tolerance");
  if (n["check_yaw"]) t.check_yaw = r.boolean(n["check_yaw"], path + ".check_yaw");
}

void read_selector(const Reader& r, const YAML::Node& n, const std::string& path,
                   actions::SelectorParams& s) {
  if (n["cost_threshold"])
    s.cost_threshold = static_cast<std::uint8_t>(r.integer(n["cost_threshold"], path + ".cost_threshold", 1, 255));
  if (n["intimate_radius"]) s.intimate_radius = r.positive(n["intimate_radius"], path + ".intimate_radius");
  if (n["max_nudge"]) {
    s.max_nudge_m = r.number(n["max_nudge"], path + ".max_nudge");
    // actions::validate's bound: the nudge compensates grid rounding, it is no search.
    if (s.max_nudge_m > actions::kMaxNudgeM)
      r.fail(n["max_nudge"], path + ".max_nudge", "expected a number <= 1 m (negative: one cell diagonal)");
  }
}

std::vector<geometry::Vec2> read_points(const Reader& r, const YAML::Node& n, const std::string& path) {
  r.sequence(n, path, kMaxMissionListItems);
  if (n.size() == 0) r.fail(n, path, "expected at least one [x, y] point");
  std::vector<geometry::Vec2> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto v = r.numbers(n[i], Reader::index(path, i), 2, 2);
    out.emplace_back(v[0], v[1]);
  }
  return out;
}

#define PROXNAV_SELECTOR_KEYS "cost_threshold", "intimate_radius", "max_nudge", "profile", "timeout_s", \
    "xy_tolerance", "yaw_tolerance", "check_yaw"

void read_actions(const Reader& r, const YAML::Node& n, actions::SocialActionParams& a) {
  r.only_keys(n, "actions", {"approach", "escort", "follow", "move"});
  if (const YAML::Node q = n["approach"]) {
    const std::string p = "actions.approach";
    r.only_keys(q, p, {PROXNAV_SELECTOR_KEYS, "reselect_distance", "reselect_turn"});
    read_selector(r, q, p, a.approach.selector);
    if (q["profile"]) a.approach.profile = r.text(q["profile"], p + ".profile");
    if (q["timeout_s"]) a.approach.timeout_s = r.positive(q["timeout_s"], p + ".timeout_s");
    read_tolerance(r, q, p, a.approach.tolerance);
    if (q["reselect_distance"]) a.approach.reselect_distance_m = r.positive(q["reselect_distance"], p + ".reselect_distance");
    if (q["reselect_turn"]) a.approach.reselect_turn_rad = r.positive(q["reselect_turn"], p + ".reselect_turn");
  }
  if (const YAML::Node q = n["escort"]) {
    const std::string p = "actions.escort";
    r.only_keys(q, p, {PROXNAV_SELECTOR_KEYS, "side_points", "fallback_points", "fallback_cost_threshold",
                       "reselect_period_s", "stop_time_s", "still_speed", "heading_filter_s", "stall_s"});
    read_selector(r, q, p, a.escort.selector);
    if (q["profile"]) a.escort.profile = r.text(q["profile"], p + ".profile");
    if (q["timeout_s"]) a.escort.timeout_s = r.positive(q["timeout_s"], p + ".timeout_s");
    read_tolerance(r, q, p, a.escort.tolerance);
    if (q["side_points"]) a.escort.selector.side_points = read_points(r, q["side_points"], p + ".side_points");
    if (q["fallback_points"]) {
      r.sequence(q["fallback_points"], p + ".fallback_points", kMaxMissionListItems);
      a.escort.selector.fallback_points.clear();
      if (q["fallback_points"].size() > 0)
        a.escort.selector.fallback_points = read_points(r, q["fallback_points"], p + ".fallback_points");
    }
    if (q["fallback_cost_threshold"])
      a.escort.selector.fallback_cost_threshold = static_cast<std::uint8_t>(
          r.integer(q["fallback_cost_threshold"], p + ".fallback_cost_threshold", 1, 255));
    if (q["reselect_period_s"]) a.escort.reselect_period_s = r.positive(q["reselect_period_s"], p + ".reselect_period_s");
    if (q["stop_time_s"]) a.escort.stop_time_s = r.non_negative(q["stop_time_s"], p + ".stop_time_s");
    if (q["still_speed"]) a.escort.still_speed_mps = r.positive(q["still_speed"], p + ".still_speed");
    if (q["heading_filter_s"]) a.escort.heading_filter_s = r.non_negative(q["heading_filter_s"], p + ".heading_filter_s");
    if (q["stall_s"]) a.escort.stall_s = r.non_negative(q["stall_s"], p + ".stall_s");
  }
  if (const YAML::Node q = n["follow"]) {
    const std::string p = "actions.follow";
    r.only_keys(q, p, {PROXNAV_SELECTOR_KEYS, "behind_distances", "reselect_period_s", "stop_time_s",
                       "still_speed", "max_duration_s", "heading_filter_s"});
    read_selector(r, q, p, a.follow.selector);
    if (q["profile"]) a.follow.profile = r.text(q["profile"], p + ".profile");
    if (q["timeout_s"]) a.follow.timeout_s = r.positive(q["timeout_s"], p + ".timeout_s");
    read_tolerance(r, q, p, a.follow.tolerance);
    if (const YAML::Node b = q["behind_distances"]) {
      r.sequence(b, p + ".behind_distances", kMaxMissionListItems);
      if (b.size() == 0) r.fail(b, p + ".behind_distances", "expected at least one distance [m]");
      a.follow.selector.behind_distances.clear();
      for (std::size_t i = 0; i < b.size(); ++i)
        a.follow.selector.behind_distances.push_back(r.positive(b[i], Reader::index(p + ".behind_distances", i)));
    }
    if (q["reselect_period_s"]) a.follow.reselect_period_s = r.positive(q["reselect_period_s"], p + ".reselect_period_s");
    if (q["stop_time_s"]) a.follow.stop_time_s = r.non_negative(q["stop_time_s"], p + ".stop_time_s");
    if (q["still_speed"]) a.follow.still_speed_mps = r.positive(q["still_speed"], p + ".still_speed");
    if (q["max_duration_s"]) a.follow.max_duration_s = r.non_negative(q["max_duration_s"], p + ".max_duration_s");
    if (q["heading_filter_s"]) a.follow.heading_filter_s = r.non_negative(q["heading_filter_s"], p + ".heading_filter_s");
  }
  if (const YAML::Node q = n["move"]) {
    const std::string p = "actions.move";
    r.only_keys(q, p, {"timeout_s", "xy_tolerance", "yaw_tolerance", "check_yaw", "home_waypoint"});
    if (q["timeout_s"]) a.move.timeout_s = r.positive(q["timeout_s"], p + ".timeout_s");
    read_tolerance(r, q, p, a.move.tolerance);
    if (q["home_waypoint"]) a.move.home_waypoint = r.text(q["home_waypoint"], p + ".home_waypoint");
  }
}
#undef PROXNAV_SELECTOR_KEYS

/// The profile name at `n`, which must be in the catalog ("unknown profile 'x' (known: ...)").
std::string known_profile(const Reader& r, const YAML::Node& n, const std::string& path,
                          const proxemics::ProfileCatalog& profiles) {
  std::string profile = r.text(n, path);
  if (!profiles.contains(profile)) r.fail(n, path, "unknown profile '" + profile + "' (known: " + join(profiles.names()) + ")");
  return profile;
}

void read_metrics(const Reader& r, const YAML::Node& n, const proxemics::ProfileCatalog& profiles,
                  metrics::RecorderParams& m, std::map<mi::Condition, std::string>& ruler_profiles) {
  r.only_keys(n, "metrics", {"intimate_radius", "personal_radius", "sample_rate_hz", "ruler_profiles"});
  if (const YAML::Node rp = n["ruler_profiles"]) {
    if (!rp.IsMap()) r.fail(rp, "metrics.ruler_profiles", "expected a mapping condition: profile, e.g. {default: default}");
    for (const auto& kv : rp) {
      const std::string key = r.text(kv.first, "metrics.ruler_profiles");
      const std::string path = "metrics.ruler_profiles." + key;
      const auto c = mi::condition_from_string(key);
      if (!c) r.fail(kv.first, path, "expected a condition (proposed, default or concentric), got '" + key + "'");
      ruler_profiles[*c] = known_profile(r, kv.second, path, profiles);
    }
  }
  if (n["intimate_radius"]) m.intimate_radius = r.positive(n["intimate_radius"], "metrics.intimate_radius");
  if (n["personal_radius"]) m.personal_radius = r.positive(n["personal_radius"], "metrics.personal_radius");
  if (n["sample_rate_hz"]) m.sample_rate_hz = r.non_negative(n["sample_rate_hz"], "metrics.sample_rate_hz");
  if (m.personal_radius <= m.intimate_radius)
    r.fail(n, "metrics", "personal_radius must be larger than intimate_radius");
}

void read_limits(const Reader& r, const YAML::Node& n, mi::MissionLimits& l) {
  r.only_keys(n, "limits", {"max_time_s", "max_replans", "at_start_timeout_s", "planner_timeout_s",
                            "replan_delay_s", "revert_unfinished_steps"});
  if (n["max_time_s"]) {
    l.max_time_s = r.positive(n["max_time_s"], "limits.max_time_s");
    if (l.max_time_s > mi::kMaxMissionTime)
      r.fail(n["max_time_s"], "limits.max_time_s",
             "expected at most " + std::to_string(static_cast<int>(mi::kMaxMissionTime)) + " s (one simulated day)");
  }
  if (n["max_replans"]) l.max_replans = static_cast<int>(r.integer(n["max_replans"], "limits.max_replans", 0, 1000));
  if (n["at_start_timeout_s"]) l.at_start_timeout_s = r.non_negative(n["at_start_timeout_s"], "limits.at_start_timeout_s");
  if (n["planner_timeout_s"]) l.planner_timeout_s = r.positive(n["planner_timeout_s"], "limits.planner_timeout_s");
  if (n["replan_delay_s"]) l.replan_delay_s = r.non_negative(n["replan_delay_s"], "limits.replan_delay_s");
  if (n["revert_unfinished_steps"])
    l.revert_unfinished_steps = r.boolean(n["revert_unfinished_steps"], "limits.revert_unfinished_steps");
}

proxemics::ProfileCatalog read_profiles(const Reader& r, const YAML::Node& n) {
  if (n.IsScalar()) return load_profiles(r.existing_file(n, "profiles"));
  if (!n.IsMap()) r.fail(n, "profiles", "expected a profile file or a mapping of profiles");
  proxemics::ProfileCatalog base = proxemics::ProfileCatalog::builtin();
  YAML::Node rest(YAML::NodeType::Map);
  for (const auto& kv : n) {
    if (kv.first.Scalar() == "file") {
      base = load_profiles(r.existing_file(kv.second, "profiles.file"));
    } else {
      rest[kv.first] = kv.second;
    }
  }
  if (rest.size() == 0) return base;
  YAML::Node wrapped(YAML::NodeType::Map);
  wrapped["profiles"] = rest;
  return parse_profiles(wrapped, r.file, std::move(base));
}

// ---- the PDDL task and bindings ----

struct World {
  const sim::WorldSpec& w;
  const costmap::Costmap2D& map;
  bool has_person(const std::string& id) const {
    return std::any_of(w.people.begin(), w.people.end(), [&](const auto& p) { return p.id == id; });
  }
  bool has_waypoint(const std::string& id) const {
    return std::any_of(w.waypoints.begin(), w.waypoints.end(), [&](const auto& p) { return p.id == id; });
  }
  std::string people_list() const {
    const std::string s = join(w.people, ", ", &sim::PersonSpec::id);
    return s.empty() ? "none" : s;
  }
  std::string waypoint_list() const {
    const std::string s = join(w.waypoints, ", ", &sim::Waypoint::id);
    return s.empty() ? "none" : s;
  }
};

void require_person(const Reader& r, const World& world, const YAML::Node& n, const std::string& path,
                    const std::string& id) {
  if (!world.has_person(id))
    r.fail(n, path, "unknown person '" + id + "' (the scenario has: " + world.people_list() + ")");
}

void require_waypoint(const Reader& r, const World& world, const YAML::Node& n, const std::string& path,
                      const std::string& id) {
  if (!world.has_waypoint(id))
    r.fail(n, path, "unknown waypoint '" + id + "' (the scenario has: " + world.waypoint_list() + ")");
}

void read_bindings(const Reader& r, const YAML::Node& n, const World& world, const pddl::Domain* domain,
                   const pddl::Problem* problem, std::map<std::string, mi::Binding>& out,
                   std::map<std::string, std::string>& sources) {
  if (n) {
    if (!n.IsMap()) r.fail(n, "bindings", "expected a mapping PDDL object -> robot | {person: ID} | {waypoint: ID}");
    for (const auto& kv : n) {
      const std::string obj = lower(kv.first.Scalar());
      const std::string path = "bindings." + kv.first.Scalar();
      if (problem && !problem->object_index.count(obj))
        r.fail(kv.first, path, "no object '" + obj + "' in the PDDL problem");
      mi::Binding b;
      const YAML::Node v = kv.second;
      if (v.IsScalar() && v.Scalar() == "robot") {
        b.kind = actions::EntityKind::kRobot;
        b.entity = "robot";
      } else if (v.IsMap() && v.size() == 1 && (v["person"] || v["waypoint"])) {
        if (v["person"]) {
          b.kind = actions::EntityKind::kPerson;
          b.entity = r.text(v["person"], path + ".person");
          require_person(r, world, v["person"], path + ".person", b.entity);
        } else {
          b.kind = actions::EntityKind::kWaypoint;
          b.entity = r.text(v["waypoint"], path + ".waypoint");
          require_waypoint(r, world, v["waypoint"], path + ".waypoint", b.entity);
        }
      } else {
        r.fail(v, path, "expected robot, {person: ID} or {waypoint: ID}");
      }
      // PDDL names are case-insensitive: HOME and home are one object (the second won).
      if (out.count(obj))
        r.fail(kv.first, path, "binds the PDDL object '" + obj + "' again (PDDL names are case-insensitive; it is bound at " +
                                   sources[obj] + ")");
      out[obj] = b;
      const auto [line, col] = Reader::where(kv.first);
      sources[obj] = r.file + ":" + std::to_string(line) + ":" + std::to_string(col);
    }
  }
  if (!problem || !domain) return;
  // Objects not bound explicitly: by type (robot) or by matching id (person, waypoint).
  const auto robot_type = domain->type_index.find("robot");
  for (const auto& o : problem->objects) {
    if (out.count(o.name)) continue;
    if (robot_type != domain->type_index.end() && domain->has_type(o.types, {robot_type->second})) {
      out[o.name] = {actions::EntityKind::kRobot, "robot"};
      sources[o.name] = "its type robot";
    } else if (world.has_person(o.name)) {
      out[o.name] = {actions::EntityKind::kPerson, o.name};
    } else if (world.has_waypoint(o.name)) {
      out[o.name] = {actions::EntityKind::kWaypoint, o.name};
    }
  }
  // The simulation has one robot: two PDDL robots on it would let a plan move "r2" while r1's
  // body drives, and the mission report facts about a robot that is not where they say.
  std::vector<std::string> robots;
  for (const auto& o : problem->objects)
    if (const auto it = out.find(o.name); it != out.end() && it->second.kind == actions::EntityKind::kRobot)
      robots.push_back(o.name + " (" + sources[o.name] + ")");
  if (robots.size() > 1)
    r.fail(n ? n : YAML::Node(), "bindings",
           "more than one PDDL object is the robot: " + join(robots) +
               "; the simulation has one robot, so a plan for two cannot run. Bind one object to robot and "
               "leave the others out of the problem");
}

std::shared_ptr<const pddl::Problem> replace_goal(const Reader& r, const YAML::Node& n,
                                                  const pddl::Domain& domain, const pddl::Problem& problem) {
  std::string text;
  if (n.IsScalar()) {
    text = r.text(n, "goals");
  } else {
    r.sequence(n, "goals", kMaxMissionListItems);
    if (n.size() == 0) r.fail(n, "goals", "expected at least one goal literal");
    text = "(and";
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string g = r.text(n[i], Reader::index("goals", i));
      // Each literal alone first, so an error points at its own list item.
      std::vector<pddl::TypedVar> vars;
      try {
        (void)pddl::parse_goal(domain, problem, g, vars, r.file);
      } catch (const LoadError& e) {
        r.relocate(n[i], Reader::index("goals", i), e);
      }
      text += " " + g;
    }
    text += ")";
  }
  auto p = std::make_shared<pddl::Problem>(problem);
  try {
    p->goal_variables.clear();
    p->goal = pddl::parse_goal(domain, problem, text, p->goal_variables, r.file);
  } catch (const LoadError& e) {
    r.relocate(n, "goals", e);
  }
  return p;
}

// ---- events ----

void read_trigger(const Reader& r, const YAML::Node& e, const std::string& path,
                  const pddl::Domain* domain, mi::Trigger& t) {
  if (e["at"].IsDefined() == e["on"].IsDefined())
    r.fail(e, path, "give exactly one trigger: 'at: SECONDS' or 'on: {start|end: ACTION, delay: S}'");
  if (e["at"]) {
    t.kind = mi::Trigger::Kind::kTime;
    t.time_s = r.non_negative(e["at"], path + ".at");
    return;
  }
  const YAML::Node on = e["on"];
  r.only_keys(on, path + ".on", {"start", "end", "delay"});
  if (on["start"].IsDefined() == on["end"].IsDefined())
    r.fail(on, path + ".on", "give exactly one of 'start: ACTION' or 'end: ACTION'");
  const bool start = on["start"].IsDefined();
  const YAML::Node a = start ? on["start"] : on["end"];
  const std::string apath = path + (start ? ".on.start" : ".on.end");
  t.kind = start ? mi::Trigger::Kind::kActionStart : mi::Trigger::Kind::kActionEnd;
  t.action = lower(r.text(a, apath));
  if (domain && !domain->action_index.count(t.action))
    r.fail(a, apath, "no action '" + t.action + "' in the domain (it has: " + join(domain->actions, ", ", &pddl::Action::name) + ")");
  if (on["delay"]) t.delay_s = r.non_negative(on["delay"], path + ".on.delay");
}

void read_event(const Reader& r, const YAML::Node& e, const std::string& path, const World& world,
                const proxemics::ProfileCatalog& profiles, const pddl::Domain* domain,
                const pddl::Problem* problem, mi::MissionEvent& ev) {
  static constexpr std::string_view kChanges[] = {"set_activity", "start_route", "set_behaviour",
                                                  "set_pose", "set_active", "set_profile_param",
                                                  "new_goal", "add_wall"};
  r.only_keys(e, path, {"at", "on", "set_activity", "start_route", "set_behaviour", "set_pose",
                        "set_active", "set_profile_param", "new_goal", "add_wall"});
  read_trigger(r, e, path, domain, ev.trigger);
  std::string change;
  for (auto c : kChanges) {
    if (!e[std::string(c)]) continue;
    if (!change.empty())
      r.fail(e[std::string(c)], path + "." + std::string(c), "one change per event ('" + change + "' given already)");
    change = c;
  }
  if (change.empty())
    r.fail(e, path, "expected one change: set_activity, start_route, set_behaviour, set_pose, "
                    "set_active, set_profile_param, new_goal or add_wall");
  const YAML::Node c = e[change];
  const std::string cp = path + "." + change;
  auto person = [&](const YAML::Node& m) {
    if (!m["person"]) r.fail(m, cp, "missing key 'person'");
    const std::string id = r.text(m["person"], cp + ".person");
    require_person(r, world, m["person"], cp + ".person", id);
    return id;
  };
  using K = mi::MissionEvent::Kind;
  if (change == "set_activity") {
    ev.kind = K::kSetActivity;
    r.only_keys(c, cp, {"person", "activity"});
    ev.person = person(c);
    if (!c["activity"]) r.fail(c, cp, "missing key 'activity'");
    ev.activity = known_profile(r, c["activity"], cp + ".activity", profiles);
  } else if (change == "start_route") {
    ev.kind = K::kStartRoute;
    r.only_keys(c, cp, {"person", "waypoints", "cycle", "speed"});
    ev.person = person(c);
    if (!c["waypoints"]) r.fail(c, cp, "missing key 'waypoints'");
    const YAML::Node w = c["waypoints"];
    r.sequence(w, cp + ".waypoints", kMaxMissionListItems);
    if (w.size() == 0) r.fail(w, cp + ".waypoints", "expected at least one waypoint id");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string id = r.text(w[i], Reader::index(cp + ".waypoints", i));
      require_waypoint(r, world, w[i], Reader::index(cp + ".waypoints", i), id);
      ev.route.waypoints.push_back(id);
    }
    ev.route.cycle = false;
    if (c["cycle"]) ev.route.cycle = r.boolean(c["cycle"], cp + ".cycle");
    if (c["speed"]) ev.speed_mps = r.person_speed(c["speed"], cp + ".speed");
  } else if (change == "set_behaviour") {
    ev.kind = K::kSetBehaviour;
    r.only_keys(c, cp, {"person", "behaviour", "heading", "rate"});
    ev.person = person(c);
    if (!c["behaviour"]) r.fail(c, cp, "missing key 'behaviour'");
    const std::string b = r.text(c["behaviour"], cp + ".behaviour");
    if (b == "standing") {
      ev.behaviour.kind = sim::BehaviourKind::kStanding;
      if (c["heading"] || c["rate"]) r.fail(c, cp, "'heading' and 'rate' are for behaviour 'rotating'");
    } else if (b == "rotating") {
      ev.behaviour.kind = sim::BehaviourKind::kRotating;
      if (!c["heading"]) r.fail(c, cp, "a rotating person needs 'heading' [rad]");
      ev.behaviour.target_yaw = geometry::normalize_angle(r.number(c["heading"], cp + ".heading"));
      if (c["rate"]) ev.behaviour.rate_radps = r.positive(c["rate"], cp + ".rate");
    } else {
      r.fail(c["behaviour"], cp + ".behaviour",
             "expected standing or rotating (use start_route for walking), got '" + b + "'");
    }
  } else if (change == "set_pose") {
    ev.kind = K::kSetPose;
    r.only_keys(c, cp, {"person", "pose"});
    ev.person = person(c);
    if (!c["pose"]) r.fail(c, cp, "missing key 'pose'");
    const auto v = r.numbers(c["pose"], cp + ".pose", 2, 3);
    ev.pose = {v[0], v[1], v.size() > 2 ? geometry::normalize_angle(v[2]) : 0.0};
    // To take a person away, set_active false; a pose off the map is a person nobody sees.
    if (const std::string off = off_map_text(v[0], v[1], world.map); !off.empty())
      r.fail(c["pose"], cp + ".pose", off + " (to take her away: set_active false)");
  } else if (change == "set_active") {
    ev.kind = K::kSetActive;
    r.only_keys(c, cp, {"person", "active"});
    ev.person = person(c);
    if (!c["active"]) r.fail(c, cp, "missing key 'active'");
    ev.active = r.boolean(c["active"], cp + ".active");
  } else if (change == "set_profile_param") {
    ev.kind = K::kSetProfileParam;
    r.only_keys(c, cp, {"profile", "param", "value"});
    for (const char* k : {"profile", "param", "value"})
      if (!c[k]) r.fail(c, cp, std::string("missing key '") + k + "'");
    ev.profile = known_profile(r, c["profile"], cp + ".profile", profiles);
    ev.param = r.text(c["param"], cp + ".param");
    ev.value = r.number(c["value"], cp + ".value");
    proxemics::ProfileCatalog trial = profiles;  // the catalog says whether the change is valid
    if (auto res = trial.set_parameter(ev.profile, ev.param, ev.value); !res)
      r.fail(c, cp, "cannot set " + ev.profile + "." + ev.param + ": " + res.reason);
  } else if (change == "new_goal") {
    ev.kind = K::kNewGoal;
    ev.goal = r.text(c, cp);
    if (!domain || !problem) r.fail(c, cp, "a new goal needs a PDDL domain and problem");
    std::vector<pddl::TypedVar> vars;
    try {
      (void)pddl::parse_goal(*domain, *problem, ev.goal, vars, r.file);
    } catch (const LoadError& err) {
      r.relocate(c, cp, err);
    }
  } else if (change == "add_wall") {
    ev.kind = K::kAddWall;
    const auto v = r.wall_numbers(c, cp);
    ev.wall = {{v[0], v[1]}, {v[2], v[3]}};
  }
}

}  // namespace

costmap::Costmap2D rasterise_walls(const sim::WorldSpec& world, double resolution_m, double margin_m) {
  if (!(resolution_m > 0.0)) throw std::invalid_argument("rasterise_walls: resolution must be > 0");
  WallsMapExtent extent;
  for (const auto& s : world.walls) {
    extent.grow(s.a.x(), s.a.y());
    extent.grow(s.b.x(), s.b.y());
  }
  extent.grow(world.robot.start.x, world.robot.start.y);
  for (const auto& p : world.people) extent.grow(p.pose.x, p.pose.y);
  for (const auto& w : world.waypoints) extent.grow(w.x, w.y);
  const std::optional<WallsMapGrid> grid = extent.grid(resolution_m, margin_m);
  if (!grid) throw std::invalid_argument("rasterise_walls: the walls span more than the map size limit");
  costmap::Costmap2D map(grid->size_x, grid->size_y, resolution_m, grid->origin_x, grid->origin_y,
                         costmap::kFreeSpace);
  const geometry::GridGeometry g{map.size_x(), map.size_y(), resolution_m, grid->origin_x, grid->origin_y};
  for (const auto& s : world.walls) {
    geometry::rasterise_segment(g, s, resolution_m, [&](int x, int y) {
      map.set_cost(x, y, costmap::kLethalObstacle);
    });
  }
  return map;
}

mi::MissionSpec mission_from_scenario(const Scenario& scenario) {
  mi::MissionSpec spec;
  spec.name = scenario.name;
  spec.world = scenario.world;
  if (!spec.world.robot.start_given) throw std::invalid_argument("the scenario gives no robot start pose");
  if (scenario.static_map) {
    spec.static_map = *scenario.static_map;
  } else if (scenario.map_yaml) {  // a scenario from parse_scenario_yaml alone: read and check here
    LoadedMap loaded = load_map_server_file(*scenario.map_yaml);
    spec.static_map = std::move(loaded.map);
    spec.inputs.emplace_back(loaded.meta.image, "the map image " + scenario.map_yaml->filename().string() + " reads");
    check_on_map(scenario, spec.static_map);
    check_robot_start(scenario, &spec.static_map);
  } else {
    if (spec.world.walls.empty()) throw std::invalid_argument("the scenario has neither a map nor walls");
    // Checked against the walls and people (the segments are the truth without a map): a start
    // on a wall recorded a collision at t = 0 (until session 23 only map scenarios were checked).
    check_robot_start(scenario, nullptr);
    spec.static_map = rasterise_walls(spec.world);
  }
  for (auto& in : scenario_inputs(scenario)) spec.inputs.push_back(std::move(in));
  spec.costmap = scenario.costmap ? *scenario.costmap : proxemics::CostmapConfig::defaults(spec.world.robot.radius_m);
  if (scenario.planner_hz) spec.navigation.replan_period_s = 1.0 / *scenario.planner_hz;
  // Defaults tied to the world: selector radii from the robot, r_i from the social layer.
  double social_ri = spec.metrics.intimate_radius;
  for (const auto& layer : spec.costmap.layers) {
    if (const auto* sp = std::get_if<proxemics::SocialLayer::Params>(&layer.params)) {
      social_ri = sp->intimate_radius;
      break;
    }
  }
  for (actions::SelectorParams* s : {static_cast<actions::SelectorParams*>(&spec.actions.approach.selector),
                                     static_cast<actions::SelectorParams*>(&spec.actions.escort.selector),
                                     static_cast<actions::SelectorParams*>(&spec.actions.follow.selector)}) {
    s->robot_radius = spec.world.robot.radius_m;
    s->intimate_radius = social_ri;
  }
  spec.metrics.intimate_radius = social_ri;
  return spec;
}

mi::MissionSpec parse_mission_yaml(const std::string& text, const std::string& file,
                                   const fs::path& base_dir, std::uint64_t seed) {
  Reader r{file, base_dir, ""};
  r.set_text(text);
  const YAML::Node root = load_yaml_single_document(text, file, "a mission file");
  if (!root.IsMap()) r.fail(root, "", "a mission is a mapping (name, scenario, domain, problem, ...)");
  r.only_keys(root, "", {"name", "description", "scenario", "domain", "problem", "goals", "bindings",
                         "condition", "profiles", "navigation", "actions", "metrics", "events", "limits"});
  mi::MissionSpec spec;
  if (root["description"] && !root["description"].IsScalar())
    r.fail(root["description"], "description", "expected a string");

  // Scenario: world, static map, costmap configuration.
  if (!root["scenario"]) r.fail(root, "", "missing key 'scenario' (a scenario file or an inline scenario)");
  Scenario scenario;
  const YAML::Node sc = root["scenario"];
  if (sc.IsScalar()) {
    scenario = load_scenario(r.existing_file(sc, "scenario"), seed);
  } else if (sc.IsMap()) {
    scenario = parse_scenario_yaml(isolate_block(text, root, sc), file, base_dir, "scenario");
    read_scenario_map(scenario);
  } else {
    r.fail(sc, "scenario", "expected a scenario file name or an inline scenario mapping");
  }
  try {
    spec = mission_from_scenario(scenario);
  } catch (const std::invalid_argument& e) {
    r.fail(sc, "scenario", e.what());
  }
  spec.name = root["name"] ? r.text(root["name"], "name") : fs::path(file).stem().string();
  const World world{spec.world, spec.static_map};

  if (root["condition"]) spec.condition = read_condition(r, root["condition"]);
  if (root["profiles"]) spec.profiles = read_profiles(r, root["profiles"]);
  const std::string of = " " + fs::path(file).filename().string() + " reads";
  spec.inputs.insert(spec.inputs.begin(), {fs::path(file), "the mission file"});
  if (const YAML::Node pn = root["profiles"]) {
    if (pn.IsScalar()) spec.inputs.emplace_back(r.existing_file(pn, "profiles"), "the profile file" + of);
    else if (pn["file"]) spec.inputs.emplace_back(r.existing_file(pn["file"], "profiles.file"), "the profile file" + of);
  }
  check_activities(scenario, spec.profiles);
  // On top of the scenario's (its rates.planner is the replan rate until replan_frequency says otherwise).
  if (root["navigation"]) spec.navigation = parse_navigator_params(root["navigation"], file, "navigation", spec.navigation);

  if (const YAML::Node an = root["actions"]) {
    read_actions(r, an, spec.actions);
    // The names the actions use, checked where they are written: a profile typo changed the
    // zones without a word, an unknown home waypoint failed every return_home at run time.
    for (const char* act : {"approach", "escort", "follow"}) {
      if (an[act] && an[act]["profile"])
        (void)known_profile(r, an[act]["profile"], std::string("actions.") + act + ".profile", spec.profiles);
    }
    if (an["move"] && an["move"]["home_waypoint"])
      require_waypoint(r, world, an["move"]["home_waypoint"], "actions.move.home_waypoint", spec.actions.move.home_waypoint);
  }
  if (root["metrics"]) read_metrics(r, root["metrics"], spec.profiles, spec.metrics, spec.ruler_profiles);

  // PDDL task.
  if (root["domain"].IsDefined() != root["problem"].IsDefined())
    r.fail(root["domain"] ? root["domain"] : root["problem"], root["domain"] ? "domain" : "problem",
           "give both 'domain' and 'problem'");
  if (root["goals"] && !root["domain"]) r.fail(root["goals"], "goals", "goals need a PDDL domain and problem");
  if (root["domain"]) {
    auto d = std::make_shared<pddl::Domain>(pddl::read_domain_file(r.existing_file(root["domain"], "domain").string()));
    auto p = std::make_shared<pddl::Problem>(
        pddl::read_problem_file(*d, r.existing_file(root["problem"], "problem").string()));
    spec.domain = d;
    spec.problem = p;
    spec.inputs.emplace_back(r.existing_file(root["domain"], "domain"), "the PDDL domain" + of);
    spec.inputs.emplace_back(r.existing_file(root["problem"], "problem"), "the PDDL problem" + of);
    if (root["goals"]) spec.problem = replace_goal(r, root["goals"], *d, *p);
  }
  read_bindings(r, root["bindings"], world, spec.domain.get(), spec.problem.get(), spec.bindings,
                spec.binding_sources);
  if (!spec.domain && root["bindings"]) r.fail(root["bindings"], "bindings", "bindings need a PDDL domain and problem");
  if (!spec.domain) r.fail(root, "", "missing keys 'domain' and 'problem' (the PDDL task of the mission)");

  if (const YAML::Node ev = root["events"]) {
    r.sequence(ev, "events", kMaxMissionListItems);
    for (std::size_t i = 0; i < ev.size(); ++i) {
      mi::MissionEvent e;
      read_event(r, ev[i], Reader::index("events", i), world, spec.profiles, spec.domain.get(),
                 spec.problem.get(), e);
      spec.events.push_back(std::move(e));
    }
    // A person switched on where the scenario left her, off the map, is a person nobody sees.
    for (std::size_t i = 0; i < spec.events.size(); ++i) {
      const mi::MissionEvent& e = spec.events[i];
      if (e.kind != mi::MissionEvent::Kind::kSetActive || !e.active) continue;
      const bool moved = std::any_of(spec.events.begin(), spec.events.end(), [&](const mi::MissionEvent& o) {
        return o.kind == mi::MissionEvent::Kind::kSetPose && o.person == e.person;
      });
      const auto person = std::find_if(spec.world.people.begin(), spec.world.people.end(),
                                       [&](const sim::PersonSpec& p) { return p.id == e.person; });
      if (moved || person == spec.world.people.end()) continue;
      const geometry::Pose2D& at = sim::first_pose(*person);
      if (const std::string off = off_map_text(at.x, at.y, spec.static_map); !off.empty()) {
        const std::string path = Reader::index("events", i);
        r.fail(ev[i], path, "set_active switches " + e.person + " on where the scenario puts her, but " + off +
                                "; no set_pose event brings her onto it");
      }
    }
  }
  if (root["limits"]) read_limits(r, root["limits"], spec.limits);
  return spec;
}

mi::MissionSpec load_mission(const fs::path& path, std::uint64_t seed) {
  const std::string text = read_file_limited(path, kMaxMissionBytes);
  return parse_mission_yaml(text, path.string(), path.parent_path(), seed);
}

}  // namespace proxnav::io
