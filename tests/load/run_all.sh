#!/usr/bin/env bash
# run_all.sh: the load matrix of issue 5 — run_load.sh at 2, 8 and 32 connections on the
# 1,000-request interval corpus, then 8 connections of it alongside 2 connections of the slow
# affine example (examples/paper-affine.json) — each DURATION seconds (default 60), loopback only,
# wrk on CLIENT_CPU and the server on SERVER_CPU (run_load.sh's defaults: 0 and 1). There is no
# result cache in dob-server, so every figure is computed work (cache hit rate: none).
#
# Writes each run's report to OUT_DIR/run-<name>.txt and all of them, one after another, to
# OUT_DIR/summary.txt (OUT_DIR defaults to tests/load/out, git-ignored). Exit status: 0 when every
# run answered every request with 200 and had no socket errors, 1 otherwise, 2 on a set-up failure.
# Environment: DURATION, OUT_DIR, BUILD_DIR, HICCUP_SECONDS (passed on to run_load.sh).
set -uo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
OUT_DIR=${OUT_DIR:-$here/out}
export DURATION=${DURATION:-60} OUT_DIR
mkdir -p "$OUT_DIR"
summary=$OUT_DIR/summary.txt
: > "$summary"
status=0
run() {
  local name=$1
  shift
  echo "run_all: $name ($*, ${DURATION} s)" >&2
  env "$@" bash "$here/run_load.sh" > "$OUT_DIR/run-$name.txt" 2>&1
  local rc=$?
  sed -n '/^=== dob-server load test/,$p' "$OUT_DIR/run-$name.txt" >> "$summary"
  echo "exit status $rc" >> "$summary"
  echo >> "$summary"
  if (( rc == 2 )); then
    cat "$OUT_DIR/run-$name.txt" >&2
    exit 2
  fi
  (( rc == 0 )) || status=1
}
run c2 CONNECTIONS=2
run c8 CONNECTIONS=8
run c32 CONNECTIONS=32
run c8-mix CONNECTIONS=8 SLOW_CONNECTIONS=2
cat "$summary"
exit "$status"
