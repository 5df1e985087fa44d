#include "proxnav/actions/social_actions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "proxnav/actions/heading_filter.hpp"
#include "proxnav/costmap/cost_values.hpp"
#include "proxnav/execution/executor_registry.hpp"

namespace proxnav::actions {

using execution::ActionFeedback;
using execution::PlanStep;
using execution::StartResult;
using geometry::Pose2D;
using navigation::NavStatus;

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// What the first argument bound to an entity of `kind` is bound to.
std::optional<std::string> find_arg(const ActionContext& ctx, const PlanStep& step, EntityKind kind) {
  for (const auto& a : step.args) {
    if (auto e = ctx.bound(a, kind)) return e;
  }
  return std::nullopt;
}

/// The destination of a move, return_home or escort step: its last argument, unless that is the
/// step's robot argument (the first bound to the robot) or its person argument (the first bound
/// to a person); then the step names none. `object` is that argument, `waypoint` what it is bound
/// to (nullopt when it is bound to no waypoint: the step cannot run).
struct DestinationArg {
  std::optional<std::string> object;
  std::optional<std::string> waypoint;
};
DestinationArg destination_arg(const ActionContext& ctx, const PlanStep& step) {
  DestinationArg d;
  if (step.args.empty()) return d;
  auto first_bound = [&](EntityKind kind) -> std::size_t {
    for (std::size_t i = 0; i < step.args.size(); ++i)
      if (ctx.bound(step.args[i], kind)) return i;
    return step.args.size();
  };
  const std::size_t last = step.args.size() - 1;
  if (first_bound(EntityKind::kRobot) == last || first_bound(EntityKind::kPerson) == last) return d;
  d.object = step.args[last];
  d.waypoint = ctx.bound(step.args[last], EntityKind::kWaypoint);
  return d;
}

bool is_return_home(const std::string& action) {
  const std::string a = execution::registry_name(action);
  return a == "return_home" || a == "return-home";
}

/// "navigation failed: no_path (start blocked)" from the navigator's last command.
std::string nav_failure(const ActionContext& ctx, const std::string& what) {
  const auto& last = ctx.last_nav_command();
  std::string s = what + ": " + std::string(navigation::to_string(last.reason));
  if (!last.text.empty()) s += " (" + last.text + ")";
  return s;
}

/// Shared parts of the person-centred actions: binding, profile override, timeout, navigation.
class PersonAction : public execution::ActionExecutor {
 public:
  PersonAction(ActionContext& ctx, std::string profile, double timeout_s)
      : ctx_(ctx), profile_(std::move(profile)), timeout_s_(timeout_s) {}
  ~PersonAction() override { release(); }

  StartResult start(const PlanStep& step, double now_s) override {
    const auto person = find_arg(ctx_, step, EntityKind::kPerson);
    if (!person) return StartResult::failure(unbindable(ctx_, step));
    person_ = *person;
    if (!ctx_.person(person_)) return StartResult::failure("person lost: " + person_);
    start_s_ = now_s;
    token_ = ctx_.push_profile(person_, profile_);
    costmap_version_at_start_ = ctx_.costmap_version();
    return on_start(step, now_s);
  }

  ActionFeedback tick(double now_s) override {
    const auto p = ctx_.person(person_);
    if (!p) return end(ActionFeedback::failed("person lost: " + person_));
    if (timeout_s_ > 0 && now_s - start_s_ >= timeout_s_ - 1e-9) {  // at the limit, not a tick after
      return end(ActionFeedback::failed("timeout after " + fmt("%.1f s", timeout_s_)));
    }
    // The social layer must have drawn the new profile before goals are chosen on it.
    if (ctx_.costmap_version() <= costmap_version_at_start_) {
      return ActionFeedback::running(0.0, "waiting for the social layer (" + profile_ + ")");
    }
    return end(on_tick(*p, now_s));
  }

  void cancel(double /*now_s*/) override {
    ctx_.navigator().cancel();
    release();
  }

 protected:
  virtual StartResult on_start(const PlanStep&, double) { return StartResult::success(); }
  virtual ActionFeedback on_tick(const PersonView& p, double now_s) = 0;

  ActionFeedback end(ActionFeedback fb) {
    if (fb.status != execution::ActionStatus::Running) {
      ctx_.navigator().cancel();
      release();
    }
    return fb;
  }
  void release() {
    if (token_ >= 0) ctx_.pop_profile(person_, token_);
    token_ = -1;
  }

  ActionContext& ctx_;
  std::string profile_;
  double timeout_s_;
  std::string person_;
  double start_s_ = 0.0;
  int token_ = -1;
  std::uint64_t costmap_version_at_start_ = 0;
};

class ApproachAction final : public PersonAction {
 public:
  ApproachAction(ActionContext& ctx, const ApproachActionParams& p)
      : PersonAction(ctx, p.profile, p.timeout_s), p_(p) {}

 private:
  ActionFeedback on_tick(const PersonView& person, double /*now_s*/) override {
    const bool moved = !have_goal_ || geometry::distance(person.pose, selected_for_) >
                                          p_.reselect_distance_m ||
                       std::abs(geometry::angle_diff(person.pose.yaw, selected_for_.yaw)) >
                           p_.reselect_turn_rad;
    // Something appeared on the chosen goal (another person, a new wall): choose again on the
    // new costmap rather than letting navigation fail on a blocked goal.
    std::string blocked;
    if (have_goal_ && !moved && ctx_.costmap_version() != checked_version_) {
      checked_version_ = ctx_.costmap_version();
      const auto c = ctx_.costmap().cost_at(goal_.pose.x, goal_.pose.y);
      if (c && *c >= costmap::kInscribedInflatedObstacle) {
        blocked = "goal " + goal_.label + " blocked (cost " + std::to_string(*c) + ")";
      }
    }
    // Someone came to stand by it (a bystander, or the person herself by less than the reselect
    // distance): under 252 the map shows no body, and the guard would hold the robot short.
    const std::vector<PersonKeepOut> keep_outs = ctx_.keep_outs();
    if (have_goal_ && !moved && blocked.empty()) {
      for (const PersonKeepOut& k : keep_outs) {
        if (inside(KeepOutDisc{k.centre, k.radius_m}, goal_.pose.position())) {
          blocked = "goal " + goal_.label + " inside " + k.id + "'s keep-out";
          break;
        }
      }
    }
    if (moved || !blocked.empty()) {
      // A goal inside the person's keep-out is one the motion guard never lets the robot reach.
      // So is one on a bystander (under 252 nothing on the map marks her body).
      SelectorParams selector = p_.selector;
      selector.keep_out_radius = std::max(selector.keep_out_radius, person.keep_out_radius_m);
      for (const PersonKeepOut& k : keep_outs)
        if (k.id != person.id) selector.other_keep_outs.push_back({k.centre, k.radius_m});
      const Selection s = select_approach_goal(ctx_.costmap(), person.pose, selector,
                                               [this](const Pose2D& g) { return ctx_.reachable(g); });
      if (!s.ok()) {
        return ActionFeedback::failed(blocked.empty() ? s.explain() : blocked + "; " + s.explain());
      }
      checked_version_ = ctx_.costmap_version();
      goal_ = s.best();
      // Drive to the centre of the cell that was evaluated (the costmap is discrete: a point at
      // the edge of the intimate ring may share a cell with ring cells), facing the person. With
      // a tolerance under half a cell the robot stops inside that cell. A centre inside the
      // person's keep-out (a passable intimate zone draws no ring to keep it out) is one the
      // guard would stop the robot short of: the point itself is the goal then.
      const auto& map = ctx_.costmap();
      if (const auto cell = map.world_to_map(goal_.pose.x, goal_.pose.y)) {
        const auto c = map.map_to_world(cell->x, cell->y);
        const bool centre_kept_out =
            inside({person.pose.position(), selector.keep_out_radius}, c) ||
            std::any_of(selector.other_keep_outs.begin(), selector.other_keep_outs.end(),
                        [&](const KeepOutDisc& k) { return inside(k, c); });
        if (!centre_kept_out) {
          goal_.pose.x = c.x();
          goal_.pose.y = c.y();
        }
        goal_.pose.yaw = std::atan2(person.pose.y - goal_.pose.y, person.pose.x - goal_.pose.x);
      }
      selected_for_ = person.pose;
      if (!have_goal_) start_distance_ = geometry::distance(ctx_.robot_pose(), goal_.pose);
      ctx_.navigator().set_goal(goal_.pose, p_.tolerance);
      have_goal_ = true;
      return ActionFeedback::running(0.0, (blocked.empty() ? "" : blocked + ", new ") + "goal " +
                                              goal_.label);
    }
    const NavStatus st = ctx_.navigator().status();
    if (st == NavStatus::kSucceeded) {
      const double d = geometry::distance(ctx_.robot_pose(), person.pose);
      return ActionFeedback::succeeded("reached " + goal_.label + ", " + fmt("%.2f m", d) +
                                       " from " + person_);
    }
    if (st == NavStatus::kFailed || st == NavStatus::kCanceled) {
      return ActionFeedback::failed(nav_failure(ctx_, "navigation failed"));
    }
    const double left = geometry::distance(ctx_.robot_pose(), goal_.pose);
    const double progress = start_distance_ > 1e-6 ? 1.0 - left / start_distance_ : 0.0;
    return ActionFeedback::running(std::clamp(progress, 0.0, 0.99),
                                   "approaching " + person_ + " (" + fmt("%.2f m left)", left));
  }
  ApproachActionParams p_;
  Candidate goal_;
  Pose2D selected_for_;
  std::uint64_t checked_version_ = 0;  ///< costmap version the goal's cell was last checked on
  bool have_goal_ = false;
  double start_distance_ = 0.0;
};

/// Escort and follow: keep a moving goal relative to the walking person.
class AccompanyAction : public PersonAction {
 public:
  AccompanyAction(ActionContext& ctx, std::string profile, double timeout_s, double period_s,
                  navigation::GoalTolerance tol, double stop_time_s, double still_speed,
                  double heading_filter_s)
      : PersonAction(ctx, std::move(profile), timeout_s),
        period_s_(period_s), tol_(tol), stop_time_s_(stop_time_s), still_speed_(still_speed),
        heading_(heading_filter_s) {}

 protected:
  virtual Selection select(const PersonView& p) = 0;
  /// Done for an action-specific reason (destination reached, duration), or nullopt.
  virtual std::optional<std::string> done(const PersonView& p, double now_s) = 0;
  /// Why the action cannot succeed any more (the person makes no progress), or nullopt.
  virtual std::optional<std::string> hopeless(const PersonView&, double) { return std::nullopt; }

  ActionFeedback on_tick(const PersonView& seen, double now_s) override {
    const double speed = seen.velocity.norm();
    if (speed > still_speed_) {
      walked_ = true;
      still_since_ = now_s;
    }
    // Goals are placed by the filtered heading (fed every tick, so its lag does not depend on
    // the reselection period); everything else uses the person as seen.
    PersonView p = seen;
    p.pose.yaw = heading_.update(now_s, seen.pose.yaw);
    if (auto why = done(p, now_s)) return ActionFeedback::succeeded(*why);
    if (auto why = hopeless(p, now_s)) return ActionFeedback::failed(*why);
    if (first_tick_) {  // the grace for "no free candidate" also runs from the start
      first_tick_ = false;
      last_ok_s_ = now_s;
    }
    if (!have_goal_ || now_s - last_select_s_ >= period_s_ - 1e-9) {
      last_select_s_ = now_s;
      const Selection s = select(p);
      if (s.ok()) {
        goal_ = s.best();
        have_goal_ = true;
        last_ok_s_ = now_s;
        auto& nav = ctx_.navigator();
        if (nav.status() == NavStatus::kRunning) {
          nav.update_goal(goal_.pose);
        } else {
          nav.set_goal(goal_.pose, tol_);
        }
      } else if (now_s - last_ok_s_ > kNoCandidateGrace) {
        return ActionFeedback::failed(s.explain());
      }
    }
    if (!have_goal_) {  // e.g. the person's back to a wall: she will walk, wait for a place
      return ActionFeedback::running(0.0, "waiting for a free place by " + person_);
    }
    if (ctx_.navigator().status() == NavStatus::kFailed && have_goal_) {
      // Goals move with the person: one failed goal is retried at the next selection; only a
      // failure that persists for the grace period ends the action.
      if (nav_failed_since_ < 0) nav_failed_since_ = now_s;
      if (now_s - nav_failed_since_ > kNoCandidateGrace) {
        return ActionFeedback::failed(
            nav_failure(ctx_, "navigation failed while keeping up with " + person_));
      }
    } else {
      nav_failed_since_ = -1;
    }
    const double d = geometry::distance(ctx_.robot_pose(), p.pose);
    return ActionFeedback::running(progress(p, now_s), goal_.label + ", " + fmt("%.2f m", d) +
                                                           " from " + person_);
  }

  virtual double progress(const PersonView&, double) const { return 0.0; }
  bool stood_still(double now_s) const {
    return walked_ && now_s - still_since_ >= stop_time_s_;
  }

  static constexpr double kNoCandidateGrace = 5.0;  ///< [s]
  double period_s_;
  navigation::GoalTolerance tol_;
  double stop_time_s_;
  double still_speed_;
  Candidate goal_;
  bool have_goal_ = false;
  double last_select_s_ = -1e9;
  double last_ok_s_ = 0.0;
  bool first_tick_ = true;
  double nav_failed_since_ = -1.0;
  HeadingFilter heading_;
  bool walked_ = false;
  double still_since_ = 0.0;
};

class EscortAction final : public AccompanyAction {
 public:
  EscortAction(ActionContext& ctx, const EscortActionParams& p)
      : AccompanyAction(ctx, p.profile, p.timeout_s, p.reselect_period_s, p.tolerance,
                        p.stop_time_s, p.still_speed_mps, p.heading_filter_s),
        p_(p) {}

 private:
  StartResult on_start(const PlanStep& step, double) override {
    const DestinationArg d = destination_arg(ctx_, step);
    if (d.object && !d.waypoint) return StartResult::failure(unbindable(ctx_, step));
    destination_ = d.waypoint;
    if (destination_ && !ctx_.waypoint(*destination_)) {
      return StartResult::failure("unknown waypoint '" + *destination_ + "'");
    }
    return StartResult::success();
  }
  Selection select(const PersonView& p) override {
    return select_escort_goal(ctx_.costmap(), p.pose, p_.selector,
                              [this](const Pose2D& g) { return ctx_.reachable(g); });
  }
  std::optional<std::string> done(const PersonView& p, double now_s) override {
    if (destination_) {
      const double d = distance_left(p);
      if (d <= ctx_.waypoint_radius(*destination_)) {
        return person_ + " reached " + *destination_;
      }
      if (start_distance_ < 0) start_distance_ = d;
      return std::nullopt;
    }
    if (stood_still(now_s)) return person_ + " stopped";  // also at her route's end, as for follow
    return std::nullopt;
  }
  std::optional<std::string> hopeless(const PersonView& p, double now_s) override {
    if (!destination_ || p_.stall_s <= 0) return std::nullopt;
    const double d = distance_left(p);
    if (nearest_ < 0 || d < nearest_ - kStallProgressM) {
      nearest_ = d;
      nearer_at_s_ = now_s;
    } else if (now_s - nearer_at_s_ >= p_.stall_s) {
      return person_ + " came no nearer " + *destination_ + " for " + fmt("%.1f s", now_s - nearer_at_s_) + " (" +
             fmt("%.2f m left)", d);
    }
    return std::nullopt;
  }
  double progress(const PersonView& p, double) const override {
    if (!destination_ || start_distance_ <= 0) return 0.0;
    return std::clamp(1.0 - distance_left(p) / start_distance_, 0.0, 0.99);
  }
  /// The person's distance to the destination [m] (on_start checked that the waypoint exists).
  double distance_left(const PersonView& p) const {
    const auto wp = ctx_.waypoint(*destination_);
    return std::hypot(p.pose.x - wp->x, p.pose.y - wp->y);
  }

  static constexpr double kStallProgressM = 0.1;  ///< progress that counts as coming nearer [m]
  EscortActionParams p_;
  std::optional<std::string> destination_;
  double start_distance_ = -1.0;
  double nearest_ = -1.0;     ///< the person's least distance to the destination so far [m]
  double nearer_at_s_ = 0.0;  ///< when she last came kStallProgressM nearer
};

class FollowAction final : public AccompanyAction {
 public:
  FollowAction(ActionContext& ctx, const FollowActionParams& p)
      : AccompanyAction(ctx, p.profile, p.timeout_s, p.reselect_period_s, p.tolerance,
                        p.stop_time_s, p.still_speed_mps, p.heading_filter_s),
        p_(p) {}

 private:
  Selection select(const PersonView& p) override {
    return select_follow_goal(ctx_.costmap(), p.pose, p_.selector,
                              [this](const Pose2D& g) { return ctx_.reachable(g); });
  }
  std::optional<std::string> done(const PersonView&, double now_s) override {
    if (p_.max_duration_s > 0 && now_s - start_s_ >= p_.max_duration_s) {
      return "followed " + person_ + " for " + fmt("%.1f s", now_s - start_s_);
    }
    // At her route's end she stops like anywhere else: the follow ends stop_time_s later (it
    // ended at once, with the robot still metres behind, whatever stop_time_s said).
    if (stood_still(now_s)) return person_ + " stopped";
    return std::nullopt;
  }
  double progress(const PersonView&, double now_s) const override {
    return p_.max_duration_s > 0 ? std::clamp((now_s - start_s_) / p_.max_duration_s, 0.0, 0.99)
                                 : 0.0;
  }
  FollowActionParams p_;
};

class MoveAction final : public execution::ActionExecutor {
 public:
  MoveAction(ActionContext& ctx, const MoveActionParams& p) : ctx_(ctx), p_(p) {}

  StartResult start(const PlanStep& step, double now_s) override {
    const DestinationArg d = destination_arg(ctx_, step);
    std::optional<std::string> wp = d.waypoint;
    if (!d.object && is_return_home(step.action)) wp = p_.home_waypoint;
    if (!wp) return StartResult::failure(unbindable(ctx_, step));
    const auto pose = ctx_.waypoint(*wp);
    if (!pose) return StartResult::failure("unknown waypoint '" + *wp + "'");
    target_ = *wp;
    goal_ = *pose;
    start_s_ = now_s;
    start_distance_ = geometry::distance(ctx_.robot_pose(), goal_);
    ctx_.navigator().set_goal(goal_, p_.tolerance);
    return StartResult::success();
  }

  ActionFeedback tick(double now_s) override {
    auto& nav = ctx_.navigator();
    if (p_.timeout_s > 0 && now_s - start_s_ > p_.timeout_s) {
      nav.cancel();
      return ActionFeedback::failed("timeout after " + fmt("%.1f s", p_.timeout_s));
    }
    const NavStatus st = nav.status();
    if (st == NavStatus::kSucceeded) return ActionFeedback::succeeded("at " + target_);
    if (st == NavStatus::kFailed || st == NavStatus::kCanceled) {
      return ActionFeedback::failed(nav_failure(ctx_, "navigation to " + target_ + " failed"));
    }
    const double left = geometry::distance(ctx_.robot_pose(), goal_);
    const double progress = start_distance_ > 1e-6 ? 1.0 - left / start_distance_ : 0.0;
    return ActionFeedback::running(std::clamp(progress, 0.0, 0.99),
                                   "to " + target_ + " (" + fmt("%.2f m left)", left));
  }

  void cancel(double) override { ctx_.navigator().cancel(); }

 private:
  ActionContext& ctx_;
  MoveActionParams p_;
  std::string target_;
  Pose2D goal_;
  double start_s_ = 0.0;
  double start_distance_ = 0.0;
};

}  // namespace

std::unique_ptr<execution::ActionExecutor> make_approach(ActionContext& ctx,
                                                         const ApproachActionParams& p) {
  return std::make_unique<ApproachAction>(ctx, p);
}
std::unique_ptr<execution::ActionExecutor> make_escort(ActionContext& ctx,
                                                       const EscortActionParams& p) {
  return std::make_unique<EscortAction>(ctx, p);
}
std::unique_ptr<execution::ActionExecutor> make_follow(ActionContext& ctx,
                                                       const FollowActionParams& p) {
  return std::make_unique<FollowAction>(ctx, p);
}
std::unique_ptr<execution::ActionExecutor> make_move(ActionContext& ctx, const MoveActionParams& p) {
  return std::make_unique<MoveAction>(ctx, p);
}

std::optional<EntityKind> needed_argument(const std::string& name) {
  const std::string action = execution::registry_name(name);
  if (action == "approach" || action == "escort" || action == "follow") return EntityKind::kPerson;
  if (action == "move") return EntityKind::kWaypoint;
  return std::nullopt;
}

std::string unbindable(const ActionContext& ctx, const PlanStep& step) {
  const std::optional<EntityKind> needed = needed_argument(step.action);
  const std::string action = execution::registry_name(step.action);
  std::string why;
  if (needed && !find_arg(ctx, step, *needed)) {
    why = "no argument of (" + step.label() + ") is bound to a " +
          (*needed == EntityKind::kPerson ? "person" : "waypoint");
  } else if (action == "move" || action == "escort" || is_return_home(action)) {
    const DestinationArg d = destination_arg(ctx, step);
    if (d.object && !d.waypoint) {
      why = "the destination of (" + step.label() + "), its last argument " + *d.object + ", is bound to no waypoint";
    } else if (!d.object && action == "move") {
      why = "(" + step.label() + ") names no destination: its last argument " + step.args.back() +
            " is its robot or person argument";
    }
  }
  if (why.empty()) return "";
  std::string bindings;
  for (const auto& a : step.args) {
    std::string what = "unbound";
    if (ctx.bound(a, EntityKind::kRobot)) {
      what = "the robot";
    } else if (const auto p = ctx.bound(a, EntityKind::kPerson)) {
      what = "person " + *p;
    } else if (const auto w = ctx.bound(a, EntityKind::kWaypoint)) {
      what = "waypoint " + *w;
    }
    if (const std::string where = ctx.binding_source(a); !where.empty()) what += " (" + where + ")";
    bindings += (bindings.empty() ? "" : ", ") + a + ": " + what;
  }
  return why + " (" + bindings + ")";
}

void register_social_actions(execution::ExecutorRegistry& registry, ActionContext& ctx,
                             const SocialActionParams& params) {
  for (std::size_t arity = 1; arity <= 4; ++arity) {
    registry.add("approach", arity, [&ctx, p = params.approach] { return make_approach(ctx, p); });
    registry.add("escort", arity, [&ctx, p = params.escort] { return make_escort(ctx, p); });
    registry.add("follow", arity, [&ctx, p = params.follow] { return make_follow(ctx, p); });
    registry.add("move", arity, [&ctx, p = params.move] { return make_move(ctx, p); });
    registry.add("return_home", arity, [&ctx, p = params.move] { return make_move(ctx, p); });
    registry.add("return-home", arity, [&ctx, p = params.move] { return make_move(ctx, p); });
  }
}

}  // namespace proxnav::actions
