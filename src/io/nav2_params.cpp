#include "proxnav/io/nav2_params.hpp"

#include <functional>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

#include "proxnav/common/join.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/geometry/angles.hpp"
#include "social_yaml_util.hpp"

namespace proxnav::io {

using namespace social_yaml;
using geometry::kPi;

namespace {

/// Mappings the search may visit. A real parameter file has a few hundred; YAML aliases can make
/// a file of a few hundred bytes name 10^9 of them. The search visits each aliased mapping once
/// (find_block), so only nodes built in code, which have no source position, can use it up.
constexpr long kMaxMappingsVisited = 20000;

/// Depth-first search for a mapping with `action_names`; fills `path`. `budget` counts down the
/// mappings still allowed; false when none has the key or the budget ran out (budget < 0).
/// `searched` maps the source position of each mapping searched to the shallowest depth it was
/// searched at: an alias names the same node, whose subtree is not searched again (so a file of
/// nested aliases costs one visit per distinct mapping). Nodes without a position (built in code)
/// are searched every time, within the budget.
/// Why Nav2 would not load the layer block `b`, the key `name` of `parent`, or "": its own
/// `enabled` is false, or `parent` lists `plugins` without it (a stale block beside the real one).
std::string not_loaded(const YAML::Node& parent, const std::string& name, const YAML::Node& b) {
  if (const YAML::Node e = b["enabled"]; e && e.IsScalar()) {
    bool on = true;
    if (YAML::convert<bool>::decode(e, on) && !on) return "has enabled: false";
  }
  if (const YAML::Node plugins = parent["plugins"]; plugins && plugins.IsSequence()) {
    for (const auto& x : plugins)
      if (x.IsScalar() && x.Scalar() == name) return "";
    return "is not in the plugins list beside it";
  }
  return "";
}

bool find_block(const YAML::Node& n, std::string& path, YAML::Node& out, int depth, long& budget,
                std::unordered_map<int, int>& searched, std::vector<std::string>& skipped) {
  if (depth > 64 || !n.IsMap()) return false;
  if (const int pos = n.Mark().pos; pos >= 0) {
    const auto [it, fresh] = searched.emplace(pos, depth);
    if (!fresh) {
      if (it->second <= depth) return false;
      it->second = depth;
    }
  }
  if (--budget < 0) return false;
  if (n["action_names"]) {
    out = n;
    return true;
  }
  for (const auto& kv : n) {
    if (!kv.second.IsMap()) continue;
    const std::string saved = path;
    path += (path.empty() ? "" : ".") + kv.first.Scalar();
    const YAML::Node child = kv.second;
    if (child["action_names"]) {
      if (const std::string why = not_loaded(n, kv.first.Scalar(), child); !why.empty()) {
        skipped.push_back(path + " " + why);
        path = saved;
        continue;
      }
    }
    if (find_block(kv.second, path, out, depth + 1, budget, searched, skipped)) return true;
    if (budget < 0) return false;
    path = saved;
  }
  return false;
}

/// A ROS 2 parameter file's number or bool: a plain scalar. A quoted one ("0.3") is a string
/// parameter in ROS 2 (rcl_yaml_param_parser), which the reference's layer, declaring a double
/// or a bool, refuses at launch.
void plain_scalar(const YAML::Node& n, const std::string& file, const std::string& key, const char* what) {
  if (n.IsScalar() && n.Tag() == "!")
    fail(n, file, key + ": expected " + what + ", found the string \"" + n.Scalar() +
                      "\" (quoted, ROS 2 reads it as a string parameter; write it without quotes)");
}
double ros_double(const YAML::Node& n, const std::string& file, const std::string& key) {
  plain_scalar(n, file, key, "a number");
  return to_double(n, file, key);
}
int ros_int(const YAML::Node& n, const std::string& file, const std::string& key) {
  plain_scalar(n, file, key, "an integer");
  return to_int(n, file, key);
}
bool ros_bool(const YAML::Node& n, const std::string& file, const std::string& key) {
  plain_scalar(n, file, key, "true or false");
  return to_bool(n, file, key);
}

}  // namespace

Nav2SocialParams parse_nav2_social(const YAML::Node& root, const std::string& file,
                                   const std::string& key_path) {
  Nav2SocialParams out;
  YAML::Node block;
  if (!key_path.empty()) {
    // The path's syntax first, whatever the file holds: `a.` is malformed even without a key `a`.
    if (key_path.front() == '.' || key_path.back() == '.' || key_path.find("..") != std::string::npos)
      throw LoadError::at_key(file, key_path, "expected keys joined by dots, such as a.b.social_layer (an empty key)");
    YAML::Node cur = root;
    std::string walked;
    std::size_t from = 0;
    for (;;) {
      const std::size_t dot = key_path.find('.', from);
      const std::string part = key_path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
      if (!cur.IsMap())  // a top level that is no mapping names no key either
        throw LoadError::at_key(file, key_path, "key path not found (" +
                                    (walked.empty() ? std::string("the file is not a mapping") : walked + " is not a mapping") + ")");
      const YAML::Node next = std::as_const(cur)[part];  // const: a lookup adds nothing to the tree
      if (!next)
        throw LoadError::at_key(file, key_path, "key path not found (" +
                                    (walked.empty() ? "no key '" + part + "' at the top level"
                                                    : walked + " has no key '" + part + "'") + ")");
      walked += (walked.empty() ? "" : ".") + part;
      cur.reset(next);  // not operator=, which would overwrite the node cur named with next
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    if (!cur.IsMap()) fail(cur, file, key_path + ": expected a mapping (the social layer block)");
    if (!cur["action_names"]) {
      // The mapping exists but is not the block: say where the block is, if the file has one.
      std::string found;
      YAML::Node ignored;
      long budget = kMaxMappingsVisited;
      std::unordered_map<int, int> searched;
      std::vector<std::string> skipped;
      const bool has = find_block(root, found, ignored, 0, budget, searched, skipped);
      fail(cur, file, key_path + ": not a social layer block (no 'action_names'); " +
                          (has ? "the file has one at " + found : std::string("no mapping in the file has one")));
    }
    block = cur;
    out.key_path = key_path;
  } else {
    std::string path;
    long budget = kMaxMappingsVisited;
    std::unordered_map<int, int> searched;
    std::vector<std::string> skipped;
    if (!find_block(root, path, block, 0, budget, searched, skipped)) {
      if (budget < 0)
        throw LoadError(file, 0, 0, "no social layer block found in the first " +
                                        std::to_string(kMaxMappingsVisited) +
                                        " mappings (aliases repeating parts of the file?); name it with --key");
      if (!skipped.empty())
        throw LoadError(file, 0, 0, "no social layer block Nav2 would load: " + join(skipped, "; ") +
                                        " (name one with --key to use it anyway)");
      throw LoadError(file, 0, 0, "no social layer block found (no mapping has 'action_names')");
    }
    out.key_path = path;
  }

  const YAML::Node names = block["action_names"];
  if (!names.IsSequence()) fail(names, file, "action_names: expected a list of action names");
  if (names.size() > 1000) fail(names, file, "action_names: more than 1000 actions");
  // Every key of the block is one the reference declares, or an action it lists: a typo
  // (personal_z_radious) or an action block left out of action_names was ignored.
  std::set<std::string> listed;
  std::string listed_text;
  for (const auto& n : names) {
    const std::string name = to_string(n, file, "action_names[]");
    if (listed.insert(name).second) listed_text += (listed_text.empty() ? "" : ", ") + name;
  }
  for (const auto& kv : block) {
    const std::string k = kv.first.Scalar();
    if (k == "intimate_z_radius" || k == "personal_z_radius" || k == "orientation_info" || k == "action_names" ||
        listed.count(k))
      continue;
    // The reference's keys that change nothing proxnav imports (its layer wiring and debugging).
    if (k == "plugin" || k == "enabled" || k == "debug_only" || k == "footprint_clearing_enabled" ||
        k == "tf_prefix" || k == "use_proxemics")
      continue;
    if (kv.second.IsMap())
      fail(kv.first, file, k + ": an action block that action_names does not list (action_names: [" + listed_text +
                               "]); add it there or remove the block");
    fail(kv.first, file, k + ": unknown key (expected one of: intimate_z_radius, personal_z_radius, "
                             "orientation_info, action_names, an action block named in action_names, or the "
                             "reference's plugin, enabled, debug_only, footprint_clearing_enabled, tf_prefix, "
                             "use_proxemics, which are ignored)");
  }

  if (auto n = block["intimate_z_radius"]) out.intimate_radius = ros_double(n, file, "intimate_z_radius");
  if (auto n = block["personal_z_radius"]) out.personal_radius = ros_double(n, file, "personal_z_radius");
  if (auto n = block["orientation_info"]) out.orientation_info = ros_bool(n, file, "orientation_info");
  if (out.intimate_radius < 0.0) fail(block["intimate_z_radius"], file, "intimate_z_radius must be >= 0");
  if (out.personal_radius <= 0.0) fail(block["personal_z_radius"], file, "personal_z_radius must be > 0");
  // proxemics::validate's bound on the social layer's radii (the costmap YAML's too).
  if (out.intimate_radius > 50.0) fail(block["intimate_z_radius"], file, "intimate_z_radius must be at most 50 m");
  if (out.personal_radius > 50.0) fail(block["personal_z_radius"], file, "personal_z_radius must be at most 50 m");
  if (out.personal_radius <= out.intimate_radius)
    fail(block["personal_z_radius"] ? block["personal_z_radius"] : block, file,
         "personal_z_radius must be greater than intimate_z_radius");

  const double def_h = out.orientation_info ? 0.9 : 1.2;
  const double def_s = out.orientation_info ? 0.9 : 1.2;
  const double def_r = 1.2;
  auto make = [&](const std::string& name, const YAML::Node& b) {
    double vh = def_h, vs = def_s, vr = def_r, alpha = 0.0, phi = 0.0;
    int n_zones = 0;
    YAML::Node alpha_node, zones_node;
    if (b && !b.IsNull()) {
      if (!b.IsMap()) fail(b, file, name + ": expected a mapping of var_h, var_s, var_r, ...");
      for (const auto& kv : b) {
        const std::string k = kv.first.Scalar();
        const std::string key = name + "." + k;
        // A var is the reference's 2 sigma; sigma is at most 100 m, so var at most 200.
        auto var = [&] {
          const double v = ros_double(kv.second, file, key);
          if (v <= 0.0 || v > 200.0)
            fail(kv.second, file, key + ": expected a number in (0, 200] (sigma = var / 2, at most 100 m), got " +
                                      kv.second.Scalar());
          return v;
        };
        if (k == "var_h") vh = var();
        else if (k == "var_s") vs = var();
        else if (k == "var_r") vr = var();
        else if (k == "n_activity_zones") { n_zones = ros_int(kv.second, file, key); zones_node = kv.second; }
        else if (k == "activity_zone_alpha") {
          alpha = ros_double(kv.second, file, key);
          alpha_node = kv.second;
          if (alpha < 0.0 || alpha > 2.0 * kPi + 1e-9)
            fail(kv.second, file, key + ": expected a sector width in [0, 2 pi] rad, got " + kv.second.Scalar());
        }
        else if (k == "activity_zone_phi") phi = ros_double(kv.second, file, key);
        else fail(kv.first, file, key + ": unknown key (var_h|var_s|var_r|n_activity_zones|activity_zone_alpha|activity_zone_phi)");
      }
    }
    proxemics::ActivityProfile p;
    p.name = name;
    p.sigma_front = vh / 2.0;  // the reference's convention: sigma = var / 2
    p.sigma_side = vs / 2.0;
    p.sigma_rear = vr / 2.0;
    p.max_radius = out.personal_radius;
    p.heading_known = out.orientation_info;
    if (n_zones < 0 || n_zones > 2) fail(zones_node, file, name + ".n_activity_zones: expected 0, 1 or 2");
    if (n_zones == 1) {
      if (alpha <= 0.0) fail(alpha_node ? alpha_node : b, file, name + ": n_activity_zones 1 needs activity_zone_alpha > 0");
      p.cooperation_zones.push_back({geometry::normalize_angle(phi), alpha});
    } else if (n_zones == 2) {
      // The reference's escort shape: two cost lobes of fixed width, front and back when phi is
      // pi/2, turned by phi - pi/2 otherwise (phi 0: at the sides); it never reads alpha. The
      // free gaps between them are pi/2 wide and centred on phi and phi + pi.
      if (alpha != 0.0)
        fail(alpha_node, file, name + ".activity_zone_alpha: not used with n_activity_zones 2 (the reference's two "
                                      "lobes have a fixed width, turned by activity_zone_phi); remove it, or give "
                                      "other widths in a proxnav profile file");
      p.cooperation_zones.push_back({geometry::normalize_angle(phi), kPi / 2});
      p.cooperation_zones.push_back({geometry::normalize_angle(phi + kPi), kPi / 2});
    }
    if (auto r = out.catalog.set(p); !r) fail(b ? b : names, file, r.reason);
  };
  for (const auto& n : names) {
    const std::string name = to_string(n, file, "action_names[]");
    if (name.empty()) fail(n, file, "action_names: empty name");
    make(name, block[name]);
  }
  if (!out.catalog.contains("default")) make("default", YAML::Node());
  return out;
}

Nav2SocialParams parse_nav2_social_text(const std::string& text, const std::string& file,
                                        const std::string& key_path) {
  return parse_nav2_social(parse_text(text, file, "a Nav2 parameters file"), file, key_path);
}

Nav2SocialParams load_nav2_social(const std::filesystem::path& path, const std::string& key_path) {
  return parse_nav2_social_text(read_file_limited(path, kMaxTextFileBytes, "params file"), path.string(), key_path);
}

proxemics::SocialLayer::Params apply_to(const Nav2SocialParams& nav2, proxemics::SocialLayer::Params base) {
  base.intimate_radius = nav2.intimate_radius;
  base.personal_radius = nav2.personal_radius;
  return base;
}

}  // namespace proxnav::io
