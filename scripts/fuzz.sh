#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into build-fuzz/ and runs each for a bounded
# time on a copy of its seed corpus (test/fuzz/corpus/<target>/). Fails on any crash, hang,
# out-of-memory or sanitizer report and says where the input was saved.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 30)] [TARGET...]   e.g. fuzz.sh 600 fuzz_pddl_domain
# Env: BUILD_DIR (build-fuzz), JOBS (2), FUZZ_CXX (clang++), FUZZ_ARGS (extra libFuzzer flags),
#      FUZZ_SEED (libFuzzer's -seed, default 1: the same sequence of inputs every run, how far it
#      gets depends on the machine's speed; set another seed to explore elsewhere).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
SECONDS_PER_TARGET=${1:-30}
shift || true
case "$SECONDS_PER_TARGET" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS_PER_TARGET must be a whole number, got '$SECONDS_PER_TARGET'" >&2; exit 2;; esac
BUILD_DIR=${BUILD_DIR:-build-fuzz}
case "$BUILD_DIR" in /*) ;; *) BUILD_DIR="$ROOT/$BUILD_DIR";; esac

PROXNAV_FUZZ_DEPS=1 scripts/install-deps.sh

if [ $# -gt 0 ]; then
  targets=("$@")
else
  targets=()
  for f in test/fuzz/fuzz_*.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi
for t in "${targets[@]}"; do
  [ -f "test/fuzz/$t.cpp" ] || { echo "fuzz.sh: no such target '$t' (test/fuzz/$t.cpp)" >&2; exit 2; }
done

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="${FUZZ_CXX:-clang++}" \
  -DPROXNAV_FUZZ=ON -DPROXNAV_BUILD_TESTS=OFF -DPROXNAV_BUILD_BENCH=OFF >/dev/null
cmake --build "$BUILD_DIR" -j"${JOBS:-2}" --target "${targets[@]}"

# Dictionary: test/fuzz/<target>.dict, else the one of its input family.
dict_for() {
  if [ -f "test/fuzz/$1.dict" ]; then echo "test/fuzz/$1.dict"; return; fi
  case "$1" in
    fuzz_pddl_*) echo test/fuzz/pddl.dict ;;
    fuzz_pedsim_*) echo test/fuzz/xml.dict ;;
    *) echo test/fuzz/yaml.dict ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
RUN_DIR="$BUILD_DIR/fuzz-run"
failed=()
for t in "${targets[@]}"; do
  work="$RUN_DIR/$t"
  rm -rf "$work/corpus"
  mkdir -p "$work/corpus" "$work/artifacts"
  [ -d "test/fuzz/corpus/$t" ] && cp -R "test/fuzz/corpus/$t/." "$work/corpus/"
  dict=$(dict_for "$t")
  echo "== $t: ${SECONDS_PER_TARGET}s, corpus $(ls "$work/corpus" | wc -l) files, dict $dict"
  set +e
  # shellcheck disable=SC2086
  "$BUILD_DIR/$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -seed="${FUZZ_SEED:-1}" -dict="$dict" -artifact_prefix="$work/artifacts/" ${FUZZ_ARGS:-} \
    "$work/corpus" >"$work/log.txt" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | grep -o '[0-9]*$' || true)
  if [ $rc -ne 0 ]; then
    failed+=("$t")
    echo "!! $t FAILED (exit $rc); last lines of $work/log.txt:"
    tail -n 40 "$work/log.txt"
    for a in "$work"/artifacts/*; do
      [ -e "$a" ] || continue
      echo "!! input saved: $a"
      echo "!! reproduce:   $BUILD_DIR/$t $a"
    done
  else
    echo "   $t ok: ${execs:-?} executions, corpus now $(ls "$work/corpus" | wc -l) files (log $work/log.txt)"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: ${#failed[@]} target(s) failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: all ${#targets[@]} targets ran ${SECONDS_PER_TARGET}s each without a finding"
