#!/usr/bin/env bash
# profile_server.sh: where dob-server's CPU time goes per request under the corpus load.
#
# Builds dob-server and dob-make-corpus with symbols in a directory of its own (PROFILE_BUILD_DIR,
# default <repo>/build-profile: Release, i.e. -O3 as measured, plus
# CMAKE_CXX_FLAGS="-g -fno-omit-frame-pointer"), starts the server on SERVER_CPU and wrk with
# corpus.lua on CLIENT_CPU (CONNECTIONS connections, one wrk thread each, as run_load.sh), and
# after WARMUP seconds of load records the server for PROFILE_SECONDS with
#   perf record -e cpu-clock -F $FREQ --call-graph $CALL_GRAPH -p PID
# (cpu-clock: this VM has no hardware counters; perf itself runs on CLIENT_CPU), its events
# enabled and disabled through perf's control FIFO, so that the requests answered in that window —
# read from the server's /metrics (dob_requests_total) just before and after it — and the
# server's CPU time in it (/proc/PID/stat, to compare with what the samples account for) are
# those of the samples. Then perf_buckets.py puts every sample into one bucket — handler (the stack holds
# dob::HandleGLower: decode + analyze + encode, and kernel time under it), kernel (otherwise, a
# kernel top frame), HTTP layer (otherwise: user space outside the handler) — and prints µs per
# request for each, the top symbols (self time) of the HTTP-layer and kernel buckets, the kernel
# bucket by its user-space caller, and how many samples had a complete stack (the issue's target:
# the HTTP layer at most 10 µs per request). perf is Debian's linux-perf; -p needs root or
# /proc/sys/kernel/perf_event_paranoid at most 1.
#
# CALL_GRAPH: dwarf (default; DWARF_STACK bytes of stack copied per sample, default 16384 — a
# deeper stack is truncated) or fp (frame pointers: the server's own code has them in this build,
# the system's libraries — libc, libstdc++, GMP, tcmalloc — do not, which breaks chains through
# them). Try both; the report says which was used and how many stacks were complete (on this VM:
# dwarf about 97 %, the misses mostly in GMP's assembly; fp about 75 %, so that worker samples
# under the handler fall into the HTTP layer). The samples account for about 90 % of the CPU time
# /proc reports for the window ("coverage"), so the buckets' sum is a little below it.
#
# Environment (defaults): PROFILE_BUILD_DIR  CONNECTIONS (8)  WARMUP (5)  PROFILE_SECONDS (10)
#   FREQ (2999)  CALL_GRAPH (dwarf)  DWARF_STACK (16384)  SERVER_CPU (1)  CLIENT_CPU (0)
#   SERVER_ARGS (extra server flags)  CORPUS_SIZE (1000)  TOP (15)
#   SERVER_BIN (none: the build above; another binary is profiled as it is — it needs its symbols)
#   CORPUS_FILE (none: generated with the build's dob-make-corpus)
#   OUT_DIR (<repo>/tests/load/out/profile: perf.data, perf script output, logs, report.txt)
# Only 127.0.0.1 is targeted; every wait is bounded; the server, wrk and perf are stopped at the
# end (trap). Exit status: 0 on a report, 2 when the set-up failed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
PROFILE_BUILD_DIR=${PROFILE_BUILD_DIR:-$root/build-profile}
CONNECTIONS=${CONNECTIONS:-8}
WARMUP=${WARMUP:-5}
PROFILE_SECONDS=${PROFILE_SECONDS:-10}
FREQ=${FREQ:-2999}
CALL_GRAPH=${CALL_GRAPH:-dwarf}
DWARF_STACK=${DWARF_STACK:-16384}
SERVER_CPU=${SERVER_CPU:-1}
CLIENT_CPU=${CLIENT_CPU:-0}
SERVER_ARGS=${SERVER_ARGS:-}
CORPUS_SIZE=${CORPUS_SIZE:-1000}
TOP=${TOP:-15}
OUT_DIR=${OUT_DIR:-$here/out/profile}
SERVER_BIN=${SERVER_BIN:-}
CORPUS_FILE=${CORPUS_FILE:-}

die() { echo "profile_server: $*" >&2; exit 2; }
for tool in perf wrk taskset curl cmake python3; do command -v "$tool" > /dev/null || die "$tool is not installed"; done
[[ $CONNECTIONS =~ ^[0-9]+$ && $CONNECTIONS -ge 1 && $CONNECTIONS -le 256 ]] || die "CONNECTIONS must be 1..256"
[[ $WARMUP =~ ^[0-9]+$ && $WARMUP -le 600 ]] || die "WARMUP must be 0..600 seconds"
[[ $PROFILE_SECONDS =~ ^[0-9]+$ && $PROFILE_SECONDS -ge 1 && $PROFILE_SECONDS -le 120 ]] || die "PROFILE_SECONDS must be 1..120"
[[ $FREQ =~ ^[0-9]+$ && $FREQ -ge 10 && $FREQ -le 20000 ]] || die "FREQ must be 10..20000"
[[ $DWARF_STACK =~ ^[0-9]+$ && $DWARF_STACK -ge 1024 && $DWARF_STACK -le 65528 && $(( DWARF_STACK % 8 )) -eq 0 ]] ||
  die "DWARF_STACK must be a multiple of 8 in 1024..65528"
case $CALL_GRAPH in
  dwarf) call_graph="dwarf,$DWARF_STACK" ;;
  fp) call_graph=fp ;;
  *) die "CALL_GRAPH is dwarf or fp" ;;
esac
paranoid=$(cat /proc/sys/kernel/perf_event_paranoid)
(( EUID == 0 || paranoid <= 1 )) || die "perf record -p needs root or kernel.perf_event_paranoid <= 1 (it is $paranoid)"
perf record -e cpu-clock -o /dev/null -q -- sleep 0.1 > /dev/null 2>&1 || die "perf record -e cpu-clock does not work here"

# --- build with symbols ----------------------------------------------------------------------
mkdir -p "$OUT_DIR"
build_log=$OUT_DIR/build.log
flags="-g -fno-omit-frame-pointer"
if [[ -z $SERVER_BIN || -z $CORPUS_FILE ]]; then
  if [[ ! -f $PROFILE_BUILD_DIR/CMakeCache.txt ]]; then
    cmake -S "$root" -B "$PROFILE_BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=$flags" \
      -DDOB_BUILD_TESTS=ON > "$build_log" 2>&1 || die "cmake configure failed (see $build_log)"
  fi
  targets=()
  [[ -z $SERVER_BIN ]] && targets+=(dob-server)
  [[ -z $CORPUS_FILE ]] && targets+=(dob-make-corpus)
  cmake --build "$PROFILE_BUILD_DIR" -j2 --target "${targets[@]}" >> "$build_log" 2>&1 ||
    die "build failed (see $build_log)"
fi
if [[ -z $SERVER_BIN ]]; then
  server_bin=$PROFILE_BUILD_DIR/dob-server
  build_line="$PROFILE_BUILD_DIR: CMAKE_BUILD_TYPE=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$PROFILE_BUILD_DIR/CMakeCache.txt"), CMAKE_CXX_FLAGS=$(sed -n 's/^CMAKE_CXX_FLAGS:[A-Z]*=//p' "$PROFILE_BUILD_DIR/CMakeCache.txt")"
else
  server_bin=$SERVER_BIN
  build_line="$SERVER_BIN (given; $(file -b "$SERVER_BIN" 2> /dev/null | grep -o 'with debug_info\|not stripped\|stripped' | head -n1))"
fi
[[ -x $server_bin ]] || die "$server_bin is not an executable"
if [[ -n $CORPUS_FILE ]]; then
  [[ -s $CORPUS_FILE ]] || die "CORPUS_FILE $CORPUS_FILE is missing or empty"
  corpus=$CORPUS_FILE
else
  corpus=$OUT_DIR/corpus.ndjson
  "$PROFILE_BUILD_DIR/dob-make-corpus" "$CORPUS_SIZE" > "$corpus" || die "dob-make-corpus failed"
fi

# --- server, load, recording -----------------------------------------------------------------
server_pid="" wrk_pid="" perf_pid=""
stop_pid() {  # INT (perf writes its file on it), TERM, then KILL; only a pid started here
  local pid=$1 sig=${2:-TERM}
  [[ -n $pid ]] && kill -0 "$pid" 2> /dev/null || return 0
  kill -"$sig" "$pid" 2> /dev/null || true
  for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
}
cleanup() {
  stop_pid "$perf_pid" INT
  stop_pid "$wrk_pid"
  stop_pid "$server_pid"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

server_log=$OUT_DIR/server.log
# shellcheck disable=SC2086  # SERVER_ARGS is split on blanks on purpose
taskset -c "$SERVER_CPU" "$server_bin" --host 127.0.0.1 --port 0 --quiet $SERVER_ARGS 2> "$server_log" &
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

answered() {  # dob_requests_total summed over routes and statuses
  curl -s --max-time 5 "$base/metrics" | awk '/^dob_requests_total\{/ { n += $NF } END { print n + 0 }'
}
cpu_ticks() {
  local stat f
  stat=$(< "/proc/$server_pid/stat")
  stat=${stat##*) }
  read -r -a f <<< "$stat"
  echo $(( f[11] + f[12] ))
}

wrk_seconds=$(( WARMUP + PROFILE_SECONDS + 15 ))  # outlasts perf's start and the window
wrk_out=$OUT_DIR/wrk.txt
taskset -c "$CLIENT_CPU" timeout --kill-after=5 $(( wrk_seconds + 30 )) \
  wrk -t"$CONNECTIONS" -c"$CONNECTIONS" -d"${wrk_seconds}s" --timeout 10s \
  -s "$here/corpus.lua" "$base/v1/g-lower" -- "$corpus" > "$wrk_out" 2>&1 &
wrk_pid=$!
sleep "$(( WARMUP > 0 ? WARMUP : 1 ))"
kill -0 "$wrk_pid" 2> /dev/null || die "wrk exited early: $(cat "$wrk_out")"

perf_data=$OUT_DIR/perf.data
perf_log=$OUT_DIR/perf-record.log
# perf starts with its events disabled (-D -1) and is told through a control FIFO when to enable
# and disable them, so that the requests and CPU time read around the window match the samples'.
ctl_fifo=$OUT_DIR/perf-ctl.fifo ack_fifo=$OUT_DIR/perf-ack.fifo
rm -f "$ctl_fifo" "$ack_fifo"
mkfifo "$ctl_fifo" "$ack_fifo"
exec {ctl_fd}<> "$ctl_fifo" {ack_fd}<> "$ack_fifo"
perf_ctl() {  # a command to perf, then its "ack" (bounded)
  local ack=""
  echo "$1" >&"$ctl_fd"
  read -r -t 10 -u "$ack_fd" ack || die "perf did not acknowledge '$1' within 10 s (see $perf_log)"
  [[ $ack == ack ]] || die "perf answered '$ack' to '$1' (see $perf_log)"
}
taskset -c "$CLIENT_CPU" timeout --signal=INT --kill-after=10 $(( PROFILE_SECONDS + 60 )) \
  perf record -e cpu-clock -F "$FREQ" --call-graph "$call_graph" -p "$server_pid" -o "$perf_data" \
  -D -1 --control "fd:$ctl_fd,$ack_fd" > "$perf_log" 2>&1 &
perf_pid=$!
for _ in $(seq 100); do  # up to 10 s for perf to attach ("Events disabled")
  grep -q 'Events disabled' "$perf_log" 2> /dev/null && break
  kill -0 "$perf_pid" 2> /dev/null || die "perf record exited: $(cat "$perf_log")"
  sleep 0.1
done
grep -q 'Events disabled' "$perf_log" || die "perf record did not start within 10 s (see $perf_log)"
answered_before=$(answered)
cpu_before=$(cpu_ticks)
perf_ctl enable
sleep "$PROFILE_SECONDS"
perf_ctl disable
cpu_after=$(cpu_ticks)
answered_after=$(answered)
kill -0 "$wrk_pid" 2> /dev/null || die "wrk ended before the recording did (see $wrk_out)"
perf_ctl stop
set +e
wait "$perf_pid"
perf_status=$?
set -e
perf_pid=""
exec {ctl_fd}>&- {ack_fd}>&-
rm -f "$ctl_fifo" "$ack_fifo"
(( perf_status == 0 )) || die "perf record failed (exit $perf_status; see $perf_log)"
kill -INT "$wrk_pid" 2> /dev/null || true  # wrk stops and prints its summary on SIGINT (timeout passes it on)
for _ in $(seq 100); do kill -0 "$wrk_pid" 2> /dev/null || break; sleep 0.1; done
set +e
wait "$wrk_pid"
set -e
wrk_pid=""
server_tid=$server_pid  # the main thread runs Serve(): the (first) I/O thread
stop_pid "$server_pid"
server_pid=""

summary=$(grep '^corpus.lua: requests=' "$wrk_out") || die "no summary line from corpus.lua (see $wrk_out)"
non200=$(sed -n 's/.* non200=\([0-9]*\).*/\1/p' <<< "$summary")
requests=$(( answered_after - answered_before - 1 ))  # less the first /metrics read itself
(( requests > 0 )) || die "no requests answered during the recording"
hz=$(getconf CLK_TCK)
cpu_us=$(awk -v t="$(( cpu_after - cpu_before ))" -v hz="$hz" -v r="$requests" 'BEGIN { printf "%.2f", t / hz / r * 1e6 }')

# --- classification ----------------------------------------------------------------------------
script_out=$OUT_DIR/perf-script.txt
echo "profile_server: perf script (unwinding $(grep -o '[0-9]* samples' "$perf_log" | head -n1); this can take a few minutes)" >&2
timeout 1800 perf script -i "$perf_data" -F comm,tid,period,ip,sym,dso --no-inline > "$script_out" 2> "$OUT_DIR/perf-script.log" ||
  die "perf script failed (see $OUT_DIR/perf-script.log)"
report=$OUT_DIR/report.txt
{
  echo "=== dob-server CPU per request by bucket: $CONNECTIONS connections of the corpus, $PROFILE_SECONDS s recorded after ${WARMUP} s of load ==="
  echo "build          $build_line"
  echo "recording      perf record -e cpu-clock -F $FREQ --call-graph $call_graph -p <server> (server on CPU $SERVER_CPU, wrk and perf on CPU $CLIENT_CPU)"
  echo "load           $(sed -n 's/^Requests\/sec: *//p' "$wrk_out") req/s by wrk over its whole run, $non200 non-200; load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
  python3 "$here/perf_buckets.py" --requests "$requests" --top "$TOP" --cpu-us-per-request "$cpu_us" \
    --main-tid "$server_tid" < "$script_out"
  echo "(the handler bucket holds the worker threads' HandleGLower; the HTTP layer target is <= 10 us per request)"
} | tee "$report"
(( non200 == 0 )) || echo "profile_server: warning: $non200 non-200 answers during the load (see $wrk_out)" >&2
