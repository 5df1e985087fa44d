// CSV in and out: an RFC 4180 writer with bit-exact doubles and a reader with located errors.
// Used for trajectory.csv, iterations.csv and the statistics tests that read them back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace proxnav::io {

/// Shortest decimal text that reads back to the same double bit for bit (std::to_chars);
/// non-finite values print as "nan", "inf", "-inf" (std::from_chars reads them back).
std::string format_double(double v);

/// One RFC 4180 field: quoted (with "" for ") when it contains a comma, quote, CR or LF, or
/// starts or ends with a space; otherwise as is.
std::string csv_field(std::string_view text);

/// Builds one row field by field.
class CsvRow {
 public:
  CsvRow& add(std::string_view text) {
    fields_.emplace_back(text);
    return *this;
  }
  CsvRow& add(const char* text) { return add(std::string_view(text)); }
  CsvRow& add(const std::string& text) { return add(std::string_view(text)); }
  CsvRow& add(bool b) { return add(std::string_view(b ? "true" : "false")); }
  CsvRow& add(double v) {
    fields_.push_back(format_double(v));
    return *this;
  }
  template <class T>
    requires(std::is_integral_v<T> && !std::is_same_v<T, bool>)
  CsvRow& add(T v) {
    fields_.push_back(std::to_string(v));
    return *this;
  }
  /// An empty cell (e.g. a person absent at this tick).
  CsvRow& empty() { return add(std::string_view{}); }
  const std::vector<std::string>& fields() const { return fields_; }

 private:
  std::vector<std::string> fields_;
};

/// A CSV text under construction: a header and rows of the same width, lines ending in "\n".
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  /// Appends a row; throws std::invalid_argument if its width differs from the header's.
  void add_row(const std::vector<std::string>& fields);
  void add_row(const CsvRow& row) { add_row(row.fields()); }
  std::size_t columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  const std::string& text() const { return text_; }
  /// Writes text() atomically (write_file_atomic); throws std::runtime_error on I/O failure.
  void write(const std::filesystem::path& path) const;

 private:
  void append_line(const std::vector<std::string>& fields);
  std::size_t columns_ = 0;
  std::size_t rows_ = 0;
  std::string text_;
};

/// A parsed CSV file: the header and its records, each field with its 1-based line and column,
/// so conversions report "file:line:col: ..." (LoadError).
class CsvDocument {
 public:
  struct Record {
    std::vector<std::string> fields;
    std::vector<std::pair<int, int>> positions;  ///< (line, column) of each field, 1-based
    int line = 0;                                ///< line the record starts on
  };

  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  const std::vector<Record>& records() const { return records_; }
  std::size_t size() const { return records_.size(); }

  std::optional<std::size_t> find_column(std::string_view name) const;
  /// Index of a header column; LoadError at the header line when missing.
  std::size_t column(std::string_view name) const;

  const std::string& text(std::size_t record, std::string_view column) const;
  /// A double (also "nan", "inf", "-inf"; a leading '+' allowed); LoadError at the field otherwise.
  double number(std::size_t record, std::string_view column) const;
  /// As number(), but an empty field gives std::nullopt.
  std::optional<double> optional_number(std::size_t record, std::string_view column) const;
  /// A whole number; LoadError at the field otherwise.
  std::int64_t integer(std::size_t record, std::string_view column) const;
  /// "true"/"false"/"1"/"0"; LoadError at the field otherwise.
  bool boolean(std::size_t record, std::string_view column) const;

 private:
  friend CsvDocument parse_csv(std::string_view text, std::string file);
  [[noreturn]] void fail_at(std::size_t record, std::size_t col, const std::string& msg) const;
  std::string file_;
  std::vector<std::string> header_;
  std::vector<Record> records_;
};

/// Largest CSV file read_csv accepts [bytes].
inline constexpr std::uintmax_t kMaxCsvBytes = 512ull * 1024 * 1024;

/// Parses RFC 4180 text (LF or CRLF line ends; a UTF-8 BOM is skipped; empty lines are skipped).
/// The first record is the header (non-empty, unique names). Throws LoadError(file, line, col,
/// ...) for: no header, an unterminated quoted field, text after a closing quote, a quote inside
/// an unquoted field, a bare CR, a record whose width differs from the header's.
CsvDocument parse_csv(std::string_view text, std::string file = "<input>");

/// Reads and parses a file; LoadError when it cannot be read or exceeds kMaxCsvBytes.
CsvDocument read_csv(const std::filesystem::path& path);

}  // namespace proxnav::io
