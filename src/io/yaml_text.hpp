// load_yaml_text: parses YAML text for every io loader, with yaml-cpp's exceptions turned into
// one LoadError at the parser's line:column (deep nesting says so instead of "bad file").
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace proxnav::io {

/// Messages: "YAML nested too deeply (N levels)", "YAML syntax error: …", "YAML: …", and
/// "duplicate key 'K' (first at line L; …)" at the second of two equal keys in one mapping.
YAML::Node load_yaml_text(const std::string& text, const std::string& file);

/// load_yaml_text for a file that holds one document: a second one (after `---`) is an error at
/// its start, "a second YAML document (WHAT holds one; …)", e.g. WHAT = "a map YAML".
YAML::Node load_yaml_single_document(const std::string& text, const std::string& file, const std::string& what);

}  // namespace proxnav::io
