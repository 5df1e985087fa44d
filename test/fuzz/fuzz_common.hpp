// Shared harness of the proxnav fuzz targets (test/fuzz/fuzz_*.cpp, built with PROXNAV_FUZZ=ON).
// A loader may succeed or throw proxnav::LoadError; anything else escaping is a bug and aborts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "proxnav/common/load_error.hpp"

namespace proxnav::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `load()`; a LoadError must carry a message, any other exception traps (libFuzzer then
/// saves the input as crash-*). With PROXNAV_FUZZ_PRINT=1 in the environment the outcome is
/// printed ("ok" or the message the user would see), e.g. `PROXNAV_FUZZ_PRINT=1 fuzz_x FILE...`.
template <class F>
void expect_load_error_only(F&& load) {
  static const bool print = std::getenv("PROXNAV_FUZZ_PRINT") != nullptr;
  try {
    load();
    if (print) std::fprintf(stderr, "PROXNAV_FUZZ_PRINT ok\n");
  } catch (const LoadError& e) {
    if (print) std::fprintf(stderr, "PROXNAV_FUZZ_PRINT %s\n", e.what());
    if (e.message().empty()) {
      std::fprintf(stderr, "LoadError without a message: %s\n", e.what());
      __builtin_trap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exception other than LoadError escaped the loader: %s\n", e.what());
    __builtin_trap();
  } catch (...) {
    std::fprintf(stderr, "non-standard exception escaped the loader\n");
    __builtin_trap();
  }
}

}  // namespace proxnav::fuzz
