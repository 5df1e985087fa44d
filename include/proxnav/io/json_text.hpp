// json_text: every JSON proxnav prints or writes, as text. A string that is not valid UTF-8 (a
// file name or an id from a Latin-1 file) is written with U+FFFD in place of the bad bytes.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace proxnav::io {

/// `j` (nlohmann::json or ordered_json, its key order kept) as JSON text (indent < 0: one line),
/// never throwing on invalid UTF-8.
template <class Json>
std::string json_text(const Json& j, int indent = 2) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace proxnav::io
