// Fuzz target: map_server YAML + image -> io::parse_map_server. The input is the YAML text, then
// a line "%%IMAGE%%", then the PGM/PNG bytes (no marker: the image is empty).
#include <string_view>

#include "fuzz_common.hpp"
#include "proxnav/io/map_server.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = proxnav::fuzz::as_text(data, size);
  constexpr std::string_view kMarker = "\n%%IMAGE%%\n";
  const std::size_t at = input.find(kMarker);
  const std::string yaml = input.substr(0, at);
  const std::string image = at == std::string::npos ? std::string() : input.substr(at + kMarker.size());
  proxnav::fuzz::expect_load_error_only([&] { (void)proxnav::io::parse_map_server(yaml, "fuzz_map.yaml", image); });
  return 0;
}
