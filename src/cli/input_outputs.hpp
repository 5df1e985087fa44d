// An output file checked against the command's inputs before anything is written: an `--out`
// that names an input (`render r.yaml --out r.yaml`, the image `map-from-walls` writes beside its
// YAML over the walls file) would replace it without a word.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace proxnav::cli {

/// What `target` overwrites among `inputs` (each a file and what it is, "the input file"): the
/// description of the first one that is the same path once made absolute and normal (so two
/// outputs that do not exist yet are caught too) or the same file (std::filesystem::equivalent,
/// so another spelling, a hard link or a symlink counts), or nullopt.
std::optional<std::string> overwritten_input(const std::filesystem::path& target,
                                             const std::vector<std::pair<std::filesystem::path, std::string>>& inputs);

/// For a command that writes a fixed set of `names` into `dir` (run, simulate, experiment, which
/// also remove an earlier run's copies of them): "DIR/NAME is WHAT" for the first name that is
/// one of `inputs` (a map image called mission.png beside `--out .`), or nullopt.
std::optional<std::string> output_over_input(const std::filesystem::path& dir, const std::vector<std::string>& names,
                                             const std::vector<std::pair<std::filesystem::path, std::string>>& inputs);

}  // namespace proxnav::cli
