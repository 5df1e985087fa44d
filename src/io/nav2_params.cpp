#include "proxnav/io/nav2_params.hpp"

#include <functional>
#include <set>
#include <unordered_map>
#include <utility>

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
bool find_block(const YAML::Node& n, std::string& path, YAML::Node& out, int depth, long& budget,
                std::unordered_map<int, int>& searched) {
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
    if (find_block(kv.second, path, out, depth + 1, budget, searched)) return true;
    if (budget < 0) return false;
    path = saved;
  }
  return false;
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
      const bool has = find_block(root, found, ignored, 0, budget, searched);
      fail(cur, file, key_path + ": not a social layer block (no 'action_names'); " +
                          (has ? "the file has one at " + found : std::string("no mapping in the file has one")));
    }
    block = cur;
    out.key_path = key_path;
  } else {
    std::string path;
    long budget = kMaxMappingsVisited;
    std::unordered_map<int, int> searched;
    if (!find_block(root, path, block, 0, budget, searched)) {
      if (budget < 0)
        throw LoadError(file, 0, 0, "no social layer block found in the first " +
                                        std::to_string(kMaxMappingsVisited) +
                                        " mappings (aliases repeating parts of the file?); name it with --key");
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

  if (auto n = block["intimate_z_radius"]) out.intimate_radius = to_double(n, file, "intimate_z_radius");
  if (auto n = block["personal_z_radius"]) out.personal_radius = to_double(n, file, "personal_z_radius");
  if (auto n = block["orientation_info"]) out.orientation_info = to_bool(n, file, "orientation_info");
  if (out.intimate_radius < 0.0) fail(block["intimate_z_radius"], file, "intimate_z_radius must be >= 0");
  if (out.personal_radius <= 0.0) fail(block["personal_z_radius"], file, "personal_z_radius must be > 0");
  if (out.personal_radius <= out.intimate_radius)
    fail(block["personal_z_radius"] ? block["personal_z_radius"] : block, file,
         "personal_z_radius must be greater than intimate_z_radius");

  const double def_h = out.orientation_info ? 0.9 : 1.2;
  const double def_s = out.orientation_info ? 0.9 : 1.2;
  const double def_r = 1.2;
  auto make = [&](const std::string& name, const YAML::Node& b) {
    double vh = def_h, vs = def_s, vr = def_r, alpha = 0.0, phi = 0.0;
    int n_zones = 0;
    bool have_alpha = false;
    if (b && !b.IsNull()) {
      if (!b.IsMap()) fail(b, file, name + ": expected a mapping of var_h, var_s, var_r, ...");
      for (const auto& kv : b) {
        const std::string k = kv.first.Scalar();
        const std::string key = name + "." + k;
        if (k == "var_h") vh = to_double(kv.second, file, key);
        else if (k == "var_s") vs = to_double(kv.second, file, key);
        else if (k == "var_r") vr = to_double(kv.second, file, key);
        else if (k == "n_activity_zones") n_zones = to_int(kv.second, file, key);
        else if (k == "activity_zone_alpha") { alpha = to_double(kv.second, file, key); have_alpha = alpha > 0.0; }
        else if (k == "activity_zone_phi") phi = to_double(kv.second, file, key);
        else fail(kv.first, file, key + ": unknown key (var_h|var_s|var_r|n_activity_zones|activity_zone_alpha|activity_zone_phi)");
      }
    }
    for (double v : {vh, vs, vr}) {
      if (v <= 0.0) fail(b, file, name + ": var_h, var_s and var_r must be > 0");
    }
    proxemics::ActivityProfile p;
    p.name = name;
    p.sigma_front = vh / 2.0;  // the reference's convention: sigma = var / 2
    p.sigma_side = vs / 2.0;
    p.sigma_rear = vr / 2.0;
    p.max_radius = out.personal_radius;
    p.heading_known = out.orientation_info;
    if (n_zones < 0 || n_zones > 2) {
      fail(b["n_activity_zones"], file, name + ".n_activity_zones: expected 0, 1 or 2");
    }
    if (n_zones == 1) {
      if (!have_alpha) fail(b, file, name + ": n_activity_zones 1 needs activity_zone_alpha > 0");
      p.cooperation_zones.push_back({geometry::normalize_angle(phi), alpha});
    } else if (n_zones == 2) {
      if (have_alpha) {
        p.cooperation_zones.push_back({geometry::normalize_angle(phi), alpha});
        p.cooperation_zones.push_back({geometry::normalize_angle(-phi), alpha});
      } else {
        const double gap = kPi - phi;
        if (gap <= 0.0 || phi < 0.0) {
          fail(b["activity_zone_phi"], file, name + ".activity_zone_phi: expected a lobe width in [0, pi)");
        }
        p.cooperation_zones.push_back({kPi / 2, gap});
        p.cooperation_zones.push_back({-kPi / 2, gap});
      }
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
  return parse_nav2_social(parse_text(text, file), file, key_path);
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
