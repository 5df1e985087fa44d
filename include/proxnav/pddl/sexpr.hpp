// S-expressions with source positions: the syntax tree every PDDL file is parsed into first.
// The reader turns this tree into a Domain or Problem; keeping positions makes every error locatable.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace proxnav::pddl {

/// One node: an atom (symbol, lower-cased; numbers keep their text) or a parenthesised list.
struct SExpr {
  bool is_list = false;
  std::string atom;           ///< the symbol (lower-case) when !is_list
  std::vector<SExpr> items;   ///< children when is_list
  int line = 0;               ///< 1-based position of the atom or of '('
  int column = 0;
  int end_line = 0;           ///< 1-based position of the closing ')' (lists only)
  int end_column = 0;

  bool is_atom(std::string_view s) const { return !is_list && atom == s; }
  /// True for a list whose first item is the atom `head`.
  bool has_head(std::string_view head) const {
    return is_list && !items.empty() && items.front().is_atom(head);
  }
};

/// Limits checked while reading, before anything large is allocated.
struct ParseLimits {
  std::size_t max_bytes = 16u << 20;   ///< input size
  int max_depth = 200;                 ///< list nesting
  std::size_t max_nodes = 4'000'000;   ///< atoms + lists
};

/// Parses all top-level s-expressions of `text`. ';' starts a comment to the end of the line.
/// Symbols are lower-cased (PDDL is case-insensitive). Throws LoadError("file:line:col: ...")
/// on an unbalanced parenthesis, a too deep nesting or a too large input.
std::vector<SExpr> parse_sexprs(std::string_view text, const std::string& file,
                                const ParseLimits& limits = {});

/// Renders a node back to text (single line), for messages.
std::string to_string(const SExpr& e);

}  // namespace proxnav::pddl
