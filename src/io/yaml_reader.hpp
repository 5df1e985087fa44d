// YamlReader: typed, located reads from yaml-cpp nodes for the io loaders (scenario, mission).
// Every failure is a LoadError with the file, the node's 1-based line:column and its key path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "proxnav/common/load_error.hpp"
#include "proxnav/common/printable.hpp"
#include "proxnav/common/utf8.hpp"
#include "proxnav/common/read_file.hpp"
#include "proxnav/geometry/pose.hpp"
#include "proxnav/simulation/world_spec.hpp"

namespace proxnav::io {

/// 1-based line and column of a node (0, 0 when unknown).
inline std::pair<int, int> yaml_where(const YAML::Node& n) {
  int line = 0, col = 0;
  if (n.IsDefined()) {
    const YAML::Mark m = n.Mark();
    if (m.line >= 0) line = m.line + 1;
    if (m.column >= 0) col = m.column + 1;
  }
  return {line, col};
}
/// yaml_where(), except for a value left empty (`radius:` with nothing after it): yaml-cpp marks
/// that null at the next token, often the next line's key; this places it just after the
/// key's ':' (or the list's '-'), where the value is missing. An explicit `~` or `null` keeps
/// its own mark. `source` is the text the node came from (null: marks as yaml-cpp gives them).
inline std::pair<int, int> locate_value(const std::string* source, const YAML::Node& n) {
  const auto [line, col] = yaml_where(n);
  if (source == nullptr || line == 0 || !n.IsNull()) return {line, col};
  const std::string& t = *source;
  // Offsets of the start of every line up to the mark's; yaml-cpp's columns on line 1 start
  // after a byte-order mark.
  const std::size_t bom = t.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  std::vector<std::size_t> starts{bom};
  for (std::size_t i = 0; i < t.size() && static_cast<int>(starts.size()) < line; ++i)
    if (t[i] == '\n') starts.push_back(i + 1);
  if (static_cast<int>(starts.size()) < line) return {line, col};
  const std::size_t at = std::min(t.size(), starts[line - 1] + static_cast<std::size_t>(col - 1));
  const std::string_view rest = std::string_view(t).substr(at);
  for (std::string_view word : {"~", "null", "Null", "NULL"})
    if (rest.substr(0, word.size()) == word) return {line, col};
  // Back over blanks and comments to the indicator before the missing value.
  for (int l = line; l >= 1; --l) {
    const std::size_t begin = starts[l - 1];
    std::size_t end = l == line ? at : starts[l] - 1;  // the mark's line: only what precedes it
    std::string_view text = std::string_view(t).substr(begin, end - begin);
    if (l != line) {
      // A comment starts at a '#' at the line's start or after a blank (quotes aside: an
      // indicator line has none after its ':').
      for (std::size_t k = 0; k < text.size(); ++k)
        if (text[k] == '#' && (k == 0 || text[k - 1] == ' ' || text[k - 1] == '\t')) {
          text = text.substr(0, k);
          break;
        }
    }
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
    if (text.empty()) continue;
    const char last = text.back();
    if (last == ':' || last == '-') return {l, static_cast<int>(text.size()) + 1};
    return {line, col};
  }
  return {line, col};
}

struct YamlReader {
  std::string file;
  std::filesystem::path base;
  /// Key path of the node the reader's paths start from ("scenario" for a mission's inline
  /// scenario), put before every path a message names; "" at a file's root.
  std::string root;

  /// Budgets over one file: a YAML alias is read again at every use, so a small file could
  /// otherwise name the same long list or string millions of times. Without aliases a file of
  /// n bytes holds at most n/2 list items and n bytes of strings; set_budget(n) allows twice that.
  std::size_t budget_items = 100000;
  std::size_t budget_text_bytes = 1u << 20;
  mutable std::size_t items_read = 0;
  mutable std::size_t text_bytes_read = 0;
  std::size_t text_size = 0;

  /// The file's text (set_text), to place an empty value at its key; null: marks as yaml-cpp
  /// gives them. Must outlive the reader's use.
  const std::string* source = nullptr;

  void set_budget(std::size_t file_bytes) {
    text_size = file_bytes;
    budget_items = 100000 + file_bytes;
    budget_text_bytes = (1u << 20) + 2 * file_bytes;
  }
  /// set_budget for `text`, which the reader also keeps to locate empty values.
  void set_text(const std::string& text) {
    set_budget(text.size());
    source = &text;
  }

  /// 1-based line and column of a node (0, 0 when unknown).
  static std::pair<int, int> where(const YAML::Node& n) { return yaml_where(n); }
  /// locate_value() in this reader's text.
  std::pair<int, int> locate(const YAML::Node& n) const { return locate_value(source, n); }
  /// The full key path of `path` (relative to `root`).
  std::string key(const std::string& path) const {
    if (root.empty() || path.empty()) return root.empty() ? path : root;
    return path.front() == '[' ? root + path : root + "." + path;
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& path, const std::string& msg) const {
    const auto [line, col] = locate(n);
    const std::string k = key(path);
    throw LoadError(file, line, col, (k.empty() ? std::string() : k + ": ") + msg);
  }
  /// Re-throws a LoadError raised about text that came from node `n` at n's position.
  [[noreturn]] void relocate(const YAML::Node& n, const std::string& path, const LoadError& e) const {
    fail(n, path, e.message());
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  void map(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n, path, "expected a mapping");
  }
  /// Every key must be one of `allowed` (typos are errors, never ignored).
  void only_keys(const YAML::Node& n, const std::string& path,
                 std::initializer_list<std::string_view> allowed) const {
    map(n, path);
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, join(path, key), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  void sequence(const YAML::Node& n, const std::string& path, std::size_t max_items) const {
    if (!n.IsSequence()) fail(n, path, "expected a list");
    if (n.size() > max_items)
      fail(n, path, "too many items (" + std::to_string(n.size()) + ", at most " +
                        std::to_string(max_items) + ")");
    items_read += n.size();
    if (items_read > budget_items)
      fail(n, path, "too many list items for the file's size (more than " + std::to_string(budget_items) +
                        " in a file of " + std::to_string(text_size) + " bytes; an alias counts at every use)");
  }
  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a number");
    double v = 0.0;
    if (!YAML::convert<double>::decode(n, v)) fail(n, path, "expected a number, got '" + n.Scalar() + "'");
    if (!std::isfinite(v)) fail(n, path, "expected a finite number");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (v <= 0.0) fail(n, path, "expected a number > 0");
    return v;
  }
  /// A person's walking speed [m/s]: > 0 and at most 10 (a sprinter's). Faster walkers step
  /// through walls in one Euler step, and the world then stops them dead every tick.
  double person_speed(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (!(v > 0.0 && v <= 10.0)) fail(n, path, "expected a speed > 0 and <= 10 [m/s]");
    return v;
  }
  /// A body's radius [m]: > 0 and at most simulation::kMaxBodyRadiusM.
  double body_radius(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (!(v > 0.0 && v <= simulation::kMaxBodyRadiusM)) fail(n, path, "expected a radius > 0 and <= 5 [m]");
    return v;
  }
  double non_negative(const YAML::Node& n, const std::string& path) const {
    const double v = number(n, path);
    if (v < 0.0) fail(n, path, "expected a number >= 0");
    return v;
  }
  long integer(const YAML::Node& n, const std::string& path, long lo, long hi) const {
    const double v = number(n, path);
    if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
      fail(n, path, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<long>(v);
  }
  bool boolean(const YAML::Node& n, const std::string& path) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(n, path, "expected true or false");
    return b;
  }
  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, path, "expected a non-empty string");
    text_bytes_read += n.Scalar().size();
    if (text_bytes_read > budget_text_bytes)
      fail(n, path, "too much text for the file's size (more than " + std::to_string(budget_text_bytes) +
                        " bytes of strings in a file of " + std::to_string(text_size) +
                        " bytes; an alias counts at every use)");
    // Ids and names end up in the JSON outputs, which must be UTF-8 (nlohmann threw "incomplete
    // UTF-8 string" after the run), and a Latin-1 file's bytes are not.
    if (const std::size_t bad = first_invalid_utf8(n.Scalar()); bad != std::string::npos)
      fail(n, path, "expected UTF-8 text (byte " + std::to_string(bad + 1) + " of '" + printable(n.Scalar()) +
                        "' is not; save the file as UTF-8)");
    return n.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& path, std::size_t lo,
                              std::size_t hi) const {
    if (!n.IsSequence() || n.size() < lo || n.size() > hi) {
      fail(n, path, lo == hi ? "expected a list of " + std::to_string(lo) + " numbers"
                             : "expected a list of " + std::to_string(lo) + " to " +
                                   std::to_string(hi) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number(n[i], index(path, i)));
    return out;
  }
  /// A wall's four numbers [x1, y1, x2, y2] or a box's, each within ±simulation::kMaxWallCoordinateM.
  std::vector<double> wall_numbers(const YAML::Node& n, const std::string& path) const {
    const auto v = numbers(n, path, 4, 4);
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (std::abs(v[i]) > simulation::kMaxWallCoordinateM)
        fail(n[i], index(path, i), "expected a coordinate within ±1e9 m of the origin");
    }
    return v;
  }
  geometry::Pose2D pose(const YAML::Node& n, const std::string& path) const {
    const auto v = numbers(n, path, 2, 3);
    return {v[0], v[1], v.size() > 2 ? geometry::normalize_angle(v[2]) : 0.0};
  }
  std::filesystem::path existing_file(const YAML::Node& n, const std::string& path) const {
    const std::filesystem::path p = std::filesystem::path(text(n, path));
    const std::filesystem::path full = p.is_absolute() ? p : base / p;
    if (const std::string why = unreadable_reason(full); !why.empty())
      fail(n, path, (why == "not found" ? "file not found: " : "expected a file, found a directory: ") + full.string());
    return full;
  }
};

}  // namespace proxnav::io
