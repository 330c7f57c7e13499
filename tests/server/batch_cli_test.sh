#!/usr/bin/env bash
# CLI contract of dob-analyze --batch (server/src/analyze_main.cc, docs/api.md "Batch"): one NDJSON line
# per request line on stdout, in input order, exit 0 when the batch ran even if lines failed;
# the problem JSON and exit 3 when the batch as a whole is over a limit; exit 2 for an
# unreadable file; progress on stderr only on a terminal or with --progress, at most a few
# reports a second, never on stdout. Usage: batch_cli_test.sh PATH/TO/dob-analyze REPO_ROOT
set -u
bin=$1
root=$2
. "$(dirname "$0")/cli_lib.sh"

paper=$(tr -d '\n' <"$root/examples/paper-interval.json")
affine=$(tr -d '\n' <"$root/examples/paper-affine.json")
with_id() { printf '{"id": %s, %s\n' "$1" "${2#\{}"; }

# 1. Mixed lines from a file: a slow one (Edge theorem) first, then fast, bad and blank lines.
{
  with_id '"slow"' "$affine"
  with_id 2 "$paper"
  printf '{"plant": \n'
  printf '\n'
  printf '%s\n' "$paper"
} >"$tmp/mixed.ndjson"
run "mixed batch" 0 --batch "$tmp/mixed.ndjson"
lines=$(printf '%s\n' "$out" | wc -l)
[ "$lines" -eq 4 ] || fail "mixed batch: $lines output lines, want 4: ${out:0:300}"
first=$(printf '%s\n' "$out" | sed -n 1p)
second=$(printf '%s\n' "$out" | sed -n 2p)
third=$(printf '%s\n' "$out" | sed -n 3p)
fourth=$(printf '%s\n' "$out" | sed -n 4p)
case "$first" in '{"id":"slow","line":1,"result":'*'"g_lower":165.18170941287'*) ;; *) fail "line 1: ${first:0:200}" ;; esac
case "$second" in '{"id":2,"line":2,"result":{"g_lower":24.01732303617'*) ;; *) fail "line 2: ${second:0:200}" ;; esac
case "$third" in '{"id":null,"line":3,"error":{'*'"status":400'*) ;; *) fail "line 3: ${third:0:200}" ;; esac
case "$fourth" in '{"id":null,"line":5,"result":'*) ;; *) fail "line 5: ${fourth:0:200}" ;; esac

# 2. The same on stdin, with one worker: the same lines.
run "stdin batch" 0 --batch --batch-workers 1 - <"$tmp/mixed.ndjson"
strip() { sed -E 's/"elapsed_ms":[0-9.e+-]+//g'; }
[ "$(printf '%s\n' "$out" | strip)" = "$("$bin" --batch "$tmp/mixed.ndjson" | strip)" ] ||
  fail "stdin batch with 1 worker differs from the file batch"

# 3. Only bad lines still ran: exit 0, an error per line.
printf 'x\n[1]\n' >"$tmp/bad.ndjson"
run "all lines bad" 0 --batch "$tmp/bad.ndjson"
[ "$(printf '%s\n' "$out" | grep -c '"error":')" -eq 2 ] || fail "all lines bad: ${out:0:300}"

# 4. Batch limits: too many lines (422) and too many bytes (413) are exit 3 with a problem.
run "line limit" 3 --batch --max-batch-lines 2 - <"$tmp/mixed.ndjson"
expect_problem "line limit" 422
expect_in "line limit" 'max-batch-lines'
run "byte limit" 3 --batch --max-batch-bytes 100 - <"$tmp/mixed.ndjson"
expect_problem "byte limit" 413
DOB_MAX_BATCH_LINES=1 run "line limit from the environment" 3 --batch "$tmp/mixed.ndjson"
expect_problem "line limit from the environment" 422

# 5. A file that cannot be read: exit 2. --batch with --family: exit 2.
run "missing file" 2 --batch "$tmp/none.ndjson"
expect_problem "missing file" 400
run "batch and family" 2 --batch --family "$tmp/mixed.ndjson"
expect_problem "batch and family" 400

# 6. An empty batch: exit 0, no output.
: >"$tmp/empty.ndjson"
run "empty batch" 0 --batch "$tmp/empty.ndjson"
[ -z "$out" ] || fail "empty batch printed: ${out:0:200}"

# 7. Progress. stderr not a terminal: none by default. --progress: a first and a final report on
#    stderr, stdout byte for byte the same (but elapsed_ms). Four fast lines, one of them bad.
{ with_id 1 "$paper"; with_id 2 "$paper"; printf '{"plant": \n'; with_id 4 "$paper"; } >"$tmp/quick.ndjson"
run "no progress off a terminal" 0 --batch "$tmp/quick.ndjson"
[ -s "$tmp/stderr" ] && fail "progress without a terminal or --progress: $(head -c 300 "$tmp/stderr")"
plain=$(printf '%s\n' "$out" | strip)
run "--progress" 0 --batch --progress "$tmp/quick.ndjson"
[ "$(printf '%s\n' "$out" | strip)" = "$plain" ] || fail "--progress changed stdout"
grep -q '^dob-analyze: 0/4 lines (0 %)$' "$tmp/stderr" || fail "--progress: no first report: $(cat "$tmp/stderr")"
tail -n 1 "$tmp/stderr" | grep -qE '^dob-analyze: 4 lines in [0-9.]+ s \([0-9.]+ lines/s\), 1 error$' ||
  fail "--progress: final report: $(tail -n 1 "$tmp/stderr")"
run "--no-progress wins" 0 --batch --progress --no-progress "$tmp/quick.ndjson"
[ -s "$tmp/stderr" ] && fail "--no-progress still reported: $(head -c 300 "$tmp/stderr")"

# A study of about 2.5 s on one worker, whatever the build (sanitizers are many times slower):
# as many Edge-theorem lines as take that long, timed on one, spread among 200 fast ones.
affine_ms=$("$bin" "$root/examples/paper-affine.json" | grep -oE '"elapsed_ms":[0-9]+' | grep -oE '[0-9]+$')
slow=$(( 2500 / (${affine_ms:-30} + 1) + 1 ))
(( slow > 100 )) && slow=100
for i in $(seq 200); do
  if (( i % (200 / slow) == 0 )); then with_id "$i" "$affine"; else with_id "$i" "$paper"; fi
done >"$tmp/study.ndjson"
total=$(wc -l <"$tmp/study.ndjson")
now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# 8. Off a terminal (--progress into a file) one report a second: lines done of the total, the
#    rate and the time left; never more than one per second plus the first and the final.
t0=$(now_ms)
run_to "progress into a file" 0 "$tmp/study.out" --batch --batch-workers 1 --progress "$tmp/study.ndjson"
seconds=$(( ($(now_ms) - t0 + 999) / 1000 ))
reports=$(wc -l <"$tmp/stderr")
(( reports <= seconds + 2 )) || fail "progress into a file: $reports reports in $seconds s"
if (( seconds >= 2 )); then
  grep -qE "^dob-analyze: [0-9]+/$total lines \([0-9]+ %\), [0-9.]+ lines/s, [0-9.]+ (s|min [0-9]+ s) left$" "$tmp/stderr" ||
    fail "progress into a file: no report with the rate and time left: $(head -c 400 "$tmp/stderr")"
fi
[ "$(wc -l <"$tmp/study.out")" -eq "$total" ] || fail "progress into a file: stdout lost lines"
grep -q 'lines' "$tmp/study.out" && fail "progress reached stdout"

# 9. On a terminal (script(1) gives stderr a pseudo-terminal; stdout goes to a file): on by
#    default, one line redrawn in place ("\r"), at most 4 times a second; --no-progress silences it.
if command -v script >/dev/null; then
  t0=$(now_ms)
  script -qefc "'$bin' --batch '$tmp/study.ndjson' >'$tmp/tty.out'" "$tmp/tty.log" >/dev/null 2>&1 ||
    fail "terminal batch: script or dob-analyze failed"
  seconds=$(( ($(now_ms) - t0 + 999) / 1000 ))
  redraws=$(tr -cd '\r' <"$tmp/tty.log" | wc -c)
  (( redraws >= 2 && redraws <= 4 * seconds + 4 )) || fail "terminal: $redraws redraws in $seconds s"
  grep -qaE "dob-analyze: $total lines in [0-9.]+ (s|min [0-9]+ s) \([0-9.]+ lines/s\), 0 errors" "$tmp/tty.log" ||
    fail "terminal: no final report: $(tr '\r' '\n' <"$tmp/tty.log" | tail -n 3)"
  [ "$(wc -l <"$tmp/tty.out")" -eq "$total" ] || fail "terminal: stdout lost lines"
  script -qefc "'$bin' --batch --no-progress '$tmp/quick.ndjson' >/dev/null" "$tmp/quiet.log" >/dev/null 2>&1
  grep -qa 'lines' "$tmp/quiet.log" && fail "terminal: --no-progress still reported"
fi

finish
