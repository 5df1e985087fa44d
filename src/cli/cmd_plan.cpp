// `proxnav plan DOMAIN PROBLEM` and `proxnav validate DOMAIN PROBLEM PLAN`: the built-in PDDL
// planner and plan validator. Exit codes: 0 ok, 1 unsolvable/invalid, 2 parse or usage error,
// 3 unsupported PDDL feature, 4 a limit reached: --timeout, or the size limits on ground actions
// and stored states (the problem may be solvable; the planner gave up).
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "number_options.hpp"
#include "proxnav/io/json_text.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav/pddl/solve.hpp"
#include "proxnav/pddl/validator.hpp"

namespace proxnav::cli {
namespace {

constexpr int kExitUnsupported = 3;
constexpr int kExitLimit = 4;  // timeout or size limit

struct PlanArgs {
  std::string domain, problem, plan_file, format = "popf";
  double timeout_s = 0.0;
  double epsilon_s = pddl::kPlanEpsilon;  ///< validate: least gap between mutex happenings
  bool optimal = false, json = false;
};

/// A file that did not load: the error on stderr, and with --json also on stdout as
/// {"status": "parse_error" | "unsupported", "reason": ...} (plus "valid": false for validate),
/// so a script reads every outcome from the JSON. Returns the exit code.
int load_failure(const PlanArgs& a, bool validating, int code, const std::string& what) {
  std::cerr << "error: " << what << "\n";
  if (a.json) {
    nlohmann::json j;
    if (validating) j["valid"] = false;
    j["status"] = code == kExitUnsupported ? "unsupported" : "parse_error";
    j["reason"] = what;
    std::cout << io::json_text(j) << "\n";
  }
  return code;
}

/// Loads domain and problem; on failure reports it (load_failure) and returns the exit code.
int load(const PlanArgs& a, bool validating, std::shared_ptr<pddl::Domain>& d, std::shared_ptr<pddl::Problem>& p) {
  try {
    d = std::make_shared<pddl::Domain>(pddl::read_domain_file(a.domain));
    p = std::make_shared<pddl::Problem>(pddl::read_problem_file(*d, a.problem));
  } catch (const pddl::UnsupportedFeature& e) {
    return load_failure(a, validating, kExitUnsupported, e.what());
  } catch (const LoadError& e) {
    return load_failure(a, validating, kExitInputError, e.what());
  }
  return kExitOk;
}

int run_plan(const PlanArgs& a) {
  std::shared_ptr<pddl::Domain> d;
  std::shared_ptr<pddl::Problem> p;
  if (int rc = load(a, false, d, p)) return rc;
  pddl::SearchOptions so;
  so.mode = a.optimal ? pddl::SearchMode::Optimal : pddl::SearchMode::Greedy;
  so.timeout_s = a.timeout_s;
  const pddl::SolveResult r = pddl::solve(d, p, so);
  const bool solved = r.status == pddl::SearchStatus::Solved;
  if (a.json) {
    nlohmann::json j;
    j["status"] = pddl::to_string(r.status);
    if (!solved) j["reason"] = r.reason;
    j["expanded"] = r.expanded;
    j["generated"] = r.generated;
    j["time_s"] = r.time_s;
    if (solved) {
      j["cost"] = r.plan.cost;
      j["makespan_s"] = r.plan.makespan_s;
      j["steps"] = nlohmann::json::array();
      for (const auto& s : r.plan.steps)
        j["steps"].push_back({{"start_s", s.start_s}, {"action", s.action}, {"args", s.args}, {"duration_s", s.duration_s}});
    }
    std::cout << io::json_text(j) << "\n";
  } else if (solved) {
    std::cout << (a.format == "classical" ? pddl::format_classical(r.plan) : pddl::format_popf(r.plan));
  }
  switch (r.status) {
    case pddl::SearchStatus::Solved: return kExitOk;
    case pddl::SearchStatus::Unsolvable:
      std::cerr << "error: " << a.problem << ": unsolvable: " << r.reason << "\n";
      return kExitFailure;
    case pddl::SearchStatus::Timeout:
      std::cerr << "error: " << a.problem << ": timeout: no plan within " << a.timeout_s << " s\n";
      return kExitLimit;
    case pddl::SearchStatus::LimitReached:
      std::cerr << "error: " << a.problem << ": " << r.reason << "\n";
      return kExitLimit;
  }
  return kExitFailure;
}

int run_validate(const PlanArgs& a) {
  std::shared_ptr<pddl::Domain> d;
  std::shared_ptr<pddl::Problem> p;
  if (int rc = load(a, true, d, p)) return rc;
  std::vector<pddl::PlanLine> lines;
  try {
    lines = pddl::parse_plan_text(pddl::read_text_file(a.plan_file, 16u << 20), a.plan_file);
  } catch (const LoadError& e) {
    return load_failure(a, true, kExitInputError, e.what());
  }
  const std::size_t n = lines.size();
  const pddl::ValidationResult v = pddl::validate_plan(*d, *p, std::move(lines), a.epsilon_s);
  if (a.json) {
    nlohmann::json j{{"valid", v.valid}, {"status", v.valid ? "valid" : "invalid"}, {"steps", n}, {"cost", v.cost}};
    if (!v.valid) j["reason"] = v.reason, j["line"] = v.line;
    std::cout << io::json_text(j) << "\n";
  }
  if (!v.valid) {
    std::cerr << "error: " << a.plan_file;
    if (v.line > 0) std::cerr << ":" << v.line;
    std::cerr << ": invalid plan: " << v.reason << "\n";
    return kExitFailure;
  }
  if (!a.json) std::cout << "valid: " << n << " steps, cost " << v.cost << "\n";
  return kExitOk;
}

void register_plan(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<PlanArgs>();
  auto* plan = app.add_subcommand("plan", "Plan a PDDL problem (exit 0 solved, 1 unsolvable, 2 parse error, "
                                          "3 unsupported feature, 4 timeout or size limit)");
  plan->add_option("domain", args->domain, "PDDL domain file")->required();
  plan->add_option("problem", args->problem, "PDDL problem file")->required();
  plan->add_option("--timeout", args->timeout_s, "Time limit for grounding + search [s] (0 = none)")
      ->check(kNonNegativeNumber);
  plan->add_flag("--optimal", args->optimal, "A* with h_max: fewest actions (or least total-cost)");
  plan->add_option("--format", args->format, "popf (timed, default) or classical")
      ->check(CLI::IsMember({"popf", "classical"}));
  plan->add_flag("--json", args->json, "Print the result as JSON");
  plan->callback([args, &ctx] { ctx.exit_code = run_plan(*args); });

  auto vargs = std::make_shared<PlanArgs>();
  auto* val = app.add_subcommand("validate", "Check a plan (popf or classical lines) against a PDDL problem "
                                             "(exit 0 valid, 1 invalid, 2 parse error, 3 unsupported feature)");
  val->add_option("domain", vargs->domain, "PDDL domain file")->required();
  val->add_option("problem", vargs->problem, "PDDL problem file")->required();
  val->add_option("plan", vargs->plan_file, "Plan file")->required();
  val->add_option("--epsilon", vargs->epsilon_s,
                  "Least gap between mutex happenings of a timed plan [s] (PDDL 2.1; 0 = no check)")
      ->check(kNonNegativeNumber)
      ->capture_default_str();
  val->add_flag("--json", vargs->json, "Print the result as JSON");
  val->callback([vargs, &ctx] { ctx.exit_code = run_validate(*vargs); });
}

const RegisterCommand kReg(&register_plan);

}  // namespace
}  // namespace proxnav::cli
