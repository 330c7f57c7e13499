#!/usr/bin/env bash
# run_ab.sh: interleaved A/B load runs of two dob-server builds on this machine, loopback only.
#   A = the cpp-httplib server, built from git ref BASE_REF (default dd83037, the last commit
#       before the HTTP layer changed) in a temporary `git worktree` under AB_DIR: Release,
#       -DDOB_BUILD_TESTS=OFF -DDOB_BUILD_BENCHMARKS=OFF, target dob-server only (dob-make-corpus
#       is a test target there); the worktree is removed afterwards, the build directory
#       (AB_DIR/build-<commit>) kept and reused when its dob-server exists;
#   B = the current tree's dob-server (BUILD_DIR, built here if needed).
# One corpus for both, generated once with the current tree's dob-make-corpus. Then A, B, A, B, …
# for ROUNDS rounds, each a run_load.sh run of DURATION seconds at CONNECTIONS connections (after
# run_load.sh's warm-up): A with SERVER_KIND=httplib and --threads A_THREADS (default the larger of
# 8 and CONNECTIONS, cpp-httplib's thread per connection), B with its default workers (B_THREADS
# to set them). A's JSON routes accept any Content-Type and B's require application/json, which
# corpus.lua sends; every run counts its non-200 answers, and each run cycles the whole corpus.
#
# Prints one row per run (throughput, server CPU µs per request, measured p50/p99, non-200, how
# long the server waited for its CPU), the median of each binary, and B against A: CPU per
# request (the issue's target: at least 15 % below A's), throughput, p99.
#
# Environment (defaults): BASE_REF (dd83037)  ROUNDS (3)  CONNECTIONS (8)  DURATION (30)
#   BUILD_DIR (<repo>/build)  AB_DIR (<repo>/build-ab, git-ignored)  OUT_DIR (tests/load/out/ab)
#   A_BIN (none: built from BASE_REF)  B_BIN (none: $BUILD_DIR/dob-server, built)
#   A_THREADS  B_THREADS  WARMUP  HICCUP_SECONDS  SERVER_CPU  CLIENT_CPU  CORPUS_SIZE (passed on)
# Exit status: 0 when every run answered every request 200 without socket errors, 1 otherwise,
# 2 when the set-up failed. Nothing here asserts on the figures.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
BASE_REF=${BASE_REF:-dd83037}
ROUNDS=${ROUNDS:-3}
CONNECTIONS=${CONNECTIONS:-8}
DURATION=${DURATION:-30}
BUILD_DIR=${BUILD_DIR:-$root/build}
AB_DIR=${AB_DIR:-$root/build-ab}
OUT_DIR=${OUT_DIR:-$here/out/ab}
A_BIN=${A_BIN:-}
B_BIN=${B_BIN:-}
CORPUS_SIZE=${CORPUS_SIZE:-1000}
default_a_threads=$CONNECTIONS
(( default_a_threads < 8 )) && default_a_threads=8
A_THREADS=${A_THREADS:-$default_a_threads}
B_THREADS=${B_THREADS:-}

die() { echo "run_ab: $*" >&2; exit 2; }
[[ $ROUNDS =~ ^[0-9]+$ && $ROUNDS -ge 1 && $ROUNDS -le 50 ]] || die "ROUNDS must be 1..50"
[[ $CONNECTIONS =~ ^[0-9]+$ && $CONNECTIONS -ge 1 && $CONNECTIONS -le 256 ]] || die "CONNECTIONS must be 1..256"
[[ $DURATION =~ ^[0-9]+$ && $DURATION -ge 1 && $DURATION -le 3600 ]] || die "DURATION is whole seconds, 1..3600"
for tool in git cmake; do command -v "$tool" > /dev/null || die "$tool is not installed"; done
mkdir -p "$OUT_DIR" "$AB_DIR"

# --- A: the base ref's server, in a worktree removed afterwards ----------------------------
worktree=""
cleanup() {
  if [[ -n $worktree && -d $worktree ]]; then
    git -C "$root" worktree remove --force "$worktree" > /dev/null 2>&1 || rm -rf "$worktree"
    git -C "$root" worktree prune > /dev/null 2>&1 || true
  fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

if [[ -z $A_BIN ]]; then
  sha=$(git -C "$root" rev-parse --verify --quiet "$BASE_REF^{commit}") || die "BASE_REF $BASE_REF is not a commit"
  a_build=$AB_DIR/build-${sha:0:12}
  A_BIN=$a_build/dob-server
  if [[ ! -x $A_BIN ]]; then
    worktree=$AB_DIR/src-${sha:0:12}
    if [[ -e $worktree ]]; then  # left by an interrupted run
      git -C "$root" worktree remove --force "$worktree" > /dev/null 2>&1 || rm -rf "$worktree"
      git -C "$root" worktree prune
    fi
    echo "run_ab: building A (dob-server at ${sha:0:12}) in $a_build" >&2
    git -C "$root" worktree add --detach "$worktree" "$sha" > "$AB_DIR/worktree.log" 2>&1 ||
      die "git worktree add failed (see $AB_DIR/worktree.log)"
    cmake -S "$worktree" -B "$a_build" -DCMAKE_BUILD_TYPE=Release -DDOB_BUILD_TESTS=OFF \
      -DDOB_BUILD_BENCHMARKS=OFF > "$AB_DIR/build-a.log" 2>&1 || die "cmake configure of A failed (see $AB_DIR/build-a.log)"
    cmake --build "$a_build" -j2 --target dob-server >> "$AB_DIR/build-a.log" 2>&1 ||
      die "the build of A failed (see $AB_DIR/build-a.log)"
    cleanup
    worktree=""
  fi
  a_label="A  $A_BIN, from ${sha:0:7} \"$(git -C "$root" log -1 --format=%s "$sha" | cut -c1-60)\""
else
  a_label="A  $A_BIN"
fi
[[ -x $A_BIN ]] || die "A_BIN $A_BIN is not an executable"

# --- B: the current tree's server, and the corpus from its generator -----------------------
build_targets=(dob-make-corpus)
[[ -z $B_BIN ]] && build_targets+=(dob-server)
if [[ ! -f $BUILD_DIR/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DDOB_BUILD_TESTS=ON > "$OUT_DIR/build-b.log" 2>&1 ||
    die "cmake configure failed (see $OUT_DIR/build-b.log)"
fi
cmake --build "$BUILD_DIR" -j2 --target "${build_targets[@]}" >> "$OUT_DIR/build-b.log" 2>&1 ||
  die "the build of B failed (see $OUT_DIR/build-b.log)"
B_BIN=${B_BIN:-$BUILD_DIR/dob-server}
[[ -x $B_BIN ]] || die "B_BIN $B_BIN is not an executable"
b_label="B  $B_BIN (the tree at $(git -C "$root" log -1 --format=%h)$(git -C "$root" diff-index --quiet HEAD -- 2> /dev/null || echo ', with uncommitted changes'))"
corpus=$OUT_DIR/corpus.ndjson
"$BUILD_DIR/dob-make-corpus" "$CORPUS_SIZE" > "$corpus" || die "dob-make-corpus failed"

# --- the runs ------------------------------------------------------------------------------
status=0
results=()  # "round binary result-file"
for round in $(seq "$ROUNDS"); do
  for which in A B; do
    run_dir=$OUT_DIR/run-$round-$which
    mkdir -p "$run_dir"
    rm -f "$run_dir/result.txt"
    if [[ $which == A ]]; then
      kind=httplib bin=$A_BIN threads=$A_THREADS
    else
      kind=beast bin=$B_BIN threads=$B_THREADS
    fi
    echo "run_ab: round $round/$ROUNDS, $which ($DURATION s at $CONNECTIONS connections)" >&2
    set +e
    env SERVER_BIN="$bin" SERVER_KIND="$kind" SERVER_THREADS="$threads" CORPUS_FILE="$corpus" \
      CONNECTIONS="$CONNECTIONS" DURATION="$DURATION" OUT_DIR="$run_dir" RESULT_FILE="$run_dir/result.txt" \
      IDLE_CONNECTIONS=0 SLOWLORIS=0 HEALTH_PROBE=0 SLOW_CONNECTIONS=0 \
      bash "$here/run_load.sh" > "$run_dir/report.txt" 2>&1
    rc=$?
    set -e
    if (( rc == 2 )) || [[ ! -s $run_dir/result.txt ]]; then
      cat "$run_dir/report.txt" >&2
      die "run_load.sh failed for $which in round $round (see $run_dir/report.txt)"
    fi
    (( rc == 0 )) || status=1
    results+=("$round $which $run_dir/result.txt")
  done
done

# --- the table -----------------------------------------------------------------------------
{
  echo "$a_label"
  echo "$b_label"
  for r in "${results[@]}"; do
    read -r round which file <<< "$r"
    echo "run $round $which $(< "$file")"
  done
} | awk -v conns="$CONNECTIONS" -v dur="$DURATION" -v corpus_size="$(grep -c . "$corpus")" \
        -v a_threads="$A_THREADS" -v b_threads="${B_THREADS:-default}" '
function median(list, n,   i, j, t, v) {
  for (i = 1; i <= n; i++) v[i] = list[i]
  for (i = 2; i <= n; i++) for (j = i; j > 1 && v[j - 1] > v[j]; j--) { t = v[j]; v[j] = v[j - 1]; v[j - 1] = t }
  return n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2
}
/^A  / { a_label = $0; next }
/^B  / { b_label = $0; next }
$1 == "run" {
  round = $2; which = $3
  delete f
  for (i = 4; i <= NF; i++) { split($i, p, "="); f[p[1]] = p[2] }
  rows[++nrows] = sprintf("%5d  %s  %10.1f  %10.1f  %9.3f  %9.3f  %8d  %8d  %8.2f", round, which, f["rps"], f["cpu_us"], f["p50_ms"], f["p99_ms"], f["non200"] + f["socket_errors"], f["requests"], f["waited_s"])
  k = ++n[which]; rps[which, k] = f["rps"]; cpu[which, k] = f["cpu_us"]; p99[which, k] = f["p99_ms"]; p50[which, k] = f["p50_ms"]
  if (f["requests"] < corpus_size) short_run = 1
  bad += f["non200"] + f["socket_errors"]
}
END {
  printf "=== A/B: %d connections, %d s per run, A and B alternating, corpus of %d requests ===\n", conns, dur, corpus_size
  print a_label " (cpp-httplib, --threads " a_threads ")"
  print b_label " (Beast, --threads " b_threads ")"
  printf "%5s  %s  %10s  %10s  %9s  %9s  %8s  %8s  %8s\n", "round", "-", "req/s", "CPU us/req", "p50 ms", "p99 ms", "errors", "requests", "waited s"
  for (i = 1; i <= nrows; i++) print rows[i]
  for (w = 0; w < 2; w++) {
    which = w ? "B" : "A"
    delete l1; delete l2; delete l3; delete l4
    for (k = 1; k <= n[which]; k++) { l1[k] = rps[which, k]; l2[k] = cpu[which, k]; l3[k] = p50[which, k]; l4[k] = p99[which, k] }
    m_rps[which] = median(l1, n[which]); m_cpu[which] = median(l2, n[which]); m_p50[which] = median(l3, n[which]); m_p99[which] = median(l4, n[which])
    printf "median %s  %10.1f  %10.1f  %9.3f  %9.3f   (%d runs)\n", which, m_rps[which], m_cpu[which], m_p50[which], m_p99[which], n[which]
  }
  printf "B vs A (medians): CPU per request %+.1f%% (target: -15%% or lower), throughput %+.1f%%, p50 %+.1f%%, p99 %+.1f%%\n", (m_cpu["B"] / m_cpu["A"] - 1) * 100, (m_rps["B"] / m_rps["A"] - 1) * 100, (m_p50["B"] / m_p50["A"] - 1) * 100, (m_p99["B"] / m_p99["A"] - 1) * 100
  if (bad == 0) print "every answer of every run was 200 (each run cycles the whole corpus" (short_run ? ", except a run with fewer requests than the corpus" : "") ")"
  else printf "warning: %d non-200 answers or socket errors (see each run'"'"'s report.txt)\n", bad
  print "(CPU us/req: utime+stime of the server over the run / requests; p50, p99: measured per response; waited: the"
  print " server threads'"'"' run-queue wait, which includes the threads waiting for one another on the one server CPU)"
}' | tee "$OUT_DIR/summary.txt"
echo "run_ab: each run's report is in $OUT_DIR/run-<round>-<A|B>/report.txt" >&2
exit "$status"
