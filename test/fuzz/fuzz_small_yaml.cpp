// Fuzz target: the smaller YAML files. The same text goes to the walls, profiles, navigation
// parameters and Nav2 social-parameters loaders (each must succeed or give a LoadError).
#include "fuzz_common.hpp"
#include "proxnav/io/nav2_params.hpp"
#include "proxnav/io/navigation_yaml.hpp"
#include "proxnav/io/profile_yaml.hpp"
#include "proxnav/io/walls_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = proxnav::fuzz::as_text(data, size);
  using proxnav::fuzz::expect_load_error_only;
  expect_load_error_only([&] { (void)proxnav::io::parse_walls(text, "fuzz_walls.yaml"); });
  expect_load_error_only([&] { (void)proxnav::io::parse_profiles_text(text, "fuzz_profiles.yaml"); });
  expect_load_error_only([&] { (void)proxnav::io::parse_navigator_params_text(text, "fuzz_nav.yaml", ""); });
  expect_load_error_only([&] { (void)proxnav::io::parse_nav2_social_text(text, "fuzz_nav2.yaml"); });
  return 0;
}
