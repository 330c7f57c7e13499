#!/usr/bin/env bash
# Builds the library and every unit and end-to-end test with AddressSanitizer and
# UndefinedBehaviorSanitizer (DOB_SANITIZE, g++ by default) into build-asan/, then runs them
# with CTest. Any report fails the run: UBSan does not recover (-fno-sanitize-recover), ASan and
# LeakSanitizer abort on their first report. Benchmarks are not built (their smoke test only
# times things). Assertions stay on (no NDEBUG); -O1 keeps the exact engine fast enough.
# Suppressions, each with its reason: tests/fuzz/sanitizers/ (docs/assurance.md).
# Usage: scripts/sanitize.sh [extra ctest arguments, e.g. -R proto]
# Environment: DOB_ASAN_BUILD_DIR (default build-asan), DOB_JOBS (default 2), CXX.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
build=${DOB_ASAN_BUILD_DIR:-build-asan}
jobs=${DOB_JOBS:-2}
supp=$root/tests/fuzz/sanitizers

start=$SECONDS
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
      -DDOB_SANITIZE=ON -DDOB_BUILD_TESTS=ON -DDOB_BUILD_BENCHMARKS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs"
echo "sanitize: build took $((SECONDS - start)) s"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:detect_odr_violation=2:suppressions=$supp/asan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
if command -v llvm-symbolizer > /dev/null; then export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-$(command -v llvm-symbolizer)}; fi
start=$SECONDS
cd "$build"
ctest --output-on-failure --timeout 1800 -j "$jobs" "$@"
echo "sanitize: tests took $((SECONDS - start)) s"
