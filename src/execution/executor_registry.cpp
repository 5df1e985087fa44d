#include "proxnav/execution/executor_registry.hpp"

#include <cctype>

namespace proxnav::execution {

std::string registry_name(const std::string& action) {
  std::string out = action;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

void ExecutorRegistry::add(const std::string& action, std::size_t arity, ExecutorFactory factory) {
  factories_[{registry_name(action), arity}] = std::move(factory);
}

bool ExecutorRegistry::contains(const std::string& action, std::size_t arity) const {
  auto it = factories_.find({registry_name(action), arity});
  return it != factories_.end() && it->second;
}

std::string ExecutorRegistry::missing(const std::string& action, std::size_t arity) const {
  if (contains(action, arity)) return "";
  const std::string name = registry_name(action);
  std::string why = "no executor for action '" + action + "' with " + std::to_string(arity) +
                    (arity == 1 ? " argument" : " arguments");
  std::string others;
  for (const auto& [key, f] : factories_)
    if (key.first == name && f) others += (others.empty() ? "" : ", ") + std::to_string(key.second);
  if (!others.empty()) why += " (registered with " + others + ")";
  return why;
}

std::unique_ptr<ActionExecutor> ExecutorRegistry::create(const std::string& action,
                                                         std::size_t arity,
                                                         std::string* why_not) const {
  if (std::string why = missing(action, arity); !why.empty()) {
    if (why_not) *why_not = std::move(why);
    return nullptr;
  }
  auto exec = factories_.find({registry_name(action), arity})->second();
  if (!exec && why_not) *why_not = "the executor factory for action '" + action + "' returned none";
  return exec;
}

std::vector<std::pair<std::string, std::size_t>> ExecutorRegistry::entries() const {
  std::vector<std::pair<std::string, std::size_t>> out;
  for (const auto& [key, f] : factories_)
    if (f) out.push_back(key);
  return out;
}

}  // namespace proxnav::execution
