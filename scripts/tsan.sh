#!/usr/bin/env bash
# Builds the test binaries that exercise threads with ThreadSanitizer (GCC, RelWithDebInfo) into
# build-tsan/ and runs them: the helper thread (test_common, test_costmap, test_proxemics),
# OMPL's planner threads (test_navigation), the experiments' parallel iterations (test_mission)
# and a whole walkers run with and without a helper (test_io). Any data race reported fails the
# test.
# Env: BUILD_DIR (build-tsan), JOBS (2).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-tsan}
scripts/install-deps.sh
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPROXNAV_TSAN=ON \
  -DPROXNAV_BUILD_TESTS=ON -DPROXNAV_BUILD_BENCH=OFF >/dev/null
targets=(test_common test_costmap test_proxemics test_navigation test_mission test_io)
cmake --build "$BUILD_DIR" -j"${JOBS:-2}" --target "${targets[@]}"
export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}
# Each binary runs whole (from the source root, as under ctest); the first failure stops.
for t in "${targets[@]}"; do
  echo "== $t"
  "$BUILD_DIR/$t" --gtest_brief=1
done
