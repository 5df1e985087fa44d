#include "proxnav/execution/fact.hpp"

#include <cctype>
#include <functional>

namespace proxnav::execution {

std::string Fact::to_string() const {
  std::string s = "(" + predicate;
  for (const auto& a : args) s += " " + a;
  return s + ")";
}

std::optional<Fact> Fact::parse(std::string_view text, std::string* error) {
  auto fail = [&](const std::string& msg) -> std::optional<Fact> {
    if (error) *error = msg;
    return std::nullopt;
  };
  auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto skip = [&] {
    while (i < n && is_space(text[i])) ++i;
  };
  skip();
  if (i >= n || text[i] != '(') return fail("expected '(' at " + std::to_string(i));
  ++i;
  std::vector<std::string> words;
  for (;;) {
    skip();
    if (i >= n) return fail("expected ')' at " + std::to_string(i));
    if (text[i] == ')') {
      ++i;
      break;
    }
    if (text[i] == '(') return fail("unexpected '(' at " + std::to_string(i));
    std::string w;
    while (i < n && !is_space(text[i]) && text[i] != '(' && text[i] != ')')
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i++])));
    words.push_back(std::move(w));
  }
  skip();
  if (i != n) return fail("unexpected text after ')' at " + std::to_string(i));
  if (words.empty()) return fail("missing predicate name");
  Fact f;
  f.predicate = std::move(words.front());
  f.args.assign(std::make_move_iterator(words.begin() + 1), std::make_move_iterator(words.end()));
  return f;
}

std::size_t FactHash::operator()(const Fact& f) const noexcept {
  // boost::hash_combine mixing.
  std::hash<std::string> h;
  std::size_t seed = h(f.predicate);
  for (const auto& a : f.args) seed ^= h(a) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
  return seed;
}

}  // namespace proxnav::execution
