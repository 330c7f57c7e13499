#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz (clang, -fsanitize=fuzzer,address,undefined; every
# library instrumented) into build-fuzz/ and runs each one for SECONDS (default 45) over a COPY of
# its committed seed corpus: CI never grows tests/fuzz/corpus. Fails on any finding — a crash, a
# sanitizer report, a leak, an input slower than the per-input timeout, a broken invariant
# (tests/fuzz/fuzz_common.h) or more memory than the RSS limit; the input is kept as
# build-fuzz/findings/<harness>/crash-… (timeout-…, leak-…, oom-…) and its start is printed.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS...]
# Environment: DOB_FUZZ_BUILD_DIR (default build-fuzz), DOB_FUZZ_CXX (default clang++-19, else
#   clang++), DOB_FUZZ_TIMEOUT (per input, s, default 20), DOB_FUZZ_RSS_MB (default 2048),
#   DOB_JOBS (build jobs, default 2).
# Reproduce a finding: build-fuzz/<harness> <file> (or, without clang, the <harness>_replay
# program of a normal build). Keep it as a regression seed: copy it into tests/fuzz/corpus/<harness>/.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-45}
shift || true
harnesses=("$@")
if (( ${#harnesses[@]} == 0 )); then harnesses=(fuzz_decode_g_lower fuzz_decode_family fuzz_decode_batch_sweep fuzz_handle fuzz_http_bytes); fi
build=${DOB_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${DOB_JOBS:-2}
timeout=${DOB_FUZZ_TIMEOUT:-20}
rss=${DOB_FUZZ_RSS_MB:-2048}
cxx=${DOB_FUZZ_CXX:-}
if [[ -z "$cxx" ]]; then
  if command -v clang++-19 > /dev/null; then cxx=clang++-19; else cxx=clang++; fi
fi
command -v "$cxx" > /dev/null || { echo "fuzz: $cxx not found (scripts/install-deps.sh installs clang-19)"; exit 1; }

start=$SECONDS
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" -DDOB_FUZZ=ON \
      -DDOB_BUILD_TESTS=OFF -DDOB_BUILD_BENCHMARKS=OFF > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target "${harnesses[@]}"
echo "fuzz: build took $((SECONDS - start)) s"

supp=$root/tests/fuzz/sanitizers
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:suppressions=$supp/asan.supp"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
symbolizer=$(command -v llvm-symbolizer-19 || command -v llvm-symbolizer || true)
if [[ -n "$symbolizer" ]]; then export ASAN_SYMBOLIZER_PATH=$symbolizer; fi

work=$build/fuzz-run
findings=$build/findings
rm -rf "$work" "$findings"
failed=()
for h in "${harnesses[@]}"; do
  seeds=$root/tests/fuzz/corpus/$h
  [[ -d "$seeds" ]] || { echo "fuzz: no seed corpus $seeds"; exit 1; }
  mkdir -p "$work/$h" "$findings/$h"
  cp "$seeds"/* "$work/$h/"
  echo "fuzz: $h for ${seconds} s over a copy of $(ls "$seeds" | wc -l) seeds"
  # -close_fd_mask=1: the program's stdout (Ipopt's banner) is closed; reports go to stderr.
  set +e
  "$build/$h" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb="$rss" -max_len=4096 \
      -dict="$root/tests/fuzz/dob.dict" -close_fd_mask=1 -print_final_stats=1 \
      -artifact_prefix="$findings/$h/" "$work/$h" > "$work/$h.log" 2>&1
  rc=$?
  set -e
  grep -E '^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' \
    "$work/$h.log" || true
  if (( rc != 0 )) || [[ -n "$(ls -A "$findings/$h")" ]]; then
    echo "fuzz: FINDING in $h (exit $rc); the report:"
    grep -v -E '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse)' "$work/$h.log" | tail -n 80
    for f in "$findings/$h"/*; do
      [[ -f "$f" ]] || continue
      echo "--- $f ($(wc -c < "$f") bytes), first 1000 bytes:"
      head -c 1000 "$f" | cat -v
      echo
    done
    failed+=("$h")
  fi
done
echo "fuzz: took $((SECONDS - start)) s in all, ${seconds} s per harness"
if (( ${#failed[@]} > 0 )); then echo "fuzz: findings in ${failed[*]} (inputs under $findings)"; fi
# One harness passes when its run ended without a finding; the plain closing line CI reads.
echo "fuzz: $(( ${#harnesses[@]} - ${#failed[@]} )) passed, ${#failed[@]} failed"
(( ${#failed[@]} == 0 ))
