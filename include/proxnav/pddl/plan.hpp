// A scheduled plan (start times and durations per step), its popf/classical text forms, and the
// plan-file reader used by `proxnav validate`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "proxnav/pddl/task.hpp"

namespace proxnav::pddl {

/// Gap between the end of one action and the start of the next [s] (popf's epsilon).
inline constexpr double kPlanEpsilon = 0.001;

/// Longest duration, latest start and longest makespan a plan may hold [s] (about 31.7 years).
/// Times are kept on a microsecond grid in doubles, which stays exact up to about 2.2e9 s; beyond
/// it a printed time no longer reads back as the time scheduled.
inline constexpr double kMaxPlanTime = 1e9;
/// Why kMaxPlanTime, as the messages that refuse a time beyond it say.
inline constexpr const char* kMaxPlanTimeWhy = "times are kept to the microsecond, which doubles hold exactly only that far";

/// One scheduled step. `op` indexes Task::actions(); its GroundAction holds the at-start /
/// over-all / at-end conditions and at-start / at-end effects as ground facts.
struct PlanStep {
  int op = -1;
  std::string action;              ///< action name
  std::vector<std::string> args;   ///< argument object names
  double start_s = 0.0;            ///< [s]
  double duration_s = 0.0;         ///< [s] (0 for plain actions)
};

struct Plan {
  std::vector<PlanStep> steps;
  double cost = 0.0;        ///< sum of action costs (number of actions without :action-costs)
  double makespan_s = 0.0;  ///< [s] end of the last step
};

/// Schedules `ops` sequentially: the first step starts at 0, each next one at the previous
/// step's end + epsilon (one robot does one thing at a time, as PlanSys2 executes it). Start
/// times lie on whole microseconds, the grid `validate` compares times on, and each start is
/// epsilon after the previous end as validate computes it (printed start + duration, rounded to
/// the microsecond), so a printed plan validates whatever its durations (0.3333333 s).
Plan schedule(const Task& task, const std::vector<int>& ops, double epsilon_s = kPlanEpsilon);

/// A plan time or duration as written in plans and messages: three decimals, more (up to the
/// microsecond) when they are needed: "10.000", "10.0005", "0.333333".
std::string plan_time_text(double t_s);

/// ";;;; Solution Found" then "0.000: (approach r1 p1)  [5.000]" lines (times as plan_time_text).
std::string format_popf(const Plan& plan);
/// "(approach r1 p1)" lines.
std::string format_classical(const Plan& plan);

/// One line of a plan file, in popf ("T: (a x y) [D]") or classical ("(a x y)") form.
struct PlanLine {
  std::string action;
  std::vector<std::string> args;
  std::optional<double> start_s;
  std::optional<double> duration_s;
  /// Digits after the duration's decimal point as written ("[0.333]" 3), or -1 (none written,
  /// "[10]" and "[10.]" alike, or an exponent form such as "[1e-3]"): a popf plan rounds
  /// durations to three decimals.
  int duration_decimals = -1;
  int line = 0;    ///< 1-based line in the file
  int column = 0;  ///< 1-based column of '('
};

/// Length of the number that starts `s` (0 if none): an optional sign, then digits with an
/// optional '.' and more digits, or '.' and digits, then an optional exponent (e or E, optional
/// sign, digits). PDDL's numbers are decimals; strtod also read hex (0x10), nan, inf and
/// infinity, so an object named nan was taken for a number and [0x10] for a duration.
std::size_t number_prefix(std::string_view s);
/// `s` as a number when all of it is one (number_prefix), else nullopt. Out of range is +-inf.
std::optional<double> parse_number(std::string_view s);

/// Reads plan text (';' comments and blank lines ignored; names lower-cased). Throws LoadError
/// with file:line:col on a malformed line, on a plan that gives start times for some steps but
/// not for others, and on a time or duration beyond kMaxPlanTime.
std::vector<PlanLine> parse_plan_text(std::string_view text, const std::string& file = "<plan>");

}  // namespace proxnav::pddl
