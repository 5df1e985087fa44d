#include "path_options.hpp"

#include <string>

namespace proxnav::cli {

const CLI::Validator kNonEmptyPath(
    [](std::string& text) -> std::string { return text.empty() ? "expected a path, got an empty string" : ""; },
    "PATH", "non-empty path");

}  // namespace proxnav::cli
