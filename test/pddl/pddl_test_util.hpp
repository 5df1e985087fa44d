// Helpers for the PDDL tests: data paths, problem generators (gripper, blocks), one-call planning.
// Kept local so test_pddl depends only on proxnav_pddl.
#pragma once

#include <memory>
#include <string>

#include "proxnav/pddl/reader.hpp"
#include "proxnav/pddl/solve.hpp"

namespace proxnav::pddl::testing {

inline std::string data(const std::string& name) {
  return std::string(PROXNAV_SOURCE_DIR) + "/test/pddl/data/" + name;
}
inline std::string domains(const std::string& name) {
  return std::string(PROXNAV_SOURCE_DIR) + "/domains/" + name;
}

/// Gripper problem with n balls in room a, all to go to room b.
inline std::string gripper_problem(int n) {
  std::string objs, init = "(at-robby a) (free left) (free right)", goal;
  for (int i = 1; i <= n; ++i) {
    objs += " ball" + std::to_string(i);
    init += " (at ball" + std::to_string(i) + " a)";
    goal += " (at ball" + std::to_string(i) + " b)";
  }
  return "(define (problem gripper-" + std::to_string(n) + ") (:domain gripper)\n (:objects a b - room" + objs +
         " - ball)\n (:init " + init + ")\n (:goal (and" + goal + ")))\n";
}

/// Blocks world with n blocks: one tower b1 on b2 ... on bn, to be reversed.
inline std::string blocks_problem(int n) {
  std::string objs, init = "(handempty) (clear b1) (ontable b" + std::to_string(n) + ")", goal;
  for (int i = 1; i <= n; ++i) objs += " b" + std::to_string(i);
  for (int i = 1; i < n; ++i) {
    init += " (on b" + std::to_string(i) + " b" + std::to_string(i + 1) + ")";
    goal += " (on b" + std::to_string(i + 1) + " b" + std::to_string(i) + ")";
  }
  return "(define (problem blocks-" + std::to_string(n) + ") (:domain blocks)\n (:objects" + objs + ")\n (:init " + init +
         ")\n (:goal (and" + goal + ")))\n";
}

struct Loaded {
  std::shared_ptr<Domain> domain;
  std::shared_ptr<Problem> problem;
};

inline Loaded load_files(const std::string& domain_path, const std::string& problem_path) {
  Loaded l;
  l.domain = std::make_shared<Domain>(read_domain_file(domain_path));
  l.problem = std::make_shared<Problem>(read_problem_file(*l.domain, problem_path));
  return l;
}

inline Loaded load_text(const std::string& domain_path, const std::string& problem_text) {
  Loaded l;
  l.domain = std::make_shared<Domain>(read_domain_file(domain_path));
  l.problem = std::make_shared<Problem>(parse_problem(*l.domain, problem_text, "problem.pddl"));
  return l;
}

inline SolveResult plan(const Loaded& l, SearchMode mode = SearchMode::Greedy, double timeout_s = 0.0) {
  SearchOptions o;
  o.mode = mode;
  o.timeout_s = timeout_s;
  return solve(l.domain, l.problem, o);
}

}  // namespace proxnav::pddl::testing
