// Fuzz target: mission YAML -> io::parse_mission_yaml, relative paths resolved in
// scenarios/missions/ so the bundled scenario, domain and problem files can be referenced.
#include "fuzz_common.hpp"
#include "proxnav/io/mission_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  proxnav::fuzz::expect_load_error_only([&] {
    (void)proxnav::io::parse_mission_yaml(text, "fuzz_mission.yaml",
                                          PROXNAV_SOURCE_DIR "/scenarios/missions");
  });
  return 0;
}
