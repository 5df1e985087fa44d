// number_text: a double as the costmap's error messages print it ("0", "0.05", "nan", "inf").
// Private to src/costmap (validation messages name the value they refuse).
#pragma once

#include <cstdio>
#include <string>

namespace proxnav::costmap::detail {

/// "%.10g" text of v: no trailing zeros, ten significant digits (origins that differ show it).
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace proxnav::costmap::detail
