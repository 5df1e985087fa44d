#!/usr/bin/env bash
# Installs every Debian package proxnav needs to build, test and benchmark (see README "Dependencies").
set -euo pipefail
pkgs=(
  build-essential cmake pkg-config
  libeigen3-dev          # geometry: poses, rotations
  libompl-dev            # sampling-based planner behind the GlobalPlanner interface
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev  # named by OMPL's CMake
  libcli11-dev           # command line
  libspdlog-dev libfmt-dev  # logging
  libyaml-cpp-dev        # configuration, scenarios, missions, map_server YAML
  libgtest-dev googletest   # unit tests
  libbenchmark-dev       # benchmarks
  libpng-dev             # raw costmap PNG / PGM-free map images
  libcairo2-dev fonts-dejavu-core  # figures with text (plots, legends)
  nlohmann-json3-dev     # JSON output
  libpugixml-dev         # PedSim scenario XML
)
# Optional: clang with libFuzzer and the sanitizer runtimes, only for scripts/fuzz.sh
# (which sets PROXNAV_FUZZ_DEPS=1). The normal build and test need none of it.
if [ "${PROXNAV_FUZZ_DEPS:-0}" = 1 ]; then
  pkgs+=(clang libclang-rt-14-dev)
fi
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update
  $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
