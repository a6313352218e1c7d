#pragma once
// One parallel loop for the host code (issue 21; issue 23's "one parallel-for"): the worker
// count comes from what the process may run on — its CPU affinity (sched_getaffinity, as
// taskset, Slurm and cgroup cpusets set it) and a cgroup v2 CPU quota (cpu.max) — never
// from std::thread::hardware_concurrency(), which counts the machine's cores whatever the job
// was given. Iterations are handed out one at a time through an atomic counter, so uneven
// rows balance; the body must not depend on which thread runs it (every caller's results are
// the same for any thread count).
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rv {

// CPUs this process may use: the affinity mask's count, lowered to ⌈quota / period⌉ of a
// cgroup v2 cpu.max limit when one is set; at least 1.
unsigned available_cpus() noexcept;

// `requested` threads, or available_cpus() for 0.
unsigned resolve_threads(unsigned requested) noexcept;

// body(i) for i in [0, n) on `threads` threads (0: available_cpus()), the calling thread
// among them. The first exception a body throws is rethrown after every thread stopped.
template <typename Body>
void parallel_for(std::size_t n, unsigned threads, Body&& body) {
  const unsigned workers =
      static_cast<unsigned>(std::min<std::size_t>(resolve_threads(threads), n == 0 ? 1 : n));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> failed{false};
  const auto worker = [&] {
    for (std::size_t i = next++; i < n && !failed.load(std::memory_order_relaxed); i = next++) {
      try {
        body(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure)
          failure = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers > 0 ? workers - 1 : 0);
  for (unsigned t = 1; t < workers; ++t)
    pool.emplace_back(worker);
  worker();
  for (auto& thread : pool)
    thread.join();
  if (failure)
    std::rethrow_exception(failure);
}

}  // namespace rv
