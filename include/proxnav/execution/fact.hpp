// A ground fact: a predicate applied to object names, e.g. "(robot_at r1 home)".
// The unit of the knowledge base, of ground conditions and of effects.
#pragma once

#include <compare>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace proxnav::execution {

/// A ground atom. Names compare exactly; PDDL names are lower-case (the reader lower-cases
/// them and `Fact::parse` does too).
struct Fact {
  std::string predicate;
  std::vector<std::string> args;

  /// "(robot_at r1 home)"; a nullary fact is "(ready)".
  std::string to_string() const;

  /// Parses the string form "(pred a b)" (whitespace-tolerant, lower-cased). Returns nullopt
  /// and sets `error` (when given) for anything else, e.g. "expected '(' at 0".
  static std::optional<Fact> parse(std::string_view text, std::string* error = nullptr);

  friend bool operator==(const Fact&, const Fact&) = default;
  friend std::strong_ordering operator<=>(const Fact&, const Fact&) = default;
};

/// Hash for unordered containers.
struct FactHash {
  std::size_t operator()(const Fact& f) const noexcept;
};

}  // namespace proxnav::execution
