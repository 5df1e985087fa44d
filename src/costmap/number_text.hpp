// number_text: a double as the costmap's error messages print it ("0", "0.05", "nan", "inf").
// Private to src/costmap (validation messages name the value they refuse).
#pragma once

#include <cstdio>
#include <string>

namespace proxnav::costmap::detail {

/// Shortest "%g" text of v (six significant digits).
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace proxnav::costmap::detail
