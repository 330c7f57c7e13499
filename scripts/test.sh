#!/usr/bin/env bash
# Quick start 2: install what is missing (scripts/install-deps.sh: what serve.sh installs plus the
# test tools), build Release with tests, run every test (CTest); then the assurance stages
# (issue 5): every test again under ASan+UBSan (scripts/sanitize.sh, build-asan/) and each
# libFuzzer harness time-boxed (scripts/fuzz.sh, build-fuzz/).
# DOB_ASSURANCE=0 stops after the Release tests; DOB_FUZZ_SECONDS (default 45) per harness.
set -euo pipefail
cd "$(dirname "$0")/.."
t0=$SECONDS
bash scripts/install-deps.sh
bash scripts/build.sh -DDOB_BUILD_TESTS=ON -DDOB_BUILD_BENCHMARKS=ON  # both: serve.sh may have cached OFF
(cd build && ctest --output-on-failure --timeout 900 -j "${DOB_JOBS:-2}")
echo "test: install, Release build and tests took $((SECONDS - t0)) s"
if [[ "${DOB_ASSURANCE:-1}" == 0 ]]; then exit 0; fi
t1=$SECONDS
bash scripts/sanitize.sh
echo "test: sanitizer build and tests took $((SECONDS - t1)) s"
t2=$SECONDS
bash scripts/fuzz.sh "${DOB_FUZZ_SECONDS:-45}"
echo "test: fuzzing took $((SECONDS - t2)) s; $((SECONDS - t0)) s in all"
