#include "voxflow/io/parallel_items.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace voxflow::io {

void forEachItem(std::size_t count, const std::function<void(std::size_t)>& work,
                 const std::function<void(std::size_t)>& progress) {
  if (count == 0) return;
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::vector<std::exception_ptr> failures(count);
  auto worker = [&] {
    for (;;) {
      if (stop.load(std::memory_order_relaxed)) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        work(i);
      } catch (...) {
        failures[i] = std::current_exception();
        stop = true;  // items after i need not be read; those before it are taken already
      }
      done.fetch_add(1);
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(count, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  std::exception_ptr cancelled;
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  } catch (...) {
    // No thread to be had: the items still get read, on the threads there are.
  }
  // The calling thread works too, reporting before each item it takes.
  for (;;) {
    if (stop.load(std::memory_order_relaxed) || next.load() >= count) break;
    try {
      progress(done.load());
    } catch (...) {
      cancelled = std::current_exception();
      stop = true;
      break;
    }
    const std::size_t i = next.fetch_add(1);
    if (i >= count) break;
    try {
      work(i);
    } catch (...) {
      failures[i] = std::current_exception();
      stop = true;
    }
    done.fetch_add(1);
  }
  for (auto& t : pool) t.join();
  if (cancelled) std::rethrow_exception(cancelled);
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
}

}  // namespace voxflow::io
