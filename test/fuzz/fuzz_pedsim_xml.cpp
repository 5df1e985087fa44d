// Fuzz target: PedSim scenario XML -> io::parse_pedsim_xml (success or LoadError only).
#include "fuzz_common.hpp"
#include "proxnav/io/pedsim_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] { (void)proxnav::io::parse_pedsim_xml(text, "fuzz.xml", 1); });
  return 0;
}
