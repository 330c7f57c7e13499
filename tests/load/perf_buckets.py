#!/usr/bin/env python3
# perf_buckets.py: classifies the samples of `perf script -F comm,tid,period,ip,sym,dso` (with
# call chains) for profile_server.sh into exactly one bucket each, and prints µs per request:
#   handler     the stack holds dob::HandleGLower (also HandleGLowerRequest, which it calls):
#               decode + analyze + encode, and whatever kernel time happens under it;
#   kernel      otherwise, the sample's top frame is in the kernel (syscalls, softirqs,
#               scheduling, the network stack);
#   HTTP layer  otherwise (user space): Beast/Asio, the connection code, the door and parser, the
#               worker pool's hand-off, and the allocations and copies done for them.
# µs per request = the samples' periods (cpu-clock: ns of CPU each) / 1000 / requests.
# A stack is "complete" when its bottom frame is a thread's root (_start, __libc_start_*,
# start_thread, clone, clone3): a truncated stack (dwarf: deeper than the copied stack; frame
# pointers: a library built without them) may hide a HandleGLower beneath it, so the HTTP-layer
# and kernel figures are also given for complete stacks only, and the handler's share among the
# complete ones; incomplete HTTP-layer stacks topped by GMP or MPFR (which only the handler
# calls; unwinding often stops in GMP's assembly routines) are counted apart. Also printed: the
# top symbols (self time) of the HTTP-layer and kernel buckets, the dob:: functions of the
# HTTP-layer bucket inclusive, the kernel bucket by the user-space function that entered it, and
# (--main-tid) the main thread's figures apart from the other threads'. On a paravirtualised VM
# most kernel samples land on the interrupt-enable function (pvm_irq_enable: the timer's
# interrupt waits for it), so the kernel's callers say more than its symbols. For the same reason
# a timer interrupt that comes while a system call runs is often taken only on the way back to
# user space, and the sample lands on the instruction right after the `syscall` in libc's wrapper
# (__libc_recv, pthread_cond_signal's futex, ...): such a sample is the kernel's, and is counted
# there (the script reads the two bytes before the sample's address in the library's file: 0f 05
# is `syscall`), with the HTTP layer's figure before that correction printed too. Python 3
# standard library only.
#
# Usage: perf script ... | perf_buckets.py --requests N [--top 15] [--cpu-us-per-request X] [--main-tid T]
import argparse
import collections
import re
import struct
import sys

ROOTS = ("_start", "__libc_start_main", "__libc_start_main_impl", "__libc_start_call_main", "start_thread",
         "clone", "clone3", "__clone", "__clone3", "__GI___clone", "__GI___clone3")
HANDLER = "dob::HandleGLower"
KERNEL_DSOS = ("[kernel.kallsyms]", "[kernel.vmlinux]")
HEADER = re.compile(r"^(?P<comm>\S.*?)\s+(?P<tid>\d+)\s+(?P<period>\d+)\s*$")
FRAME = re.compile(r"^\s+(?P<ip>[0-9a-f]+)\s+(?P<sym>.*?)\s+\((?P<dso>[^()]*)\)\s*$")


def short(sym, width=110):
    """A symbol without its argument list's bulk, to fit a line."""
    if len(sym) <= width:
        return sym
    return sym[:width - 3] + "..."


def is_kernel(frame):
    ip, sym, dso = frame
    return dso in KERNEL_DSOS or dso.startswith("[kernel") or int(ip, 16) >= 0xFFFF800000000000


def samples(stream):
    header, frames = None, []
    for line in stream:
        line = line.rstrip("\n")
        if not line.strip():
            if header is not None:
                yield header, frames
            header, frames = None, []
            continue
        m = HEADER.match(line)
        if m and not line[0].isspace():
            if header is not None:
                yield header, frames
            header, frames = (m["comm"], int(m["tid"]), int(m["period"])), []
            continue
        f = FRAME.match(line)
        if f and header is not None:
            frames.append((f["ip"], f["sym"], f["dso"]))
    if header is not None:
        yield header, frames


class SyscallReturns:
    """Whether a user-space address (as perf script prints it for a shared object or PIE: the ELF
    virtual address) directly follows a `syscall` instruction (0f 05) in its file."""

    def __init__(self):
        self.files = {}  # path → (bytes, [(vaddr, offset, filesz)]) or None

    def _load(self, path):
        if path not in self.files:
            try:
                with open(path, "rb") as f:
                    data = f.read()
                if data[:4] != b"\x7fELF" or data[4] != 2:  # ELF64 only
                    raise ValueError
                phoff, = struct.unpack_from("<Q", data, 0x20)
                phentsize, phnum = struct.unpack_from("<HH", data, 0x36)
                loads = []
                for i in range(phnum):
                    p_type, _, p_offset, p_vaddr, _, p_filesz = struct.unpack_from("<IIQQQQ", data, phoff + i * phentsize)
                    if p_type == 1:  # PT_LOAD
                        loads.append((p_vaddr, p_offset, p_filesz))
                self.files[path] = (data, loads)
            except (OSError, ValueError, struct.error):
                self.files[path] = None
        return self.files[path]

    def after_syscall(self, ip, dso):
        if not dso.startswith("/"):
            return False
        loaded = self._load(dso)
        if loaded is None:
            return False
        data, loads = loaded
        address = int(ip, 16)
        for vaddr, offset, size in loads:
            if vaddr + 2 <= address < vaddr + size:
                at = offset + address - vaddr
                return data[at - 2:at] == b"\x0f\x05"
        return False


def root_of(frames):
    return frames[-1][1].split("+")[0] if frames else ""


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--requests", type=int, required=True, help="requests answered during the recording")
    p.add_argument("--top", type=int, default=15)
    p.add_argument("--cpu-us-per-request", type=float, help="the server's CPU per request over the recording (/proc)")
    p.add_argument("--main-tid", type=int, help="the server's main thread (its first I/O thread)")
    args = p.parse_args()
    if args.requests <= 0:
        sys.exit("perf_buckets.py: --requests must be positive")

    total = collections.Counter()           # bucket → ns
    complete_ns = collections.Counter()     # bucket → ns, complete stacks only
    count = collections.Counter()           # bucket → samples
    self_sym = {"HTTP layer": collections.Counter(), "kernel": collections.Counter()}
    self_incomplete = {"HTTP layer": collections.Counter(), "kernel": collections.Counter()}
    by_role = collections.Counter()         # (role, bucket) → ns
    inclusive = collections.Counter()       # dob:: functions in the HTTP layer's stacks, once per sample
    numeric_incomplete = 0                  # HTTP-layer ns: incomplete stacks topped by GMP/MPFR
    kernel_entry = collections.Counter()    # the first user frame under a kernel top (the syscall's caller)
    by_comm = collections.Counter()
    roots = collections.Counter()
    syscall_returns = SyscallReturns()
    at_syscall_return = 0                   # ns: user-space samples right after a `syscall`, counted as kernel
    n = complete = empty = 0
    for (comm, tid, period), frames in samples(sys.stdin):
        n += 1
        by_comm[comm] += period
        role = "main (I/O) thread" if tid == args.main_tid else "other threads"
        if not frames:
            empty += 1
            bucket = "HTTP layer"
            total[bucket] += period
            count[bucket] += 1
            by_role[role, bucket] += period
            continue
        root = root_of(frames)
        is_complete = root in ROOTS
        roots[root if is_complete else "(incomplete) " + short(root, 60)] += 1
        complete += is_complete
        if any(HANDLER in sym for _, sym, _ in frames):
            bucket = "handler"
        elif is_kernel(frames[0]) or syscall_returns.after_syscall(frames[0][0], frames[0][2]):
            bucket = "kernel"
            if not is_kernel(frames[0]):
                at_syscall_return += period
            user = next((f for f in frames if not is_kernel(f)), None)
            kernel_entry[short(user[1], 70) + "  (" + user[2].rsplit("/", 1)[-1] + ")" if user else "(no user frame)"] += period
        else:
            bucket = "HTTP layer"
        total[bucket] += period
        count[bucket] += 1
        by_role[role, bucket] += period
        if is_complete:
            complete_ns[bucket] += period
        if bucket in self_sym:
            ip, sym, dso = frames[0]
            key = short(sym) + "  (" + dso.rsplit("/", 1)[-1] + ")"
            self_sym[bucket][key] += period
            if not is_complete:
                self_incomplete[bucket][key] += period
                if bucket == "HTTP layer" and ("libgmp" in dso or "libmpfr" in dso):
                    numeric_incomplete += period
        if bucket == "HTTP layer":
            seen = set()
            for _, fsym, fdso in frames:
                if fsym.startswith("dob::") and fsym not in seen and not fsym.startswith("dob::HttpServer::Serve"):
                    seen.add(fsym)
                    inclusive[short(fsym)] += period

    if n == 0:
        sys.exit("perf_buckets.py: no samples")
    req = args.requests
    all_ns = sum(total.values())
    us = lambda ns: ns / 1e3 / req
    print(f"samples        {n} ({all_ns / 1e9:.2f} s of CPU); {complete} ({complete * 100 / n:.1f}%) with a complete "
          f"stack (bottom frame a thread root), {empty} with none")
    print(f"requests       {req} answered during the recording")
    if args.cpu_us_per_request:
        print(f"coverage       samples {us(all_ns):.1f} us per request against {args.cpu_us_per_request:.1f} us of the "
              f"server's CPU per request over the recording (/proc)")
    print()
    print(f"{'bucket':12s} {'us/request':>11s} {'share':>7s} {'samples':>8s}   {'complete stacks only: us/request':s}")
    for bucket in ("handler", "HTTP layer", "kernel"):
        print(f"{bucket:12s} {us(total[bucket]):11.1f} {total[bucket] * 100 / all_ns:6.1f}% {count[bucket]:8d}   "
              f"{us(complete_ns[bucket]):.1f}")
    print(f"{'all':12s} {us(all_ns):11.1f} {100.0:6.1f}% {n:8d}   {us(sum(complete_ns.values())):.1f}")
    c_all = sum(complete_ns.values())
    if c_all:
        print(f"(among complete stacks: handler {complete_ns['handler'] * 100 / c_all:.1f}%, HTTP layer "
              f"{complete_ns['HTTP layer'] * 100 / c_all:.1f}%, kernel {complete_ns['kernel'] * 100 / c_all:.1f}%; "
              f"an incomplete stack may hide a HandleGLower, so the HTTP layer's figure over all samples is an upper bound)")
    if numeric_incomplete:
        print(f"(of the HTTP layer's {us(total['HTTP layer']):.1f} us, {us(numeric_incomplete):.1f} are incomplete stacks topped by "
              f"GMP or MPFR, which the HTTP layer never calls — almost surely the handler's: without them "
              f"{us(total['HTTP layer'] - numeric_incomplete):.1f} us)")
    if at_syscall_return:
        print(f"(the kernel's {us(total['kernel']):.1f} us include {us(at_syscall_return):.1f} us of samples on the instruction "
              f"after a `syscall` in user space — a system call's time, taken at its return; counted as user space, the "
              f"HTTP layer would be {us(total['HTTP layer'] + at_syscall_return):.1f} us, "
              f"{us(total['HTTP layer'] + at_syscall_return - numeric_incomplete):.1f} without the GMP-topped stacks)")
    for bucket in ("HTTP layer", "kernel"):
        print()
        print(f"top {args.top} symbols of the {bucket} bucket (self time: us per request, share of the bucket, "
              f"share of the symbol's samples whose stack was incomplete):")
        for sym, ns in self_sym[bucket].most_common(args.top):
            print(f"  {us(ns):7.2f}  {ns * 100 / max(1, total[bucket]):5.1f}%  "
                  f"{self_incomplete[bucket][sym] * 100 / ns:4.0f}% inc.  {sym}")
    print()
    print(f"top {args.top} dob:: functions in the HTTP layer bucket, inclusive (us per request, share of the bucket):")
    for sym, ns in inclusive.most_common(args.top):
        print(f"  {us(ns):7.2f}  {ns * 100 / max(1, total['HTTP layer']):5.1f}%  {sym}")
    print()
    print("kernel bucket by its caller (the first user-space frame under the kernel's, e.g. the syscall wrapper):")
    for sym, ns in kernel_entry.most_common(10):
        print(f"  {us(ns):7.2f}  {ns * 100 / max(1, total['kernel']):5.1f}%  {sym}")
    print()
    print("CPU by thread name (us per request):", ", ".join(f"{c} {us(ns):.1f}" for c, ns in by_comm.most_common()))
    if args.main_tid:
        for role in ("main (I/O) thread", "other threads"):
            print(f"{role + ':':19s}" + ", ".join(f"{b} {us(by_role[role, b]):.1f}" for b in ("handler", "HTTP layer", "kernel"))
                  + " us per request")
    print("bottom frames (samples):", ", ".join(f"{r} {k}" for r, k in roots.most_common(8)))


if __name__ == "__main__":
    main()
