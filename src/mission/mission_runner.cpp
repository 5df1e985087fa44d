#include "proxnav/mission/mission_runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "proxnav/common/helper_thread.hpp"
#include "proxnav/execution/pddl_bridge.hpp"
#include "proxnav/execution/plan_executor.hpp"
#include "proxnav/navigation/planner_factory.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav/proxemics/social_cost.hpp"
#include "proxnav/proxemics/social_layer.hpp"
#include "proxnav/simulation/clock.hpp"
#include "proxnav/simulation/diff_drive.hpp"

namespace proxnav::mission {

using actions::EntityKind;
using execution::EventKind;
using execution::ExecutionStatus;
using geometry::Pose2D;

namespace {

constexpr const char* kGotoWaypoint = "__goal";

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// The social layer parameters of the first social layer in the config (defaults if none).
proxemics::SocialLayer::Params social_params(const proxemics::CostmapConfig& cfg) {
  for (const auto& l : cfg.layers) {
    if (const auto* p = std::get_if<proxemics::SocialLayer::Params>(&l.params)) return *p;
  }
  return {};
}

/// The guard checks the world robot's body.
navigation::MotionGuardParams guard_params(const MissionSpec& spec) {
  navigation::MotionGuardParams g = spec.navigation.guard;
  g.robot_radius = spec.world.robot.radius_m;
  g.evade_speed_mps = std::min(g.evade_speed_mps, std::min(spec.world.robot.max_v_mps,
                                                           spec.world.robot.max_reverse_mps));
  return g;
}

std::string step_label_of(const execution::ExecutorEvent& e) {
  std::string s = e.action;
  for (const auto& a : e.args) s += " " + a;
  return s;
}

}  // namespace

class MissionRunner::Impl final : public actions::ActionContext {
 public:
  Impl(MissionSpec spec, std::uint64_t seed, RunOptions options)
      : helper_(options.helper_thread ? std::make_unique<common::HelperThread>() : nullptr),
        spec_(prepare(std::move(spec))),
        world_(spec_.world, seed),
        clock_(spec_.world.rates.sim_hz),
        navigator_(spec_.navigation),
        reach_planner_(navigation::make_planner(spec_.navigation.planner)),
        recorder_(spec_.metrics) {
    if (!reach_planner_) {
      throw std::invalid_argument("unknown planner '" + spec_.navigation.planner.plugin + "'");
    }
    build_costmaps();
    costmap_->set_helper(helper_.get());
    for (const auto& [object, b] : spec_.bindings) check_binding(object, b);
    actions::register_social_actions(registry_, *this, spec_.actions);

    execution::Replanner replanner;
    const bool has_task = spec_.domain && spec_.problem;
    if (has_task) {
      kb_ = execution::knowledge_from_problem(*spec_.domain, *spec_.problem);
      pddl::SearchOptions options;
      options.timeout_s = spec_.limits.planner_timeout_s;
      // Every plan is checked against the bindings before it runs: a step whose executor would
      // find no argument of the kind it needs fails the plan before the robot moves for it.
      replanner = [this, pddl_replanner = execution::make_pddl_replanner(spec_.domain, spec_.problem, options)](
                      const execution::KnowledgeBase& kb, std::string* why) {
        std::optional<execution::TimedPlan> plan = pddl_replanner(kb, why);
        if (!plan) return plan;
        for (std::size_t i = 0; i < plan->steps.size(); ++i) {
          // A step no executor performs (a domain action proxnav has no behaviour for) fails the
          // plan here too: it was started after the steps before it had moved the robot.
          const execution::PlanStep& st = plan->steps[i];
          std::string bad = registry_.missing(st.action, st.args.size());
          if (bad.empty()) bad = actions::unbindable(*this, st);
          if (bad.empty()) continue;
          if (!started_plan_) unrunnable_first_plan_ = true;
          if (why) {
            *why = "the planner's plan cannot run with the mission's bindings: step " + std::to_string(i + 1) +
                   ": " + bad;
          }
          return std::optional<execution::TimedPlan>{};
        }
        return plan;
      };
    } else if (spec_.goto_goal) {
      replanner = [](const execution::KnowledgeBase&, std::string* why) {
        if (why) *why = "a goal pose has no plan to repair";
        return std::optional<execution::TimedPlan>{};
      };
    } else {
      throw std::invalid_argument("a mission needs a PDDL domain and problem, or a goal pose");
    }
    replanner_ = replanner;
    execution::ExecutorParams ep;
    ep.at_start_timeout_s = spec_.limits.at_start_timeout_s;
    // A goal pose has no plan to repair: its failure is the run's reason, with no replan tried
    // ("...; replan 1: no plan: a goal pose has no plan to repair" beside "0 replans").
    ep.max_replans = has_task ? spec_.limits.max_replans : 0;
    ep.replan_delay_s = spec_.limits.replan_delay_s;
    ep.revert_unfinished_steps = spec_.limits.revert_unfinished_steps;
    executor_ = std::make_unique<execution::PlanExecutor>(registry_, kb_, replanner, ep);
    fired_.assign(spec_.events.size(), false);
    due_at_.assign(spec_.events.size(), -1.0);
    for (std::size_t i = 0; i < spec_.events.size(); ++i) {
      if (spec_.events[i].trigger.kind == Trigger::Kind::kTime) {
        due_at_[i] = spec_.events[i].trigger.time_s;
      }
    }
  }

  // ---------------------------------------------------------------- run control
  bool start() {
    if (started_) return !finished_;
    started_ = true;
    update_costmap(0.0);
    std::optional<execution::TimedPlan> plan;
    if (spec_.goto_goal) {
      execution::TimedPlan p;
      execution::PlanStep s;
      s.id = 0;
      s.action = "move";
      s.args = {"robot", kGotoWaypoint};
      s.duration_s = 1.0;
      p.steps.push_back(std::move(s));
      plan = std::move(p);
    } else {
      std::string why;
      plan = replanner_(kb_, &why);
      if (!plan) {
        finish(false, "no plan: " + why);
        log(0.0, "mission", "mission_failed", "", 0.0, reason_);
        return false;
      }
    }
    started_plan_ = true;
    plans_.push_back(";;;; Solution Found\n" + plan->to_string());
    executor_->start(std::move(*plan), 0.0);
    drain_executor_events();
    return true;
  }

  bool step() {
    if (!started_ && !start()) return false;
    if (finished_) return false;
    const double now = clock_.time_s();

    fire_events(now);
    if (clock_.due(spec_.world.rates.costmap_hz) && clock_.ticks() > 0) update_costmap(now);

    if (cancel_requested_) {
      executor_->cancel(now, cancel_reason_);
    } else if (now >= spec_.limits.max_time_s - 1e-9) {  // at the limit, not a tick after
      timed_out_ = true;
      executor_->cancel(now, "time limit of " + fmt("%g s", spec_.limits.max_time_s) +
                                 " reached");
    } else {
      executor_->tick(now);
    }
    drain_executor_events();

    // The navigator runs at the controller rate; its command holds between its ticks.
    // costmap_version_ counts updates from 0; the navigator takes 0 as "unknown".
    if (clock_.due(spec_.world.rates.controller_hz)) {
      last_nav_ = navigator_.tick(now, world_.robot().pose, world_.robot().velocity,
                                  costmap_->master(), costmap_version_ + 1);
    }
    if (navigator_.recoveries() != recoveries_logged_) {
      recoveries_logged_ = navigator_.recoveries();
      const auto& np = navigator_.params();
      log(now, "navigation", "recovery", "", 0.0,
          "the guard held the robot for " + fmt("%.1f s", np.recovery_after_s) + ": backing up " +
              fmt("%.2f m", np.recovery_backup_m) + ", then planning with up to " +
              std::to_string(np.recovery_margin_cells) +
              (np.recovery_margin_cells == 1 ? " cell" : " cells") + " more clearance");
    }
    geometry::Twist2D cmd = last_nav_.twist;
    if (navigator_.status() != navigation::NavStatus::kRunning) cmd = {};
    cmd = guard(now, cmd);
    navigator_.report_guard(last_guard_ == navigation::GuardAction::kStop);

    record_sample(now);

    ExecutionStatus st = executor_->status();
    if (st == ExecutionStatus::Succeeded) {
      // An event the last action's end armed for now (delay 0) fires before the mission ends
      // (it waited for the next tick, which never came): a new_goal there extends the mission.
      fire_events(now);
      drain_executor_events();
      st = executor_->status();
    }
    if (st == ExecutionStatus::Succeeded) {
      finish(true, "");
    } else if (st == ExecutionStatus::Failed) {
      finish(false, executor_->failure_reason());
    } else if (st == ExecutionStatus::Cancelled) {
      if (timed_out_) {
        finish(false, "time limit of " + fmt("%g s", spec_.limits.max_time_s) + " reached");
      } else {
        cancelled_ = true;
        finish(false, cancel_reason_.empty() ? "cancelled" : cancel_reason_);
      }
    }
    if (finished_) {
      log_unfired_events(now);
      log(now, "mission", success_ ? "mission_succeeded" : (cancelled_ ? "mission_cancelled"
                                                                        : "mission_failed"),
          "", success_ ? 1.0 : 0.0, reason_);
      brake();
      return false;
    }

    const std::size_t before = world_.collisions().size();
    world_.step(clock_.dt_s(), cmd);
    for (std::size_t i = before; i < world_.collisions().size(); ++i) {
      const auto& c = world_.collisions()[i];
      navigator_.report_collision();
      // At the end of this tick on the clock (ticks · dt, as trajectory.csv's times), not the
      // world's summed dt, which drifts (2.0500000000000007 against 2.05).
      log(static_cast<double>(clock_.ticks() + 1) / clock_.rate_hz(), "world", "collision", "", 0.0,
          std::string(simulation::to_string(c.kind)) + " " + c.what);
    }
    clock_.tick();
    return true;
  }

  void cancel(const std::string& why) {
    if (finished_) return;
    cancel_requested_ = true;
    cancel_reason_ = why;
    navigator_.cancel();
    if (!started_) {
      cancelled_ = true;
      finish(false, why);
    }
  }

  MissionResult result() const {
    MissionResult r;
    r.success = success_;
    r.cancelled = cancelled_;
    r.reason = reason_;
    r.plans = plans_;
    r.replans = executor_ ? executor_->plan_index() : 0;
    r.input_error = unrunnable_first_plan_ && !started_plan_;
    r.metrics = metrics::compute_run_metrics(recorder_.samples(), recorder_.marks(),
                                             recorder_.params(), success_, reason_);
    r.actions = actions_;
    r.events = events_;
    r.samples = recorder_.samples();
    r.collisions = world_.collisions();
    r.sim_time_s = clock_.time_s();
    r.ticks = clock_.ticks();
    return r;
  }

  std::vector<std::string> plan_steps() const {
    std::vector<std::string> out;
    for (const auto& st : executor_->steps()) out.push_back(st.step.label());
    return out;
  }

  std::string status_line() const {
    std::string s = "t=" + fmt("%.1fs", clock_.time_s());
    bool any = false;
    for (const auto& st : executor_->steps()) {
      if (st.phase != execution::StepPhase::Running && st.phase != execution::StepPhase::Waiting) {
        continue;
      }
      any = true;
      s += "  " + st.step.label() + "  " + execution::to_string(st.phase) + " " +
           fmt("%.0f%%", 100.0 * st.progress);
      if (!st.text.empty()) s += "  " + st.text;
    }
    if (!any) s += finished_ ? (success_ ? "  done" : "  ended: " + reason_) : "  idle";
    return s;
  }

  // ---------------------------------------------------------------- ActionContext
  std::string binding_source(const std::string& object) const override {
    const auto it = spec_.binding_sources.find(object);
    return it == spec_.binding_sources.end() ? "" : it->second;
  }
  std::optional<std::string> bound(const std::string& object, EntityKind kind) const override {
    const auto it = spec_.bindings.find(object);
    if (it != spec_.bindings.end()) {
      if (it->second.kind != kind) return std::nullopt;
      return it->second.entity;
    }
    // Unbound names that match an entity of the wanted kind bind to it (a problem whose object
    // names equal the scenario's ids needs no bindings section).
    switch (kind) {
      case EntityKind::kPerson:
        if (world_.person(object)) return object;
        break;
      case EntityKind::kWaypoint:
        if (object == kGotoWaypoint && spec_.goto_goal) return object;
        if (world_.waypoint(object)) return object;
        break;
      case EntityKind::kRobot:
        break;
    }
    return std::nullopt;
  }

  std::optional<actions::PersonView> person(const std::string& id) const override {
    const auto* p = world_.person(id);
    if (!p || !p->active) return std::nullopt;
    actions::PersonView v;
    v.id = p->id;
    v.pose = p->pose;
    v.velocity = p->velocity;
    v.heading_known = p->heading_known;
    v.activity = p->activity;
    v.keep_out_radius_m = keep_out_radius(*p);
    return v;
  }

  std::vector<actions::PersonKeepOut> keep_outs() const override {
    std::vector<actions::PersonKeepOut> out;
    for (const auto& p : world_.people())
      if (p.active) out.push_back({p.id, p.pose.position(), keep_out_radius(p)});
    return out;
  }

  std::optional<Pose2D> waypoint(const std::string& id) const override {
    if (id == kGotoWaypoint && spec_.goto_goal) return *spec_.goto_goal;
    const auto w = world_.waypoint(id);
    if (!w) return std::nullopt;
    return Pose2D{w->x, w->y, 0.0};
  }

  double waypoint_radius(const std::string& id) const override {
    const auto w = world_.waypoint(id);
    return w ? w->radius_m : 0.5;
  }

  Pose2D robot_pose() const override { return world_.robot().pose; }
  double robot_radius() const override { return world_.robot().radius_m; }
  const costmap::Costmap2D& costmap() const override { return costmap_->master(); }
  std::uint64_t costmap_version() const override { return costmap_version_; }
  navigation::Navigator& navigator() override { return navigator_; }
  const navigation::NavCommand& last_nav_command() const override { return last_nav_; }

  bool reachable(const Pose2D& goal) override {
    return reach_planner_->plan(costmap_->master(), world_.robot().pose, goal).ok;
  }

  int push_profile(const std::string& person, const std::string& profile) override {
    const int token = next_token_++;
    overrides_[person].push_back({token, profile});
    return token;
  }
  void pop_profile(const std::string& person, int token) override {
    auto it = overrides_.find(person);
    if (it == overrides_.end()) return;
    auto& stack = it->second;
    for (auto s = stack.begin(); s != stack.end(); ++s) {
      if (s->first == token) {
        stack.erase(s);
        break;
      }
    }
    if (stack.empty()) overrides_.erase(it);
  }
  std::string effective_profile(const std::string& person) const override {
    const auto it = overrides_.find(person);
    if (it != overrides_.end() && !it->second.empty()) return it->second.back().second;
    const auto* p = world_.person(person);
    return p ? p->activity : std::string();
  }

  // ---------------------------------------------------------------- accessors
  const MissionSpec& spec() const { return spec_; }
  const simulation::World& world() const { return world_; }
  const costmap::LayeredCostmap& layered() const { return *costmap_; }
  /// Drawn on request (pictures only; Ψ evaluates the rules at the robot centre every tick).
  const costmap::LayeredCostmap& ruler() const {
    update_ruler();
    return *ruler_;
  }
  const navigation::Path& path() const { return navigator_.path(); }
  bool finished() const { return finished_; }

 private:
  static MissionSpec prepare(MissionSpec spec) {
    // Non-finite numbers would stall time limits or poison poses and metrics: refused here, like
    // the world refuses a non-finite person pose.
    if (const std::string why = validate(spec); !why.empty()) throw std::invalid_argument(why);
    // Walkers keep the robot's body out of the disc the run measures as intimate, unless the
    // scenario says otherwise.
    if (!spec.world.social_force.keep_robot_out_given) {
      spec.world.social_force.keep_robot_out_m = spec.metrics.intimate_radius;
    }
    if (spec.goto_goal) {
      // The goal pose is reached through the same move action as a named waypoint.
      spec.bindings[kGotoWaypoint] = Binding{EntityKind::kWaypoint, kGotoWaypoint};
    }
    if (spec.condition == Condition::kDefault) {
      // "ROS2 Navigation": people are plain obstacles (no filter, no social layer).
      for (auto& l : spec.costmap.layers) {
        const std::string t = l.type();
        if (t == "people_filter" || t == "social") l.enabled = false;
      }
    }
    return spec;
  }

  void check_binding(const std::string& object, const Binding& b) const {
    switch (b.kind) {
      case EntityKind::kPerson:
        if (!world_.person(b.entity)) {
          throw std::invalid_argument("binding '" + object + "': no person '" + b.entity + "'");
        }
        break;
      case EntityKind::kWaypoint:
        if (b.entity != kGotoWaypoint && !world_.waypoint(b.entity)) {
          throw std::invalid_argument("binding '" + object + "': no waypoint '" + b.entity + "'");
        }
        break;
      case EntityKind::kRobot:
        break;
    }
  }

  void build_costmaps() {
    costmap_ = proxemics::build_costmap(spec_.costmap, spec_.static_map, spec_.profiles);
    nav_social_ = costmap_->find_as<proxemics::SocialLayer>();
    const auto& m = spec_.static_map;
    ruler_ = std::make_unique<costmap::LayeredCostmap>(
        costmap::Costmap2D(m.size_x(), m.size_y(), m.resolution(), m.origin_x(), m.origin_y()));
    ruler_social_ = static_cast<proxemics::SocialLayer*>(&ruler_->add_layer(
        std::make_unique<proxemics::SocialLayer>("ruler", social_params(spec_.costmap),
                                                 spec_.profiles)));
    // The ruler sees the walls the navigation layer sees (used under line_of_sight only).
    ruler_social_->set_occluders(nav_social_ ? nav_social_->occluders()
                                             : std::make_shared<const costmap::Costmap2D>(m));
  }

  /// People as the navigation costmap sees them under the mission's condition.
  std::vector<costmap::TrackedPerson> tracked_people(bool for_ruler) const {
    std::vector<costmap::TrackedPerson> out;
    for (const auto& p : world_.people()) {
      if (!p.active) continue;
      costmap::TrackedPerson t;
      t.id = p.id;
      t.pose = p.pose;
      t.heading_known = p.heading_known;
      t.velocity = p.velocity;
      t.radius = p.radius_m;
      t.activity = (!for_ruler && spec_.condition == Condition::kConcentric)
                       ? std::string("concentric")
                       : effective_profile(p.id);
      if (for_ruler) {
        if (const auto it = spec_.ruler_profiles.find(spec_.condition); it != spec_.ruler_profiles.end())
          t.activity = it->second;
      }
      out.push_back(std::move(t));
    }
    return out;
  }

  void update_costmap(double now) {
    input_.time_s = now;
    input_.robot = world_.robot().pose;
    input_.scans.clear();
    input_.scans.push_back(world_.scan());
    input_.people = tracked_people(false);
    costmap_->update(input_);
    ++costmap_version_;
  }

  void update_ruler() const {
    ruler_input_.time_s = clock_.time_s();
    ruler_input_.robot = world_.robot().pose;
    ruler_input_.people = tracked_people(true);
    ruler_->update(ruler_input_);
  }

  void record_sample(double now) {
    metrics::Sample s;
    s.time_s = now;
    s.robot = world_.robot().pose;
    s.robot_radius = world_.robot().radius_m;
    s.velocity = world_.robot().velocity;
    for (const auto& p : world_.people()) {
      if (p.active) s.people.push_back({p.id, p.pose, p.radius_m});
    }
    // Reference-style Ψ: the proposed-profile social cost at the robot centre, exactly (no grid
    // rounding), for the people as they are at this tick.
    s.ruler_cost = proxemics::social_cost_at(s.robot.x, s.robot.y, tracked_people(true),
                                             ruler_social_->catalog(), ruler_social_->params(),
                                             ruler_social_->occluders().get());
    s.master_cost = costmap_->master().cost_at(s.robot.x, s.robot.y).value_or(0);
    s.collision = world_.robot().in_contact;
    if (s.collision && !world_.collisions().empty()) {
      const auto& c = world_.collisions().back();
      s.collision_with = c.kind == simulation::CollisionKind::kPerson ? c.what : "wall";
    }
    recorder_.add(std::move(s));
    apply_pending_marks();
  }

  /// An action that starts or ends in this tick's events owns the tick intervals after this
  /// tick's sample (the robot moves after it) up to the sample of the tick it ends in, so its
  /// segment's start_time and end_time are the action's own and consecutive actions' segments
  /// add up to the run. Events are drained before the tick's sample; the marks wait for it.
  void apply_pending_marks() {
    for (auto& m : pending_marks_) {
      if (m) recorder_.mark(std::move(*m));
      else recorder_.end_segment();
    }
    pending_marks_.clear();
  }

  // ---------------------------------------------------------------- events
  void fire_events(double now) {
    for (std::size_t i = 0; i < spec_.events.size(); ++i) {
      if (fired_[i] || due_at_[i] < 0 || due_at_[i] > now + 1e-9) continue;
      fired_[i] = true;
      apply_event(spec_.events[i], now);
    }
  }

  /// Each event that never fired, with why, so a trigger that never came (an action the plan
  /// did not run) or came too late (the mission ended first) is on record, not silently dropped.
  void log_unfired_events(double now) {
    for (std::size_t i = 0; i < spec_.events.size(); ++i) {
      if (fired_[i]) continue;
      const Trigger& t = spec_.events[i].trigger;
      std::string why;
      if (due_at_[i] >= 0) {
        why = "due at " + fmt("%g", due_at_[i]) + " s, after the mission ended at " + fmt("%g", now) + " s";
      } else {
        why = std::string("no ") + (t.kind == Trigger::Kind::kActionStart ? "start" : "end") + " of " + t.action +
              " in this run";
      }
      log(now, "mission", "event_not_fired", "", 0.0, spec_.events[i].description() + ": " + why);
    }
  }

  void arm_action_triggers(const std::string& action, bool is_start, double now) {
    for (std::size_t i = 0; i < spec_.events.size(); ++i) {
      const Trigger& t = spec_.events[i].trigger;
      if (fired_[i] || due_at_[i] >= 0) continue;
      const bool match = (is_start && t.kind == Trigger::Kind::kActionStart) ||
                         (!is_start && t.kind == Trigger::Kind::kActionEnd);
      if (match && t.action == action) due_at_[i] = now + t.delay_s;
    }
  }

  void apply_event(const MissionEvent& e, double now) {
    bool ok = true;
    std::string detail;
    switch (e.kind) {
      case MissionEvent::Kind::kSetActivity: ok = world_.set_activity(e.person, e.activity); break;
      case MissionEvent::Kind::kStartRoute: ok = world_.start_route(e.person, e.route, e.speed_mps);
        break;
      case MissionEvent::Kind::kSetBehaviour: ok = world_.set_behaviour(e.person, e.behaviour);
        break;
      case MissionEvent::Kind::kSetPose: ok = world_.set_person_pose(e.person, e.pose); break;
      case MissionEvent::Kind::kSetActive: ok = world_.set_person_active(e.person, e.active); break;
      case MissionEvent::Kind::kSetProfileParam: {
        for (auto* layer : {nav_social_, ruler_social_}) {
          if (!layer) continue;
          const auto r = layer->catalog().set_parameter(e.profile, e.param, e.value);
          if (!r.ok) {
            ok = false;
            detail = r.reason;
          }
        }
        break;
      }
      case MissionEvent::Kind::kNewGoal: {
        // The goal is read as the loader checked it: any PDDL goal (case-insensitive keywords,
        // and/or/not/quantifiers), grounded on the mission's problem. Only a bare literal or
        // "(not " was understood here, so "(NOT ...)" or "(and ...)" loaded, failed and was
        // dropped while the mission went on to report success.
        if (!spec_.domain || !spec_.problem) {
          ok = false;
          detail = "the mission has no PDDL task";
          break;
        }
        try {
          std::vector<pddl::TypedVar> vars;
          const pddl::Formula f = pddl::parse_goal(*spec_.domain, *spec_.problem, e.goal, vars, "new_goal");
          auto goal = execution::ground_condition(*spec_.domain, *spec_.problem, f, vars,
                                                  std::vector<int>(vars.size(), -1));
          kb_.set_goal(execution::Condition::all({kb_.goal(), std::move(goal)}));
        } catch (const std::exception& ex) {
          ok = false;
          detail = ex.what();
          break;
        }
        executor_->replan(now, "new goal " + e.goal);
        break;
      }
      case MissionEvent::Kind::kAddWall: ok = world_.add_wall(e.wall); break;
    }
    log(now, "mission", ok ? "event" : "event_failed", "", 0.0,
        e.description() + (detail.empty() ? "" : ": " + detail));
  }

  void drain_executor_events() {
    for (auto& e : executor_->events()) {
      const std::string label = step_label_of(e);
      const std::string action = e.has_step() ? "(" + label + ")" : "";
      log(e.time_s, "executor", execution::to_string(e.kind), action, e.progress, e.text);
      switch (e.kind) {
        case EventKind::ActionStarted: {
          ActionRecord r;
          r.label = label;
          r.plan_index = e.plan_index;
          r.start_s = e.time_s;
          r.end_s = e.time_s;
          r.outcome = "running";
          r.robot_start = r.robot_end = world_.robot().pose;
          for (const auto& a : e.args) {
            if (auto p = bound(a, EntityKind::kPerson)) {
              r.person = *p;
              r.profile = effective_profile(*p);
              break;
            }
          }
          running_[e.step_id + 1000003u * static_cast<std::size_t>(e.plan_index)] =
              actions_.size();
          actions_.push_back(std::move(r));
          pending_marks_.emplace_back(label);
          arm_action_triggers(e.action, true, e.time_s);
          break;
        }
        case EventKind::ActionSucceeded:
        case EventKind::ActionFailed:
        case EventKind::ActionCancelled: {
          const auto key = e.step_id + 1000003u * static_cast<std::size_t>(e.plan_index);
          auto it = running_.find(key);
          if (it == running_.end() && e.kind == EventKind::ActionFailed) {
            // Failed before it started (at-start timeout, arguments not bound, person lost):
            // still one record, of zero duration.
            ActionRecord r;
            r.label = label;
            r.plan_index = e.plan_index;
            r.start_s = r.end_s = e.time_s;
            r.robot_start = r.robot_end = world_.robot().pose;
            it = running_.emplace(key, actions_.size()).first;
            actions_.push_back(std::move(r));
            pending_marks_.emplace_back(label);
          }
          if (it != running_.end()) {
            ActionRecord& r = actions_[it->second];
            r.end_s = e.time_s;
            r.robot_end = world_.robot().pose;
            r.outcome = e.kind == EventKind::ActionSucceeded ? "succeeded"
                        : e.kind == EventKind::ActionFailed  ? "failed"
                                                             : "cancelled";
            r.reason = e.text;
            running_.erase(it);
            pending_marks_.emplace_back(std::nullopt);
          }
          arm_action_triggers(e.action, false, e.time_s);  // "end" = any outcome
          break;
        }
        case EventKind::PlanStarted:
          if (e.plan_index > 0) {
            // Written as the first plan is (TimedPlan::to_string: times to the microsecond where
            // needed), so every plan in plan.txt validates ("[0.333]" for 0.3333333 s did not).
            execution::TimedPlan replanned;
            for (const auto& st : executor_->steps()) replanned.steps.push_back(st.step);
            plans_.push_back(";;;; Solution Found\n" + replanned.to_string());
          }
          break;
        default:
          break;
      }
    }
  }

  /// The radius of a person's keep-out disc, which the robot's centre never enters [m]: the
  /// bodies apart (body + robot radius), and, unless people are plain obstacles (default), what
  /// the social layer forbids (r_i + robot radius for its lethal intimate zone; nothing more for
  /// the reference's passable 252, whose robot may put its body inside r_i).
  double keep_out_radius(const simulation::PersonState& p) const {
    return std::max(p.radius_m + world_.robot().radius_m, social_keep_out_);
  }

  /// What the first enabled social layer forbids the robot's centre (forbidden_centre_radius,
  /// with the robot's own radius: its body stays out of r_i). Under `default` the social layers
  /// are disabled (prepare); a mission may disable or leave out its own: then 0, the bodies
  /// only (until session 24 a disabled or absent layer's r_i, or the defaults' 0.45 m, still
  /// held the robot off).
  static double social_keep_out(const MissionSpec& spec) {
    for (const auto& l : spec.costmap.layers) {
      const auto* sp = std::get_if<proxemics::SocialLayer::Params>(&l.params);
      if (!sp || !l.enabled) continue;
      auto social = *sp;
      social.robot_radius = spec.world.robot.radius_m;
      return proxemics::forbidden_centre_radius(social);
    }
    return 0.0;
  }

  /// The motion guard (collision monitor) on the command: walls from the static map, people as
  /// keep-out discs (keep_out_radius). Logs each change of what it does.
  geometry::Twist2D guard(double now, const geometry::Twist2D& cmd) {
    last_keep_out_.swap(keep_out_);
    keep_out_.clear();
    keep_out_velocity_.clear();
    for (const auto& p : world_.people()) {
      if (!p.active) continue;
      keep_out_.push_back({p.id, p.pose.position(), keep_out_radius(p)});
      keep_out_velocity_.push_back(p.velocity);
    }
    auto g = guard_.filter(world_.robot().pose, cmd, &spec_.static_map, keep_out_);
    if (g.action == navigation::GuardAction::kPass && g.twist.v != 0.0) {
      // The robot follows a command only as fast as its acceleration limits allow, so its arc
      // differs from the command's while it speeds up or turns. Check what it really drives this
      // tick and, from there, the ticks of braking to a stop after it: the command passes only
      // when stopping next tick still keeps the body out. A person who came closer since the
      // last tick gets the braking margin on top. A walking person is checked both where she
      // is and where her velocity takes her by the end of each of those ticks: walking past the
      // robot, she comes closer to where it will stop even while she moves away from where it
      // is now.
      const geometry::Vec2 at = world_.robot().pose.position();
      const std::size_t n_people = keep_out_.size();
      braking_keep_out_ = keep_out_;
      for (auto& k : braking_keep_out_) {
        const auto prev = std::find_if(last_keep_out_.begin(), last_keep_out_.end(),
                                       [&](const navigation::KeepOut& o) { return o.id == k.id; });
        if (prev != last_keep_out_.end() && (at - k.centre).norm() < (at - prev->centre).norm())
          k.radius += guard_.params().braking_margin_m;
      }
      braking_keep_out_.reserve(2 * n_people);
      for (std::size_t j = 0; j < n_people; ++j) braking_keep_out_.push_back(braking_keep_out_[j]);
      const double dt = clock_.dt_s();
      geometry::Pose2D p = world_.robot().pose;
      geometry::Twist2D current = world_.robot().velocity;
      geometry::Twist2D want = g.twist;
      for (int i = 0; i < kMaxBrakingTicks; ++i) {
        const geometry::Twist2D reach = simulation::limit_command(want, current, spec_.world.robot, dt);
        if (reach.v == 0.0) break;
        for (std::size_t j = 0; j < n_people; ++j)  // the second copy: where she will be
          braking_keep_out_[n_people + j].centre = keep_out_[j].centre + keep_out_velocity_[j] * ((i + 1) * dt);
        std::string why = guard_.arc_conflict(p, reach, dt, &spec_.static_map, braking_keep_out_);
        if (!why.empty()) {
          g.twist.v = 0.0;
          g.action = navigation::GuardAction::kStop;
          g.why = std::move(why) + (i == 0 ? " this tick" : " while braking after this tick");
          break;
        }
        p = simulation::integrate_arc(p, reach, dt);
        current = reach;
        want = {0.0, g.twist.w};
      }
    }
    if (g.action != last_guard_) {
      static constexpr const char* kKinds[] = {"guard_clear", "guard_stop", "guard_evade"};
      log(now, "navigation", kKinds[static_cast<int>(g.action)], "", 0.0,
          g.action == navigation::GuardAction::kPass ? std::string("commands pass again") : g.why);
      last_guard_ = g.action;
    }
    return g.twist;
  }

  /// Zero commands until the robot stands still (acceleration-limited; at most 1 s, recorded).
  void brake() {
    for (int i = 0; i < static_cast<int>(clock_.rate_hz()); ++i) {
      const auto& v = world_.robot().velocity;
      if (v.v == 0.0 && v.w == 0.0) break;
      world_.step(clock_.dt_s(), {});
      clock_.tick();
      record_sample(clock_.time_s());
    }
  }

  void log(double t, std::string source, std::string kind, std::string action, double progress,
           std::string text) {
    events_.push_back({t, std::move(source), std::move(kind), std::move(action), progress,
                       std::move(text)});
  }

  void finish(bool success, std::string reason) {
    finished_ = true;
    success_ = success;
    reason_ = std::move(reason);
    navigator_.cancel();
    apply_pending_marks();
    for (auto& [key, idx] : running_) {
      actions_[idx].outcome = "cancelled";
      actions_[idx].end_s = clock_.time_s();
    }
    if (!running_.empty()) recorder_.end_segment();  // the braking samples are no action's
    running_.clear();
  }

  std::unique_ptr<common::HelperThread> helper_;  // first: outlives the planners using it
  MissionSpec spec_;
  simulation::World world_;
  simulation::Clock clock_;
  std::unique_ptr<costmap::LayeredCostmap> costmap_;
  std::unique_ptr<costmap::LayeredCostmap> ruler_;  // mutable content: drawn lazily
  proxemics::SocialLayer* nav_social_ = nullptr;
  proxemics::SocialLayer* ruler_social_ = nullptr;
  costmap::UpdateInput input_;
  mutable costmap::UpdateInput ruler_input_;
  std::uint64_t costmap_version_ = 0;
  navigation::Navigator navigator_;
  navigation::NavCommand last_nav_;
  navigation::MotionGuard guard_{guard_params(spec_)};
  static constexpr int kMaxBrakingTicks = 40;  // the chain checked per command (2 s at 20 Hz)
  const double social_keep_out_ = social_keep_out(spec_);  ///< see keep_out_radius
  std::vector<navigation::KeepOut> keep_out_, last_keep_out_, braking_keep_out_;
  std::vector<geometry::Vec2> keep_out_velocity_;  ///< each keep-out's person's velocity [m/s]
  navigation::GuardAction last_guard_ = navigation::GuardAction::kPass;
  int recoveries_logged_ = 0;  ///< navigator recoveries already written to the event log
  std::unique_ptr<navigation::GlobalPlanner> reach_planner_;
  execution::ExecutorRegistry registry_;
  execution::KnowledgeBase kb_;
  execution::Replanner replanner_;
  std::unique_ptr<execution::PlanExecutor> executor_;
  metrics::Recorder recorder_;
  /// Segment marks of this tick's events (a label opens, nullopt closes), applied after its sample.
  std::vector<std::optional<std::string>> pending_marks_;

  std::map<std::string, std::vector<std::pair<int, std::string>>> overrides_;
  int next_token_ = 0;
  std::vector<bool> fired_;
  std::vector<double> due_at_;  ///< [s] when an event fires; < 0 while its trigger is unarmed
  std::map<std::size_t, std::size_t> running_;  ///< executor step key -> index in actions_

  std::vector<std::string> plans_;
  std::vector<ActionRecord> actions_;
  std::vector<LogEvent> events_;
  bool started_ = false;
  bool finished_ = false;
  bool success_ = false;
  bool started_plan_ = false;           ///< a first plan was found and started
  bool unrunnable_first_plan_ = false;  ///< the first plan cannot run with the bindings
  bool cancelled_ = false;
  bool timed_out_ = false;
  bool cancel_requested_ = false;
  std::string cancel_reason_;
  std::string reason_;
};

MissionRunner::MissionRunner(MissionSpec spec, std::uint64_t seed, RunOptions options)
    : impl_(std::make_unique<Impl>(std::move(spec), seed, options)) {}
MissionRunner::~MissionRunner() = default;

bool MissionRunner::start() { return impl_->start(); }
bool MissionRunner::step() { return impl_->step(); }
void MissionRunner::cancel(const std::string& why) { impl_->cancel(why); }
bool MissionRunner::finished() const { return impl_->finished(); }

MissionResult MissionRunner::run(const std::atomic<bool>* stop,
                                 const std::function<void(const MissionRunner&)>& on_tick) {
  if (start()) {
    while (true) {
      if (stop && stop->load()) cancel("cancelled by the user (SIGINT)");
      if (!step()) break;
      if (on_tick) on_tick(*this);
    }
  }
  if (on_tick) on_tick(*this);
  return result();
}

MissionResult MissionRunner::result() const { return impl_->result(); }
std::string MissionRunner::status_line() const { return impl_->status_line(); }
std::vector<std::string> MissionRunner::plan_steps() const { return impl_->plan_steps(); }
std::optional<std::string> MissionRunner::bound_person(const std::string& object) const {
  return impl_->bound(object, EntityKind::kPerson);
}
const MissionSpec& MissionRunner::spec() const { return impl_->spec(); }
const simulation::World& MissionRunner::world() const { return impl_->world(); }
const costmap::LayeredCostmap& MissionRunner::costmap() const { return impl_->layered(); }
const costmap::LayeredCostmap& MissionRunner::ruler() const { return impl_->ruler(); }
std::string MissionRunner::effective_profile(const std::string& person) const {
  return impl_->effective_profile(person);
}
const navigation::Path& MissionRunner::current_path() const { return impl_->path(); }

}  // namespace proxnav::mission
