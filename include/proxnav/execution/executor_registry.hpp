// Registry of action executors keyed by PDDL action name (case-insensitive) and arity.
// How the mission binds "approach/2", "move/3", ... to their implementations; no plugin loader.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "proxnav/execution/action_executor.hpp"

namespace proxnav::execution {

using ExecutorFactory = std::function<std::unique_ptr<ActionExecutor>()>;

/// An action name as the registry matches it: lower-case ("Approach" and "approach" are one).
std::string registry_name(const std::string& action);

class ExecutorRegistry {
 public:
  /// Registers (or replaces) the factory for `action` with `arity` arguments.
  void add(const std::string& action, std::size_t arity, ExecutorFactory factory);
  bool contains(const std::string& action, std::size_t arity) const;
  /// "" when `action` with `arity` arguments has an executor, else why not, e.g.
  /// "no executor for action 'dance' with 2 arguments" (plus " (registered with 1)" when the
  /// name is known with other arities).
  std::string missing(const std::string& action, std::size_t arity) const;
  /// A new executor, or nullptr with `why_not` set (missing()'s text).
  std::unique_ptr<ActionExecutor> create(const std::string& action, std::size_t arity,
                                         std::string* why_not = nullptr) const;
  /// Registered (lower-case name, arity) pairs, sorted.
  std::vector<std::pair<std::string, std::size_t>> entries() const;

 private:
  std::map<std::pair<std::string, std::size_t>, ExecutorFactory> factories_;
};

}  // namespace proxnav::execution
