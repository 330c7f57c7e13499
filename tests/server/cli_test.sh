#!/usr/bin/env bash
# CLI contract of dob-analyze (docs/api.md, server/src/analyze_main.cc): the response JSON on stdout
# and exit 0 on an answer; the problem JSON on stdout, one "dob-analyze: DETAIL (at POINTER)"
# line on stderr and exit 2 on invalid input or bad usage, 3 on a limit, 1 when stdout cannot be
# written; input read only up to its limit; --help in man's layout, --version.
# Usage: cli_test.sh PATH/TO/dob-analyze REPO_ROOT
set -u
bin=$1
root=$2
. "$(dirname "$0")/cli_lib.sh"

# 1. The paper's interval case from a file: exit 0, g_lower 24.0173230361747 (outer loop,
#    2nd positive root of 1647g^3 - 35527g^2 - 96846g + 1620).
run "paper file" 0 "$root/examples/paper-interval.json"
expect_in "paper file" '24.01732303617'
expect_in "paper file" '"g_lower":'

# 2. The same request on stdin ("-"), pretty-printed.
run "paper stdin" 0 --pretty - <"$root/examples/paper-interval.json"
expect_in "paper stdin" '24.01732303617'

# 3. Malformed JSON on stdin: exit 2, a 400 problem on stdout.
printf '{"plant": {"numerator": [1, 9,' >"$tmp/malformed.json"
run "malformed stdin" 2 <"$tmp/malformed.json"
expect_problem "malformed stdin" 400

# 4. A degree-45 plant denominator (characteristic degree 47 > 40): exit 3, a 422 problem.
zeros=$(printf '0, %.0s' $(seq 44))
cat >"$tmp/degree.json" <<EOF
{"plant": {"numerator": [1, 9], "denominator": [1, ${zeros}1]},
 "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]},
 "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}}}
EOF
run "degree limit" 3 "$tmp/degree.json"
expect_problem "degree limit" 422
expect_in "degree limit" 'degree'

# 5. The same limit lowered by flag: the paper case (degree bound 5) with --max-degree 4 is exit 3.
run "max-degree flag" 3 --max-degree 4 "$root/examples/paper-interval.json"
expect_problem "max-degree flag" 422

# 5b. A body above 1 MiB on stdin is a limit (exit 3, problem 413); --max-body-bytes lowers it.
head -c $((1024 * 1024 + 1)) /dev/zero | tr '\0' ' ' >"$tmp/big.json"
run "oversized stdin" 3 - <"$tmp/big.json"
expect_problem "oversized stdin" 413
run "max-body-bytes flag" 3 --max-body-bytes=64 "$root/examples/paper-interval.json"
expect_problem "max-body-bytes flag" 413

# 6. An unreadable file and an unknown option are invalid input: exit 2 with a problem.
run "missing file" 2 "$tmp/does-not-exist.json"
expect_problem "missing file" 400
run "unknown option" 2 --frobnicate "$root/examples/paper-interval.json"
expect_problem "unknown option" 400

# 7. The affine example through the Edge theorem: exit 0, the paper's outer bound (166 rad/s printed,
#    165.181709412870 exact: docs/ARCHITECTURE.md §7).
run "edge answer" 0 "$root/examples/paper-affine.json"
expect_in "edge answer" '"g_lower":165.18170941287'

# 8. An Edge-theorem family above the parameter limit: exit 3, a 422 limit problem.
run "edge limit" 3 --max-edge-parameters 4 "$root/examples/paper-affine.json"
expect_problem "edge limit" 422
expect_in "edge limit" '"pointer":"/plant"'

# 9. One human line on stderr for a problem, with the pointer; nothing on stderr for an answer.
run "malformed: stderr" 2 "$tmp/malformed.json"
expect_stderr_line "malformed: stderr" 'malformed JSON'
cat >"$tmp/backwards.json" <<EOF
{"plant": {"numerator": [1, 9], "denominator": [[8, 0.2], [3, 15], [12, 32]]},
 "nominal": {"numerator": [1, 9], "denominator": [1, 8, 20]},
 "controller": {"pid": {"kp": 10, "ki": 30, "kd": 0.5}}}
EOF
run "backwards interval" 2 "$tmp/backwards.json"
expect_problem "backwards interval" 400
expect_stderr_line "backwards interval" 'exceeds its maximum 1/5 (at /plant/denominator/0)'
run "answer: quiet stderr" 0 "$root/examples/paper-interval.json"
[ -s "$tmp/stderr" ] && fail "an answer wrote to stderr: $(head -c 300 "$tmp/stderr")"

# 10. Usage: a second FILE or an unknown option is exit 2 with a problem and one stderr line;
#     after "--" a name starting with "-" is a FILE; --pretty does not apply to --batch.
run "second FILE" 2 "$root/examples/paper-interval.json" "$root/examples/paper-affine.json"
expect_problem "second FILE" 400
expect_stderr_line "second FILE" 'one FILE at most'
run "unknown option: stderr" 2 --frobnicate "$root/examples/paper-interval.json"
expect_stderr_line "unknown option: stderr" 'unknown option "--frobnicate"'
cp "$root/examples/paper-interval.json" "$tmp/-dash.json"
run "FILE after --" 0 -- "$tmp/-dash.json"
expect_in "FILE after --" '24.01732303617'
run "two FILEs after --" 2 -- "$tmp/-dash.json" "$tmp/-dash.json"
expect_stderr_line "two FILEs after --" 'one FILE at most'
run "--pretty with --batch" 2 --pretty --batch "$root/examples/paper-interval.json"
expect_problem "--pretty with --batch" 400
run "bad limit value" 2 --max-degree many "$root/examples/paper-interval.json"
expect_stderr_line "bad limit value" '--max-degree must be an integer'

# 11. --version: the one version (server/version.h); --help: man's sections, every flag listed.
run "version" 0 --version
[[ "$out" =~ ^dob-analyze\ \(dob-robust\)\ [0-9]+\.[0-9]+\.[0-9]+$ ]] || fail "version: '$out'"
run "help" 0 --help
for section in NAME SYNOPSIS DESCRIPTION OPTIONS 'EXIT STATUS' EXAMPLES; do
  grep -qx "$section" <<<"$out" || fail "help: no section $section"
done
for flag in --pretty --family --batch --progress --no-progress --help --version --max-body-bytes \
            --max-batch-bytes --max-batch-lines --batch-workers --deadline-ms; do
  grep -qF -- "$flag" <<<"$out" || fail "help: no $flag"
done
# The EXAMPLES' commands (the verbatim lines, 14 columns in) run as written, with dob-analyze on
# the PATH, the examples at hand and a small study with one bad line (so grep -c finds one).
mkdir -p "$tmp/examples-run/bin"
ln -s "$(realpath "$bin")" "$tmp/examples-run/bin/dob-analyze"
ln -s "$root/examples" "$tmp/examples-run/examples"
{ tr -d '\n' <"$root/examples/paper-interval.json"; printf '\n{"plant": 1}\n'; } >"$tmp/examples-run/study.ndjson"
examples=$(sed -n '/^EXAMPLES$/,/^[A-Z]/p' <<<"$out" | sed -n 's/^              //p')
[ -n "$examples" ] || fail "help: no example commands"
if ! command -v parallel >/dev/null; then examples=$(sed '/^parallel/,$d' <<<"$examples"); fi
if ! (cd "$tmp/examples-run" && PATH="$tmp/examples-run/bin:$PATH" bash -e -c "$examples") >"$tmp/examples.out" 2>&1; then
  fail "help: the EXAMPLES do not run: $(tail -c 300 "$tmp/examples.out")"
fi

# Three inputs, one per mode: a g-lower request, a family, a batch of one line.
tr -d '\n' <"$root/examples/paper-interval.json" >"$tmp/one.ndjson"
echo >>"$tmp/one.ndjson"
modes=("" --family --batch)
inputs=("$root/examples/paper-interval.json" "$root/examples/family.json" "$tmp/one.ndjson")

# 12. A directory or an unreadable file (even for root: /proc/self/mem fails with EIO) is a
#     "cannot read" problem and exit 2, in every mode, as FILE and on stdin.
for mode in "${modes[@]}"; do
  name="directory ${mode:-(g-lower)}"
  run "$name" 2 ${mode:+"$mode"} "$tmp"
  expect_problem "$name" 400
  expect_stderr_line "$name" "cannot read \"$tmp\": Is a directory"
  run "$name on stdin" 2 ${mode:+"$mode"} - <"$tmp"
  expect_stderr_line "$name on stdin" 'cannot read standard input: Is a directory'
  run "unreadable ${mode:-(g-lower)}" 2 ${mode:+"$mode"} /proc/self/mem
  expect_stderr_line "unreadable ${mode:-(g-lower)}" 'cannot read "/proc/self/mem"'
  run "missing ${mode:-(g-lower)}" 2 ${mode:+"$mode"} "$tmp/none.json"
  expect_stderr_line "missing ${mode:-(g-lower)}" 'No such file or directory'
done

# 13. Write failures are exit 1 in every mode: a full disk (/dev/full; a problem answer too, and
#     --help, --version) and a closed stdout.
for i in "${!modes[@]}"; do
  mode=${modes[$i]}
  name="/dev/full ${mode:-(g-lower)}"
  run_to "$name" 1 /dev/full ${mode:+"$mode"} "${inputs[$i]}"
  expect_stderr_line "$name" 'cannot write standard output: No space left on device'
  "$bin" ${mode:+"$mode"} "${inputs[$i]}" >&- 2>"$tmp/stderr"
  rc=$?
  [ "$rc" -eq 1 ] || fail "closed stdout ${mode:-(g-lower)}: exit $rc, want 1"
  expect_stderr_line "closed stdout ${mode:-(g-lower)}" 'cannot write standard output: Bad file descriptor'
done
run_to "/dev/full problem" 1 /dev/full "$tmp/malformed.json"
run_to "/dev/full help" 1 /dev/full --help
run_to "/dev/full version" 1 /dev/full --version
cat "$tmp/one.ndjson" "$tmp/one.ndjson" >"$tmp/two.ndjson"
run_to "/dev/full batch refusal" 1 /dev/full --batch --max-batch-lines 1 "$tmp/two.ndjson"

# 14. Input is read only up to its limit + 1 byte, whatever arrives: /dev/zero is a 413 and exit 3
#     at once in every mode (it used to be read without end), with memory bounded by the limit.
for mode in "${modes[@]}"; do
  name="/dev/zero ${mode:-(g-lower)}"
  out=$(timeout 20 "$bin" ${mode:+"$mode"} --max-batch-bytes 1000000 - </dev/zero 2>"$tmp/stderr")
  rc=$?
  [ "$rc" -eq 3 ] || fail "$name: exit $rc, want 3 (124: still reading after 20 s)"
  expect_problem "$name" 413
  expect_stderr_line "$name" 'the limit is'
done
if [ -x /usr/bin/time ] && ! ldd "$bin" 2>/dev/null | grep -q libasan; then
  # Peak memory (KiB) of reading /dev/zero: the program's own (about 12 MiB) plus the limit, as
  # the buffer is one mapping of limit + 1 bytes — not a buffer regrown by doubling (twice to
  # three times the limit) nor one without end. (Not under AddressSanitizer, whose own memory
  # varies by more than the limits here.)
  peak() { /usr/bin/time -f %M -o "$tmp/rss" timeout 20 "$bin" "$@" - </dev/zero >/dev/null 2>&1; tail -n 1 "$tmp/rss"; }
  base=$(peak --max-body-bytes 64)
  small=$(peak --max-body-bytes 16777216)
  big=$(peak --batch --max-batch-bytes 67108864)
  (( small - base > 14000 && small - base < 16384 + 8192 )) ||
    fail "/dev/zero g-lower: peak RSS $base KiB + $((small - base)) KiB for a 16 MiB limit"
  (( big - base > 58000 && big - base < 65536 + 16384 )) ||
    fail "/dev/zero batch: peak RSS $base KiB + $((big - base)) KiB for a 64 MiB limit"
fi
finish
