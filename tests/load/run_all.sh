#!/usr/bin/env bash
# run_all.sh: the load matrix of issue 5 — run_load.sh at 2, 8 and 32 connections on the
# 1,000-request interval corpus; 8 connections of it alongside 2 connections of the slow affine
# example (examples/paper-affine.json), c8-mix; and 8 connections of it beside 200 idle
# connections, 8 slowloris connections and a GET /healthz probe every 10 ms, c8-background — each
# DURATION seconds (default 60), loopback only, wrk on CLIENT_CPU and the server on SERVER_CPU
# (run_load.sh's defaults: 0 and 1). There is no result cache in dob-server, so every figure is
# computed work (cache hit rate: none). At the end it sets c8-background's throughput beside
# c8's (the target: at least 90 %) and quotes its /healthz p99 (the target: at most 10 ms).
#
# Writes each run's report to OUT_DIR/run-<name>.txt (its figures as key=value to
# OUT_DIR/result-<name>.txt) and all of them, one after another, to OUT_DIR/summary.txt (OUT_DIR
# defaults to tests/load/out, git-ignored). Exit status: 0 when every run answered every request
# with 200 and had no socket errors (nor background-client errors), 1 otherwise, 2 on a set-up
# failure. Environment: DURATION, OUT_DIR, BUILD_DIR, HICCUP_SECONDS, and any other of
# run_load.sh's (SERVER_BIN, SERVER_ARGS, ...), passed on to it.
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
  rm -f "$OUT_DIR/result-$name.txt"
  env "$@" RESULT_FILE="$OUT_DIR/result-$name.txt" bash "$here/run_load.sh" > "$OUT_DIR/run-$name.txt" 2>&1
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
run c8-background CONNECTIONS=8 IDLE_CONNECTIONS=200 SLOWLORIS=8 HEALTH_PROBE=1
value() { sed -n "s/.*\b$2=\([-0-9.]*\).*/\1/p" "$OUT_DIR/result-$1.txt" 2> /dev/null; }
c8=$(value c8 rps) bg=$(value c8-background rps) probe=$(value c8-background probe_p99_ms)
if [[ -n $c8 && -n $bg ]]; then
  awk -v a="$c8" -v b="$bg" -v p="$probe" 'BEGIN {
    printf "c8-background: %.1f req/s = %.1f%% of c8 (%.1f req/s; target >= 90%%); /healthz p99 %.3f ms (target <= 10 ms)\n", b, b / a * 100, a, p }' >> "$summary"
fi
cat "$summary"
exit "$status"
