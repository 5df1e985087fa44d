// Mission files for end-to-end CLI tests: the house with the social-navigation domain and a
// bundled problem, the never-ending follow used to test cancellation, the outputs of `run`.
#pragma once

#include <string>

#include "proxnav_test/helpers.hpp"

namespace proxnav::testing {

/// Keys naming the house scenario, the domain and domains/problems/<problem>.pddl; `extra` is
/// appended as further top-level keys. bindings = true binds living_room to the home waypoint.
inline std::string house_mission(const std::string& problem, const std::string& extra = "",
                                 bool bindings = true) {
  return "scenario: " + (source_dir() / "scenarios/house.yaml").string() +
         "\ndomain: " + (source_dir() / "domains/social_nav.pddl").string() +
         "\nproblem: " + (source_dir() / "domains/problems" / (problem + ".pddl")).string() + "\n" +
         (bindings ? "bindings: {living_room: {waypoint: home}}\n" : "") + extra;
}

/// A follow that cannot end by itself (p1 never walks) and no time limit to speak of.
inline std::string endless_follow_mission() {
  return house_mission("mission_follow_walker",
                       "actions: {follow: {timeout_s: 86400}}\nlimits: {max_time_s: 86400}\n");
}

/// The five files `proxnav run` writes, whatever the result.
inline constexpr const char* kRunOutputs[] = {"plan.txt", "events.jsonl", "metrics.json", "trajectory.csv",
                                              "mission.png"};

}  // namespace proxnav::testing
