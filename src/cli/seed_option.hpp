// The `--seed N` option of run, simulate, experiment and scenario-info: a whole number from 0 to
// 2^64 - 1, checked as written, so a negative or too large seed is an input error, not wrapped.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

namespace proxnav::cli {

/// "" when `text` is a decimal seed (digits only, at most 18446744073709551615), else the reason:
/// "expected a whole number from 0 to 18446744073709551615, got '-1'".
std::string seed_error(const std::string& text);

/// Adds `--seed` to `command`, into `seed` (its current value is the default shown in --help).
CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& help);

}  // namespace proxnav::cli
