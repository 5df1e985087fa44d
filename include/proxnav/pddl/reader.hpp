// PDDL reader: domain and problem files (or strings) into the lifted model (model.hpp).
// Errors are LoadErrors with file:line:column; used-but-unsupported features raise UnsupportedFeature.
#pragma once

#include <string>
#include <string_view>

#include "proxnav/common/load_error.hpp"
#include "proxnav/pddl/model.hpp"
#include "proxnav/pddl/sexpr.hpp"

namespace proxnav::pddl {

/// A PDDL construct the planner does not support, used at a known location (CLI exit code 3).
/// what() is "file:line:col: unsupported feature: <feature> ...".
class UnsupportedFeature : public LoadError {
 public:
  UnsupportedFeature(std::string file, int line, int column, std::string feature, std::string msg)
      : LoadError(std::move(file), line, column, std::move(msg)), feature_(std::move(feature)) {}
  /// Short name of the feature, e.g. "when", "numeric comparison".
  const std::string& feature() const { return feature_; }

 private:
  std::string feature_;
};

/// Reads a domain file. Throws LoadError / UnsupportedFeature.
Domain read_domain_file(const std::string& path, const ParseLimits& limits = {});
/// Parses domain text; `file` names it in messages.
Domain parse_domain(std::string_view text, const std::string& file = "<domain>",
                    const ParseLimits& limits = {});
/// Reads a problem file for `domain`.
Problem read_problem_file(const Domain& domain, const std::string& path,
                          const ParseLimits& limits = {});
Problem parse_problem(const Domain& domain, std::string_view text,
                      const std::string& file = "<problem>", const ParseLimits& limits = {});

/// Parses a goal formula such as "(and (approached p1))" against a domain and problem (for
/// replanning with new goals). Quantifier slots are written to `goal_variables`.
Formula parse_goal(const Domain& domain, const Problem& problem, std::string_view text,
                   std::vector<TypedVar>& goal_variables, const std::string& file = "<goal>");

/// Reads a whole file with a size check before allocation. Throws LoadError.
std::string read_text_file(const std::string& path, std::size_t max_bytes);

}  // namespace proxnav::pddl
