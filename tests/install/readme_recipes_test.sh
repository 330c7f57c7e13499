#!/usr/bin/env bash
# The README's "Install" block and the three recipes of docs/api.md "Running a big study" (GNU
# parallel with dob-analyze, GNU parallel with curl against dob-server, a Slurm job array), taken
# out of the documents and run exactly as written — so they cannot drift — on a generated study of 3,000
# varied g-lower requests with ids (some Edge-theorem, some invalid; fewer under the sanitizers). Every recipe must give back
# every line, in order, equal to one `dob-analyze --batch` run of the whole study (but
# elapsed_ms, and line numbers, which restart in each 1,000-line chunk), and must fail loudly
# (non-zero exit) when a chunk fails. The Install block installs under $HOME/.local, so HOME is a
# temporary directory; `build` is a link to this build; the curl recipe runs against a dob-server
# on 127.0.0.1 at a free port (DOB_URL); sbatch is a stand-in that runs the array's tasks here,
# one after another, as Slurm would (with --wait).
# Usage: readme_recipes_test.sh CMAKE BUILD_DIR REPO_ROOT
set -u
cmake=$1
build=$2
root=$3
. "$root/tests/server/cli_lib.sh"
readme=$root/README.md
api=$root/docs/api.md
server_pid=
trap 'if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null; fi; rm -rf "$tmp"' EXIT

for tool in parallel curl; do
  command -v "$tool" >/dev/null || { fail "$tool is not installed (scripts/install-deps.sh installs it)"; finish; }
done

# doc_block FILE HEADING N: the N-th ```sh block of the section of FILE whose heading line is HEADING.
doc_block() {
  awk -v heading="$2" -v n="$3" '
    $0 == heading { inside = 1; next }
    inside && /^#+ / { inside = 0 }
    inside && /^```sh$/ && ++count == n { printing = 1; next }
    printing && /^```$/ { exit }
    printing { print }' "$1"
}
install_block=$(doc_block "$readme" '## Install' 1)
cli_recipe=$(doc_block "$api" '### Running a big study' 1)
curl_recipe=$(doc_block "$api" '### Running a big study' 2)
slurm_recipe=$(doc_block "$api" '### Running a big study' 3)
# Each block must still be the one this test is about: a README edit that moves them fails here.
grep -q 'cmake --install build' <<<"$install_block" || fail "README Install: no 'cmake --install build' block"
grep -q 'parallel .*dob-analyze\|dob-analyze --batch' <<<"$cli_recipe" || fail "big study block 1 is not the dob-analyze recipe"
grep -q 'curl' <<<"$curl_recipe" || fail "big study block 2 is not the curl recipe"
grep -q 'sbatch' <<<"$slurm_recipe" || fail "big study block 3 is not the Slurm recipe"
(( failures == 0 )) || finish

export HOME=$tmp/home
mkdir -p "$HOME" "$tmp/work"
ln -s "$build" "$tmp/work/build"
cd "$tmp/work" || exit 1
export PATH="$(dirname "$cmake"):$PATH"
now_ms() { echo $(( $(date +%s%N) / 1000000 )); }

# 1. Install, as the README writes it.
if ! bash -e -c "$install_block" >"$tmp/install.out" 2>&1; then
  fail "the Install block failed: $(tail -n 20 "$tmp/install.out")"
  finish
fi
grep -q '"g_lower":24.01732303617' "$tmp/install.out" || fail "Install block: no answer: $(head -c 300 "$tmp/install.out")"
grep -q 'dob-analyze - exact robust-stability sets' "$tmp/install.out" || fail "Install block: man dob-analyze showed no page"
export PATH="$HOME/.local/bin:$PATH"
[ "$(command -v dob-analyze)" = "$HOME/.local/bin/dob-analyze" ] || fail "dob-analyze on the PATH is not the installed one"

# 2. The study: 3,000 requests with ids s0001..s3000 (1,200 under AddressSanitizer, which
#    analyses some 40 times slower: still three chunks, the last one short), varied gains, plant
#    boxes, DOb orders, methods and options; every 20th with a second-order DOb and every 300th
#    with an uncertain numerator (both Edge theorem, a few ms and ~30 ms), every 250th with a
#    backwards interval (an error line). About 2 s of analysis in all in a Release build.
lines=3000
if ldd "$(command -v dob-analyze)" 2>/dev/null | grep -q libasan; then lines=1200; fi
awk -v lines="$lines" 'BEGIN {
  for (i = 1; i <= lines; i++) {
    num = (i % 300 == 150) ? "[[0.8, 1.2], 9]" : "[1, 9]"
    a2 = (i % 250 == 0) ? "[8, 0.2]" : sprintf("[%.1f, %d]", 0.1 + (i % 5) / 10, 4 + i % 5)
    line = sprintf("{\"id\": \"s%04d\", \"plant\": {\"numerator\": %s, \"denominator\": [%s, [%d, %d], [%d, %d]]}, ", \
                   i, num, a2, 2 + i % 3, 12 + i % 4, 10 + i % 6, 30 + i % 7)
    line = line sprintf("\"nominal\": {\"numerator\": [1, 9], \"denominator\": [1, 8, 20]}, ")
    line = line sprintf("\"controller\": {\"pid\": {\"kp\": %.1f, \"ki\": %d, \"kd\": %.2f}}, \"dob\": {\"order\": %d}", \
                        5 + (i * 7 % 23) / 2, 10 + i * 13 % 40, (i % 4) / 4, (i % 20 == 0) ? 2 : 1)
    if (i % 7 == 0) line = line ", \"method\": \"kharitonov\""
    if (i % 11 == 0) line = line ", \"at_g0\": [30]"
    if (i % 13 == 0) line = line ", \"require\": [\"outer\"]"
    print line "}"
  }
}' >study.ndjson

# The reference: one batch of the whole study, line numbers turned into each chunk's own.
t0=$(now_ms)
dob-analyze --batch study.ndjson >"$tmp/single.ndjson" || fail "the single --batch run failed"
single_ms=$(( $(now_ms) - t0 ))
normalise() { sed -E 's/"elapsed_ms":[0-9.e+-]+//g' "$1"; }
awk '{ n = (NR - 1) % 1000 + 1; sub(/"line":[0-9]+,/, "\"line\":" n ","); print }' "$tmp/single.ndjson" |
  sed -E 's/"elapsed_ms":[0-9.e+-]+//g' >"$tmp/expected.ndjson"
seq -f 's%04g' "$lines" >"$tmp/ids"
errors=$(grep -c '"error"' "$tmp/single.ndjson")
[ "$errors" -eq $((lines / 250)) ] || fail "the study has $errors error lines, want $((lines / 250)) (every 250th)"
grep -q '"loops"' "$tmp/single.ndjson" || fail "the study gave no results"

# check_results NAME FILE: every line, in order, equal to the reference.
check_results() {
  local got
  got=$(wc -l <"$2")
  [ "$got" -eq "$lines" ] || fail "$1: $got lines, want $lines"
  grep -oE '^\{"id":"s[0-9]{4}"' "$2" | cut -d'"' -f4 | cmp -s - "$tmp/ids" || fail "$1: ids missing or out of order"
  local differs
  if ! differs=$(normalise "$2" | cmp - "$tmp/expected.ndjson" 2>&1); then
    fail "$1: differs from the single run ($differs): $(normalise "$2" | head -c 200)"
  fi
}

# 3. GNU parallel with dob-analyze: the results, the README's error count, and a loud failure
#    when every chunk is refused (DOB_MAX_BATCH_LINES=999 < 1,000 lines a chunk: exit 3 each).
t0=$(now_ms)
bash -e -c "$cli_recipe" >"$tmp/cli.out" 2>"$tmp/cli.err" || fail "CLI recipe: exit $?: $(head -c 300 "$tmp/cli.err")"
cli_ms=$(( $(now_ms) - t0 ))
check_results "CLI recipe" results.ndjson
[ "$(cat "$tmp/cli.out")" = "$errors" ] || fail "CLI recipe: grep -c printed '$(cat "$tmp/cli.out")', want $errors"
rm -f results.ndjson
if DOB_MAX_BATCH_LINES=999 bash -e -c "$cli_recipe" >/dev/null 2>"$tmp/cli.err"; then
  fail "CLI recipe: exit 0 although every chunk was refused"
fi
# parallel names the failed chunk; dob-analyze's own reason follows unless --halt now killed an
# earlier chunk first and --keep-order held the reason back with it (docs/api.md says so).
grep -q 'This job failed' "$tmp/cli.err" || fail "CLI recipe: parallel did not name the refused chunk: $(head -c 300 "$tmp/cli.err")"
if grep -q 'dob-analyze:' "$tmp/cli.err"; then
  grep -q 'the limit is 999' "$tmp/cli.err" || fail "CLI recipe: the refusal gives another reason: $(head -c 300 "$tmp/cli.err")"
fi

# 4. GNU parallel with curl against dob-server (on a free port; it prints where it listens).
dob-server --host 127.0.0.1 --port 0 --quiet 2>"$tmp/server.err" &
server_pid=$!
port=
for _ in $(seq 200); do
  port=$(grep -oE 'listening on http://127\.0\.0\.1:[0-9]+' "$tmp/server.err" | grep -oE '[0-9]+$')
  [ -n "$port" ] && break
  kill -0 "$server_pid" 2>/dev/null || break
  sleep 0.1
done
if [ -z "$port" ]; then
  fail "dob-server did not say where it listens: $(head -c 300 "$tmp/server.err")"
else
  t0=$(now_ms)
  DOB_URL=http://127.0.0.1:$port bash -e -c "$curl_recipe" 2>"$tmp/curl.err" || fail "curl recipe: exit $?: $(head -c 300 "$tmp/curl.err")"
  curl_ms=$(( $(now_ms) - t0 ))
  check_results "curl recipe" results.ndjson
  rm -f results.ndjson
  # A chunk the server refuses (here: a route that does not exist, 404) must fail the run.
  # parallel names the failed chunk on stderr; its problem reaches the results unless --halt now
  # killed an earlier chunk first (--keep-order then holds the later output back): api.md says so.
  if DOB_URL=http://127.0.0.1:$port/no-such-route bash -e -c "$curl_recipe" 2>"$tmp/refused.err"; then
    fail "curl recipe: exit 0 although every chunk was refused"
  fi
  grep -q 'This job failed' "$tmp/refused.err" || fail "curl recipe: parallel did not name the refused chunk: $(head -c 300 "$tmp/refused.err")"
  if [ -s results.ndjson ]; then
    grep -q '"status":404' results.ndjson || fail "curl recipe: the results hold something other than the refusal"
  fi
  rm -f results.ndjson
fi

# 5. The Slurm job array, with a stand-in sbatch on the PATH.
mkdir -p "$tmp/fakebin" "$tmp/slurm"
cat >"$tmp/fakebin/sbatch" <<'EOF'
#!/usr/bin/env bash
# Stand-in for Slurm's sbatch --wait --array=A-B --cpus-per-task=N --wrap CMD: runs the tasks
# here, one after another, with the variables Slurm sets; exits non-zero if one failed.
array= cpus=1 wrap= wait=0
while (($#)); do
  case "$1" in
    --wait) wait=1 ;;
    --array=*) array=${1#--array=} ;;
    --cpus-per-task=*) cpus=${1#--cpus-per-task=} ;;
    --wrap) wrap=$2; shift ;;
    *) echo "sbatch (stand-in): unexpected argument $1" >&2; exit 2 ;;
  esac
  shift
done
# Without --wait, sbatch returns at submission: the next command would read results not yet written.
(( wait )) || { echo "sbatch (stand-in): no --wait" >&2; exit 2; }
rc=0
for ((task = ${array%-*}; task <= ${array#*-}; task++)); do
  SLURM_ARRAY_TASK_ID=$task SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" || rc=1
done
exit $rc
EOF
chmod +x "$tmp/fakebin/sbatch"
cp study.ndjson "$tmp/slurm/"
cd "$tmp/slurm" || exit 1
t0=$(now_ms)
PATH="$tmp/fakebin:$PATH" bash -e -c "$slurm_recipe" 2>"$tmp/slurm.err" || fail "Slurm recipe: exit $?: $(head -c 300 "$tmp/slurm.err")"
slurm_ms=$(( $(now_ms) - t0 ))
check_results "Slurm recipe" results.ndjson
rm -f chunk.* out.* results.ndjson
if DOB_MAX_BATCH_LINES=999 PATH="$tmp/fakebin:$PATH" bash -e -c "$slurm_recipe" 2>/dev/null; then
  fail "Slurm recipe: exit 0 although every task failed"
fi

echo "recipes on $lines lines: single --batch ${single_ms} ms, parallel+dob-analyze ${cli_ms:-?} ms," \
     "parallel+curl ${curl_ms:-?} ms, Slurm stand-in ${slurm_ms:-?} ms"
finish
