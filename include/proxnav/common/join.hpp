// join(): the items of a range as one text, e.g. the names an error message lists
// ("unknown profile 'x' (known: approaching, cooking, default, ...)").
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace proxnav {

/// The items of `range`, each turned into text by `name` (identity by default), with `sep`
/// between them; "" for an empty range.
template <class Range, class Name = std::identity>
std::string join(const Range& range, std::string_view sep = ", ", Name name = {}) {
  std::string out;
  bool first = true;
  for (const auto& item : range) {
    if (!first) out.append(sep);
    out.append(std::invoke(name, item));
    first = false;
  }
  return out;
}

}  // namespace proxnav
