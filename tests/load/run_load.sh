#!/usr/bin/env bash
# run_load.sh: HTTP load test of dob-server on 127.0.0.1 with a varied interval corpus.
#
# Builds dob-server and dob-make-corpus if needed (only what is used: not the server when
# SERVER_BIN names another binary, not the generator when CORPUS_FILE is given), writes the corpus
# (NDJSON), starts
#   taskset -c $SERVER_CPU $SERVER_BIN --host 127.0.0.1 --port 0 [--threads $SERVER_THREADS] --quiet $SERVER_ARGS
# (port 0: the kernel picks a free port, read back from the server's banner), then runs
#   taskset -c $CLIENT_CPU wrk -t$WRK_THREADS -c$CONNECTIONS -d${DURATION}s --latency -s corpus.lua
# cycling through the corpus as POST /v1/g-lower bodies (one wrk thread per connection by
# default, so that corpus.lua can time each response itself: see "latency" below). With
# SLOW_CONNECTIONS > 0 a second wrk (same client CPU) keeps that many connections busy with the
# slow affine example (examples/paper-affine.json, tens of ms each) for the same time: the figures
# of the first wrk are then those of fast requests sharing the server with slow ones (not
# starved?), and the slow ones are reported on their own line.
#
# Background clients beside the load (background.py, Python 3's standard library: Debian's
# python3), on CLIENT_CPU, started after the warm-up once every one of their connections is open,
# their counters reset as the measured wrk starts, stopped after it:
#   IDLE_CONNECTIONS=N  N connections that never send a byte; each one the server closes at its
#                       idle timeout is reopened and counted;
#   SLOWLORIS=M         M connections dribbling a request header that never ends at 1 byte/s; the
#                       server's 408 (header timeout) is counted and the connection reopened;
#   HEALTH_PROBE=1      GET /healthz every 10 ms on a kept connection, each timed (request written
#                       → answer read): p50/p90/p99/max and errors. It runs in a process of its own
#                       (so that its times do not include the handling of the idle and slowloris
#                       connections) at nice PROBE_NICE (default -5 when root, so that wrk's
#                       threads on the same CPU delay it less: the figure is the server's).
# Their counts are set beside the server's own (dob_timeouts_total{phase="idle"|"header"} from
# /metrics, read just before and after the measured run), and the server's answers during the run
# by status (dob_requests_total) are listed. For a cpp-httplib server (SERVER_KIND=httplib) those
# series do not exist and each idle connection holds one of its threads.
#
# Reports:
#   - throughput (requests/s);
#   - latency p50/p90/p99/max twice: "latency" (marked "measured"), the times of the responses
#     themselves (request written → response read, per connection, corpus.lua), and "latency (wrk)", wrk's
#     histogram after its coordinated-omission correction (for every response slower than the
#     mean interval e between a connection's requests it adds samples at L − e, L − 2e, ...: what
#     an open-loop client at the same rate would see; a few CPU stalls of the machine fill its top
#     percent). The measured line needs WRK_THREADS = CONNECTIONS (else it says "not measured");
#   - errors: non-200 responses (counted by corpus.lua) and socket errors;
#   - server CPU time per request: utime+stime from /proc/PID/stat before and after the run,
#     divided by the requests completed by the (first) wrk — with background clients, their cost
#     is in it;
#   - server RSS (VmRSS from /proc/PID/status) before and after;
#   - how trustworthy the run was on a shared machine: how long the server's threads waited for
#     their CPU (schedstat) and, measured just before, how much of SERVER_CPU a spinning process
#     loses ("hiccups": other processes, interrupts, a VM's host);
#   - the background clients' lines (above).
# Only 127.0.0.1 is targeted; every wait is bounded (timeouts); the server and every client are
# always stopped at the end (trap). Nothing here asserts on the figures.
#
# Environment (defaults):
#   BUILD_DIR (<repo>/build)  DURATION (20 seconds)  CONNECTIONS (4)  WRK_THREADS (CONNECTIONS)
#   CORPUS_SIZE (1000)  CORPUS_FILE (none: generated with dob-make-corpus CORPUS_SIZE)
#   SERVER_CPU (1)  CLIENT_CPU (0)  SLOW_CONNECTIONS (0)
#   SERVER_BIN ($BUILD_DIR/dob-server)  SERVER_ARGS (extra flags, split on blanks)
#   SERVER_KIND (beast: the Boost.Beast server; httplib: a cpp-httplib build, e.g. run_ab.sh's A)
#   SERVER_THREADS (beast: not passed, the server's default of 4 analysis workers — connections
#   cost it no thread; httplib: the larger of 8 and CONNECTIONS + SLOW_CONNECTIONS, because
#   cpp-httplib holds a worker per keep-alive connection, so fewer threads than connections queue
#   whole connections)
#   IDLE_CONNECTIONS (0)  SLOWLORIS (0)  HEALTH_PROBE (0)  PROBE_NICE (-5 as root, else 0)
#   WARMUP (5 seconds of the same load before the measured run, so that RSS "before" is a warm
#   server's — thread caches and stacks in use — and growth during the run means a leak; 0 skips)
#   HICCUP_SECONDS (3; 0 skips the check)  OUT_DIR (<repo>/tests/load/out, git-ignored: corpus,
#   build/server logs, wrk and background output)
#   RESULT_FILE (none; else one line of key=value figures is written there, for run_ab.sh)
# Exit status: 0 when every request answered 200 with no socket errors (and the background clients
# saw no error: no probe error, no unexpected answer, reset or silent close, no failed connect),
# 1 otherwise, 2 when the set-up failed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
BUILD_DIR=${BUILD_DIR:-$root/build}
DURATION=${DURATION:-20}
CONNECTIONS=${CONNECTIONS:-4}
WRK_THREADS=${WRK_THREADS:-$CONNECTIONS}
CORPUS_SIZE=${CORPUS_SIZE:-1000}
CORPUS_FILE=${CORPUS_FILE:-}
SERVER_CPU=${SERVER_CPU:-1}
SLOW_CONNECTIONS=${SLOW_CONNECTIONS:-0}
SERVER_BIN=${SERVER_BIN:-}
SERVER_ARGS=${SERVER_ARGS:-}
SERVER_KIND=${SERVER_KIND:-beast}
SERVER_THREADS=${SERVER_THREADS:-}
IDLE_CONNECTIONS=${IDLE_CONNECTIONS:-0}
SLOWLORIS=${SLOWLORIS:-0}
HEALTH_PROBE=${HEALTH_PROBE:-0}
if (( EUID == 0 )); then PROBE_NICE=${PROBE_NICE:--5}; else PROBE_NICE=${PROBE_NICE:-0}; fi
HICCUP_SECONDS=${HICCUP_SECONDS:-3}
WARMUP=${WARMUP:-5}
CLIENT_CPU=${CLIENT_CPU:-0}
OUT_DIR=${OUT_DIR:-$here/out}
RESULT_FILE=${RESULT_FILE:-}

die() { echo "run_load: $*" >&2; exit 2; }
[[ $SLOW_CONNECTIONS =~ ^[0-9]+$ && $SLOW_CONNECTIONS -le 32 ]] || die "SLOW_CONNECTIONS must be 0..32"
case $SERVER_KIND in
  beast) ;;
  httplib)
    if [[ -z $SERVER_THREADS ]]; then
      SERVER_THREADS=$(( CONNECTIONS + SLOW_CONNECTIONS ))
      (( SERVER_THREADS < 8 )) && SERVER_THREADS=8
    fi ;;
  *) die "SERVER_KIND is beast or httplib" ;;
esac
for tool in wrk taskset curl cmake; do command -v "$tool" > /dev/null || die "$tool is not installed"; done
[[ $DURATION =~ ^[0-9]+$ && $DURATION -ge 1 && $DURATION -le 3600 ]] || die "DURATION is whole seconds, 1..3600"
[[ $CONNECTIONS =~ ^[0-9]+$ && $CONNECTIONS -ge 1 ]] || die "CONNECTIONS must be a positive integer"
[[ $WRK_THREADS =~ ^[0-9]+$ && $WRK_THREADS -ge 1 && $WRK_THREADS -le $CONNECTIONS ]] ||
  die "WRK_THREADS must be 1..CONNECTIONS"
[[ $HICCUP_SECONDS =~ ^[0-9]+$ && $HICCUP_SECONDS -le 60 ]] || die "HICCUP_SECONDS must be 0..60"
[[ $WARMUP =~ ^[0-9]+$ && $WARMUP -le 600 ]] || die "WARMUP must be 0..600 seconds"
[[ -z $SERVER_THREADS || ( $SERVER_THREADS =~ ^[0-9]+$ && $SERVER_THREADS -ge 1 && $SERVER_THREADS -le 256 ) ]] ||
  die "SERVER_THREADS must be 1..256"
[[ $IDLE_CONNECTIONS =~ ^[0-9]+$ && $IDLE_CONNECTIONS -le 10000 ]] || die "IDLE_CONNECTIONS must be 0..10000"
[[ $SLOWLORIS =~ ^[0-9]+$ && $SLOWLORIS -le 1000 ]] || die "SLOWLORIS must be 0..1000"
[[ $HEALTH_PROBE == 0 || $HEALTH_PROBE == 1 ]] || die "HEALTH_PROBE is 0 or 1"
[[ $PROBE_NICE =~ ^-?[0-9]+$ && $PROBE_NICE -ge -20 && $PROBE_NICE -le 19 ]] || die "PROBE_NICE must be -20..19"
background=$(( IDLE_CONNECTIONS + SLOWLORIS > 0 ? 1 : 0 ))
if (( background || HEALTH_PROBE )); then
  command -v python3 > /dev/null || die "python3 is not installed (the background clients need it)"
fi
if (( IDLE_CONNECTIONS + CONNECTIONS + SLOW_CONNECTIONS + SLOWLORIS + 64 > $(ulimit -n) )); then
  ulimit -n $(( IDLE_CONNECTIONS + CONNECTIONS + SLOW_CONNECTIONS + SLOWLORIS + 1024 )) 2> /dev/null ||
    die "too many connections for the open-file limit ($(ulimit -n))"
fi

# --- build (incremental; configures only a fresh build directory; only what is used) -----------
mkdir -p "$OUT_DIR"
build_log=$OUT_DIR/build.log
targets=()
[[ -z $SERVER_BIN ]] && targets+=(dob-server)
[[ -z $CORPUS_FILE ]] && targets+=(dob-make-corpus)
if (( ${#targets[@]} > 0 )); then
  if [[ ! -f $BUILD_DIR/CMakeCache.txt ]]; then
    cmake -S "$root" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DDOB_BUILD_TESTS=ON > "$build_log" 2>&1 ||
      die "cmake configure failed (see $build_log)"
  fi
  cmake --build "$BUILD_DIR" -j2 --target "${targets[@]}" >> "$build_log" 2>&1 ||
    die "build failed (see $build_log)"
fi
SERVER_BIN=${SERVER_BIN:-$BUILD_DIR/dob-server}
[[ -x $SERVER_BIN ]] || die "SERVER_BIN $SERVER_BIN is not an executable"

# --- corpus ------------------------------------------------------------------------------
if [[ -n $CORPUS_FILE ]]; then
  [[ -s $CORPUS_FILE ]] || die "CORPUS_FILE $CORPUS_FILE is missing or empty"
  corpus=$CORPUS_FILE
  CORPUS_SIZE=$(grep -c . "$corpus")
else
  corpus=$OUT_DIR/corpus.ndjson
  "$BUILD_DIR/dob-make-corpus" "$CORPUS_SIZE" > "$corpus" || die "dob-make-corpus failed"
fi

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
bg_pids=()
stop_pid() {  # TERM, up to 5 s, then KILL; only a pid this script started
  local pid=$1
  [[ -n $pid ]] && kill -0 "$pid" 2> /dev/null || return 0
  kill -TERM "$pid" 2> /dev/null || true
  for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  kill -KILL "$pid" 2> /dev/null || true
  wait "$pid" 2> /dev/null || true
}
cleanup() {
  local pid
  for pid in "${bg_pids[@]}"; do stop_pid "$pid"; done
  bg_pids=()
  stop_pid "$server_pid"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

server_log=$OUT_DIR/server.log
server_cmd=("$SERVER_BIN" --host 127.0.0.1 --port 0)
[[ -n $SERVER_THREADS ]] && server_cmd+=(--threads "$SERVER_THREADS")
server_cmd+=(--quiet)
# shellcheck disable=SC2206  # SERVER_ARGS is split on blanks on purpose
[[ -n $SERVER_ARGS ]] && server_cmd+=($SERVER_ARGS)
# taskset execs the server, so $! is the server's own pid.
taskset -c "$SERVER_CPU" "${server_cmd[@]}" 2> "$server_log" &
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
# What the server says about its threads: the Beast server's dob_workers gauge, else the flag.
metrics() { curl -s --max-time 5 "$base/metrics" 2> /dev/null || true; }
workers=$(metrics | awk '$1 == "dob_workers" {print $2; exit}')
if [[ -n $SERVER_THREADS ]]; then threads_label="$SERVER_THREADS server thread(s) (--threads)"
elif [[ -n $workers ]]; then threads_label="$workers analysis workers (the server's default)"
else threads_label="the server's default threads"; fi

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
# Counters of the Beast server's /metrics, one "name value" per line: timeouts by phase, answers
# by status (summed over routes). Empty for a server without them.
counters() {
  metrics | awk '
    /^dob_timeouts_total\{/ { match($0, /phase="[a-z]*"/); print "timeout_" substr($0, RSTART + 7, RLENGTH - 8), $NF }
    /^dob_requests_total\{/ { match($0, /status="[0-9]*"/); s[substr($0, RSTART + 8, RLENGTH - 9)] += $NF }
    END { for (k in s) print "status_" k, s[k] }'
}

rss_cold=$(rss_kib)
if (( WARMUP > 0 )); then
  timeout --kill-after=5 $(( WARMUP + 30 )) \
    taskset -c "$CLIENT_CPU" wrk -t"$WRK_THREADS" -c"$CONNECTIONS" -d"${WARMUP}s" --timeout 10s \
    -s "$here/corpus.lua" "$base/v1/g-lower" -- "$corpus" > "$OUT_DIR/wrk-warmup.txt" 2>&1 ||
    die "the warm-up wrk failed (see $OUT_DIR/wrk-warmup.txt)"
fi

# --- background clients (after the warm-up; counters reset by SIGUSR1 as wrk starts) -----------
bg_out=$OUT_DIR/background.txt
probe_out=$OUT_DIR/probe.txt
rm -f "$bg_out" "$probe_out" "$OUT_DIR"/background.ready "$OUT_DIR"/probe.ready
bg_max=$(( DURATION + 120 ))  # background.py's own hard bound (s)
bg_pid="" probe_pid=""
if (( background )); then
  # taskset execs python3, so $! is background.py's own pid (it takes SIGUSR1 and SIGTERM).
  taskset -c "$CLIENT_CPU" python3 "$here/background.py" --port "$port" --idle "$IDLE_CONNECTIONS" \
    --slowloris "$SLOWLORIS" --max-seconds "$bg_max" --ready-file "$OUT_DIR/background.ready" > "$bg_out" 2>&1 &
  bg_pid=$!
  bg_pids+=("$bg_pid")
fi
if (( HEALTH_PROBE )); then
  nice -n "$PROBE_NICE" taskset -c "$CLIENT_CPU" python3 "$here/background.py" --port "$port" --probe \
    --max-seconds "$bg_max" --ready-file "$OUT_DIR/probe.ready" > "$probe_out" 2>&1 &
  probe_pid=$!
  bg_pids+=("$probe_pid")
fi
for _ in $(seq 200); do  # up to 20 s for every connection to be open
  ready=1
  if [[ -n $bg_pid && ! -f $OUT_DIR/background.ready ]]; then
    ready=0; kill -0 "$bg_pid" 2> /dev/null || die "background.py exited: $(cat "$bg_out")"
  fi
  if [[ -n $probe_pid && ! -f $OUT_DIR/probe.ready ]]; then
    ready=0; kill -0 "$probe_pid" 2> /dev/null || die "background.py --probe exited: $(cat "$probe_out")"
  fi
  (( ready )) && break
  sleep 0.1
done
(( ready )) || die "the background clients did not open their connections within 20 s"

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
counters_before=$(counters)
rss_before=$(rss_kib)
wait_before=$(runqueue_wait_ns)
cpu_before=$(cpu_ticks)

# --- load ----------------------------------------------------------------------------------
raw_mode=""  # corpus.lua times each response when every wrk thread has one connection
(( WRK_THREADS == CONNECTIONS )) && raw_mode=raw
wrk_out=$OUT_DIR/wrk.txt
slow_out=$OUT_DIR/wrk-slow.txt
slow_pid=""
for pid in $bg_pid $probe_pid; do kill -USR1 "$pid"; done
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
counters_after=$(counters)
bg_lost=""
for pid in $bg_pid $probe_pid; do
  kill -TERM "$pid" 2> /dev/null || bg_lost="$bg_lost $pid"
done
for pid in $bg_pid $probe_pid; do  # background.py reports and exits at once; bounded anyway
  for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
done
cleanup
server_pid=""

cat "$wrk_out"
[[ $wrk_status -eq 0 ]] || die "wrk failed (exit $wrk_status)"
[[ $slow_status -eq 0 ]] || die "the slow-request wrk failed (exit $slow_status; see $slow_out)"
[[ -z $bg_lost ]] || die "background client(s)$bg_lost had exited before the end of the run (see $bg_out, $probe_out)"
slow_summary=""; slow_bad=0
if (( SLOW_CONNECTIONS > 0 )); then
  slow_summary=$(grep '^corpus.lua: requests=' "$slow_out") || die "no summary line from the slow wrk"
  slow_bad=$(( $(sed -n 's/.* non200=\([0-9]*\).*/\1/p' <<< "$slow_summary") + $(sed -n 's/.* timeout=\([0-9]*\).*/\1/p' <<< "$slow_summary") ))
fi
bg_summary="" probe_summary=""
if [[ -n $bg_pid ]]; then
  cat "$bg_out"
  bg_summary=$(grep '^background.py: window_ms=' "$bg_out") || die "no summary line from background.py (see $bg_out)"
fi
if [[ -n $probe_pid ]]; then
  cat "$probe_out"
  probe_summary=$(grep '^background.py: window_ms=' "$probe_out") || die "no summary line from background.py --probe (see $probe_out)"
fi
# The server's counters during the run: "name=delta ..." (only the non-zero ones).
counter_delta=$(awk 'NR == FNR { b[$1] = $2; next } { d = $2 - b[$1]; if (d != 0) printf "%s=%d ", $1, d }' \
  <(printf '%s\n' "$counters_before") <(printf '%s\n' "$counters_after"))

# --- report --------------------------------------------------------------------------------
summary=$(grep '^corpus.lua: requests=' "$wrk_out") || die "no summary line from corpus.lua"
field() { sed -n "s/.* $1=\([0-9]*\).*/\1/p" <<< " ${summary#corpus.lua: }"; }
requests=$(field requests)
non200=$(field non200)
socket_errors=$(( $(field connect) + $(field read) + $(field write) + $(field timeout) ))
rps=$(awk '/^Requests\/sec:/ {print $2}' "$wrk_out")
(( requests > 0 )) || die "no requests completed"

bad_file=$OUT_DIR/background-errors.txt
awk -v req="$requests" -v dur="$(field duration_us)" -v rps="$rps" \
    -v p50="$(field p50_us)" -v p90="$(field p90_us)" -v p99="$(field p99_us)" -v max="$(field max_us)" \
    -v rp50="$(field raw_p50_us)" -v rp90="$(field raw_p90_us)" -v rp99="$(field raw_p99_us)" -v rmax="$(field raw_max_us)" \
    -v rn="$(field raw_n)" \
    -v non200="$non200" -v sock="$socket_errors" \
    -v ticks="$(( cpu_after - cpu_before ))" -v hz="$ticks_per_second" \
    -v rss0="$rss_before" -v rss1="$rss_after" -v rssc="$rss_cold" -v warm="$WARMUP" -v load="$load_before" \
    -v waited="$(( wait_after - wait_before ))" -v hiccup="$hiccup_report" -v scpu="$SERVER_CPU" \
    -v conns="$CONNECTIONS" -v threads_label="$threads_label" -v corpus_size="$CORPUS_SIZE" \
    -v server_bin="$SERVER_BIN" -v server_kind="$SERVER_KIND" -v server_args="$SERVER_ARGS" \
    -v slowc="$SLOW_CONNECTIONS" -v slow="${slow_summary#corpus.lua: }" \
    -v bg="${bg_summary#background.py: }" -v probe="${probe_summary#background.py: }" -v probe_nice="$PROBE_NICE" \
    -v counters="$counter_delta" -v has_timeouts="$(grep -c '^timeout_idle ' <<< "$counters_after" || true)" -v result_file="$RESULT_FILE" -v bad_file="$bad_file" 'BEGIN {
  n = split(counters, kv, " "); for (i = 1; i <= n; i++) { split(kv[i], p, "="); sc[p[1]] = p[2] }
  have_counters = has_timeouts > 0  # dob_timeouts_total: the Beast server
  printf "\n=== dob-server load test: %d connections, %s, %.1f s, corpus of %d requests ===\n", conns, threads_label, dur / 1e6, corpus_size
  printf "server         %s (%s)%s\n", server_bin, server_kind, server_args != "" ? " " server_args : ""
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
  print  "               (with several server threads this includes them waiting for one another)"
  printf "CPU hiccups    before the run, on CPU %s: %s\n", scpu, hiccup
  bg_bad = 0
  if (bg != "") {
    n = split(bg, kv, " "); for (i = 1; i <= n; i++) { split(kv[i], p, "="); b[p[1]] = p[2] }
    if (b["idle"] > 0)
      printf "idle           %d connections: %d closed by the server and reopened (server: %s idle timeouts; each lived %s-%s ms, median %s), %d answered unexpectedly\n", b["idle"], b["idle_reopened"], have_counters ? sc["timeout_idle"] + 0 : "n/a", b["idle_life_ms_min"], b["idle_life_ms_max"], b["idle_life_ms_p50"], b["idle_unexpected"]
    if (b["slowloris"] > 0)
      printf "slowloris      %d connections at 1 byte/s: %d answered 408 (server: %s header timeouts; first byte to 408 %s-%s ms), %d other answers, %d closed silently, %d reset\n", b["slowloris"], b["slow_408"], have_counters ? sc["timeout_header"] + 0 : "n/a", b["slow_408_after_ms_min"], b["slow_408_after_ms_max"], b["slow_other"], b["slow_silent_close"], b["slow_reset"]
    printf "               (those clients: %d failed connects, %.2f s of client CPU over %.1f s)\n", b["connect_errors"], b["cpu_ms"] / 1e3, b["window_ms"] / 1e3
    bg_bad = b["idle_unexpected"] + b["slow_other"] + b["slow_silent_close"] + b["slow_reset"] + b["connect_errors"] + b["timed_out"]
    if (have_counters && (b["idle_reopened"] - sc["timeout_idle"] > 2 || sc["timeout_idle"] - b["idle_reopened"] > 2))
      print "warning: the idle reopenings differ from the idle timeouts of the server by more than 2 (window edges)"
    if (have_counters && (b["slow_408"] - sc["timeout_header"] > 1 || sc["timeout_header"] - b["slow_408"] > 1))
      print "warning: the 408s seen differ from the header timeouts of the server by more than 1 (window edges)"
  }
  if (probe != "") {
    n = split(probe, kv, " "); for (i = 1; i <= n; i++) { split(kv[i], p, "="); q[p[1]] = p[2] }
    printf "health probe   GET /healthz every 10 ms (nice %d): %d answered, p50 %.3f ms   p90 %.3f ms   p99 %.3f ms   max %.3f ms, %d errors, %d reconnects (keep-alive allowance)\n", probe_nice, q["probe_n"], q["probe_p50_us"] / 1e3, q["probe_p90_us"] / 1e3, q["probe_p99_us"] / 1e3, q["probe_max_us"] / 1e3, q["probe_errors"], q["probe_reconnects"]
    bg_bad += q["probe_errors"] + q["connect_errors"] + q["timed_out"]
  }
  line = ""
  for (k in sc) if (k ~ /^status_/) line = line sprintf(" %s: %d", substr(k, 8), sc[k])
  if (line != "") {
    printf "server answers during the run, by status (/metrics):%s\n", line
  }
  if (result_file != "") {
    printf "rps=%.1f requests=%d cpu_us=%.2f p50_ms=%.3f p99_ms=%.3f max_ms=%.3f wrk_p99_ms=%.3f non200=%d socket_errors=%d waited_s=%.2f rss_after_kib=%d probe_p99_ms=%.3f bg_bad=%d\n", rps, req, ticks / hz / req * 1e6, rp50 / 1e3, rp99 / 1e3, rmax / 1e3, p99 / 1e3, non200, sock, waited / 1e9, rss1, probe != "" ? q["probe_p99_us"] / 1e3 : -1, bg_bad > result_file
  }
  print bg_bad + 0 > bad_file
}'
bg_bad=$(< "$bad_file")
[[ $bg_bad =~ ^[0-9]+$ ]] || die "the report failed"
if [[ -s $bg_out ]] && grep -q '^background.py: first error' "$bg_out"; then grep '^background.py: first error' "$bg_out"; fi
if [[ -s $probe_out ]] && grep -q '^background.py: first error' "$probe_out"; then grep '^background.py: first error' "$probe_out" | sed 's/^background.py:/probe:/'; fi

(( non200 == 0 && socket_errors == 0 && slow_bad == 0 && bg_bad == 0 ))
