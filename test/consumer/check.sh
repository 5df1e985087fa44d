#!/usr/bin/env bash
# check.sh BUILD_DIR WORK_DIR: installs the build into WORK_DIR/prefix, builds this consumer
# project against it with find_package(proxnav) and runs its test; then configures the project
# with proxnav's source tree under add_subdirectory (configure and generate only: building the
# library a second time would take minutes).
set -euo pipefail
build=$1 work=$2 here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/build"
"$work/build/goal_selection_test"
cmake -S "$here" -B "$work/subdirectory" -DPROXNAV_SOURCE="$here/../.." >/dev/null
grep -q 'PROXNAV_BUILD_TESTS:BOOL=OFF' "$work/subdirectory/CMakeCache.txt"
grep -q 'PROXNAV_BUILD_CLI:BOOL=OFF' "$work/subdirectory/CMakeCache.txt"
if grep -q '^CLI11_DIR:\|^spdlog_DIR:' "$work/subdirectory/CMakeCache.txt"; then
  echo "add_subdirectory looked for CLI11 or spdlog, which only the tool needs" >&2
  exit 1
fi
echo "add_subdirectory: configured, proxnav's own tool and tests off (no CLI11, no spdlog)"
