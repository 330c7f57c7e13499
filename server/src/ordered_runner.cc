#include "server/ordered_runner.h"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

namespace dob {

OrderedRunStats RunInOrder(std::size_t count, const OrderedRunOptions& options,
                           const std::function<std::string(std::size_t)>& work,
                           const std::function<bool(std::size_t, std::string&&)>& emit) {
  OrderedRunStats stats;
  if (count == 0) return stats;
  const std::size_t workers = static_cast<std::size_t>(std::max(1, options.workers));
  const std::size_t window = std::max<std::size_t>({options.window, workers, 1});

  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::optional<std::string>> slots(window);  // item i lives in slots[i % window]
  std::size_t next_start = 0;  // the next item a worker will take
  std::size_t next_emit = 0;   // the next item to hand to emit
  bool stop = false;

  auto worker = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      changed.wait(lock, [&] { return stop || next_start >= count || next_start < next_emit + window; });
      if (stop || next_start >= count) return;
      const std::size_t i = next_start++;
      lock.unlock();
      std::string result = work(i);
      lock.lock();
      ++stats.computed;
      if (!stop) slots[i % window] = std::move(result);
      changed.notify_all();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(std::min(workers, count));
  for (std::size_t t = 0; t < std::min(workers, count); ++t) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: run on those started (or below, on this one)
    }
  }
  if (threads.empty()) {
    for (std::size_t i = 0; i < count; ++i) {
      std::string result = work(i);
      ++stats.computed;
      ++stats.emitted;
      if (!emit(i, std::move(result))) {
        stats.stopped = true;
        stats.skipped = count - i - 1;
        break;
      }
    }
    return stats;
  }

  {
    std::unique_lock<std::mutex> lock(mutex);
    while (next_emit < count) {
      std::optional<std::string>& slot = slots[next_emit % window];
      changed.wait(lock, [&] { return slot.has_value(); });
      std::string result = std::move(*slot);
      slot.reset();
      const std::size_t i = next_emit++;
      changed.notify_all();  // a window slot is free
      lock.unlock();
      const bool more = emit(i, std::move(result));
      lock.lock();
      ++stats.emitted;
      if (!more) {
        stop = true;
        stats.stopped = true;
        stats.skipped = count - next_start;
        changed.notify_all();
        break;
      }
    }
  }
  for (auto& t : threads) t.join();
  return stats;
}

}  // namespace dob
