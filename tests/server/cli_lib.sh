# Shared by the dob-analyze CLI tests: run a command and check its exit status, stdout and stderr.
# Expects $bin (the dob-analyze binary); defines fail, run, run_to, expect_in, expect_problem,
# expect_stderr_line, finish. Every run leaves its stderr in $tmp/stderr.
failures=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# run NAME EXPECTED_EXIT [args...] (stdin inherited); leaves stdout in $out.
run() {
  local name=$1 want=$2
  shift 2
  out=$("$bin" "$@" 2>"$tmp/stderr")
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    fail "$name: exit $rc, want $want; stdout: ${out:0:300}; stderr: $(head -c 300 "$tmp/stderr")"
  fi
}

# run_to NAME EXPECTED_EXIT TARGET [args...]: the same with stdout going to TARGET (a file,
# /dev/full); $out is empty.
run_to() {
  local name=$1 want=$2 target=$3
  shift 3
  out=
  "$bin" "$@" >"$target" 2>"$tmp/stderr"
  local rc=$?
  if [ "$rc" -ne "$want" ]; then
    fail "$name: exit $rc, want $want; stderr: $(head -c 300 "$tmp/stderr")"
  fi
}

# expect_stderr_line NAME NEEDLE: stderr is exactly one line, "dob-analyze: ...", containing
# the fixed string NEEDLE.
expect_stderr_line() {
  local lines
  lines=$(wc -l <"$tmp/stderr")
  if [ "$lines" -ne 1 ] || ! grep -q '^dob-analyze: ' "$tmp/stderr"; then
    fail "$1: stderr is not one 'dob-analyze: ' line: $(head -c 300 "$tmp/stderr")"
  elif ! grep -qF -- "$2" "$tmp/stderr"; then
    fail "$1: stderr lacks '$2': $(head -c 300 "$tmp/stderr")"
  fi
}

# expect_in NAME NEEDLE: stdout contains the fixed string NEEDLE.
expect_in() {
  if ! grep -qF -- "$2" <<<"$out"; then fail "$1: stdout lacks '$2': ${out:0:300}"; fi
}

# expect_problem NAME STATUS: stdout is one RFC 9457 problem object with that status.
expect_problem() {
  local name=$1 status=$2
  if [ "${out:0:1}" != "{" ]; then fail "$name: stdout is not a JSON object: ${out:0:300}"; fi
  for field in '"type":' '"title":' '"detail":' "\"status\":$status"; do expect_in "$name" "$field"; done
}

# finish: the summary line and exit status of a test script.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures CLI check(s) failed" >&2
    exit 1
  fi
  echo "all CLI checks passed"
}
