#include "proxnav/io/profile_yaml.hpp"

#include <iomanip>
#include <sstream>

#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"
#include "social_yaml_util.hpp"

namespace proxnav::io {

using namespace social_yaml;
using proxemics::ActivityProfile;
using proxemics::ProfileCatalog;

proxemics::ActivityProfile parse_profile(const YAML::Node& node, const std::string& file,
                                         ActivityProfile p) {
  if (node.IsNull()) return p;
  if (!node.IsMap()) fail(node, file, "profile " + p.name + ": expected a mapping of parameters");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    const YAML::Node& v = kv.second;
    if (key == "sigma_front") p.sigma_front = to_double(v, file, key);
    else if (key == "sigma_side") p.sigma_side = to_double(v, file, key);
    else if (key == "sigma_rear") p.sigma_rear = to_double(v, file, key);
    else if (key == "heading_known") p.heading_known = to_bool(v, file, key);
    else if (key == "max_radius") {
      if (v.IsNull()) p.max_radius.reset();
      else p.max_radius = to_double(v, file, key);
    } else if (key == "cooperation_zones") {
      if (v.IsNull()) {
        p.cooperation_zones.clear();
        continue;
      }
      if (!v.IsSequence()) fail(v, file, "cooperation_zones: expected a list of {direction, width}");
      if (v.size() > proxemics::kMaxCooperationZones) {
        fail(v, file, "cooperation_zones: at most " + std::to_string(proxemics::kMaxCooperationZones) +
                          " zones");
      }
      p.cooperation_zones.clear();
      for (const auto& z : v) {
        if (!z.IsMap()) fail(z, file, "cooperation zone: expected a mapping {direction, width}");
        proxemics::CooperationZone cz;
        bool have_width = false;
        for (const auto& zk : z) {
          const std::string k = zk.first.Scalar();
          if (k == "direction") cz.direction = to_double(zk.second, file, k);
          else if (k == "width") { cz.width = to_double(zk.second, file, k); have_width = true; }
          else fail(zk.first, file, "cooperation zone: unknown key '" + k + "' (direction|width)");
        }
        if (!have_width) fail(z, file, "cooperation zone: missing 'width' [rad]");
        p.cooperation_zones.push_back(cz);
      }
    } else {
      fail(kv.first, file,
           "profile " + p.name + ": unknown key '" + key +
               "' (sigma_front|sigma_side|sigma_rear|heading_known|max_radius|cooperation_zones)");
    }
  }
  if (auto why = proxemics::validate(p); !why.empty()) {
    // At the value at fault when the file gives it ("sigma_side must be ..." names its key), not
    // at the start of the profile's mapping.
    YAML::Node at = node;
    for (const char* k : {"sigma_front", "sigma_side", "sigma_rear", "max_radius"}) {
      if (why.rfind(k, 0) == 0 && node[k]) at = node[k];
    }
    if (why.rfind("cooperation zone", 0) == 0 && node["cooperation_zones"]) at = node["cooperation_zones"];
    fail(at, file, "profile " + p.name + ": " + why);
  }
  return p;
}

ProfileCatalog parse_profiles(const YAML::Node& root, const std::string& file, ProfileCatalog base) {
  if (!root || root.IsNull()) return base;
  // Not `profiles = root["profiles"]` on a copy of root: yaml-cpp's operator= would overwrite
  // the node root names.
  const bool wrapped = root.IsMap() && root["profiles"];
  const YAML::Node profiles = wrapped ? root["profiles"] : root;
  if (wrapped) {
    for (const auto& kv : root) {  // beside `profiles:` a key was ignored without a word
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
      if (key != "profiles") fail(kv.first, file, "unknown key '" + key + "' (a profile file has one key: profiles)");
    }
  }
  if (profiles.IsNull()) return base;
  if (!profiles.IsMap()) fail(profiles, file, "profiles: expected a mapping name -> parameters");
  if (profiles.size() > 10000) fail(profiles, file, "profiles: more than 10000 profiles");
  for (const auto& kv : profiles) {
    const std::string name = kv.first.Scalar();
    if (name.empty()) fail(kv.first, file, "profile name must not be empty");
    ActivityProfile start = base.contains(name) ? *base.find(name) : ProfileCatalog::builtin_default();
    start.name = name;
    ActivityProfile p = parse_profile(kv.second, file, start);
    if (auto r = base.set(p); !r) fail(kv.second, file, r.reason);
  }
  return base;
}

ProfileCatalog parse_profiles_text(const std::string& text, const std::string& file, ProfileCatalog base) {
  const YAML::Node root = parse_text(text, file, "a profile file");
  // An empty file (a wrong path to /dev/null, a file cut off) loaded as "no change"; the other
  // loaders refuse one.
  if (!root || root.IsNull())
    throw LoadError(file, 1, 1, "an empty profile file (expected a mapping 'profiles: {NAME: {sigma_front: ...}}')");
  return parse_profiles(root, file, std::move(base));
}

ProfileCatalog load_profiles(const std::filesystem::path& path, ProfileCatalog base) {
  return parse_profiles_text(read_file_limited(path, kMaxTextFileBytes, "profile file"), path.string(), std::move(base));
}

std::string profiles_to_yaml(const ProfileCatalog& catalog) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "# proxnav activity profiles (sigma in metres, angles in radians)\nprofiles:\n";
  for (const auto& p : catalog.profiles()) {
    o << "  " << p.name << ":\n";
    o << "    sigma_front: " << p.sigma_front << "\n";
    o << "    sigma_side: " << p.sigma_side << "\n";
    o << "    sigma_rear: " << p.sigma_rear << "\n";
    o << "    heading_known: " << (p.heading_known ? "true" : "false") << "\n";
    o << "    max_radius: ";
    if (p.max_radius) o << *p.max_radius << "\n"; else o << "null\n";
    o << "    cooperation_zones: [";
    for (std::size_t i = 0; i < p.cooperation_zones.size(); ++i) {
      o << (i ? ", " : "") << "{direction: " << p.cooperation_zones[i].direction
        << ", width: " << p.cooperation_zones[i].width << "}";
    }
    o << "]\n";
  }
  return o.str();
}

}  // namespace proxnav::io
