#pragma once
// The one way lego fans work out over threads: parallel_for(n, threads, job) runs job(i, worker) for
// every index i in [0, n), each worker pulling the next unclaimed index. It is deterministic for any
// thread count as long as job i writes only what belongs to i (its own slot of a result array, the
// worker's own scratch): which worker runs i changes from run to run, what i computes does not.
//
// Exceptions come back to the caller: once a job throws, no index above it is claimed any more, the
// workers finish what they hold, and the exception of the lowest index that threw is rethrown. That
// is the exception a one-thread run throws too (indices are claimed in increasing order, so every
// index below a failed one has been claimed and runs to its end).
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lego {

// Runs job(i, worker) for i in [0, n) on up to `threads` threads, the caller's included (worker 0);
// worker < min(threads, n). Rethrows the lowest-index exception (see the file comment). threads < 1
// counts as 1; when no extra thread can be started, the caller runs every job.
template <class Job>
void parallel_for(int n, int threads, Job&& job) {
  if (n <= 0) return;
  const int workers = std::max(1, std::min(threads, n));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  int error_index = n;
  auto work = [&](int worker) {
    for (;;) {
      if (failed.load(std::memory_order_acquire)) return;
      const int i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= n) return;
      try {
        job(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (i < error_index) {
          error_index = i;
          error = std::current_exception();
        }
        failed.store(true, std::memory_order_release);
      }
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    try {
      pool.reserve(std::size_t(workers - 1));
      for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
    } catch (...) {
      // No thread to be had: the workers that did start (and this one) take every index.
    }
    work(0);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace lego
