#include "input_outputs.hpp"

namespace proxnav::cli {

std::optional<std::string> overwritten_input(const std::filesystem::path& target,
                                             const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) {
  // The same path as spelled (neither need exist yet: two outputs), or the same file.
  const auto spelled = [](const std::filesystem::path& p) { return std::filesystem::absolute(p).lexically_normal(); };
  for (const auto& [input, what] : inputs) {
    std::error_code ec;  // either missing: not the same file
    if (spelled(target) == spelled(input) || (std::filesystem::equivalent(target, input, ec) && !ec)) return what;
  }
  return std::nullopt;
}

std::optional<std::string> output_over_input(const std::filesystem::path& dir, const std::vector<std::string>& names,
                                             const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) {
  for (const auto& name : names) {
    if (const auto what = overwritten_input(dir / name, inputs)) return (dir / name).string() + " is " + *what;
  }
  return std::nullopt;
}

}  // namespace proxnav::cli
