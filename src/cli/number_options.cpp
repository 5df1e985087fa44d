// Number options checked as written, before CLI11 converts them: `--seed` (the conversion wraps
// "-1" to 2^64 - 1 and saturates values above 2^64 - 1 without a word), whole-number counts and
// finite reals.
#include "number_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <system_error>

namespace proxnav::cli {

std::string seed_error(const std::string& text) {
  std::uint64_t value = 0;
  const char* first = text.data();
  const char* last = first + text.size();
  // from_chars takes no sign, no blank and no prefix for an unsigned type, and reports overflow.
  const auto [end, ec] = std::from_chars(first, last, value);
  if (!text.empty() && ec == std::errc() && end == last) return "";
  return "expected a whole number from 0 to " + std::to_string(std::numeric_limits<std::uint64_t>::max()) +
         ", got '" + text + "'";
}

CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& help) {
  const CLI::Validator whole_number([](std::string& text) { return seed_error(text); }, "", "seed");
  return command.add_option("--seed", seed, help)->check(whole_number)->capture_default_str();
}

CLI::Validator whole_number(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        long long value = 0;
        const char* first = text.data();
        const char* last = first + text.size();
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        const auto [end, ec] = std::from_chars(first, last, value);
        if (digits && ec == std::errc() && end == last && value >= lo && value <= hi) return "";
        return "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
               text + "'";
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]", "whole number");
}

namespace {
/// The finite number `text` spells out in full, if it does.
std::optional<double> finite_number(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (!text.empty() && ec == std::errc() && end == last && std::isfinite(value)) return value;
  return std::nullopt;
}
}  // namespace

const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      if (finite_number(text)) return "";
      // An option taking up to three numbers takes the next word too (`--goal -2 -5 s.yaml`).
      std::error_code ec;
      if (!text.empty() && std::filesystem::exists(text, ec))
        return "expected a finite number, got '" + text + "' (a file: put it before the option, or end the "
               "option's numbers with --)";
      return "expected a finite number, got '" + text + "'";
    },
    "", "finite number");

const CLI::Validator kNonNegativeNumber(
    [](std::string& text) -> std::string {
      const auto v = finite_number(text);
      if (!v) return "expected a finite number, got '" + text + "'";
      if (!(*v >= 0.0)) return "expected a number >= 0, got '" + text + "'";
      return "";
    },
    "NONNEGATIVE", "non-negative number");

CLI::Validator positive_up_to(double hi) {
  char bound[32];
  std::snprintf(bound, sizeof bound, "%g", hi);
  const std::string expected = std::string("expected a number > 0 and <= ") + bound;
  return CLI::Validator(
      [expected, hi](std::string& text) -> std::string {
        const auto v = finite_number(text);
        if (v && *v > 0.0 && *v <= hi) return "";
        return expected + ", got '" + text + "'";
      },
      std::string("(0, ") + bound + "]", "positive number up to " + std::string(bound));
}

}  // namespace proxnav::cli
