#!/usr/bin/env bash
# Quick start 1: install what building and serving need (scripts/install-deps.sh --serve: no test
# tools), build Release without tests or benchmarks, run dob-server on 127.0.0.1:8080.
# Extra arguments go to dob-server (e.g. --port 9000, --threads 4; see build/dob-server --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --serve
bash scripts/build.sh -DDOB_BUILD_TESTS=OFF -DDOB_BUILD_BENCHMARKS=OFF
exec ./build/dob-server --host 127.0.0.1 --port 8080 "$@"
