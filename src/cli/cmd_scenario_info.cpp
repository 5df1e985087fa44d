// `proxnav scenario-info FILE`: loads a scenario (YAML or PedSim XML) and prints what was loaded
// as JSON: wall, waypoint and people counts, people by type, each person's start (PedSim agents
// spread by --seed, as `run` and `simulate` spread them), the robot's start, unsupported items
// and the activities no built-in profile has.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "command_registry.hpp"
#include "number_options.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/io/scenario_yaml.hpp"
#include "proxnav/proxemics/profile_catalog.hpp"

namespace proxnav::cli {
namespace {

void register_scenario_info(CLI::App& app, Context& ctx) {
  auto* sub = app.add_subcommand("scenario-info",
                                 "Print what a scenario file (YAML or PedSim .xml) contains, as JSON");
  auto file = std::make_shared<std::string>();
  auto seed = std::make_shared<std::uint64_t>(1);
  sub->add_option("FILE", *file, "scenario YAML or PedSim XML")->required();
  add_seed_option(*sub, *seed, "seed for spreading PedSim agents over dx/dy (as run and simulate use it)");
  sub->callback([&ctx, file, seed] {
    const io::Scenario s = io::load_scenario(*file, *seed);
    nlohmann::ordered_json by_type = {{"adult", 0}, {"child", 0}, {"elder", 0}};
    for (const auto& p : s.world.people) by_type[simulation::to_string(p.type)] = by_type[simulation::to_string(p.type)].get<int>() + 1;
    nlohmann::ordered_json out;
    out["walls"] = s.world.walls.size();
    out["waypoints"] = s.world.waypoints.size();
    out["people"] = s.world.people.size();
    out["people_by_type"] = by_type;
    nlohmann::ordered_json people = nlohmann::ordered_json::array();
    for (const auto& p : s.world.people) {
      nlohmann::ordered_json e;
      e["id"] = p.id;
      e["type"] = simulation::to_string(p.type);
      // Where she stands at t = 0: a scripted person's first script row, whatever `pose` says.
      const geometry::Pose2D& at = simulation::first_pose(p);
      e["pose"] = {at.x, at.y, at.yaw};
      e["activity"] = p.activity;
      e["behaviour"] = simulation::to_string(p.behaviour.kind);
      if (p.behaviour.kind == simulation::BehaviourKind::kWalking) {
        e["route"] = p.behaviour.route.waypoints;
        e["cycle"] = p.behaviour.route.cycle;
        if (p.behaviour.speed_mps) e["speed_mps"] = *p.behaviour.speed_mps;
      }
      people.push_back(std::move(e));
    }
    out["people_detail"] = std::move(people);
    if (s.world.robot.start_given)
      out["robot_start"] = {s.world.robot.start.x, s.world.robot.start.y};
    else
      out["robot_start"] = nullptr;
    out["unsupported"] = s.unsupported;
    // Activities no built-in profile has: `simulate` refuses them; a mission can define them
    // under `profiles:`, so here they are listed, not an error.
    const auto builtin = proxemics::ProfileCatalog::builtin();
    nlohmann::ordered_json unknown = nlohmann::ordered_json::array();
    for (const auto& m : s.activity_mentions) {
      if (builtin.contains(m.activity)) continue;
      unknown.push_back(s.source.string() + ":" + std::to_string(m.line) + ":" + std::to_string(m.column) + ": " +
                        m.key_path + ": '" + m.activity + "'");
    }
    out["unknown_activities"] = std::move(unknown);
    std::cout << io::json_text(out) << "\n";
    ctx.exit_code = kExitOk;
  });
}
const RegisterCommand kReg(&register_scenario_info);

}  // namespace
}  // namespace proxnav::cli
