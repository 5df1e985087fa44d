#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (GCC,
# RelWithDebInfo) into build-asan/ and runs it (ctest -LE slow). Any sanitizer report fails a test.
# test_cli runs the proxnav binary of the same build, so the CLI is checked too.
# Env: BUILD_DIR (build-asan), JOBS (2), SANITIZE_CXX (c++).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-asan}
scripts/install-deps.sh
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${SANITIZE_CXX:-c++}" \
  -DPROXNAV_SANITIZE=ON -DPROXNAV_BUILD_TESTS=ON -DPROXNAV_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD_DIR" -j"${JOBS:-2}"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$(pwd)/scripts/lsan-suppressions.txt:print_suppressions=0}
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"${JOBS:-2}" -LE slow
