// ground -> search -> schedule -> lifted validation.
#include "proxnav/pddl/solve.hpp"

#include <chrono>

#include "proxnav/pddl/validator.hpp"

namespace proxnav::pddl {

SolveResult solve(std::shared_ptr<const Domain> domain, std::shared_ptr<const Problem> problem,
                  const SearchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  SolveResult r;
  GroundingOptions go;
  if (options.timeout_s > 0)
    go.deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  GroundResult g = ground(domain, problem, go);
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  if (!g.task) {
    r.status = g.timed_out ? SearchStatus::Timeout : SearchStatus::LimitReached;
    r.reason = g.timed_out ? "timeout while grounding" : "grounding: " + g.error;
    r.time_s = elapsed();
    return r;
  }
  r.task = g.task;
  SearchOptions so = options;
  if (options.timeout_s > 0) {
    so.timeout_s = options.timeout_s - elapsed();
    if (so.timeout_s <= 0) {
      r.status = SearchStatus::Timeout;
      r.reason = "timeout while grounding";
      r.time_s = elapsed();
      return r;
    }
  }
  const SearchResult s = search(*g.task, g.task->initial_state(), g.task->goal(), so);
  r.status = s.status;
  r.reason = s.reason;
  r.expanded = s.expanded;
  r.generated = s.generated;
  if (s.status == SearchStatus::Solved) {
    r.plan = schedule(*g.task, s.plan);
    std::vector<PlanLine> lines;
    for (const auto& st : r.plan.steps) {
      PlanLine l;
      l.action = st.action;
      l.args = st.args;
      l.start_s = st.start_s;
      l.duration_s = st.duration_s;
      lines.push_back(std::move(l));
    }
    const ValidationResult v = validate_plan(*domain, *problem, std::move(lines));
    if (!v.valid) {
      r.status = SearchStatus::LimitReached;
      r.reason = "internal error: the plan found failed validation: " + v.reason;
    }
  }
  r.time_s = elapsed();
  return r;
}

}  // namespace proxnav::pddl
