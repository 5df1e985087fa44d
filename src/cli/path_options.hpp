// Path options of the commands (`--out`): an empty path is refused as written, before it reaches
// a writer ("error: : cannot write: Success") or silently means the default directory.
#pragma once

#include <CLI/CLI.hpp>

namespace proxnav::cli {

/// Accepts any non-empty text, else "expected a path, got an empty string".
extern const CLI::Validator kNonEmptyPath;

}  // namespace proxnav::cli
