#include "yaml_text.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include "proxnav/common/load_error.hpp"

#include <cstdio>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace proxnav::io {

namespace {
int one_based(int v) { return v >= 0 ? v + 1 : 0; }

/// Throws at the second of two equal keys in one mapping: yaml-cpp keeps both, and a lookup finds
/// the first, so the later value would be dropped without a word. `budget` bounds the walk (a
/// tree of aliases can be exponentially larger than its text; the loaders' own budgets refuse
/// those), so the check costs at most about one visit per byte.
void reject_duplicate_keys(const YAML::Node& n, const std::string& file, std::size_t& budget) {
  if (budget == 0) return;
  --budget;
  if (n.IsMap()) {
    std::unordered_map<std::string, int> first_line;
    for (const auto& kv : n) {
      if (kv.first.IsScalar()) {
        const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), one_based(kv.first.Mark().line));
        if (!fresh)
          throw LoadError(file, one_based(kv.first.Mark().line), one_based(kv.first.Mark().column),
                          "duplicate key '" + kv.first.Scalar() + "' (first at line " + std::to_string(it->second) +
                              "; a key may appear once in a mapping)");
      }
      reject_duplicate_keys(kv.second, file, budget);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) reject_duplicate_keys(item, file, budget);
  }
}

/// Throws at the first control byte YAML does not allow (all below 0x20 but tab, LF and CR, and
/// 0x7f): yaml-cpp reads a NUL as an escape ("unknown escape character: y").
void reject_control_bytes(const std::string& text, const std::string& file) {
  int line = 1, column = 1;
  for (const char ch : text) {
    const auto b = static_cast<unsigned char>(ch);
    if ((b < 0x20 && b != '\t' && b != '\n' && b != '\r') || b == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", b);
      throw LoadError(file, line, column,
                      std::string("control byte ") + hex + " (YAML text holds no control characters but tab and line breaks)");
    }
    if (b == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}
/// Records where each document starts (its `---`, else its first token) and whether it holds
/// anything but null: a file that ends with `---` has an empty last document, nothing ignored.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  std::vector<bool> content;
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    content.push_back(false);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { mark_content(); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override { mark_content(); }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    mark_content();
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    mark_content();
  }
  void OnMapEnd() override {}
  /// The start of the first document after the first that holds something, if any.
  const YAML::Mark* second_with_content() const {
    for (std::size_t i = 1; i < starts.size(); ++i)
      if (content[i]) return &starts[i];
    return nullptr;
  }

 private:
  void mark_content() {
    if (!content.empty()) content.back() = true;
  }
};
}  // namespace

YAML::Node load_yaml_single_document(const std::string& text, const std::string& file, const std::string& what) {
  YAML::Node root = load_yaml_text(text, file);
  // yaml-cpp's Load (and Nav2's LoadFile) reads the first document only: a second one after a
  // `---` was dropped without a word. Its start is known before its text is parsed, so a
  // syntax error inside it is reported as the second document it is.
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts starts;
  const YAML::Mark* second = nullptr;
  bool not_yaml = false;
  try {
    // yaml-cpp can start document after empty document at a token it does not consume (a fuzzed
    // input hung here, adding documents for ever): a document that starts where the one before
    // it started is text after the first document that is not YAML (`[5, 13], y in ...`).
    for (std::size_t seen = 0; !(second = starts.second_with_content()); seen = starts.starts.size()) {
      if (!parser.HandleNextDocument(starts) || starts.starts.size() == seen) break;
      const std::size_t n = starts.starts.size();
      if (n >= 3 && starts.starts[n - 1].pos <= starts.starts[n - 2].pos) {
        second = &starts.starts[n - 1];
        not_yaml = true;
        break;
      }
    }
  } catch (const YAML::Exception&) {
    // A syntax error inside a later document: it holds something, and is refused as one.
    if (starts.starts.size() >= 2) second = &starts.starts.back();
  }
  if (not_yaml) {
    throw LoadError(file, one_based(second->line), one_based(second->column),
                    "YAML syntax error: text after the end of the document");
  }
  if (second) {
    throw LoadError(file, one_based(second->line), one_based(second->column),
                    "a second YAML document (" + what + " holds one; the first would be read and this one ignored)");
  }
  return root;
}

YAML::Node load_yaml_text(const std::string& text, const std::string& file) {
  reject_control_bytes(text, file);
  try {
    YAML::Node root = YAML::Load(text);
    std::size_t budget = text.size() + 64;
    reject_duplicate_keys(root, file, budget);
    return root;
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
