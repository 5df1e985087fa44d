// Fuzz target: PDDL domain text -> pddl::parse_domain (success or LoadError only).
#include "fuzz_common.hpp"
#include "proxnav/pddl/reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] { (void)proxnav::pddl::parse_domain(text, "fuzz_domain.pddl"); });
  return 0;
}
