// LoadError: the one exception type every loader throws for bad input.
// It carries where the problem is (file:line:column or a key path) and what was expected.
#pragma once

#include <stdexcept>
#include <string>

#include "proxnav/common/printable.hpp"

namespace proxnav {

/// Error raised by a loader (file formats, configs). what() is the one-line message the CLI prints:
/// "FILE:LINE:COLUMN: MESSAGE" (line/column 1-based, omitted when 0) or "FILE: KEY.PATH: MESSAGE",
/// made printable(): control bytes and bytes that are not UTF-8 (quoted bad input) appear as \xNN.
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string file, int line, int column, std::string message)
      : std::runtime_error(format(file, line, column, {}, message)),
        file_(std::move(file)), line_(line), column_(column), message_(std::move(message)) {}

  /// Error located by a key path inside a structured file (e.g. "robot.radius").
  static LoadError at_key(std::string file, std::string key_path, std::string message) {
    LoadError e(file, 0, 0, message, key_path);
    return e;
  }

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key_path() const { return key_path_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

 private:
  LoadError(std::string file, int line, int column, std::string message, std::string key_path)
      : std::runtime_error(format(file, line, column, key_path, message)),
        file_(std::move(file)), line_(line), column_(column), key_path_(std::move(key_path)),
        message_(std::move(message)) {}

  static std::string format(const std::string& file, int line, int column,
                            const std::string& key_path, const std::string& message) {
    // append() rather than operator+: GCC 12 reports a false -Wrestrict for the latter.
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
      out.append(":").append(std::to_string(line));
      if (column > 0) out.append(":").append(std::to_string(column));
    }
    if (!key_path.empty()) out.append(": ").append(key_path);
    out.append(": ").append(message);
    return printable(out);
  }

  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string key_path_;
  std::string message_;
};

}  // namespace proxnav
