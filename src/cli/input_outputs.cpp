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

}  // namespace proxnav::cli
