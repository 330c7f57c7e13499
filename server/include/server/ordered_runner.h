// An ordered parallel map with bounded look-ahead: the engine under POST /v1/batch, POST /v1/sweep
// and dob-analyze --batch.
//
// RunInOrder(count, options, work, emit) computes work(i) for i = 0 … count−1 on
// `options.workers` threads of its own and hands every result to emit(i, result) on the CALLING
// thread, strictly in index order, each as soon as it and all before it are done. A slow item
// therefore delays the output behind it but not the work: the workers keep going on later items,
// at most `options.window` items ahead of the one being emitted, so at most `window` results
// (running or done) wait besides it at any time (memory is bounded whatever `count` is). emit returning false (the
// client went away, stdout closed) stops the run: no further item is started, the items already
// running finish and are dropped, and RunInOrder returns once every worker has left.
//
// Threads: `workers` std::threads are started per call and joined before it returns (so a
// server bounds its analysis threads by its HTTP threads × workers); if none can be started the
// items run one by one on the calling thread. Never throws itself. work must not throw (it runs
// on a worker thread; an escaping exception would end the process) and must be safe to call
// concurrently; emit is only ever called on the calling thread, never concurrently.
// Cost: the work itself plus one mutex hand-off per item.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace dob {

struct OrderedRunOptions {
  int workers = 2;          // analysis threads, ≥ 1
  std::size_t window = 16;  // items started but not yet emitted, ≥ 1 (raised to `workers` if below)
};

struct OrderedRunStats {
  std::size_t emitted = 0;   // results handed to emit (including the one that returned false)
  std::size_t computed = 0;  // work() calls that finished (≥ emitted; the rest were dropped)
  std::size_t skipped = 0;   // items never started because emit stopped the run
  bool stopped = false;      // emit returned false
};

OrderedRunStats RunInOrder(std::size_t count, const OrderedRunOptions& options,
                           const std::function<std::string(std::size_t)>& work,
                           const std::function<bool(std::size_t, std::string&&)>& emit);

}  // namespace dob
