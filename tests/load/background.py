#!/usr/bin/env python3
# background.py: background clients beside the load of run_load.sh (IDLE_CONNECTIONS, SLOWLORIS,
# HEALTH_PROBE), against dob-server on 127.0.0.1 only. Python 3 standard library only (Debian's
# python3); one thread, one epoll loop, so it costs the client CPU little beside wrk.
#
#   --idle N       keeps N connections open that never send a byte. When the server closes one (its
#                  idle timeout, --idle-timeout-ms, 5 s), it is reopened at once; counted as
#                  idle_reopened, with how long each had lived (idle_life_ms_*: the timeout as the
#                  server applied it). Bytes received on one (a 503 for --max-connections, say) are
#                  counted as idle_unexpected.
#   --slowloris M  keeps M connections sending a request header that never ends, one byte per
#                  second ("POST /v1/g-lower HTTP/1.1\r\nHost: …\r\nX-Slow: aaaa…"). The server
#                  answers 408 at its header timeout (--header-timeout-ms, 10 s from the first
#                  byte) and closes; the connection is then reopened. Counted: slow_408 (with the
#                  time from the first byte to the answer, slow_408_after_ms_*), slow_other (any
#                  other answer), slow_silent_close (closed without an answer), slow_reset.
#   --probe        sends GET /healthz every --probe-interval-ms (10) on one kept connection and
#                  times each, request written → whole answer read (time.perf_counter_ns). A probe
#                  is sent at the next free slot of that grid (never two at once); a non-200 answer,
#                  an answer missing after --probe-timeout-ms (2000) or the connection closing
#                  under a probe count as probe_errors (the first one is printed). When the server
#                  ends the connection (Connection: close, its --keep-alive-requests allowance) the
#                  probe reconnects before the next slot, untimed: probe_reconnects.
#
# The measured window starts at SIGUSR1 (run_load.sh sends it just before the measured wrk
# starts: every counter and latency is reset then) or at start when no SIGUSR1 comes, and ends at
# SIGTERM or SIGINT (or --max-seconds, a hard bound: then timed_out=1). Then it prints one line,
#   background.py: window_ms=… idle=… idle_reopened=… … probe_p99_us=… cpu_ms=…
# and "background.py: first error: …" when there was one, and exits 0 (1 when set-up failed).
# With --ready-file F it writes F once every connection has been opened the first time. Times
# include this process's own wait for the client CPU, which it shares with wrk, and its handling
# of the other connections: the idle connections are opened together, so the server closes them
# together every idle timeout (a burst of N closes and N accepts, a harsher case than scattered
# clients), and a slowloris answer read during such a burst is timed late by it (tens of ms at
# 200 idle connections). run_load.sh therefore runs the probe in a process of its own.
import argparse
import errno
import heapq
import os
import resource
import selectors
import signal
import socket
import sys
import time


def now_ns():
    return time.perf_counter_ns()


def percentile(sorted_values, p):
    """Nearest-rank percentile of a sorted list (p in 0..100); -1 when empty."""
    if not sorted_values:
        return -1
    rank = max(1, -(-len(sorted_values) * p // 100))
    return sorted_values[min(len(sorted_values), int(rank)) - 1]


class Stats:
    def __init__(self):
        self.reset()

    def reset(self):
        self.window_start = now_ns()
        self.idle_reopened = 0
        self.idle_life_ms = []
        self.idle_unexpected = 0
        self.connect_errors = 0
        self.slow_408 = 0
        self.slow_408_after_ms = []
        self.slow_other = 0
        self.slow_silent_close = 0
        self.slow_reset = 0
        self.slow_bytes = 0
        self.probe_latency_us = []
        self.probe_errors = 0
        self.probe_reconnects = 0
        self.first_error = ""
        self.cpu_start = self.cpu_seconds()

    @staticmethod
    def cpu_seconds():
        r = resource.getrusage(resource.RUSAGE_SELF)
        return r.ru_utime + r.ru_stime

    def error(self, text):
        if not self.first_error:
            self.first_error = text


class Loop:
    """The selector and a timer heap; timers are invalidated by a per-object generation."""

    def __init__(self):
        self.sel = selectors.DefaultSelector()
        self.timers = []
        self.seq = 0

    def at(self, when_ns, obj, what):
        self.seq += 1
        obj.timer_gen += 1
        heapq.heappush(self.timers, (when_ns, self.seq, obj, obj.timer_gen, what))

    def run_due(self):
        t = now_ns()
        while self.timers and self.timers[0][0] <= t:
            _, _, obj, gen, what = heapq.heappop(self.timers)
            if gen == obj.timer_gen:
                obj.on_timer(what)
        return (self.timers[0][0] - now_ns()) / 1e9 if self.timers else None


class Client:
    """One connection slot: opens (non-blocking), is told when connected, readable or timed."""

    kind = "client"

    def __init__(self, app):
        self.app = app
        self.sock = None
        self.timer_gen = 0
        self.opened_once = False
        self.backoff_s = 0.0

    def open(self):
        if self.app.stopping:
            return
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        s.setblocking(False)
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        rc = s.connect_ex((self.app.host, self.app.port))
        if rc not in (0, errno.EINPROGRESS):
            s.close()
            return self.connect_failed(os.strerror(rc))
        self.sock = s
        self.app.loop.sel.register(s, selectors.EVENT_WRITE, (self, "connect"))

    def connect_failed(self, why):
        self.app.stats.connect_errors += 1
        self.app.stats.error(f"{self.kind}: connect failed: {why}")
        self.backoff_s = min(1.0, max(0.1, self.backoff_s * 2))
        self.app.loop.at(now_ns() + int(self.backoff_s * 1e9), self, "reopen")

    def close(self):
        if self.sock is not None:
            try:
                self.app.loop.sel.unregister(self.sock)
            except (KeyError, ValueError):
                pass
            self.sock.close()
            self.sock = None
        self.timer_gen += 1  # drops this connection's pending timers

    def reopen(self, delay_s=0.0):
        self.close()
        if delay_s > 0:
            self.app.loop.at(now_ns() + int(delay_s * 1e9), self, "reopen")
        else:
            self.open()

    def on_event(self, what):
        if what == "connect":
            err = self.sock.getsockopt(socket.SOL_SOCKET, socket.SO_ERROR)
            if err:
                self.close()
                return self.connect_failed(os.strerror(err))
            self.backoff_s = 0.0
            self.app.loop.sel.modify(self.sock, selectors.EVENT_READ, (self, "read"))
            first = not self.opened_once
            self.opened_once = True
            self.on_connected()
            if first:
                self.app.opened_one()
        else:
            try:
                data = self.sock.recv(65536)
            except (ConnectionResetError, ConnectionAbortedError) as e:
                return self.on_eof(reset=True, why=str(e))
            except BlockingIOError:
                return
            if data:
                self.on_data(data)
            else:
                self.on_eof(reset=False, why="end of stream")

    def on_timer(self, what):
        if what == "reopen":
            self.open()


class Idle(Client):
    kind = "idle"

    def on_connected(self):
        self.opened_at = now_ns()
        self.got_data = False

    def on_data(self, data):
        if not self.got_data:
            self.got_data = True
            self.app.stats.idle_unexpected += 1
            self.app.stats.error("idle connection received: " + data[:200].decode("latin-1").replace("\r\n", " | "))

    def on_eof(self, reset, why):
        life_ms = (now_ns() - self.opened_at) / 1e6
        st = self.app.stats
        st.idle_reopened += 1
        st.idle_life_ms.append(life_ms)
        if reset:
            st.error(f"idle connection reset after {life_ms:.0f} ms: {why}")
        self.reopen(0.5 if life_ms < 500 else 0.0)  # no hot loop if the server refuses at once


class Slowloris(Client):
    kind = "slowloris"

    def __init__(self, app):
        super().__init__(app)
        host = f"{app.host}:{app.port}".encode()
        self.payload = b"POST /v1/g-lower HTTP/1.1\r\nHost: " + host + b"\r\nX-Slow: "

    def on_connected(self):
        self.sent = 0
        self.first_byte_at = None
        self.answer = b""
        self.answer_at = None
        self.drip_start = now_ns()
        self.drip()

    def drip(self):
        byte = self.payload[self.sent:self.sent + 1] if self.sent < len(self.payload) else b"a"
        try:
            n = self.sock.send(byte)
        except (BrokenPipeError, ConnectionResetError) as e:
            return self.on_eof(reset=True, why=str(e))
        except BlockingIOError:
            n = 0
        if n:
            if self.first_byte_at is None:
                self.first_byte_at = now_ns()
            self.sent += 1
            self.app.stats.slow_bytes += 1
        self.app.loop.at(self.drip_start + (self.sent + (0 if n else 1)) * 1_000_000_000, self, "drip")

    def on_timer(self, what):
        if what == "drip":
            self.drip()
        elif what == "linger":  # an answer came but the server never closed: give up on it
            self.finish()
        else:
            super().on_timer(what)

    def on_data(self, data):
        if self.answer_at is None:
            self.answer_at = now_ns()
            self.app.loop.at(self.answer_at + 5_000_000_000, self, "linger")  # stops the drip too
        if len(self.answer) < 4096:
            self.answer += data

    def on_eof(self, reset, why):
        st = self.app.stats
        if self.answer:
            self.finish()
            return
        if reset:
            st.slow_reset += 1
            st.error(f"slowloris connection reset after {self.sent} bytes without an answer: {why}")
        else:
            st.slow_silent_close += 1
            st.error(f"slowloris connection closed after {self.sent} bytes without an answer")
        self.reopen(0.5)

    def finish(self):
        st = self.app.stats
        status_line = self.answer.split(b"\r\n", 1)[0].decode("latin-1")
        if status_line.startswith("HTTP/1.1 408 "):
            st.slow_408 += 1
            if self.first_byte_at is not None:
                st.slow_408_after_ms.append((self.answer_at - self.first_byte_at) / 1e6)
        else:
            st.slow_other += 1
            st.error("slowloris connection answered: " + self.answer[:300].decode("latin-1").replace("\r\n", " | "))
        self.reopen()


class Probe(Client):
    kind = "probe"

    def __init__(self, app, interval_ms, timeout_ms):
        super().__init__(app)
        self.interval_ns = interval_ms * 1_000_000
        self.timeout_ns = timeout_ms * 1_000_000
        self.request = f"GET /healthz HTTP/1.1\r\nHost: {app.host}:{app.port}\r\n\r\n".encode()
        self.grid_start = now_ns()
        self.sent_at = None
        self.buf = b""
        self.connected = False

    def next_slot(self):
        k = (now_ns() - self.grid_start) // self.interval_ns + 1
        return self.grid_start + k * self.interval_ns

    def on_connected(self):
        self.connected = True
        self.sent_at = None
        self.buf = b""
        self.app.loop.at(self.next_slot(), self, "send")

    def on_timer(self, what):
        if what == "send":
            self.send()
        elif what == "timeout":
            self.fail(f"no answer to GET /healthz within {self.timeout_ns // 1_000_000} ms")
        else:
            super().on_timer(what)

    def send(self):
        self.buf = b""
        self.sent_at = now_ns()
        try:
            n = self.sock.send(self.request)
        except (BrokenPipeError, ConnectionResetError, BlockingIOError) as e:
            return self.fail(f"writing GET /healthz: {e}")
        if n != len(self.request):
            return self.fail(f"GET /healthz written in part ({n} of {len(self.request)} bytes)")
        self.app.loop.at(self.sent_at + self.timeout_ns, self, "timeout")

    def on_data(self, data):
        if self.sent_at is None:
            return self.fail("bytes without a probe outstanding: " + data[:200].decode("latin-1"))
        self.buf += data
        head_end = self.buf.find(b"\r\n\r\n")
        if head_end < 0:
            return
        lines = self.buf[:head_end].decode("latin-1").split("\r\n")
        length, close = 0, False
        for line in lines[1:]:
            name, _, value = line.partition(":")
            name, value = name.strip().lower(), value.strip()
            if name == "content-length":
                length = int(value)
            elif name == "connection" and "close" in value.lower():
                close = True
        if len(self.buf) < head_end + 4 + length:
            return
        latency_us = (now_ns() - self.sent_at) / 1e3
        self.sent_at = None
        st = self.app.stats
        if not lines[0].startswith("HTTP/1.1 200 "):
            st.probe_errors += 1
            st.error("GET /healthz answered: " + self.buf[:300].decode("latin-1").replace("\r\n", " | "))
        else:
            st.probe_latency_us.append(latency_us)
        if len(self.buf) > head_end + 4 + length:
            return self.fail("bytes after the answer to GET /healthz")
        if close:
            st.probe_reconnects += 1
            self.connected = False
            return self.reopen()
        self.app.loop.at(self.next_slot(), self, "send")

    def on_eof(self, reset, why):
        if self.sent_at is not None:
            return self.fail(f"connection closed under GET /healthz: {why}")
        self.app.stats.probe_reconnects += 1  # closed between probes (not expected at 10 ms)
        self.connected = False
        self.reopen()

    def fail(self, why):
        st = self.app.stats
        st.probe_errors += 1
        st.error(why)
        self.connected = False
        self.sent_at = None
        self.reopen()


class App:
    def __init__(self, args):
        self.host, self.port = args.host, args.port
        self.stopping = False
        self.loop = Loop()
        self.stats = Stats()
        self.ready_file = args.ready_file
        self.clients = [Idle(self) for _ in range(args.idle)]
        self.clients += [Slowloris(self) for _ in range(args.slowloris)]
        if args.probe:
            self.clients.append(Probe(self, args.probe_interval_ms, args.probe_timeout_ms))
        self.to_open = len(self.clients)
        self.deadline = now_ns() + int(args.max_seconds * 1e9)
        self.timed_out = False

    def opened_one(self):
        self.to_open -= 1
        if self.to_open == 0 and self.ready_file:
            with open(self.ready_file, "w") as f:
                f.write("ready\n")

    def run(self):
        wake_r, wake_w = socket.socketpair()
        wake_r.setblocking(False)
        wake_w.setblocking(False)
        signal.set_wakeup_fd(wake_w.fileno(), warn_on_full_buffer=False)
        pending = []
        for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGUSR1):
            signal.signal(sig, lambda s, f: pending.append(s))
        self.loop.sel.register(wake_r, selectors.EVENT_READ, (None, "wake"))
        for c in self.clients:
            c.open()
        while True:
            timeout = self.loop.run_due()
            left = (self.deadline - now_ns()) / 1e9
            if left <= 0:
                self.timed_out = True
                break
            timeout = left if timeout is None else max(0.0, min(timeout, left))
            for key, _ in self.loop.sel.select(timeout):
                obj, what = key.data
                if obj is None:
                    try:
                        wake_r.recv(4096)
                    except BlockingIOError:
                        pass
                    continue
                if obj.sock is key.fileobj:  # not closed by an earlier event of this round
                    obj.on_event(what)
            while pending:
                sig = pending.pop(0)
                if sig == signal.SIGUSR1:
                    self.stats.reset()
                else:
                    self.stopping = True
            if self.stopping:
                break
        self.report()
        for c in self.clients:
            c.close()

    def report(self):
        st = self.stats
        window_ms = (now_ns() - st.window_start) / 1e6
        open_now = sum(1 for c in self.clients if c.sock is not None)
        life = sorted(st.idle_life_ms)
        after = sorted(st.slow_408_after_ms)
        lat = sorted(st.probe_latency_us)
        probes = [c for c in self.clients if isinstance(c, Probe)]
        fields = [
            ("window_ms", f"{window_ms:.0f}"),
            ("open", open_now),
            ("connect_errors", st.connect_errors),
            ("idle", sum(1 for c in self.clients if isinstance(c, Idle))),
            ("idle_reopened", st.idle_reopened),
            ("idle_life_ms_min", f"{life[0]:.0f}" if life else -1),
            ("idle_life_ms_p50", f"{percentile(life, 50):.0f}" if life else -1),
            ("idle_life_ms_max", f"{life[-1]:.0f}" if life else -1),
            ("idle_unexpected", st.idle_unexpected),
            ("slowloris", sum(1 for c in self.clients if isinstance(c, Slowloris))),
            ("slow_408", st.slow_408),
            ("slow_408_after_ms_min", f"{after[0]:.0f}" if after else -1),
            ("slow_408_after_ms_max", f"{after[-1]:.0f}" if after else -1),
            ("slow_other", st.slow_other),
            ("slow_silent_close", st.slow_silent_close),
            ("slow_reset", st.slow_reset),
            ("slow_bytes", st.slow_bytes),
            ("probe", len(probes)),
            ("probe_n", len(lat)),
            ("probe_p50_us", f"{percentile(lat, 50):.0f}"),
            ("probe_p90_us", f"{percentile(lat, 90):.0f}"),
            ("probe_p99_us", f"{percentile(lat, 99):.0f}"),
            ("probe_max_us", f"{lat[-1]:.0f}" if lat else -1),
            ("probe_errors", st.probe_errors),
            ("probe_reconnects", st.probe_reconnects),
            ("cpu_ms", f"{(Stats.cpu_seconds() - st.cpu_start) * 1e3:.0f}"),
            ("timed_out", int(self.timed_out)),
        ]
        print("background.py: " + " ".join(f"{k}={v}" for k, v in fields), flush=True)
        if st.first_error:
            print("background.py: first error: " + st.first_error.replace("\n", " "), flush=True)


def main():
    p = argparse.ArgumentParser(description="idle, slowloris and /healthz-probe clients beside a load test")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, required=True)
    p.add_argument("--idle", type=int, default=0)
    p.add_argument("--slowloris", type=int, default=0)
    p.add_argument("--probe", action="store_true")
    p.add_argument("--probe-interval-ms", type=int, default=10)
    p.add_argument("--probe-timeout-ms", type=int, default=2000)
    p.add_argument("--max-seconds", type=float, default=3700)
    p.add_argument("--ready-file")
    args = p.parse_args()
    if args.host != "127.0.0.1":
        sys.exit("background.py: only 127.0.0.1 is targeted")
    if not (0 <= args.idle <= 10000 and 0 <= args.slowloris <= 1000 and 1 <= args.probe_interval_ms <= 10000):
        sys.exit("background.py: --idle 0..10000, --slowloris 0..1000, --probe-interval-ms 1..10000")
    if not (0 < args.max_seconds <= 7200):
        sys.exit("background.py: --max-seconds must be in (0, 7200]")
    App(args).run()


if __name__ == "__main__":
    main()
