#!/usr/bin/env bash
# Every example of the README runs as written, and its shown answer is the real one. An example is
# a `<!-- example -->` line, then a ```sh block (the command), then a ```json block (the answer,
# shortened: every field shown must be in the real answer with the same value, checked by
# readme_example_check). Each command runs from the repository root against a dob-server started
# here on 127.0.0.1 at a free port ("localhost:8080" in the command is rewritten to it), with
# build/ meaning this build. The README must hold at least 7 examples: an edit that drops the
# markers fails here.
# Usage: readme_examples_test.sh BUILD_DIR REPO_ROOT CHECKER
set -u
build=$1 root=$2 checker=$3
. "$root/tests/server/cli_lib.sh"
server_pid=
trap 'if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null; fi; rm -rf "$tmp"' EXIT
command -v curl >/dev/null || { fail "curl is not installed (scripts/install-deps.sh installs it)"; finish; }

# The examples, as tmp/N.sh and tmp/N.json.
awk -v dir="$tmp" '
  /^<!-- example -->$/ { n++; want = "sh"; next }
  want == "sh" && /^```sh$/ { out = dir "/" n ".sh"; want = "json"; copying = 1; next }
  want == "json" && !copying && /^```json$/ { out = dir "/" n ".json"; want = ""; copying = 1; next }
  copying && /^```$/ { copying = 0; next }
  copying { print > out }' "$root/README.md"
count=$(ls "$tmp"/*.sh 2>/dev/null | wc -l)
(( count >= 7 )) || { fail "the README has $count examples marked <!-- example -->, want at least 7"; finish; }

for attempt in 1 2 3; do
  port=$((20000 + RANDOM % 20000))
  "$build/dob-server" --port "$port" >"$tmp/server.log" 2>&1 &
  server_pid=$!
  for _ in $(seq 50); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break; sleep 0.1; done
  curl -sf "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null; server_pid=
done
[ -n "$server_pid" ] || { fail "dob-server did not start: $(tail -3 "$tmp/server.log")"; finish; }

ln -s "$build" "$tmp/build"
for n in $(seq "$count"); do
  [ -s "$tmp/$n.json" ] || { fail "example $n has no answer block"; continue; }
  command=$(sed "s|localhost:8080|127.0.0.1:$port|g; s|^build/|$tmp/build/|" "$tmp/$n.sh")
  if ! (cd "$root" && bash -e -c "$command") >"$tmp/$n.out" 2>"$tmp/$n.err"; then
    fail "example $n failed: $(cat "$tmp/$n.sh"): $(tail -3 "$tmp/$n.err")"
    continue
  fi
  if ! "$checker" "$tmp/$n.json" "$tmp/$n.out" 2>"$tmp/$n.diff"; then
    fail "example $n ($(cat "$tmp/$n.sh")) does not answer what the README shows: $(cat "$tmp/$n.diff")"
  fi
done
finish
