// The running simulation (see world.hpp).
#include "proxnav/simulation/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "proxnav/geometry/ray_cast.hpp"
#include "proxnav/simulation/diff_drive.hpp"

namespace proxnav::simulation {

using geometry::Vec2;

namespace {
constexpr std::size_t kNpos = static_cast<std::size_t>(-1);
constexpr double kContactHysteresis_m = 0.02;  // a contact ends once 2 cm clear
bool finite_pose(const geometry::Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}
}  // namespace

struct World::PersonRuntime {
  std::unique_ptr<PedestrianModel> model;
  std::string base_activity;
  bool base_heading_known = true;
};

World::World(WorldSpec spec, std::uint64_t seed)
    : spec_(std::move(spec)), rng_(seed), laser_(spec_.laser) {
  if (const std::string err = validate(spec_); !err.empty()) throw std::invalid_argument(err);
  robot_.pose = spec_.robot.start;
  robot_.radius_m = spec_.robot.radius_m;
  for (const PersonSpec& p : spec_.people) {
    PersonState s;
    s.id = p.id;
    s.type = p.type;
    s.pose = first_pose(p);  // a scripted person stands at her first script row from t = 0
    s.pose.yaw = geometry::normalize_angle(s.pose.yaw);
    s.radius_m = p.radius_m;
    s.activity = p.activity;
    s.heading_known = p.heading_known;
    s.active = p.active;
    s.behaviour = p.behaviour.kind;
    PersonRuntime rt;
    rt.model = make_model(p.behaviour, s.desired_speed_mps);
    rt.base_activity = p.activity;
    rt.base_heading_known = p.heading_known;
    people_.push_back(std::move(s));
    runtime_.push_back(std::move(rt));
  }
  update_regions();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

double World::draw_speed() {
  // Box–Muller on 53-bit uniforms from mt19937_64: identical on every standard library.
  auto uniform = [this] { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; };
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * geometry::kPi * u2);
  const auto& p = spec_.social_force;
  return std::clamp(p.speed_mean_mps + p.speed_std_mps * z, p.speed_min_mps, p.speed_max_mps);
}

std::unique_ptr<PedestrianModel> World::make_model(const Behaviour& b, double& speed_out) {
  speed_out = 0.0;
  switch (b.kind) {
    case BehaviourKind::kRotating: return std::make_unique<RotatingModel>(b.target_yaw, b.rate_radps);
    case BehaviourKind::kScripted: return std::make_unique<ScriptedModel>(b.script);
    case BehaviourKind::kWalking: {
      std::vector<Waypoint> route;
      for (const auto& id : b.route.waypoints) {
        auto w = waypoint(id);
        if (!w) return nullptr;
        route.push_back(*w);
      }
      const double drawn = draw_speed();  // always drawn, so the seed stream does not depend on overrides
      speed_out = b.speed_mps.value_or(drawn);
      return std::make_unique<RouteWalkerModel>(std::move(route), b.route.cycle, speed_out);
    }
    case BehaviourKind::kStanding: break;
  }
  return std::make_unique<StandingModel>();
}

std::size_t World::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < people_.size(); ++i)
    if (people_[i].id == id) return i;
  return kNpos;
}

const PersonState* World::person(const std::string& id) const {
  const auto i = index_of(id);
  return i == kNpos ? nullptr : &people_[i];
}

std::optional<Waypoint> World::waypoint(const std::string& id) const {
  for (const auto& w : spec_.waypoints)
    if (w.id == id) return w;
  return std::nullopt;
}

geometry::LaserScan World::scan() const {
  std::vector<Disc> discs;
  discs.reserve(people_.size());
  for (const auto& p : people_)
    if (p.active) discs.push_back({p.pose.position(), p.radius_m});
  return laser_.scan(robot_.pose, spec_.walls, discs);
}

void World::keep_robot_out(const Vec2& from, PedestrianMotion& next, const Vec2& robot_at,
                           double radius_m) const {
  // Never less than her own body: a limit below it (r_i 0.2 m) let her walk into the robot.
  const double given = spec_.social_force.keep_robot_out_m;
  if (!(given > 0.0)) return;
  const double limit = std::max(given, radius_m);
  const Vec2 away = from - robot_at;
  const double d = away.norm();
  const Vec2 to = next.pose.position();
  if (d < 1e-9 || (to - robot_at).norm() >= robot_.radius_m + limit) return;
  const Vec2 u = away / d;
  const Vec2 step = to - from;
  const double inward = step.dot(u);
  if (inward >= 0.0) return;  // moving away or around: fine
  const Vec2 slid = from + (step - inward * u);
  next.pose.x = slid.x();
  next.pose.y = slid.y();
  const double vin = next.velocity.dot(u);
  if (vin < 0.0) next.velocity -= vin * u;
}

void World::step(double dt_s, const geometry::Twist2D& command) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;

  // Where the robot's command would take it (applied in 2., after the people).
  const geometry::Twist2D twist = limit_command(command, robot_.velocity, spec_.robot, dt_s);
  const geometry::Pose2D robot_target = integrate_arc(robot_.pose, twist, dt_s);

  // 1. People: synchronous social-force substeps of at most step_s.
  const double max_h = spec_.social_force.step_s;
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / max_h - 1e-9)));
  const double h = dt_s / substeps;
  const Vec2 robot_velocity(robot_.velocity.v * std::cos(robot_.pose.yaw),
                            robot_.velocity.v * std::sin(robot_.pose.yaw));
  std::vector<ForceAgent> agents, others;
  for (int k = 0; k < substeps; ++k) {
    agents.clear();
    for (const auto& p : people_)
      agents.push_back({p.pose.position(), p.velocity, p.radius_m});
    agents.push_back({robot_.pose.position(), robot_velocity, robot_.radius_m});
    std::vector<PedestrianMotion> next(people_.size());
    for (std::size_t i = 0; i < people_.size(); ++i) {
      PersonState& p = people_[i];
      next[i] = {p.pose, p.velocity, p.radius_m};
      if (!p.active || !runtime_[i].model) continue;
      others.clear();
      for (std::size_t j = 0; j < agents.size(); ++j)
        if (j != i && (j == people_.size() || people_[j].active)) others.push_back(agents[j]);
      PedestrianContext ctx{spec_.walls, others, &spec_.social_force, time_s_ + k * h};
      next[i] = runtime_[i].model->step(next[i], ctx, h);
      if (runtime_[i].model->kind() == BehaviourKind::kWalking) {
        // Both where the robot is and where this step's command takes it (it moves after the
        // people; if that move is refused it stays where it is).
        const Vec2 from = p.pose.position();
        keep_robot_out(from, next[i], robot_.pose.position(), p.radius_m);
        keep_robot_out(from, next[i], robot_target.position(), p.radius_m);
      }
    }
    for (std::size_t i = 0; i < people_.size(); ++i) {
      people_[i].pose = next[i].pose;
      people_[i].velocity = next[i].velocity;
      people_[i].route_finished = runtime_[i].model && runtime_[i].model->finished();
    }
  }

  // 2. Robot: limited command along the exact arc; refuse moves into walls or people.
  const geometry::Pose2D& target = robot_target;
  const Vec2 from = robot_.pose.position(), to = target.position();
  const double r = robot_.radius_m;
  std::vector<std::pair<CollisionKind, std::string>> blocked;
  for (std::size_t i = 0; i < spec_.walls.size(); ++i) {
    const double d_to = geometry::point_segment_distance(to, spec_.walls[i]);
    if (d_to < r && d_to < geometry::point_segment_distance(from, spec_.walls[i]))
      blocked.emplace_back(CollisionKind::kWall, "wall " + std::to_string(i));
  }
  for (const auto& p : people_) {
    if (!p.active) continue;
    const Vec2 c = p.pose.position();
    const double d_to = (to - c).norm();
    if (d_to < r + p.radius_m && d_to < (from - c).norm())
      blocked.emplace_back(CollisionKind::kPerson, p.id);
  }
  if (blocked.empty()) {
    robot_.pose = target;
    robot_.velocity = twist;
  } else {
    robot_.velocity = {};
  }
  time_s_ += dt_s;

  // 3. Contacts (new ones recorded) and regions.
  for (const auto& [kind, what] : blocked) {
    const std::string key = (kind == CollisionKind::kWall ? "" : "person ") + what;
    if (contacts_.insert(key).second) collisions_.push_back({time_s_, kind, what, robot_.pose});
  }
  check_contacts(true);
  update_regions();
}

void World::check_contacts(bool record) {
  const Vec2 c = robot_.pose.position();
  const double r = robot_.radius_m;
  std::set<std::string> now;
  bool touching = false;
  for (std::size_t i = 0; i < spec_.walls.size(); ++i) {
    const double d = geometry::point_segment_distance(c, spec_.walls[i]);
    const std::string key = "wall " + std::to_string(i);
    if (d < r) {
      touching = true;
      now.insert(key);
      if (record && !contacts_.count(key))
        collisions_.push_back({time_s_, CollisionKind::kWall, key, robot_.pose});
    } else if (d < r + kContactHysteresis_m && contacts_.count(key)) {
      now.insert(key);
    }
  }
  for (const auto& p : people_) {
    if (!p.active) continue;
    const double d = (c - p.pose.position()).norm();
    const std::string key = "person " + p.id;
    if (d < r + p.radius_m) {
      touching = true;
      now.insert(key);
      if (record && !contacts_.count(key))
        collisions_.push_back({time_s_, CollisionKind::kPerson, p.id, robot_.pose});
    } else if (d < r + p.radius_m + kContactHysteresis_m && contacts_.count(key)) {
      now.insert(key);
    }
  }
  contacts_ = std::move(now);
  robot_.in_contact = touching;
}

void World::update_regions() {
  for (std::size_t i = 0; i < people_.size(); ++i) {
    PersonState& p = people_[i];
    const Region* inside = nullptr;
    if (p.active) {
      for (const auto& g : spec_.regions)
        if (polygon_contains(g.polygon, p.pose.position())) {
          inside = &g;
          break;
        }
    }
    const std::string now = inside ? inside->id : std::string();
    if (now == p.region) continue;
    p.region = now;
    p.activity = runtime_[i].base_activity;
    p.heading_known = runtime_[i].base_heading_known;
    if (inside) {
      if (!inside->activity.empty()) p.activity = inside->activity;
      p.heading_known = p.heading_known && inside->heading_known;
    }
  }
}

bool World::set_activity(const std::string& id, const std::string& activity) {
  const auto i = index_of(id);
  if (i == kNpos) return false;
  runtime_[i].base_activity = activity;
  people_[i].activity = activity;
  return true;
}

bool World::set_heading_known(const std::string& id, bool known) {
  const auto i = index_of(id);
  if (i == kNpos) return false;
  runtime_[i].base_heading_known = known;
  people_[i].heading_known = known;
  return true;
}

bool World::start_route(const std::string& id, const Route& route, std::optional<double> speed_mps) {
  Behaviour b;
  b.kind = BehaviourKind::kWalking;
  b.route = route;
  b.speed_mps = speed_mps;
  return set_behaviour(id, b);
}

bool World::set_behaviour(const std::string& id, const Behaviour& behaviour) {
  const auto i = index_of(id);
  if (i == kNpos) return false;
  if (behaviour.kind == BehaviourKind::kWalking) {
    if (behaviour.route.waypoints.empty()) return false;
    for (const auto& w : behaviour.route.waypoints)
      if (!waypoint(w)) return false;
    if (behaviour.speed_mps && !(*behaviour.speed_mps > 0.0 && std::isfinite(*behaviour.speed_mps)))
      return false;
  }
  if (behaviour.kind == BehaviourKind::kRotating &&
      !(std::isfinite(behaviour.target_yaw) && std::isfinite(behaviour.rate_radps) &&
        behaviour.rate_radps > 0.0))
    return false;
  if (behaviour.kind == BehaviourKind::kScripted) {
    if (behaviour.script.empty()) return false;
    for (std::size_t k = 0; k < behaviour.script.size(); ++k) {
      const ScriptedPose& s = behaviour.script[k];
      if (!std::isfinite(s.t_s) || !finite_pose(s.pose)) return false;
      if (k > 0 && s.t_s < behaviour.script[k - 1].t_s) return false;
    }
  }
  double speed = 0.0;
  auto model = make_model(behaviour, speed);
  if (!model) return false;
  runtime_[i].model = std::move(model);
  people_[i].behaviour = behaviour.kind;
  people_[i].desired_speed_mps = speed;
  people_[i].route_finished = false;
  return true;
}

bool World::set_person_pose(const std::string& id, const geometry::Pose2D& pose) {
  const auto i = index_of(id);
  if (i == kNpos || !finite_pose(pose)) return false;
  people_[i].pose = pose;
  people_[i].pose.yaw = geometry::normalize_angle(pose.yaw);
  people_[i].velocity = Vec2(0.0, 0.0);
  update_regions();
  return true;
}

bool World::set_person_active(const std::string& id, bool active) {
  const auto i = index_of(id);
  if (i == kNpos) return false;
  people_[i].active = active;
  if (!active) people_[i].velocity = Vec2(0.0, 0.0);
  update_regions();
  return true;
}

bool World::reset_robot(const geometry::Pose2D& pose) {
  if (!finite_pose(pose)) return false;
  robot_.pose = pose;
  robot_.pose.yaw = geometry::normalize_angle(pose.yaw);
  robot_.velocity = {};
  contacts_.clear();
  check_contacts(false);
  return true;
}

}  // namespace proxnav::simulation
