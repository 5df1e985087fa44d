#include "proxnav/io/navigation_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/navigation/planner_factory.hpp"

#include "yaml_text.hpp"

namespace proxnav::io {

namespace {

using navigation::NavigatorParams;

/// Reads one mapping: every key must have a handler; positions are reported 1-based.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& msg) const {
    const auto m = n.Mark();
    throw LoadError(file_, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0,
                    (key.empty() ? std::string("<root>") : key) + ": " + msg);
  }

  using Handler = std::function<void(const YAML::Node&, const std::string&)>;

  void mapping(const YAML::Node& node, const std::string& path,
               const std::map<std::string, Handler>& handlers) const {
    if (!node || node.IsNull()) return;
    if (!node.IsMap()) fail(node, path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      const std::string sub = path.empty() ? key : path + "." + key;
      const auto it = handlers.find(key);
      if (it == handlers.end()) {
        std::string known;
        for (const auto& h : handlers) known += (known.empty() ? "" : ", ") + h.first;
        fail(kv.first, sub, "unknown key (expected one of: " + known + ")");
      }
      it->second(kv.second, sub);
    }
  }

  double number(const YAML::Node& n, const std::string& key, double min, bool strict_min = false) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "expected a finite number, got '" + n.Scalar() + "'");
    if (strict_min ? !(v > min) : !(v >= min)) {
      std::ostringstream os;
      os << "expected a number " << (strict_min ? "> " : ">= ") << min << ", got " << n.Scalar();
      fail(n, key, os.str());
    }
    return v;
  }

  long integer(const YAML::Node& n, const std::string& key, long min, long max) const {
    if (!n.IsScalar()) fail(n, key, "expected an integer");
    long v = 0;
    try {
      v = n.as<long>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected an integer, got '" + n.Scalar() + "'");
    }
    if (v < min || v > max)
      fail(n, key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                       "], got " + n.Scalar());
    return v;
  }

  bool boolean(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false, got '" + n.Scalar() + "'");
    }
  }

  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }

 private:
  std::string file_;
};

}  // namespace

NavigatorParams parse_navigator_params(const YAML::Node& node, const std::string& file,
                                       const std::string& key_path, NavigatorParams base) {
  NavigatorParams p = std::move(base);
  const Reader r(file);
  constexpr long kMaxLong = std::numeric_limits<long>::max();
  auto num = [&r](double& field, double min, bool strict = false) {
    return [&r, &field, min, strict](const YAML::Node& n, const std::string& k) { field = r.number(n, k, min, strict); };
  };
  auto flag = [&r](bool& field) {
    return [&r, &field](const YAML::Node& n, const std::string& k) { field = r.boolean(n, k); };
  };
  auto& pl = p.planner;
  auto& sm = p.smoother;
  auto& om = p.planner.ompl;
  auto& c = p.controller;

  const std::map<std::string, Reader::Handler> smoother = {
      {"shortcut", flag(sm.shortcut)},
      {"resample_step", num(sm.resample_step_m, 0.0)},
      {"relax_iterations", [&](const YAML::Node& n, const std::string& k) {
         sm.relax_iterations = static_cast<int>(r.integer(n, k, 0, 1000000));
       }},
      {"w_data", num(sm.w_data, 0.0)},
      {"w_smooth", num(sm.w_smooth, 0.0)},
  };
  const std::map<std::string, Reader::Handler> ompl = {
      {"time_limit", num(om.time_limit_s, 0.0, true)},
      {"max_iterations", [&](const YAML::Node& n, const std::string& k) { om.max_iterations = r.integer(n, k, 0, kMaxLong); }},
      {"seed", [&](const YAML::Node& n, const std::string& k) {
         om.seed = static_cast<std::uint32_t>(r.integer(n, k, 0, 4294967295L));
       }},
      {"range", num(om.range_m, 0.0)},
      {"shortcut", flag(om.shortcut)},
  };
  const std::map<std::string, Reader::Handler> planner = {
      {"plugin", [&](const YAML::Node& n, const std::string& k) {
         pl.plugin = r.string(n, k);
         const auto names = navigation::planner_names();
         if (std::find(names.begin(), names.end(), pl.plugin) == names.end())
           r.fail(n, k, "unknown planner '" + pl.plugin + "' (expected one of: " + join(names) + ")");
       }},
      {"allow_unknown", flag(pl.cost.allow_unknown)},
      {"neutral_cost", num(pl.cost.neutral_cost, 0.0, true)},
      {"cost_factor", num(pl.cost.cost_factor, 0.0)},
      {"max_iterations", [&](const YAML::Node& n, const std::string& k) { pl.max_iterations = r.integer(n, k, 0, kMaxLong); }},
      {"smooth_path", flag(p.smooth_path)},
      {"smoother", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, smoother); }},
      {"ompl", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, ompl); }},
  };
  const std::map<std::string, Reader::Handler> controller = {
      {"desired_linear_vel", num(c.desired_linear_vel, 0.0, true)},
      {"max_angular_vel", num(c.max_angular_vel, 0.0, true)},
      {"lookahead_dist", num(c.lookahead_dist, 0.0, true)},
      {"min_lookahead_dist", num(c.min_lookahead_dist, 0.0, true)},
      {"max_lookahead_dist", num(c.max_lookahead_dist, 0.0, true)},
      {"lookahead_time", num(c.lookahead_time, 0.0, true)},
      {"use_velocity_scaled_lookahead_dist", flag(c.use_velocity_scaled_lookahead_dist)},
      {"min_approach_linear_velocity", num(c.min_approach_linear_vel, 0.0, true)},
      {"approach_velocity_scaling_dist", num(c.approach_velocity_scaling_dist, 0.0)},
      {"use_regulated_linear_velocity_scaling", flag(c.use_regulated_linear_velocity_scaling)},
      {"regulated_linear_scaling_min_radius", num(c.regulated_linear_scaling_min_radius, 0.0)},
      {"regulated_linear_scaling_min_speed", num(c.regulated_linear_scaling_min_speed, 0.0)},
      {"use_cost_regulated_linear_velocity_scaling", flag(c.use_cost_regulated_linear_velocity_scaling)},
      {"inflation_cost_scaling_factor", num(c.inflation_cost_scaling_factor, 0.0, true)},
      {"inscribed_radius", num(c.inscribed_radius, 0.0)},
      {"cost_scaling_dist", num(c.cost_scaling_dist, 0.0, true)},
      {"cost_scaling_gain", num(c.cost_scaling_gain, 0.0)},
      {"use_rotate_to_heading", flag(c.use_rotate_to_heading)},
      {"rotate_to_heading_angular_vel", num(c.rotate_to_heading_angular_vel, 0.0, true)},
      {"rotate_to_heading_min_angle", num(c.rotate_to_heading_min_angle, 0.0)},
      {"max_angular_accel", num(c.max_angular_accel, 0.0, true)},
      {"use_collision_aware_lookahead", flag(c.use_collision_aware_lookahead)},
      {"min_collision_lookahead_dist", num(c.min_collision_lookahead_dist, 0.0, true)},
      {"transform_tolerance", [&](const YAML::Node& n, const std::string& k) { (void)r.number(n, k, 0.0); }},
  };
  const std::map<std::string, Reader::Handler> goal_checker = {
      {"xy_goal_tolerance", num(p.tolerance.xy_m, 0.0, true)},
      {"yaw_goal_tolerance", num(p.tolerance.yaw_rad, 0.0, true)},
      {"check_yaw", flag(p.tolerance.check_yaw)},
  };
  const std::map<std::string, Reader::Handler> progress_checker = {
      {"required_movement_radius", num(p.required_movement_radius_m, 0.0)},
      {"movement_time_allowance", num(p.movement_time_allowance_s, 0.0, true)},
  };
  auto& g = p.guard;
  const std::map<std::string, Reader::Handler> motion_guard = {
      {"enabled", flag(g.enabled)},
      {"horizon", num(g.horizon_s, 0.0, true)},
      {"evade_margin", num(g.evade_margin_m, 0.0)},
      {"evade_speed", num(g.evade_speed_mps, 0.0)},
      {"braking_margin", num(g.braking_margin_m, 0.0)},
  };
  const std::map<std::string, Reader::Handler> recovery = {
      {"after", num(p.recovery_after_s, 0.0)},
      {"margin_cells", [&](const YAML::Node& n, const std::string& k) {
         p.recovery_margin_cells = static_cast<int>(r.integer(n, k, 0, 20));
       }},
      {"backup_distance", num(p.recovery_backup_m, 0.0)},
      {"backup_speed", num(p.recovery_backup_speed, 0.0)},
  };
  double replan_hz = 1.0 / p.replan_period_s;
  const std::map<std::string, Reader::Handler> top = {
      {"planner", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, planner); }},
      {"controller", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, controller); }},
      {"goal_checker", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, goal_checker); }},
      {"progress_checker", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, progress_checker); }},
      {"motion_guard", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, motion_guard); }},
      {"recovery", [&](const YAML::Node& n, const std::string& k) { r.mapping(n, k, recovery); }},
      {"replan_frequency", num(replan_hz, 0.0)},
      {"goal_timeout", num(p.goal_timeout_s, 0.0)},
      {"max_planning_failures", [&](const YAML::Node& n, const std::string& k) {
         p.max_planning_failures = static_cast<int>(r.integer(n, k, 1, 1000000));
       }},
  };
  r.mapping(node, key_path, top);
  p.replan_period_s = replan_hz > 0.0 ? 1.0 / replan_hz : std::numeric_limits<double>::infinity();
  // Cross-field checks, reported at the block.
  if (c.min_lookahead_dist > c.max_lookahead_dist)
    throw LoadError::at_key(file, (key_path.empty() ? "" : key_path + ".") + "controller.min_lookahead_dist",
                            "must not exceed max_lookahead_dist");
  return p;
}

NavigatorParams parse_navigator_params_text(const std::string& text, const std::string& file,
                                            const std::string& key_path, NavigatorParams base) {
  const YAML::Node root = load_yaml_single_document(text, file, "a navigation file");
  YAML::Node node = root;
  std::string walked;
  std::stringstream ss(key_path);
  std::string part;
  while (!key_path.empty() && std::getline(ss, part, '.')) {
    walked += (walked.empty() ? "" : ".") + part;
    const YAML::Node& cur = node;
    if (!cur.IsMap() || !cur[part]) throw LoadError::at_key(file, walked, "missing");
    node.reset(cur[part]);  // reset, not operator= (which would overwrite the parent's content)
  }
  return parse_navigator_params(node, file, key_path, std::move(base));
}

}  // namespace proxnav::io
