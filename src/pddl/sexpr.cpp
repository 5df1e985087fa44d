// S-expression tokenizer/parser with positions (iterative, so deep input cannot overflow the stack).
// GCC 12 reports a false -Wrestrict inside std::string concatenation inlined from LoadError::format
// (GCC bug 105329); the code is correct.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "proxnav/pddl/sexpr.hpp"

#include <cctype>

#include "proxnav/common/load_error.hpp"

namespace proxnav::pddl {

std::vector<SExpr> parse_sexprs(std::string_view text, const std::string& file,
                                const ParseLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw LoadError(file, 0, 0,
                    "file too large (" + std::to_string(text.size()) + " bytes; limit " +
                        std::to_string(limits.max_bytes) + ")");
  }
  SExpr root;
  root.is_list = true;
  std::vector<SExpr*> stack{&root};
  std::size_t nodes = 0;
  int line = 1, col = 1;
  // A UTF-8 byte-order mark (editors on Windows write one) is not text; YAML and XML skip it too.
  std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  auto advance = [&](char c) {
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    ++i;
  };
  while (i < text.size()) {
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance(text[i]);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c)) || c == '\0') {
      advance(c);
      continue;
    }
    if (++nodes > limits.max_nodes) {
      throw LoadError(file, line, col,
                      "too many elements (limit " + std::to_string(limits.max_nodes) + ")");
    }
    if (c == '(') {
      if (static_cast<int>(stack.size()) > limits.max_depth) {
        throw LoadError(file, line, col,
                        "nesting deeper than " + std::to_string(limits.max_depth) + " levels");
      }
      SExpr list;
      list.is_list = true;
      list.line = line;
      list.column = col;
      stack.back()->items.push_back(std::move(list));
      stack.push_back(&stack.back()->items.back());
      advance(c);
      continue;
    }
    if (c == ')') {
      if (stack.size() == 1) throw LoadError(file, line, col, "unexpected ')' (no list is open)");
      stack.back()->end_line = line;
      stack.back()->end_column = col;
      stack.pop_back();
      advance(c);
      continue;
    }
    SExpr a;
    a.line = line;
    a.column = col;
    while (i < text.size()) {
      const char d = text[i];
      if (d == '(' || d == ')' || d == ';' || d == '\0' || std::isspace(static_cast<unsigned char>(d)))
        break;
      a.atom.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(d))));
      advance(d);
    }
    stack.back()->items.push_back(std::move(a));
  }
  if (stack.size() > 1) {
    const SExpr* open = stack.back();
    throw LoadError(file, line, col,
                    "unexpected end of file: expected ')' to close the '(' opened at line " +
                        std::to_string(open->line) + ", column " + std::to_string(open->column));
  }
  return std::move(root.items);
}

std::string to_string(const SExpr& e) {
  if (!e.is_list) return e.atom;
  std::string s = "(";
  for (std::size_t k = 0; k < e.items.size(); ++k) {
    if (k) s += ' ';
    s += to_string(e.items[k]);
  }
  return s + ")";
}

}  // namespace proxnav::pddl
