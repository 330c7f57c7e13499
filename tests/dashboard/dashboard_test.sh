#!/usr/bin/env bash
# End-to-end test of the dashboard (GET /) in headless Chromium against a real dob-server:
# 1. GET /, GET /openapi.json over HTTP (curl): status, media type, Cache-Control, ETag, 304.
# 2. /?run=paper: the page loads the paper's interval example, posts it with plots and margins,
#    and the rendered DOM (chromium --dump-dom, virtual time) shows g_lower = 24.0173… in
#    #g-lower, its 30-digit exact form, the stable set drawn (#stable-set rects), polylines in
#    #mikhailov, #margin and #z (with the unit square), and #status in state "done".
# 3. /?run=affine: the Edge-theorem answer 165.18… (docs/ARCHITECTURE.md §7).
# 4. /?request=<the affine example with method kharitonov>: #g-lower and #summary say "not decided"
#    (never "none"), and the loop notes are listed; /?request=<bad JSON body>: the problem (title,
#    detail, pointer) is shown in #error.
# 5. A screenshot (1280×1000, 64 colours via pngquant when present) into OUT_DIR/dashboard.png;
#    copied to docs/dashboard.png when that is missing or DOB_UPDATE_DOCS=1 (a test run does not
#    dirty the tree otherwise).
# Chromium is a dependency (scripts/install-deps.sh installs it): without it the test FAILS.
# Usage: dashboard_test.sh PATH/TO/dob-server REPO_ROOT OUT_DIR
set -u
server=$1
root=$2
out=$3
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

browser=""
for b in chromium chromium-browser google-chrome; do
  if command -v "$b" >/dev/null 2>&1; then browser=$(command -v "$b"); break; fi
done
if [ -z "$browser" ]; then
  echo "FAIL: no chromium on PATH; the dashboard test needs it (bash scripts/install-deps.sh installs it)" >&2
  exit 1
fi
command -v curl >/dev/null 2>&1 || { echo "FAIL: curl is missing (bash scripts/install-deps.sh)" >&2; exit 1; }

tmp=$(mktemp -d)
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null; wait "$server_pid" 2>/dev/null; fi
  rm -rf "$tmp"
}
trap cleanup EXIT

# dob-server --port 0 picks a free port and prints "listening on http://HOST:PORT" on stderr.
"$server" --host 127.0.0.1 --port 0 --quiet 2>"$tmp/server.log" &
server_pid=$!
port=""
for _ in $(seq 100); do
  port=$(sed -n 's/.*listening on http:\/\/127\.0\.0\.1:\([0-9]*\).*/\1/p' "$tmp/server.log" | head -1)
  [ -n "$port" ] && break
  kill -0 "$server_pid" 2>/dev/null || break
  sleep 0.1
done
if [ -z "$port" ]; then
  echo "FAIL: dob-server did not start: $(cat "$tmp/server.log")" >&2
  exit 1
fi
base="http://127.0.0.1:$port"

# --- 1. the routes over HTTP ---
headers() { rm -f "$tmp/body"; curl -s -o "$tmp/body" -D - "$@" | tr -d '\r'; }
h=$(headers "$base/")
grep -q '^HTTP/1.1 200' <<<"$h" || fail "GET /: not 200: $h"
grep -qi '^content-type: text/html; charset=utf-8' <<<"$h" || fail "GET /: content type: $h"
grep -qi '^cache-control: no-cache' <<<"$h" || fail "GET /: no Cache-Control: $h"
etag=$(sed -n 's/^[Ee][Tt][Aa][Gg]: //p' <<<"$h")
[ -n "$etag" ] || fail "GET /: no ETag"
grep -q 'id="g-lower"' "$tmp/body" || fail "GET /: not the dashboard"
h=$(headers -H "If-None-Match: $etag" "$base/")
grep -q '^HTTP/1.1 304' <<<"$h" || fail "GET / with its ETag: not 304: $h"
[ ! -s "$tmp/body" ] || fail "GET / 304 has a body: $(head -c 100 "$tmp/body")"
h=$(headers "$base/openapi.json")
grep -q '^HTTP/1.1 200' <<<"$h" || fail "GET /openapi.json: not 200: $h"
grep -qi '^content-type: application/json' <<<"$h" || fail "GET /openapi.json: content type: $h"
grep -q '"openapi": "3.1' "$tmp/body" || fail "GET /openapi.json: not an OpenAPI 3.1 document"

# --- 2.-4. the page in headless Chromium ---
chrome() {
  timeout 120 "$browser" --headless=new --no-sandbox --disable-gpu --no-first-run --disable-extensions \
    --user-data-dir="$tmp/profile" --virtual-time-budget=10000 "$@" 2>>"$tmp/chromium.log"
}
# The DOM as one tag per line, for the checks below.
dump() { chrome --dump-dom "$1" | tr '\n' ' ' | sed 's/</\n</g'; }
# Text of the element with id $2 (no nested tags) in dump $1.
text_of() { grep -m1 "id=\"$2\"" <<<"$1" | sed 's/^[^>]*>//'; }
# Number of <$3 tags of class $4 inside the figure with id $2 in dump $1.
count_in() {
  awk -v id="id=\"$2\"" -v tag="<$3 " -v cls="class=\"$4\"" 'index($0, id) {inside = 1}
       inside && index($0, tag) == 1 && index($0, cls) {n++}
       inside && /^<\/figure>/ {inside = 0} END {print n + 0}' <<<"$1"
}
# Polylines with at least 10 points inside figure $2.
curves_in() {
  awk -v id="id=\"$2\"" 'index($0, id) {inside = 1}
       inside && /^<polyline/ {match($0, /points="[^"]*"/); if (split(substr($0, RSTART, RLENGTH), p, " ") >= 10) n++}
       inside && /^<\/figure>/ {inside = 0} END {print n + 0}' <<<"$1"
}

dom=$(dump "$base/?run=paper")
[ -n "$dom" ] || fail "chromium dumped no DOM: $(tail -5 "$tmp/chromium.log")"
grep -q 'id="status"[^>]*data-state="done"\|data-state="done"[^>]*id="status"' <<<"$dom" ||
  fail "paper: #status is not done: $(text_of "$dom" status) $(grep -A3 'id="error"' <<<"$dom" | head -4)"
g=$(text_of "$dom" g-lower)
[[ "$g" == 24.0173* ]] || fail "paper: #g-lower shows '$g', want 24.0173…"
exact=$(text_of "$dom" g-lower-exact)
[[ "$exact" == *24.017323036174734683531925934469* ]] || fail "paper: #g-lower-exact shows '$exact'"
[[ "$exact" == *"1647 g0³ − 35527 g0² − 96846 g0 + 1620"* ]] || fail "paper: #g-lower-exact lacks the polynomial: '$exact'"
n=$(count_in "$dom" stable-set rect interval)
(( n >= 6 )) || fail "paper: $n stable-set intervals drawn, want 6 (two per row: design, inner, outer)"
n=$(curves_in "$dom" mikhailov); (( n >= 6 )) || fail "paper: $n Mikhailov curves, want 6 (2 loops × g_lower, 5, 100)"
n=$(curves_in "$dom" margin); (( n == 2 )) || fail "paper: $n margin curves, want 2"
n=$(count_in "$dom" margin line ref); (( n == 1 )) || fail "paper: no line ρ = 1"
n=$(curves_in "$dom" z); (( n >= 6 )) || fail "paper: $n Tsypkin–Polyak curves, want 6"
n=$(count_in "$dom" z rect square); (( n == 1 )) || fail "paper: no unit square"
grep -q '<svg[^>]*role="img"[^>]*aria-label=' <<<"$dom" || fail "paper: plots lack role/aria-label"

dom=$(dump "$base/?run=affine")
g=$(text_of "$dom" g-lower)
[[ "$g" == 165.18170941287* ]] || fail "affine: #g-lower shows '$g', want 165.18170941287…"
n=$(curves_in "$dom" z); (( n >= 6 )) || fail "affine: $n zero-exclusion curves, want 6"

# r*(ω) spanning decades (the interval example with dob.order 2, an affine family, and kp 30: up to
# ~1e8) gets a log axis that still shows the line r* = 1; the paper's case keeps its linear ρ axis.
wide='{"plant":{"numerator":[1,9],"denominator":[[0.2,8],[3,15],[12,32]]},"nominal":{"numerator":[1,9],"denominator":[1,8,20]},"controller":{"pid":{"kp":30,"ki":30,"kd":0.5}},"dob":{"order":2}}'
urlencode() { printf '%s' "$1" | sed 's/\[/%5B/g; s/\]/%5D/g; s/{/%7B/g; s/}/%7D/g; s/"/%22/g; s/,/%2C/g; s/:/%3A/g'; }
dom=$(dump "$base/?request=$(urlencode "$wide")")
awk '/id="z"/ {inside = 1} inside && /^<svg/ {print; exit}' <<<"$dom" | grep -q 'data-y-scale="log"' ||
  fail "wide: the zero-exclusion plot has no log y axis: $(awk '/id="z"/ {inside = 1} inside && /^<svg/ {print; exit}' <<<"$dom" | head -c 200)"
n=$(count_in "$dom" z line ref); (( n == 1 )) || fail "wide: no line r* = 1 in the zero-exclusion plot"
dom=$(dump "$base/?run=paper")
awk '/id="margin"/ {inside = 1} inside && /^<svg/ {print; exit}' <<<"$dom" | grep -q 'data-y-scale="lin"' ||
  fail "paper: the margin plot's y axis is no longer linear"

# Kharitonov on the affine hull finds no bound: the headline says "not decided", never "none".
hull='{"plant":{"numerator":[[0.2,3],[6,13]],"denominator":[[0.2,8],[3,15],[12,32]]},"nominal":{"numerator":[1,9],"denominator":[1,8,20]},"controller":{"pid":{"kp":10,"ki":30,"kd":0.5}},"method":"kharitonov"}'
dom=$(dump "$base/?request=$(urlencode "$hull")")
g=$(text_of "$dom" g-lower)
[[ "$g" == "not decided"* ]] || fail "hull: #g-lower shows '$g', want 'not decided…'"
summary=$(text_of "$dom" summary)
[[ "$summary" == "not decided"*'"edge"'* ]] || fail "hull: #summary shows '$summary'"
grep -q '<li>inner loop: not decided' <<<"$dom" || fail "hull: the loop notes are not listed"

bad='{"plant":{"numerator":[1,9],"denominator":[[8,0.2],[3,15],[12,32]]},"nominal":{"numerator":[1,9],"denominator":[1,8,20]},"controller":{"pid":{"kp":10}}}'
dom=$(dump "$base/?request=$(urlencode "$bad")")
err=$(awk '/id="error"/ {inside = 1} inside {print} inside && /^<\/div>/ {exit}' <<<"$dom" | sed 's/<[^>]*>//g' | tr -s ' \n' ' ')
[[ "$err" == *"Invalid request (400)"* ]] || fail "bad request: #error lacks the title: '$err'"
[[ "$err" == *"exceeds its maximum"* ]] || fail "bad request: #error lacks the detail: '$err'"
[[ "$err" == *"/plant/denominator/0"* ]] || fail "bad request: #error lacks the pointer: '$err'"
grep -q 'id="status"[^>]*data-state="error"\|data-state="error"[^>]*id="status"' <<<"$dom" || fail "bad request: #status not in error"

# --- 5. the screenshot ---
mkdir -p "$out"
(cd "$tmp" && chrome --screenshot="$out/dashboard.png" --window-size=1280,1000 --hide-scrollbars "$base/?run=paper" >/dev/null)
if [ ! -s "$out/dashboard.png" ]; then
  fail "no screenshot: $(tail -3 "$tmp/chromium.log")"
else
  # 64 colours keep the picture and cut the file about 3x (pngquant: scripts/install-deps.sh).
  if command -v pngquant >/dev/null 2>&1; then
    pngquant 64 --speed 1 --strip --force --output "$out/dashboard.png" "$out/dashboard.png" || fail "pngquant failed"
  fi
  if [ ! -e "$root/docs/dashboard.png" ] || [ "${DOB_UPDATE_DOCS:-0}" = 1 ]; then
    mkdir -p "$root/docs" && cp "$out/dashboard.png" "$root/docs/dashboard.png" && echo "wrote $root/docs/dashboard.png"
  fi
fi

if (( failures > 0 )); then
  echo "$failures dashboard check(s) failed (chromium log: last lines below)" >&2
  tail -5 "$tmp/chromium.log" >&2
  exit 1
fi
echo "dashboard: all checks passed; screenshot $out/dashboard.png"
