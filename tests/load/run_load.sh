#!/usr/bin/env bash
# run_load.sh: HTTP load test of dob-server on 127.0.0.1 with a varied interval corpus.
#
# Builds dob-server and dob-make-corpus if needed, writes the corpus (NDJSON), starts
#   taskset -c $SERVER_CPU dob-server --host 127.0.0.1 --port 0 --threads $SERVER_THREADS --quiet
# (port 0: the kernel picks a free port, read back from the server's banner), then runs
#   taskset -c $CLIENT_CPU wrk -t$WRK_THREADS -c$CONNECTIONS -d${DURATION}s --latency -s corpus.lua
# cycling through the corpus as POST /v1/g-lower bodies (one wrk thread per connection by
# default, so that corpus.lua can time each response itself: see "latency" below). With
# SLOW_CONNECTIONS > 0 a second wrk (same client CPU) keeps that many connections busy with the slow affine example
# (examples/paper-affine.json, tens of ms each) for the same time: the figures of the first wrk are
# then those of fast requests sharing the server with slow ones (not starved?), and the slow
# ones are reported on their own line. Reports:
#   - throughput (requests/s);
#   - latency p50/p90/p99/max twice: "latency" (marked "measured"), the times of the responses
#     themselves (request written → response read, per connection, corpus.lua), and "latency (wrk)", wrk's
#     histogram after its coordinated-omission correction (for every response slower than the
#     mean interval e between a connection's requests it adds samples at L − e, L − 2e, ...: what
#     an open-loop client at the same rate would see; a few CPU stalls of the machine fill its top
#     percent). The measured line needs WRK_THREADS = CONNECTIONS (else it says "not measured");
#   - errors: non-200 responses (counted by corpus.lua) and socket errors;
#   - server CPU time per request: utime+stime from /proc/PID/stat before and after the run,
#     divided by the requests completed;
#   - server RSS (VmRSS from /proc/PID/status) before and after;
#   - how trustworthy the run was on a shared machine: how long the server's threads waited for
#     their CPU (schedstat) and, measured just before, how much of SERVER_CPU a spinning process
#     loses ("hiccups": other processes, interrupts, a VM's host).
# Only 127.0.0.1 is targeted; every wait is bounded (timeouts); the server is always stopped at
# the end (trap). Nothing here asserts on the figures.
#
# Environment (defaults):
#   BUILD_DIR (<repo>/build)  DURATION (20 seconds)  CONNECTIONS (4)  WRK_THREADS (CONNECTIONS)
#   CORPUS_SIZE (1000)  SERVER_CPU (1)  CLIENT_CPU (0)  SLOW_CONNECTIONS (0)
#   SERVER_THREADS (the larger of 8 and CONNECTIONS + SLOW_CONNECTIONS: cpp-httplib holds a
#   worker per keep-alive connection, so fewer threads than connections queue whole connections)
#   WARMUP (5 seconds of the same load before the measured run, so that RSS "before" is a warm
#   server's — thread caches and stacks in use — and growth during the run means a leak; 0 skips)
#   HICCUP_SECONDS (3; 0 skips the check)  OUT_DIR (<repo>/tests/load/out, git-ignored: corpus,
#   build/server logs, wrk output)
# Exit status: 0 when every request answered 200 with no socket errors, 1 otherwise, 2 when the
# set-up failed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD_DIR=${BUILD_DIR:-$root/build}
DURATION=${DURATION:-20}
CONNECTIONS=${CONNECTIONS:-4}
WRK_THREADS=${WRK_THREADS:-$CONNECTIONS}
CORPUS_SIZE=${CORPUS_SIZE:-1000}
SERVER_CPU=${SERVER_CPU:-1}
SLOW_CONNECTIONS=${SLOW_CONNECTIONS:-0}
[[ $SLOW_CONNECTIONS =~ ^[0-9]+$ && $SLOW_CONNECTIONS -le 32 ]] || { echo "run_load: SLOW_CONNECTIONS must be 0..32" >&2; exit 2; }
default_threads=$(( CONNECTIONS + SLOW_CONNECTIONS ))
(( default_threads < 8 )) && default_threads=8
SERVER_THREADS=${SERVER_THREADS:-$default_threads}
HICCUP_SECONDS=${HICCUP_SECONDS:-3}
WARMUP=${WARMUP:-5}
CLIENT_CPU=${CLIENT_CPU:-0}
OUT_DIR=${OUT_DIR:-$here/out}

die() { echo "run_load: $*" >&2; exit 2; }
for tool in wrk taskset curl cmake; do command -v "$tool" > /dev/null || die "$tool is not installed"; done
[[ $DURATION =~ ^[0-9]+$ && $DURATION -ge 1 && $DURATION -le 3600 ]] || die "DURATION is whole seconds, 1..3600"
[[ $CONNECTIONS =~ ^[0-9]+$ && $CONNECTIONS -ge 1 ]] || die "CONNECTIONS must be a positive integer"
[[ $WRK_THREADS =~ ^[0-9]+$ && $WRK_THREADS -ge 1 && $WRK_THREADS -le $CONNECTIONS ]] ||
  die "WRK_THREADS must be 1..CONNECTIONS"
[[ $HICCUP_SECONDS =~ ^[0-9]+$ && $HICCUP_SECONDS -le 60 ]] || die "HICCUP_SECONDS must be 0..60"
[[ $WARMUP =~ ^[0-9]+$ && $WARMUP -le 600 ]] || die "WARMUP must be 0..600 seconds"
[[ $SERVER_THREADS =~ ^[0-9]+$ && $SERVER_THREADS -ge 1 && $SERVER_THREADS -le 64 ]] || die "SERVER_THREADS must be 1..64"

# --- build (incremental; configures only a fresh build directory) -------------------------
mkdir -p "$OUT_DIR"
build_log=$OUT_DIR/build.log
if [[ ! -f $BUILD_DIR/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DDOB_BUILD_TESTS=ON > "$build_log" 2>&1 ||
    die "cmake configure failed (see $build_log)"
fi
cmake --build "$BUILD_DIR" -j2 --target dob-server dob-make-corpus >> "$build_log" 2>&1 ||
  die "build failed (see $build_log)"

# --- corpus ------------------------------------------------------------------------------
corpus=$OUT_DIR/corpus.ndjson
"$BUILD_DIR/dob-make-corpus" "$CORPUS_SIZE" > "$corpus" || die "dob-make-corpus failed"

# --- how steady is the CPU itself? ---------------------------------------------------------
# A shell spin loop on SERVER_CPU reading the clock: gaps > 1 ms are time the core was taken
# away (other processes, interrupts, or a virtual machine's host). A request in flight during
# such a gap takes at least that long, so this bounds what the latency tail can show.
hiccups() {
  local seconds=$1 now prev end gap n=0 lost=0 worst=0
  prev=${EPOCHREALTIME/./}
  end=$(( prev + seconds * 1000000 ))
  while (( prev < end )); do
    now=${EPOCHREALTIME/./}
    gap=$(( now - prev ))
    if (( gap > 1000 )); then
      n=$(( n + 1 )); lost=$(( lost + gap ))
      (( gap > worst )) && worst=$gap
    fi
    prev=$now
  done
  echo "$n gaps > 1 ms, $(( lost / 1000 )) ms lost of $(( seconds * 1000 )) ms, worst gap $(( worst / 1000 )) ms"
}
hiccup_report="not measured (HICCUP_SECONDS=0)"
if (( HICCUP_SECONDS > 0 )); then
  hiccup_report=$(export -f hiccups; taskset -c "$SERVER_CPU" bash -c "hiccups $HICCUP_SECONDS")
fi

# --- server ------------------------------------------------------------------------------
server_pid=""
cleanup() {
  if [[ -n $server_pid ]] && kill -0 "$server_pid" 2> /dev/null; then
    kill -TERM "$server_pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$server_pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$server_pid" 2> /dev/null || true
    wait "$server_pid" 2> /dev/null || true
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

server_log=$OUT_DIR/server.log
# taskset execs the server, so $! is the server's own pid.
taskset -c "$SERVER_CPU" "$BUILD_DIR/dob-server" --host 127.0.0.1 --port 0 --threads "$SERVER_THREADS" --quiet 2> "$server_log" &
server_pid=$!
port=""
for _ in $(seq 100); do  # up to 10 s
  port=$(sed -n 's|.*listening on http://127\.0\.0\.1:\([0-9]*\).*|\1|p' "$server_log" | head -n1)
  [[ -n $port ]] && break
  kill -0 "$server_pid" 2> /dev/null || die "dob-server exited: $(cat "$server_log")"
  sleep 0.1
done
[[ -n $port ]] || die "dob-server did not report its port within 10 s"
base=http://127.0.0.1:$port
curl -sf --max-time 5 "$base/healthz" > /dev/null || die "GET /healthz failed"
code=$(curl -s --max-time 10 -o /dev/null -w '%{http_code}' -H 'Content-Type: application/json' \
  --data-binary @"$root/examples/paper-interval.json" "$base/v1/g-lower") || true
[[ $code == 200 ]] || die "POST of examples/paper-interval.json answered $code"

ticks_per_second=$(getconf CLK_TCK)
cpu_ticks() {  # utime + stime of the whole process (all threads); fields after "(comm)"
  local stat f
  stat=$(< "/proc/$server_pid/stat")
  stat=${stat##*) }
  read -r -a f <<< "$stat"
  echo $(( f[11] + f[12] ))  # fields 14 and 15 of proc(5)
}
rss_kib() { awk '/^VmRSS:/ {print $2}' "/proc/$server_pid/status"; }
# Time the server's threads were runnable but waited for a CPU (ns, /proc/PID/task/*/schedstat):
# CPU taken by other processes on SERVER_CPU. Large values mean the figures are not the server's.
runqueue_wait_ns() {
  local total=0 on wait slices f
  for f in /proc/"$server_pid"/task/*/schedstat; do
    read -r on wait slices < "$f" || continue
    total=$(( total + wait ))
  done
  echo "$total"
}

rss_cold=$(rss_kib)
if (( WARMUP > 0 )); then
  timeout --kill-after=5 $(( WARMUP + 30 )) \
    taskset -c "$CLIENT_CPU" wrk -t"$WRK_THREADS" -c"$CONNECTIONS" -d"${WARMUP}s" --timeout 10s \
    -s "$here/corpus.lua" "$base/v1/g-lower" -- "$corpus" > "$OUT_DIR/wrk-warmup.txt" 2>&1 ||
    die "the warm-up wrk failed (see $OUT_DIR/wrk-warmup.txt)"
fi
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
rss_before=$(rss_kib)
wait_before=$(runqueue_wait_ns)
cpu_before=$(cpu_ticks)

# --- load ----------------------------------------------------------------------------------
raw_mode=""  # corpus.lua times each response when every wrk thread has one connection
(( WRK_THREADS == CONNECTIONS )) && raw_mode=raw
wrk_out=$OUT_DIR/wrk.txt
slow_out=$OUT_DIR/wrk-slow.txt
slow_pid=""
if (( SLOW_CONNECTIONS > 0 )); then
  slow_corpus=$OUT_DIR/slow.ndjson
  tr -d '\n' < "$root/examples/paper-affine.json" > "$slow_corpus" && echo >> "$slow_corpus"
  timeout --kill-after=5 $(( DURATION + 30 )) \
    taskset -c "$CLIENT_CPU" wrk -t"$SLOW_CONNECTIONS" -c"$SLOW_CONNECTIONS" -d"${DURATION}s" --timeout 10s --latency \
    -s "$here/corpus.lua" "$base/v1/g-lower" -- "$slow_corpus" raw > "$slow_out" 2>&1 &
  slow_pid=$!
fi
set +e
timeout --kill-after=5 $(( DURATION + 30 )) \
  taskset -c "$CLIENT_CPU" wrk -t"$WRK_THREADS" -c"$CONNECTIONS" -d"${DURATION}s" --timeout 10s --latency \
  -s "$here/corpus.lua" "$base/v1/g-lower" -- "$corpus" "$raw_mode" > "$wrk_out" 2>&1
wrk_status=$?
slow_status=0
if [[ -n $slow_pid ]]; then wait "$slow_pid"; slow_status=$?; fi
set -e

cpu_after=$(cpu_ticks)
wait_after=$(runqueue_wait_ns)
rss_after=$(rss_kib)
cleanup
server_pid=""

cat "$wrk_out"
[[ $wrk_status -eq 0 ]] || die "wrk failed (exit $wrk_status)"
[[ $slow_status -eq 0 ]] || die "the slow-request wrk failed (exit $slow_status; see $slow_out)"
slow_summary=""; slow_bad=0
if (( SLOW_CONNECTIONS > 0 )); then
  slow_summary=$(grep '^corpus.lua: requests=' "$slow_out") || die "no summary line from the slow wrk"
  slow_bad=$(( $(sed -n 's/.* non200=\([0-9]*\).*/\1/p' <<< "$slow_summary") + $(sed -n 's/.* timeout=\([0-9]*\).*/\1/p' <<< "$slow_summary") ))
fi

# --- report --------------------------------------------------------------------------------
summary=$(grep '^corpus.lua: requests=' "$wrk_out") || die "no summary line from corpus.lua"
field() { sed -n "s/.* $1=\([0-9]*\).*/\1/p" <<< " ${summary#corpus.lua: }"; }
requests=$(field requests)
non200=$(field non200)
socket_errors=$(( $(field connect) + $(field read) + $(field write) + $(field timeout) ))
rps=$(awk '/^Requests\/sec:/ {print $2}' "$wrk_out")
(( requests > 0 )) || die "no requests completed"

awk -v req="$requests" -v dur="$(field duration_us)" -v rps="$rps" \
    -v p50="$(field p50_us)" -v p90="$(field p90_us)" -v p99="$(field p99_us)" -v max="$(field max_us)" \
    -v rp50="$(field raw_p50_us)" -v rp90="$(field raw_p90_us)" -v rp99="$(field raw_p99_us)" -v rmax="$(field raw_max_us)" \
    -v rn="$(field raw_n)" \
    -v non200="$non200" -v sock="$socket_errors" \
    -v ticks="$(( cpu_after - cpu_before ))" -v hz="$ticks_per_second" \
    -v rss0="$rss_before" -v rss1="$rss_after" -v rssc="$rss_cold" -v warm="$WARMUP" -v load="$load_before" \
    -v waited="$(( wait_after - wait_before ))" -v hiccup="$hiccup_report" -v scpu="$SERVER_CPU" \
    -v conns="$CONNECTIONS" -v sthreads="$SERVER_THREADS" -v corpus_size="$CORPUS_SIZE" \
    -v slowc="$SLOW_CONNECTIONS" -v slow="${slow_summary#corpus.lua: }" 'BEGIN {
  printf "\n=== dob-server load test: %d connections, %d server thread(s), %.1f s, corpus of %d requests ===\n", conns, sthreads, dur / 1e6, corpus_size
  if (slowc > 0) {
    n = split(slow, kv, " "); for (i = 1; i <= n; i++) { split(kv[i], p, "="); sv[p[1]] = p[2] }
    printf "slow requests  %d connections of paper-affine.json alongside: %d answered (%.1f/s), p50 %.1f ms, p99 %.1f ms (measured), %d non-200\n", slowc, sv["requests"], sv["requests"] / (sv["duration_us"] / 1e6), sv["raw_p50_us"] / 1e3, sv["raw_p99_us"] / 1e3, sv["non200"]
    print  "               (the lines below are the fast interval requests only, except server CPU and RSS)"
  }
  printf "requests       %d (%.1f req/s by wrk; %.1f by count/duration)\n", req, rps, req / (dur / 1e6)
  if (rn > 0) printf "latency        p50 %.3f ms   p90 %.3f ms   p99 %.3f ms   max %.3f ms   (measured: %d responses, 10 us buckets)\n", rp50 / 1e3, rp90 / 1e3, rp99 / 1e3, rmax / 1e3, rn
  else print "latency        not measured per response (WRK_THREADS differs from CONNECTIONS)"
  printf "latency (wrk)  p50 %.3f ms   p90 %.3f ms   p99 %.3f ms   max %.3f ms   (coordinated-omission corrected)\n", p50 / 1e3, p90 / 1e3, p99 / 1e3, max / 1e3
  printf "errors         %d non-200, %d socket errors\n", non200, sock
  printf "server CPU     %.2f s user+system = %.1f us per request (clock tick %.0f ms)\n", ticks / hz, ticks / hz / req * 1e6, 1000 / hz
  printf "server RSS     %.1f MiB at start, %.1f MiB after %d s of warm-up (before), %.1f MiB after: %+.1f%% during the run\n", rssc / 1024, rss0 / 1024, warm, rss1 / 1024, (rss1 - rss0) * 100 / rss0
  printf "contention     server threads waited %.2f s for their CPU (%.1f%% of the run); load average before: %s\n", waited / 1e9, waited / 1e9 / (dur / 1e6) * 100, load
  if (sthreads > 1) print "               (with several server threads this includes them waiting for one another)"
  else if (waited / 1e9 > 0.05 * dur / 1e6) print "warning: other processes shared the server CPU; the figures understate the server"
  printf "CPU hiccups    before the run, on CPU %s: %s\n", scpu, hiccup
}'

(( non200 == 0 && socket_errors == 0 && slow_bad == 0 ))
