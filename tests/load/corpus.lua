-- corpus.lua: wrk script for the dob-server load test (tests/load/run_load.sh).
--
-- Sends the lines of an NDJSON corpus (from dob-make-corpus) as POST /v1/g-lower bodies,
-- cycling through them; each wrk thread starts at a different offset. Counts every response
-- that is not HTTP 200 and, in done(), prints one machine-readable summary line:
--   corpus.lua: requests=N non200=N connect=N read=N write=N timeout=N p50_us=.. p90_us=.. p99_us=.. max_us=..
--               raw_p50_us=.. raw_p90_us=.. raw_p99_us=.. raw_max_us=.. raw_n=..
-- followed by the first non-200 status/body seen, if any.
--
-- Two latency figures, because wrk's own are not per-request times: at the end of a run wrk
-- "corrects" its histogram for coordinated omission (stats_correct in wrk.c): every response
-- that took L > e, with e the mean interval between one connection's requests, adds samples
-- at L − e, L − 2e, …, as if requests had kept arriving at the mean rate while it waited. That
-- is the latency an open-loop client at the same rate would have seen, and a strict figure:
-- on a virtual machine whose CPU is taken away for tens of milliseconds a few times a second, a
-- handful of stalls then fill the top few percent. p50_us … max_us are those (wrk's).
-- raw_* are the measured times of the responses themselves (request written → response
-- complete, CLOCK_MONOTONIC through LuaJIT's FFI), kept when each wrk thread drives exactly one
-- connection (pass "raw" as the second argument with -t equal to -c; request() and response()
-- then alternate on a thread and pair up). 10 µs buckets.
--
-- Usage: wrk ... -s corpus.lua http://127.0.0.1:PORT/v1/g-lower -- CORPUS.ndjson [raw]

local threads = {}
local thread_count = 0

-- Main state: runs once per thread before the run; gives each thread its number.
function setup(thread)
  thread_count = thread_count + 1
  thread:set("thread_id", thread_count)
  table.insert(threads, thread)
end

-- Thread state from here on.
local requests = {}
local next_index = 1
non200 = 0           -- globals: read back by done() through thread:get
first_bad = ""
raw = {}             -- 10 µs bucket → count (raw mode only)
raw_count = 0

local ffi = require("ffi")
ffi.cdef[[
typedef struct { long tv_sec; long tv_nsec; } dob_load_timespec;
int clock_gettime(int clock_id, dob_load_timespec* tp);
]]
local now_spec = ffi.new("dob_load_timespec")
local CLOCK_MONOTONIC = 1
local function now_us()
  ffi.C.clock_gettime(CLOCK_MONOTONIC, now_spec)
  return tonumber(now_spec.tv_sec) * 1000000 + tonumber(now_spec.tv_nsec) / 1000
end
local raw_mode = false
local sent_at = nil

function init(args)
  local path = args[1]
  if path == nil then error("corpus.lua: pass the corpus file after --") end
  local file = io.open(path, "r")
  if file == nil then error("corpus.lua: cannot read " .. path) end
  for line in file:lines() do
    if #line > 0 then
      local headers = { ["Content-Type"] = "application/json" }
      requests[#requests + 1] = wrk.format("POST", "/v1/g-lower", headers, line)
    end
  end
  file:close()
  if #requests == 0 then error("corpus.lua: " .. path .. " has no requests") end
  raw_mode = args[2] == "raw"
  local id = thread_id or 1
  next_index = ((id - 1) * 97) % #requests + 1  -- threads do not move in lockstep
end

function request()
  local r = requests[next_index]
  next_index = next_index % #requests + 1
  if raw_mode then sent_at = now_us() end
  return r
end

function response(status, headers, body)
  if raw_mode and sent_at ~= nil then
    local bucket = math.floor((now_us() - sent_at) / 10)
    raw[bucket] = (raw[bucket] or 0) + 1
    raw_count = raw_count + 1
    sent_at = nil
  end
  if status ~= 200 then
    non200 = non200 + 1
    if first_bad == "" then first_bad = tostring(status) .. " " .. string.sub(body or "", 1, 300) end
  end
end

-- The p-th percentile (0..100) of a bucket → count table holding n samples, in µs (bucket top).
local function raw_percentile(buckets, keys, n, p)
  if n == 0 then return -1 end
  local rank, seen = math.max(1, math.ceil(n * p / 100)), 0
  for _, k in ipairs(keys) do
    seen = seen + buckets[k]
    if seen >= rank then return (k + 1) * 10 end
  end
  return (keys[#keys] + 1) * 10
end

function done(summary, latency, requests_stats)
  local bad, sample = 0, ""
  local buckets, n = {}, 0
  for _, thread in ipairs(threads) do
    bad = bad + (thread:get("non200") or 0)
    local fb = thread:get("first_bad") or ""
    if sample == "" then sample = fb end
    for k, c in pairs(thread:get("raw") or {}) do buckets[k] = (buckets[k] or 0) + c end
    n = n + (thread:get("raw_count") or 0)
  end
  local keys = {}
  for k in pairs(buckets) do keys[#keys + 1] = k end
  table.sort(keys)
  local e = summary.errors
  io.write(string.format(
    "corpus.lua: requests=%d non200=%d connect=%d read=%d write=%d timeout=%d " ..
    "p50_us=%d p90_us=%d p99_us=%d max_us=%d duration_us=%d " ..
    "raw_p50_us=%d raw_p90_us=%d raw_p99_us=%d raw_max_us=%d raw_n=%d\n",
    summary.requests, bad, e.connect, e.read, e.write, e.timeout,
    latency:percentile(50.0), latency:percentile(90.0), latency:percentile(99.0), latency.max,
    summary.duration,
    raw_percentile(buckets, keys, n, 50), raw_percentile(buckets, keys, n, 90),
    raw_percentile(buckets, keys, n, 99), raw_percentile(buckets, keys, n, 100), n))
  if sample ~= "" then io.write("corpus.lua: first non-200 response: " .. sample .. "\n") end
end
