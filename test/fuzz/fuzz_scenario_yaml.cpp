// Fuzz target: scenario YAML -> io::parse_scenario_yaml, relative paths resolved in scenarios/.
#include "fuzz_common.hpp"
#include "proxnav/io/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] {
    (void)proxnav::io::parse_scenario_yaml(text, "fuzz_scenario.yaml", PROXNAV_SOURCE_DIR "/scenarios");
  });
  return 0;
}
