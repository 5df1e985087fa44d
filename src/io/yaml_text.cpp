#include "yaml_text.hpp"

#include <yaml-cpp/depthguard.h>

#include "proxnav/common/load_error.hpp"

namespace proxnav::io {

namespace {
int one_based(int v) { return v >= 0 ? v + 1 : 0; }
}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own message is "bad file"
    throw LoadError(file, one_based(e.mark.line), one_based(e.mark.column),
                    "YAML nested too deeply (" + std::to_string(e.depth()) + " levels)");
  } catch (const YAML::ParserException& e) {
    throw LoadError(file, one_based(e.mark.line), one_based(e.mark.column), "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw LoadError(file, one_based(e.mark.line), one_based(e.mark.column), "YAML: " + e.msg);
  }
}

}  // namespace proxnav::io
