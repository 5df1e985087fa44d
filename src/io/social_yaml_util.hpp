// Private helpers of the proxemics YAML readers (profiles, Nav2 params, costmap config):
// typed scalar reads that throw LoadError at the node's 1-based line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "proxnav/common/load_error.hpp"

#include "yaml_text.hpp"

namespace proxnav::io::social_yaml {

inline int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }
inline int col_of(const YAML::Node& n) { return n.Mark().column >= 0 ? n.Mark().column + 1 : 0; }

[[noreturn]] inline void fail(const YAML::Node& n, const std::string& file, const std::string& msg) {
  throw LoadError(file, line_of(n), col_of(n), msg);
}

inline double to_double(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) fail(n, file, key + ": expected a number");
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(n, file, key + ": expected a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(n, file, key + ": expected a number, got '" + n.Scalar() + "'");
  }
}

inline int to_int(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) fail(n, file, key + ": expected an integer");
  try {
    return n.as<int>();
  } catch (const YAML::Exception&) {
    fail(n, file, key + ": expected an integer, got '" + n.Scalar() + "'");
  }
}

inline bool to_bool(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) fail(n, file, key + ": expected true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, file, key + ": expected true or false, got '" + n.Scalar() + "'");
  }
}

inline std::string to_string(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n.IsScalar()) fail(n, file, key + ": expected a string");
  return n.Scalar();
}

/// Parses YAML text of one document (see load_yaml_single_document; `what` names the file's
/// kind in the message, "a profile file").
inline YAML::Node parse_text(const std::string& text, const std::string& file, const std::string& what) {
  return load_yaml_single_document(text, file, what);
}

}  // namespace proxnav::io::social_yaml
