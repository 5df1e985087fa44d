// `proxnav profiles [--params FILE [--key PATH]] [--profiles FILE] [--json]`: lists the activity
// profiles in effect (built-ins, or imported from a Nav2 params file), sigma in metres.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/io/nav2_params.hpp"
#include "proxnav/io/profile_yaml.hpp"
#include "proxnav/proxemics/social_layer.hpp"

namespace proxnav::cli {
namespace {

struct ProfilesOptions {
  std::string params;
  std::string key;
  std::string profiles;
  bool json = false;
};

void register_profiles(CLI::App& app, Context& ctx) {
  auto opts = std::make_shared<ProfilesOptions>();
  auto* sub = app.add_subcommand("profiles", "List the activity profiles (sigma [m], zones [rad])");
  sub->add_option("--params", opts->params, "Nav2 params file whose social layer block to import");
  sub->add_option("--key", opts->key, "dot path of the social layer block (default: search)");
  sub->add_option("--profiles", opts->profiles, "proxnav profile file applied on top");
  sub->add_flag("--json", opts->json, "machine-readable output");
  sub->callback([opts, &ctx] {
    proxemics::ProfileCatalog catalog = proxemics::ProfileCatalog::builtin();
    const proxemics::SocialLayer::Params defaults;
    double intimate = defaults.intimate_radius, personal = defaults.personal_radius;
    std::string source = "built-in";
    if (!opts->key.empty() && opts->params.empty()) {
      std::cerr << "error: --key needs --params\n";
      ctx.exit_code = kExitInputError;
      return;
    }
    if (!opts->params.empty()) {
      const auto n2 = io::load_nav2_social(opts->params, opts->key);
      catalog = n2.catalog;
      intimate = n2.intimate_radius;
      personal = n2.personal_radius;
      source = opts->params + " (" + n2.key_path + ", sigma = var / 2)";
    }
    if (!opts->profiles.empty()) {
      catalog = io::load_profiles(opts->profiles, catalog);
      source += ", with " + opts->profiles + " on top";
    }
    if (opts->json) {
      nlohmann::ordered_json j;
      j["profiles"] = nlohmann::ordered_json::array();
      for (const auto& p : catalog.profiles()) {
        nlohmann::ordered_json q;
        q["name"] = p.name;
        q["sigma_front"] = p.sigma_front;
        q["sigma_side"] = p.sigma_side;
        q["sigma_rear"] = p.sigma_rear;
        q["cooperation_zones"] = nlohmann::ordered_json::array();
        for (const auto& z : p.cooperation_zones) {
          q["cooperation_zones"].push_back({{"direction", z.direction}, {"width", z.width}});
        }
        q["max_radius"] = p.max_radius ? nlohmann::ordered_json(*p.max_radius) : nlohmann::ordered_json();
        q["heading_known"] = p.heading_known;
        j["profiles"].push_back(q);
      }
      j["intimate_radius"] = intimate;
      j["personal_radius"] = personal;
      std::cout << io::json_text(j) << "\n";
      return;
    }
    std::cout << "profiles from " << source << "; intimate radius " << intimate << " m, personal radius "
              << personal << " m\n";
    std::printf("%-14s %8s %8s %8s %8s  %s\n", "name", "front[m]", "side[m]", "rear[m]", "max_r[m]",
                "cooperation zones (direction/width rad)");
    for (const auto& p : catalog.profiles()) {
      std::string zones;
      for (const auto& z : p.cooperation_zones) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%.4f/%.4f", zones.empty() ? "" : ", ", z.direction, z.width);
        zones += buf;
      }
      if (zones.empty()) zones = "-";
      if (!p.heading_known) zones += " (heading unknown: circular)";
      char mr[32];
      if (p.max_radius) std::snprintf(mr, sizeof mr, "%.3f", *p.max_radius);
      else std::snprintf(mr, sizeof mr, "-");
      std::printf("%-14s %8.3f %8.3f %8.3f %8s  %s\n", p.name.c_str(), p.sigma_front, p.sigma_side,
                  p.sigma_rear, mr, zones.c_str());
    }
  });
}
const RegisterCommand kReg(&register_profiles);
}  // namespace
}  // namespace proxnav::cli
