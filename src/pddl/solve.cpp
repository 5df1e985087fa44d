// ground -> search -> schedule -> lifted validation.
#include "proxnav/pddl/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "proxnav/pddl/validator.hpp"

namespace proxnav::pddl {
namespace {

/// The predicates `e` adds (positive = true) or deletes, through conjunctions and foralls.
void literals(const Effect& e, bool positive, std::vector<int>& out) {
  if (e.kind == EffectKind::Literal && e.positive == positive) out.push_back(e.predicate);
  for (const auto& c : e.children) literals(c, positive, out);
}

/// A durative action whose at-start effect adds a predicate its at-end effect deletes: the fact
/// holds only while it runs, so another action that needs it must overlap it, which sequential
/// plans never do. Returns "(light) while light-match runs" (arguments as "...") for the first
/// one, else "".
std::string window_fact(const Domain& d) {
  for (const auto& a : d.actions) {
    if (!a.durative) continue;
    std::vector<int> added, deleted;
    literals(a.start_effect, true, added);
    literals(a.end_effect, false, deleted);
    for (int p : added) {
      if (std::find(deleted.begin(), deleted.end(), p) == deleted.end()) continue;
      const Predicate& pred = d.predicates[static_cast<std::size_t>(p)];
      return "(" + pred.name + (pred.params.empty() ? "" : " ...") + ") while " + a.name + " runs";
    }
  }
  return "";
}

}  // namespace

SolveResult solve(std::shared_ptr<const Domain> domain, std::shared_ptr<const Problem> problem,
                  const SearchOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  SolveResult r;
  GroundingOptions go;
  go.deadline = deadline_after(t0, options.timeout_s);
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
  if (go.deadline) {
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
  if (s.status == SearchStatus::Timeout) {
    // The search had what grounding left of the limit; name the limit the caller gave.
    char buf[48];
    std::snprintf(buf, sizeof buf, "%g", options.timeout_s);
    r.reason = std::string("timeout after ") + buf + " s";
  }
  if (s.status == SearchStatus::Unsolvable) {
    // The verdict is about sequential plans; say so where the domain may need overlap.
    if (const std::string w = window_fact(*domain); !w.empty())
      r.reason += " with sequential plans; the planner does not overlap durative actions, and this domain has a fact "
                  "that holds only while an action runs: " + w;
  }
  r.expanded = s.expanded;
  r.generated = s.generated;
  if (s.status == SearchStatus::Solved) {
    r.plan = schedule(*g.task, s.plan);
    if (r.plan.makespan_s > kMaxPlanTime) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%g", r.plan.makespan_s);
      r.status = SearchStatus::LimitReached;
      r.reason = std::string("the plan found ends at ") + buf +
                 " s, after 1e9 s: plan " + kMaxPlanTimeWhy;
      r.plan = {};
      r.time_s = elapsed();
      return r;
    }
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
