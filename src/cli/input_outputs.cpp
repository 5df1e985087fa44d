#include "input_outputs.hpp"

namespace proxnav::cli {

std::optional<std::string> overwritten_input(const std::filesystem::path& target,
                                             const std::vector<std::pair<std::filesystem::path, std::string>>& inputs) {
  for (const auto& [input, what] : inputs) {
    std::error_code ec;  // either missing: not the same file
    if (std::filesystem::equivalent(target, input, ec) && !ec) return what;
  }
  return std::nullopt;
}

}  // namespace proxnav::cli
