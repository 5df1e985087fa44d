// Fuzz target: PDDL problem text for the bundled domain (domains/social_nav.pddl) ->
// pddl::parse_problem (success or LoadError only).
#include "fuzz_common.hpp"
#include "proxnav/pddl/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const proxnav::pddl::Domain domain =
      proxnav::pddl::read_domain_file(PROXNAV_SOURCE_DIR "/domains/social_nav.pddl");
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only(
      [&] { (void)proxnav::pddl::parse_problem(domain, text, "fuzz_problem.pddl"); });
  return 0;
}
