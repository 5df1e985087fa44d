// RFC 4180 CSV writer and reader with located errors.
#include "proxnav/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>
#include <unordered_set>

#include "proxnav/common/atomic_file.hpp"
#include "proxnav/common/load_error.hpp"
#include "proxnav/common/read_file.hpp"

namespace proxnav::io {

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, res.ptr);
}

std::string csv_field(std::string_view text) {
  const bool needs_quotes = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                            (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs_quotes) return std::string(text);
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

CsvWriter::CsvWriter(std::vector<std::string> header) : columns_(header.size()) {
  append_line(header);
}

void CsvWriter::add_row(const std::vector<std::string>& fields) {
  if (fields.size() != columns_) {
    throw std::invalid_argument("CSV row has " + std::to_string(fields.size()) +
                                " fields, header has " + std::to_string(columns_));
  }
  append_line(fields);
  ++rows_;
}

void CsvWriter::append_line(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) text_ += ',';
    text_ += csv_field(fields[i]);
  }
  text_ += '\n';
}

void CsvWriter::write(const std::filesystem::path& path) const { write_file_atomic(path, text_); }

// ---------------------------------------------------------------------------------------------
// Reader

std::optional<std::size_t> CsvDocument::find_column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  return std::nullopt;
}

std::size_t CsvDocument::column(std::string_view name) const {
  if (auto i = find_column(name)) return *i;
  throw LoadError(file_, 1, 0, "missing column '" + std::string(name) + "'");
}

void CsvDocument::fail_at(std::size_t record, std::size_t col, const std::string& msg) const {
  const auto [line, column] = records_.at(record).positions.at(col);
  throw LoadError(file_, line, column, msg);
}

const std::string& CsvDocument::text(std::size_t record, std::string_view name) const {
  return records_.at(record).fields.at(column(name));
}

namespace {

bool parse_double_text(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

}  // namespace

double CsvDocument::number(std::size_t record, std::string_view name) const {
  const std::size_t c = column(name);
  const std::string& s = records_.at(record).fields.at(c);
  double v = 0.0;
  if (!parse_double_text(s, v)) {
    fail_at(record, c, "column '" + std::string(name) + "': expected a number, got '" + s + "'");
  }
  return v;
}

std::optional<double> CsvDocument::optional_number(std::size_t record,
                                                   std::string_view name) const {
  if (text(record, name).empty()) return std::nullopt;
  return number(record, name);
}

std::int64_t CsvDocument::integer(std::size_t record, std::string_view name) const {
  const std::size_t c = column(name);
  std::string_view s = records_.at(record).fields.at(c);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) {
    fail_at(record, c,
            "column '" + std::string(name) + "': expected a whole number, got '" +
                records_.at(record).fields.at(c) + "'");
  }
  return v;
}

bool CsvDocument::boolean(std::size_t record, std::string_view name) const {
  const std::size_t c = column(name);
  const std::string& s = records_.at(record).fields.at(c);
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  fail_at(record, c, "column '" + std::string(name) + "': expected true or false, got '" + s + "'");
}

CsvDocument parse_csv(std::string_view text, std::string file) {
  CsvDocument doc;
  doc.file_ = std::move(file);
  std::size_t i = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  int line = 1, col = 1;  // of text[i]
  const std::size_t n = text.size();
  auto fail = [&](int l, int c, const std::string& msg) { throw LoadError(doc.file_, l, c, msg); };
  auto at_line_end = [&](std::size_t k) { return k >= n || text[k] == '\n' || text[k] == '\r'; };
  // Consumes a line end at i (LF or CRLF); a CR without LF is an error.
  auto eat_line_end = [&] {
    if (i >= n) return;
    if (text[i] == '\r') {
      if (i + 1 >= n || text[i + 1] != '\n') fail(line, col, "bare CR (quote fields that hold one)");
      ++i;
    }
    ++i;
    ++line;
    col = 1;
  };

  bool have_header = false;
  while (i < n) {
    if (text[i] == '\n' || (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n')) {
      eat_line_end();  // empty line
      continue;
    }
    CsvDocument::Record rec;
    rec.line = line;
    for (;;) {  // one field per iteration
      const int fl = line, fc = col;
      std::string field;
      if (i < n && text[i] == '"') {
        ++i;
        ++col;
        for (;;) {
          if (i >= n) fail(fl, fc, "unterminated quoted field (missing closing '\"')");
          const char c = text[i];
          if (c == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              field += '"';
              i += 2;
              col += 2;
              continue;
            }
            ++i;
            ++col;
            break;
          }
          field += c;
          ++i;
          if (c == '\n') {
            ++line;
            col = 1;
          } else {
            ++col;
          }
        }
        if (i < n && text[i] != ',' && !at_line_end(i)) {
          fail(line, col, "expected ',' or end of line after a closing quote");
        }
      } else {
        while (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          if (text[i] == '"') fail(line, col, "quote inside an unquoted field (quote the whole field)");
          field += text[i];
          ++i;
          ++col;
        }
      }
      rec.fields.push_back(std::move(field));
      rec.positions.emplace_back(fl, fc);
      if (i < n && text[i] == ',') {
        ++i;
        ++col;
        continue;
      }
      eat_line_end();
      break;
    }
    if (!have_header) {
      std::unordered_set<std::string> seen;
      for (std::size_t k = 0; k < rec.fields.size(); ++k) {
        const auto [l, c] = rec.positions[k];
        if (rec.fields[k].empty()) fail(l, c, "empty column name in the header");
        if (!seen.insert(rec.fields[k]).second) {
          fail(l, c, "duplicate column '" + rec.fields[k] + "'");
        }
      }
      doc.header_ = std::move(rec.fields);
      have_header = true;
      continue;
    }
    if (rec.fields.size() != doc.header_.size()) {
      fail(rec.line, 1, "expected " + std::to_string(doc.header_.size()) + " fields, found " +
                            std::to_string(rec.fields.size()));
    }
    doc.records_.push_back(std::move(rec));
  }
  if (!have_header) fail(1, 1, "empty CSV, expected a header row");
  return doc;
}

CsvDocument read_csv(const std::filesystem::path& path) {
  return parse_csv(read_file_limited(path, kMaxCsvBytes), path.string());
}

}  // namespace proxnav::io
