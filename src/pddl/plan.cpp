// Plan scheduling, text output in popf/classical form, and the plan-file reader.
// GCC 12 reports a false -Wrestrict inside std::string concatenation inlined from LoadError::format
// (GCC bug 105329); the code is correct.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
#include "proxnav/pddl/plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "proxnav/common/load_error.hpp"

namespace proxnav::pddl {

Plan schedule(const Task& task, const std::vector<int>& ops, double epsilon_s) {
  Plan p;
  const double eps_us = std::round(epsilon_s * 1e6);
  double end_us = 0.0;  // the previous step's end, on the microsecond grid
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const GroundAction& a = task.actions()[ops[k]];
    PlanStep s;
    s.op = ops[k];
    s.action = task.domain().actions[a.action].name;
    for (int o : a.args) s.args.push_back(task.problem().objects[o].name);
    const double start_us = k == 0 ? 0.0 : end_us + eps_us;
    s.start_s = start_us / 1e6;
    s.duration_s = a.duration_s;
    end_us = std::round((s.start_s + s.duration_s) * 1e6);
    p.makespan_s = s.start_s + s.duration_s;
    p.cost += a.cost;
    p.steps.push_back(std::move(s));
  }
  return p;
}

std::string plan_time_text(double t_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t_s);
  std::string s = buf;
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos) return s;
  while (s.size() > dot + 4 && s.back() == '0') s.pop_back();
  return s;
}

namespace {
std::string call(const PlanStep& s) {
  std::string out = "(" + s.action;
  for (const auto& a : s.args) out += " " + a;
  return out + ")";
}
}  // namespace

std::string format_popf(const Plan& plan) {
  std::string out = ";;;; Solution Found\n";
  for (const auto& s : plan.steps) {
    out += plan_time_text(s.start_s) + ": " + call(s) + "  [" + plan_time_text(s.duration_s) + "]\n";
  }
  return out;
}

std::string format_classical(const Plan& plan) {
  std::string out;
  for (const auto& s : plan.steps) out += call(s) + "\n";
  return out;
}

std::size_t number_prefix(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - from;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    const std::size_t mark = i++;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) i = mark;  // "5e" or "5e+": the number is "5"
  }
  return i;
}

std::optional<double> parse_number(std::string_view s) {
  if (s.empty() || number_prefix(s) != s.size()) return std::nullopt;
  // A decimal number only: strtod reads it exactly as written (and no further).
  const std::string text(s);
  return std::strtod(text.c_str(), nullptr);
}

std::vector<PlanLine> parse_plan_text(std::string_view text, const std::string& file) {
  std::vector<PlanLine> out;
  if (text.size() > (16u << 20)) throw LoadError(file, 0, 0, "plan file too large");
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  const std::string too_long = kMaxPlanTimeWhy;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (const auto c = line.find(';'); c != std::string_view::npos) line = line.substr(0, c);
    std::size_t i = 0;
    auto skip_ws = [&] {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    };
    auto fail_at = [&](std::size_t at, const std::string& msg) {
      throw LoadError(file, line_no, static_cast<int>(at + 1), msg);
    };
    auto fail = [&](const std::string& msg) { fail_at(i, msg); };
    skip_ws();
    if (i == line.size()) continue;
    const std::size_t first = i;  // the start time, or the '(' of a step without one
    PlanLine pl;
    pl.line = line_no;
    if (line[i] != '(') {
      // "T:" prefix.
      const std::size_t time_at = i;  // a bad time is reported where it is written
      const std::string_view rest = line.substr(i);
      const std::string_view word = rest.substr(0, std::min(rest.find_first_of(": \t\r\v\f("), rest.size()));
      const std::size_t n = number_prefix(word);
      if (n == 0) fail("expected '(' or a start time such as '0.000:'");
      if (n != word.size()) fail("expected a start time such as '0.000:', got '" + std::string(word) + "'");
      const double t = *parse_number(word);
      if (!std::isfinite(t)) fail_at(time_at, "expected a finite start time");
      i += n;
      skip_ws();
      if (i >= line.size() || line[i] != ':') fail("expected ':' after the start time");
      ++i;
      skip_ws();
      if (t < 0) fail_at(time_at, "expected a non-negative start time");
      if (t > kMaxPlanTime) fail_at(time_at, "expected a start time of at most 1e9 s (" + too_long + ")");
      pl.start_s = t;
    }
    if (i >= line.size() || line[i] != '(') fail("expected '(' to start an action such as (move r1 a b)");
    pl.column = static_cast<int>(i + 1);
    ++i;
    std::vector<std::string> words;
    for (;;) {
      skip_ws();
      if (i >= line.size()) fail("expected ')' to close the action");
      if (line[i] == ')') {
        ++i;
        break;
      }
      if (line[i] == '(') fail("expected an object name, found '('");
      std::string w;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != ')' && line[i] != '(')
        w.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(line[i++]))));
      words.push_back(std::move(w));
    }
    if (words.empty()) fail("expected an action name after '('");
    pl.action = words[0];
    pl.args.assign(words.begin() + 1, words.end());
    skip_ws();
    if (i < line.size()) {
      if (line[i] != '[') fail("expected '[DURATION]' or end of line");
      ++i;
      skip_ws();  // "[ 10.000 ]": blanks on both sides, as around the action's words
      const std::string_view rest = line.substr(i);
      const std::string_view written = rest.substr(0, std::min(rest.find_first_of("] \t\r\v\f"), rest.size()));
      const auto d_read = parse_number(written);
      if (!d_read) fail("expected a duration number" + (written.empty() ? std::string() : ", got '" + std::string(written) + "'"));
      const double d = *d_read;
      if (!std::isfinite(d)) fail("expected a finite duration");
      if (d > kMaxPlanTime) fail("expected a duration of at most 1e9 s (" + too_long + ")");
      // "[10.]" gives no decimal, as "[10]" does: both are checked to the microsecond (a trailing
      // '.' counted as 0 decimals, which allowed +-0.5 s).
      if (const auto dot = written.find('.'); dot != std::string_view::npos && dot + 1 < written.size() &&
                                              written.find_first_of("eE") == std::string_view::npos)
        pl.duration_decimals = static_cast<int>(written.size() - dot - 1);
      i += written.size();
      skip_ws();
      if (i >= line.size() || line[i] != ']') fail("expected ']' after the duration");
      ++i;
      skip_ws();
      if (i < line.size()) fail("expected end of line");
      pl.duration_s = d;
    }
    // A plan is timed (every step has its start) or sequential (none has): a start written on
    // some lines only would be dropped or made up.
    if (!out.empty() && pl.start_s.has_value() != out.front().start_s.has_value()) {
      const bool timed = out.front().start_s.has_value();
      fail_at(first, timed ? "expected a start time such as '0.000:' before the action, as line " +
                                         std::to_string(out.front().line) +
                                         " has: a plan gives start times for all its steps or for none"
                                   : "expected no start time, as line " + std::to_string(out.front().line) +
                                         " has none: a plan gives start times for all its steps or for none");
    }
    out.push_back(std::move(pl));
  }
  return out;
}

}  // namespace proxnav::pddl
