#!/usr/bin/env bash
# The reverse-proxy recipe of docs/reverse-proxy.md, run as the doc writes it: the nginx config
# block after the marker comment is cut out of the doc, only its documented placeholders are
# replaced (server name → dob.test, listen ports → free loopback ports, the upstream → a
# dob-server started here with --port 0 --allowed-hosts dob.test,localhost,127.0.0.1, certificate
# and log paths → a temporary directory with a throwaway self-signed certificate for dob.test), and
# a private nginx master (own pid file, error log and temporary paths, loopback only, never port
# 80/443 or a system nginx) serves it. curl reaches nginx by the name dob.test (--resolve), so
# every request through the proxy passes dob-server's Host check only if the block passes the
# public name on. Then over HTTPS: /healthz (HTTP/2 and 1.1), /v1/g-lower (also uploaded without a
# length, chunked and over HTTP/2), a 3-line /v1/batch in order, upstream keep-alive, the batch
# streamed line by line (and dob-server's X-Accel-Buffering: no), the Host check (421 for a name
# not allowed, directly and through nginx), body limits (413 problem), X-Request-Id both ways and
# in nginx's log, /metrics allowed from 127.0.0.1 and refused from 127.0.0.2, the http://
# redirect; then SIGTERM during a batch: the kept idle connection is closed at once, /readyz
# through nginx is nginx's 502, the batch finishes, dob-server exits 0 right after it, and nginx
# answers 502 problem JSON. A broken block (nginx -t), a leftover placeholder or an nginx that does
# not start fails the test. About 7-10 s on a busy 2-core machine.
# Usage: reverse_proxy_test.sh PATH/TO/dob-server REPO_ROOT
set -u
# Bounded: the whole test, nginx and dob-server included, gets 50 s (timeout signals its process group).
if [ -z "${DOB_REVERSE_PROXY_TEST_TIMED:-}" ] && command -v timeout >/dev/null 2>&1; then
  DOB_REVERSE_PROXY_TEST_TIMED=1 exec timeout -k 5 50 bash "$0" "$@"
fi
server=${1:?usage: reverse_proxy_test.sh PATH/TO/dob-server REPO_ROOT}
root=${2:?usage: reverse_proxy_test.sh PATH/TO/dob-server REPO_ROOT}
doc=$root/docs/reverse-proxy.md
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
die() {
  echo "FAIL: $*" >&2
  exit 1
}

for tool in nginx openssl curl awk sed; do
  command -v "$tool" >/dev/null 2>&1 || die "$tool is missing (apt-get install -y nginx-light openssl curl)"
done
[ -x "$server" ] || die "no dob-server at $server"
[ -r "$doc" ] || die "no $doc"

tmp=$(mktemp -d)
server_pid=""
nginx_pid=""
stop_pid() {  # stop_pid PID: SIGTERM, wait up to 5 s, then SIGKILL (only that process)
  local pid=$1
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}
stop_nginx() {
  [ -n "$nginx_pid" ] || return 0
  local workers
  workers=$(pgrep -P "$nginx_pid" 2>/dev/null)
  stop_pid "$nginx_pid"  # SIGTERM to the master: fast shutdown, its workers exit with it
  for w in $workers; do stop_pid "$w"; done
  nginx_pid=""
}
cleanup() {
  stop_nginx
  if [ -n "$server_pid" ]; then stop_pid "$server_pid"; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'echo "FAIL: stopped by a signal (the 50 s limit of the test?)" >&2; exit 1' INT TERM

# --- the block, as the doc writes it ---
awk '/<!-- reverse-proxy-test: nginx config/ { marker = 1; next }
     marker && !inside && /^```nginx[[:space:]]*$/ { inside = 1; next }
     inside && /^```[[:space:]]*$/ { exit }
     inside { print }' "$doc" >"$tmp/block.conf"
[ -s "$tmp/block.conf" ] || die "no \`\`\`nginx block after the marker comment in $doc"

# The public name: the doc's dob.example.org becomes this, in the server block, the certificate,
# curl's --resolve and dob-server's --allowed-hosts (as section 1 of the doc lists it).
name=dob.test

# --- dob-server on a free port (it prints "listening on http://HOST:PORT" on stderr). A 1 s
# analysis deadline makes the slow batch line below end after ~1 s instead of ~2 s. ---
"$server" --host 127.0.0.1 --port 0 --quiet --deadline-ms 1000 --allowed-hosts "$name,localhost,127.0.0.1" \
  2>"$tmp/server.log" &
server_pid=$!
dob_port=""
for _ in $(seq 100); do
  dob_port=$(sed -n 's/.*listening on http:\/\/127\.0\.0\.1:\([0-9]*\).*/\1/p' "$tmp/server.log" | head -1)
  [ -n "$dob_port" ] && break
  kill -0 "$server_pid" 2>/dev/null || break
  sleep 0.1
done
[ -n "$dob_port" ] || die "dob-server did not start: $(cat "$tmp/server.log")"

# --- a throwaway certificate for the public name ---
openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 -subj "/CN=$name" \
  -addext "subjectAltName=DNS:$name" -keyout "$tmp/key.pem" -out "$tmp/cert.pem" >"$tmp/openssl.log" 2>&1 ||
  die "openssl could not make a certificate: $(cat "$tmp/openssl.log")"

# --- nginx: the block with its placeholders replaced, inside a minimal main config ---
free_port() {  # a random high port nothing listens on (ss when present; nginx's bind decides)
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 40000))
    if ! command -v ss >/dev/null 2>&1 || [ -z "$(ss -Htln "sport = :$p" 2>/dev/null)" ]; then
      echo "$p"
      return
    fi
  done
  echo $((20000 + RANDOM % 40000))
}
write_nginx_config() {
  sed -e "s|/etc/ssl/certs/dob-robust\.crt|$tmp/cert.pem|g" \
      -e "s|/etc/ssl/private/dob-robust\.key|$tmp/key.pem|g" \
      -e "s|/var/log/nginx/dob-robust\.access\.log|$tmp/access.log|g" \
      -e "s|dob\.example\.org|$name|g" \
      -e "s|127\.0\.0\.1:8080\([^0-9]\)|127.0.0.1:$dob_port\1|g" \
      -e "s|listen 443\([ ;]\)|listen 127.0.0.1:$tls_port\1|g" \
      -e "s|listen 80\([ ;]\)|listen 127.0.0.1:$plain_port\1|g" \
      "$tmp/block.conf" >"$tmp/dob-robust.conf"
  local user_line=""
  [ "$(id -u)" = 0 ] && user_line="user root;"  # workers would be nobody, shut out of $tmp
  cat >"$tmp/nginx.conf" <<EOF
daemon off;
$user_line
worker_processes 1;
pid $tmp/nginx.pid;
error_log $tmp/error.log notice;
events { worker_connections 128; }
http {
    default_type application/octet-stream;
    access_log $tmp/default-access.log;
    client_body_temp_path $tmp/client_body;
    proxy_temp_path $tmp/proxy;
    fastcgi_temp_path $tmp/fastcgi;
    uwsgi_temp_path $tmp/uwsgi;
    scgi_temp_path $tmp/scgi;
    include $tmp/dob-robust.conf;
}
EOF
}
nginx_started=""
for attempt in 1 2 3; do
  tls_port=$(free_port)
  plain_port=$(free_port)
  [ "$tls_port" != "$plain_port" ] || continue
  write_nginx_config
  # Placeholders the test does not know would reach a real path, name or port: refuse.
  leftover=$(grep -nE 'dob\.example\.org|/etc/ssl/|/var/log/|127\.0\.0\.1:8080([^0-9]|$)' "$tmp/dob-robust.conf")
  [ -z "$leftover" ] || die "placeholders left in the doc's block after substitution:"$'\n'"$leftover"
  not_loopback=$(grep -nE '^[[:space:]]*listen[[:space:]]' "$tmp/dob-robust.conf" | grep -vE "listen 127\.0\.0\.1:($tls_port|$plain_port)[ ;]")
  [ -z "$not_loopback" ] || die "a listen line the test cannot move to loopback (only 'listen 443 ...' and 'listen 80 ...' are placeholders):"$'\n'"$not_loopback"
  grep -q "listen 127\.0\.0\.1:$tls_port " "$tmp/dob-robust.conf" || die "the doc's block has no 'listen 443 ssl ...'"
  if ! nginx -p "$tmp/" -c "$tmp/nginx.conf" -e "$tmp/error.log" -t >"$tmp/nginx-t.log" 2>&1; then
    die "nginx -t rejects the doc's block (as substituted):"$'\n'"$(cat "$tmp/nginx-t.log")"$'\n'"$(cat -n "$tmp/dob-robust.conf")"
  fi
  nginx -p "$tmp/" -c "$tmp/nginx.conf" -e "$tmp/error.log" >>"$tmp/nginx.out" 2>&1 &
  nginx_pid=$!
  for _ in $(seq 100); do  # the pid file is written once the listening sockets are bound
    [ -s "$tmp/nginx.pid" ] && break
    kill -0 "$nginx_pid" 2>/dev/null || break
    sleep 0.05
  done
  if [ -s "$tmp/nginx.pid" ] && kill -0 "$nginx_pid" 2>/dev/null; then
    nginx_started=1
    break
  fi
  wait "$nginx_pid" 2>/dev/null
  nginx_pid=""
  grep -q 'Address already in use' "$tmp/error.log" "$tmp/nginx.out" 2>/dev/null || break
  # A port taken between free_port and nginx's bind (another test): try other ports. The failed
  # attempt's [emerg] lines are set aside, so that the final check of the error log reads only
  # the nginx that serves the test.
  mv "$tmp/error.log" "$tmp/error-attempt$attempt.log" 2>/dev/null || true
  mv "$tmp/nginx.out" "$tmp/nginx-attempt$attempt.out" 2>/dev/null || true
done
[ -n "$nginx_started" ] || die "nginx did not start:"$'\n'"$(cat "$tmp"/error*.log "$tmp"/nginx*.out 2>/dev/null)"

https=https://$name:$tls_port
direct=http://127.0.0.1:$dob_port  # dob-server itself (Host: 127.0.0.1, allowed)
c() {  # curl through nginx over TLS, by the public name, trusting only the throwaway certificate
  curl -s --max-time 10 --cacert "$tmp/cert.pem" --resolve "$name:$tls_port:127.0.0.1" "$@"
}
header() {  # header NAME FILE: the value of a response header (any case, HTTP/1.1 or 2)
  tr -d '\r' <"$2" | sed -n "s/^$1: //Ip" | head -1
}
paper=$root/examples/paper-interval.json
paper_line=$(tr '\n' ' ' <"$paper")
with_id() { sed "0,/{/s//{\"id\": \"$1\", /" <<<"$2"; }
g_lower='"g_lower":24.017323036174734'

# --- GET /healthz, HTTP/2 (ALPN) and HTTP/1.1 ---
out=$(c --fail -w '\n%{http_version}' "$https/healthz")
[ "$out" = $'{"status":"ok"}\n2' ] || fail "GET /healthz over HTTP/2: $out"
out=$(c --fail --http1.1 -w '\n%{http_version}' "$https/healthz")
[ "$out" = $'{"status":"ok"}\n1.1' ] || fail "GET /healthz over HTTP/1.1: $out"

# --- POST /v1/g-lower; and as uploads without a length, which only the proxy lets through:
# chunked over HTTP/1.1, and over HTTP/2 with no content-length. Their body comes 0.3 s after the
# head, so nginx has only the head when it must decide: with request buffering on it waits for the
# whole body and sends a Content-Length; with it off it would forward the upload chunked, and
# dob-server answers that 411. (A body that arrives with the head is sent with a length anyway.) ---
out=$(c --fail -H 'Content-Type: application/json' --data-binary @"$paper" "$https/v1/g-lower")
grep -qF "$g_lower" <<<"$out" || fail "POST /v1/g-lower: $(head -c 300 <<<"$out")"
for version in --http1.1 --http2; do
  out=$({ sleep 0.3; cat "$paper"; } | c -X POST "$version" -H 'Content-Type: application/json' -T - \
          -w '\n%{http_code}' "$https/v1/g-lower")
  grep -qF "$g_lower" <<<"$out" && [ "${out##*$'\n'}" = 200 ] ||
    fail "POST /v1/g-lower $version, a body without a length, late, through nginx: $(head -c 300 <<<"$out")"
done
code=$(curl -s --max-time 10 -o /dev/null -w '%{http_code}' -H 'Transfer-Encoding: chunked' \
         -H 'Content-Type: application/json' --data-binary @"$paper" "$direct/v1/g-lower")
[ "$code" = 411 ] || fail "dob-server alone answered a chunked upload $code, not 411 (the doc says 411)"

# --- POST /v1/batch: 3 lines in order, HTTP/1.1 and HTTP/2 ---
for id in a b c; do with_id "$id" "$paper_line"; done >"$tmp/three.ndjson"
for version in --http1.1 --http2; do
  c --fail "$version" -D "$tmp/batch.h" -o "$tmp/batch.out" -H 'Content-Type: application/x-ndjson' \
    --data-binary @"$tmp/three.ndjson" "$https/v1/batch" || fail "POST /v1/batch $version: curl $?"
  [ "$(wc -l <"$tmp/batch.out")" = 3 ] || fail "POST /v1/batch $version: not 3 lines: $(head -c 300 "$tmp/batch.out")"
  n=0
  for id in a b c; do
    n=$((n + 1))
    line=$(sed -n "${n}p" "$tmp/batch.out")
    grep -qF "{\"id\":\"$id\",\"line\":$n,\"result\":{" <<<"$line" && grep -qF "$g_lower" <<<"$line" ||
      fail "POST /v1/batch $version, line $n: $(head -c 200 <<<"$line")"
  done
  case "$(header content-type "$tmp/batch.h")" in
    application/x-ndjson*) ;;
    *) fail "POST /v1/batch $version: Content-Type $(header content-type "$tmp/batch.h")" ;;
  esac
done

# --- upstream keep-alive: the connections nginx used stay open to dob-server, idle (keepalive,
# proxy_http_version 1.1, Connection ""); without them each would be closed after its answer. ---
if command -v ss >/dev/null 2>&1; then
  kept=$(ss -Htn state established "( dport = :$dob_port )" 2>/dev/null | wc -l)
  [ "$kept" -ge 1 ] || fail "no kept connection from nginx to dob-server after the requests (upstream keep-alive off?)"
else
  echo "note: no ss (iproute2): upstream keep-alive not checked" >&2
fi

# --- streaming: a fast line reaches the client well before the slow line behind it is done.
# Line 2 is docs/performance.md's Edge-theorem scaling case at m = 7 (a degree-11 loop, 448 edges per loop,
# ~2 s), cut by --deadline-ms 1000 (a 504 line) or answered, either way after >= ~0.5 s. nginx
# holds line 1 back until line 2 is there only with proxy_buffering on *and* without dob-server's
# X-Accel-Buffering: no (checked directly below): the doc's block says proxy_buffering off, so
# either suffices here. ---
slow='{"id": "slow", "plant": {"numerator": [1, 3, ["27/10", "33/10"], ["9/10", "11/10"]],
  "denominator": [1, [9, 11], [36, 44], [72, 88], [72, 88], ["144/5", "176/5"]]},
  "nominal": {"numerator": [1, 3, 3, 1], "denominator": [1, 10, 40, 80, 80, 32]},
  "controller": {"pid": {"kp": 2, "ki": 1}}, "dob": {"order": 2}}'
{ with_id fast "$paper_line"; tr '\n' ' ' <<<"$slow"; echo; } >"$tmp/stream.ndjson"
start=$EPOCHREALTIME
c -N -H 'Content-Type: application/x-ndjson' --data-binary @"$tmp/stream.ndjson" "$https/v1/batch" |
  while IFS= read -r line; do printf '%s %s\n' "$EPOCHREALTIME" "$line"; done >"$tmp/stream.out"
grep -q '^[0-9.]* {"id":"fast","line":1,"result":{' "$tmp/stream.out" &&
  grep -q '^[0-9.]* {"id":"slow","line":2,"\(result\|error\)":{' "$tmp/stream.out" &&
  [ "$(wc -l <"$tmp/stream.out")" = 2 ] ||
  fail "streamed batch: $(cut -c 1-200 "$tmp/stream.out")"
gap=$(awk -v start="$start" 'NR == 1 { t1 = $1 } NR == 2 { t2 = $1 }
        END { printf "%.3f %.3f", t1 - start, t2 - t1 }' "$tmp/stream.out")
awk -v g="${gap#* }" 'BEGIN { exit !(g >= 0.4) }' ||
  fail "streamed batch: line 1 came $(cut -d' ' -f1 <<<"$gap") s after the start and only ${gap#* } s before line 2 (buffered, not streamed)"
# The second line of defence: dob-server's own batch answer tells nginx not to buffer it (nginx
# consumes the header, so it is seen only directly).
curl -s --max-time 10 -o /dev/null -D "$tmp/direct-batch.h" -H 'Content-Type: application/x-ndjson' \
  --data-binary @"$tmp/three.ndjson" "$direct/v1/batch"
[ "$(header x-accel-buffering "$tmp/direct-batch.h")" = no ] ||
  fail "dob-server's /v1/batch answer has no X-Accel-Buffering: no: $(tr -d '\r' <"$tmp/direct-batch.h" | head -12)"

# --- the Host check: nginx passes the public name on (proxy_set_header Host $host; every request
# above passed dob-server's --allowed-hosts with it). A Host dob-server does not allow is its 421
# problem: directly (what a DNS-rebinding page would send), and through nginx under a name the
# server block does not list (it is the default server of its port, so it takes the request). ---
code=$(curl -s --max-time 10 -o "$tmp/421.out" -w '%{http_code}' -H 'Host: evil.example' "$direct/healthz")
[ "$code" = 421 ] && grep -qF '"type":"urn:dob-robust:problem:misdirected-request"' "$tmp/421.out" ||
  fail "dob-server with Host: evil.example: $code $(head -c 300 "$tmp/421.out") (421 expected)"
code=$(c --http1.1 -o "$tmp/421.out" -w '%{http_code}' -H 'Host: other.test' "$https/healthz")
[ "$code" = 421 ] && grep -qF '"type":"urn:dob-robust:problem:misdirected-request"' "$tmp/421.out" ||
  fail "through nginx with Host: other.test: $code $(head -c 300 "$tmp/421.out") (dob-server's 421 expected)"

# --- body limits: /v1/batch takes more than 1 MiB, other routes refuse above 1 MiB (nginx's 413) ---
{ with_id big "$paper_line"; head -c 1200000 /dev/zero | tr '\0' '\n'; } >"$tmp/big.ndjson"
out=$(c --fail -H 'Content-Type: application/x-ndjson' --data-binary @"$tmp/big.ndjson" "$https/v1/batch")
grep -qF '{"id":"big","line":1,"result":{' <<<"$out" && [ "$(wc -l <<<"$out")" = 1 ] ||
  fail "a 1.2 MiB batch through nginx: $(head -c 300 <<<"$out")"
head -c 1048577 /dev/zero | tr '\0' ' ' >"$tmp/large.json"
code=$(c -o "$tmp/large.out" -D "$tmp/large.h" -w '%{http_code}' -H 'Content-Type: application/json' \
         --data-binary @"$tmp/large.json" "$https/v1/g-lower")
[ "$code" = 413 ] && grep -qF '"type":"urn:dob-robust:problem:payload-too-large"' "$tmp/large.out" &&
  [ "$(header content-type "$tmp/large.h")" = application/problem+json ] ||
  fail "1 MiB + 1 to /v1/g-lower: $code $(header content-type "$tmp/large.h") $(head -c 300 "$tmp/large.out")"

# --- X-Request-Id: the client's comes back; nginx's own is the one in its log ---
c -o /dev/null -D "$tmp/rid.h" -H 'X-Request-Id: trace-42' "$https/healthz"
[ "$(header x-request-id "$tmp/rid.h")" = trace-42 ] || fail "X-Request-Id trace-42 sent, answered: $(cat "$tmp/rid.h")"
[ "$(grep -ci '^x-request-id:' "$tmp/rid.h")" = 1 ] || fail "not exactly one X-Request-Id: $(cat "$tmp/rid.h")"
c -o /dev/null -D "$tmp/rid.h" -H 'Content-Type: application/json' --data-binary @"$paper" "$https/v1/g-lower"
rid=$(header x-request-id "$tmp/rid.h")
grep -qE '^[0-9a-f]{32}$' <<<"$rid" || fail "no X-Request-Id of nginx's form in the answer: '$rid'"
for _ in $(seq 20); do  # nginx writes the line when it finalises the request
  grep -qF "request_id=$rid " "$tmp/access.log" 2>/dev/null && break
  sleep 0.05
done
grep -qF "\"POST /v1/g-lower HTTP/2.0\" 200" <<<"$(grep -F "request_id=$rid " "$tmp/access.log" 2>/dev/null)" ||
  fail "nginx's access log has no line with request_id=$rid: $(tail -3 "$tmp/access.log" 2>/dev/null)"

# --- /metrics: allowed from 127.0.0.1, refused from 127.0.0.2 (still loopback) ---
out=$(c --fail "$https/metrics")
grep -q '^dob_requests_total{' <<<"$out" || fail "GET /metrics from 127.0.0.1: $(head -c 300 <<<"$out")"
code=$(c --interface 127.0.0.2 -o "$tmp/metrics.out" -w '%{http_code}' "$https/metrics")
[ "$code" = 403 ] && grep -qF '"status":403' "$tmp/metrics.out" ||
  fail "GET /metrics from 127.0.0.2: $code $(head -c 300 "$tmp/metrics.out")"

# --- http:// → https:// ---
out=$(curl -s --max-time 10 --resolve "$name:$plain_port:127.0.0.1" -o /dev/null -w '%{http_code} %{redirect_url}' \
        "http://$name:$plain_port/healthz")
[ "$out" = "301 https://$name/healthz" ] || fail "http:// redirect: $out"

# --- shutdown behind nginx: SIGTERM while a batch runs. During the batch a probe makes nginx open
# a second connection, which stays kept, idle. dob-server closes that one at once, closes its
# listener (/readyz through nginx: nginx's 502, as no new connection is accepted), finishes the
# batch already begun, and exits 0 right after it. ---
# Three slow lines behind a fast one: with --batch-workers 2, about 2 s after the fast line.
{ cat "$tmp/stream.ndjson"; tail -1 "$tmp/stream.ndjson"; tail -1 "$tmp/stream.ndjson"; } >"$tmp/drain.ndjson"
: >"$tmp/drain.out"
c -N -H 'Content-Type: application/x-ndjson' --data-binary @"$tmp/drain.ndjson" "$https/v1/batch" |
  while IFS= read -r line; do printf '%s %s\n' "$EPOCHREALTIME" "$line"; done >"$tmp/drain.out" &
drain_pid=$!
for _ in $(seq 100); do  # the fast line is out: the batch has begun
  [ -s "$tmp/drain.out" ] && break
  sleep 0.02
done
code=$(c -o /dev/null -w '%{http_code}' "$https/readyz")
[ "$code" = 200 ] || fail "GET /readyz during a batch: $code"
kept_before=$(ss -Htn state established "( dport = :$dob_port )" 2>/dev/null | wc -l)
term_at=$EPOCHREALTIME
kill -TERM "$server_pid"
sleep 0.3
kept_after=$(ss -Htn state established "( dport = :$dob_port )" 2>/dev/null | wc -l)
code=$(c -o "$tmp/drain-ready.out" -w '%{http_code}' "$https/readyz")
wait "$drain_pid"
for _ in $(seq 500); do  # up to 10 s
  kill -0 "$server_pid" 2>/dev/null || break
  sleep 0.02
done
exit_at=$EPOCHREALTIME
rc=alive
if ! kill -0 "$server_pid" 2>/dev/null; then
  rc=0
  wait "$server_pid" || rc=$?
  server_pid=""
fi
[ "$code" = 502 ] && grep -qF '"status":502' "$tmp/drain-ready.out" ||
  fail "GET /readyz through nginx 0.3 s after SIGTERM: $code $(head -c 300 "$tmp/drain-ready.out") (nginx's 502 expected: listener closed)"
if command -v ss >/dev/null 2>&1; then
  [ "$kept_before" -ge 2 ] || fail "before SIGTERM nginx had $kept_before connection(s) to dob-server, not the batch's and a kept idle one"
  [ "$kept_after" -le 1 ] ||
    fail "0.3 s after SIGTERM nginx still had $kept_after connections to dob-server (only the batch's expected: idle ones closed at once)"
fi
grep -q '^[0-9.]* {"id":"fast","line":1,"result":{' "$tmp/drain.out" &&
  [ "$(grep -c '^[0-9.]* {"id":"slow","line":[234],"\(result\|error\)":{' "$tmp/drain.out")" = 3 ] &&
  [ "$(wc -l <"$tmp/drain.out")" = 4 ] || fail "the batch begun before SIGTERM: $(cut -c 1-200 "$tmp/drain.out")"
last_at=$(awk 'END { print $1 }' "$tmp/drain.out")
awk -v t="$term_at" -v l="${last_at:-0}" 'BEGIN { exit !(l > t) }' ||
  fail "the batch's last line came before SIGTERM: the batch was not in flight (test timing)"
[ "$rc" = 0 ] || fail "dob-server after SIGTERM: exit status $rc, not 0 (still alive 10 s after the batch?)"
timing=$(awk -v t="$term_at" -v l="${last_at:-$term_at}" -v e="$exit_at" \
           'BEGIN { printf "exit %.2f s after SIGTERM, %.2f s after the batch'"'"'s last line", e - t, e - l }')
# Measured: some 20 ms. The bound is dob-server's lingering close (up to 2 s after its last answer
# on a connection nginx is slow to close) plus slack; the old server waited for nginx's idle kept
# connections instead (keepalive_timeout, 4 s), which kept_after above rules out directly.
awk -v l="${last_at:-$term_at}" -v e="$exit_at" 'BEGIN { exit !(e - l < 3) }' ||
  fail "dob-server took long to exit: $timing (the kept connections should not hold it)"

# --- dob-server gone: nginx's own 502, as problem JSON ---
code=$(c -o "$tmp/gone.out" -D "$tmp/gone.h" -w '%{http_code}' "$https/healthz")
[ "$code" = 502 ] && grep -qF '"status":502' "$tmp/gone.out" &&
  [ "$(header content-type "$tmp/gone.h")" = application/problem+json ] ||
  fail "with dob-server stopped: $code $(head -c 300 "$tmp/gone.out")"

if grep -E '\[(emerg|alert|crit)\]' "$tmp/error.log" >&2; then fail "nginx's error log has errors (above)"; fi
if [ "$failures" -gt 0 ]; then
  echo "reverse_proxy_test: $failures check(s) failed; nginx's error log:" >&2
  tail -20 "$tmp/error.log" >&2
  exit 1
fi
echo "reverse_proxy_test: all checks passed (nginx $(nginx -v 2>&1 | sed 's|.*/||'), TLS port $tls_port, dob-server port $dob_port; shutdown: $timing)"
