// Fuzz target: plan text -> pddl::parse_plan_text, then validate_plan against the bundled
// approach-and-return task (what `proxnav validate` does). Success or LoadError only.
#include "fuzz_common.hpp"
#include "proxnav/pddl/plan.hpp"
#include "proxnav/pddl/reader.hpp"
#include "proxnav/pddl/validator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const proxnav::pddl::Domain domain =
      proxnav::pddl::read_domain_file(PROXNAV_SOURCE_DIR "/domains/social_nav.pddl");
  static const proxnav::pddl::Problem problem = proxnav::pddl::read_problem_file(
      domain, PROXNAV_SOURCE_DIR "/domains/problems/mission_approach_and_return.pddl");
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] {
    auto lines = proxnav::pddl::parse_plan_text(text, "fuzz_plan.txt");
    (void)proxnav::pddl::validate_plan(domain, problem, std::move(lines));
  });
  return 0;
}
