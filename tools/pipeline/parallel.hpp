#pragma once
// One way to run independent jobs on threads: job i is handed to whichever thread is free, and each job writes
// only its own result slot, so results never depend on the number of threads or on scheduling.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace graspsim::pipeline {

// The thread count for `jobs` (<= 0: every core), at most `max_workers` (and at least 1).
inline std::size_t worker_count(int jobs, std::size_t max_workers) {
  const std::size_t wanted = jobs > 0 ? static_cast<std::size_t>(jobs) : std::max(1u, std::thread::hardware_concurrency());
  return std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, max_workers));
}

// Calls job(i) for i in [0, count) on `workers` threads (the calling thread is one of them). job must not throw.
template <typename Job>
void for_each_index(std::size_t count, std::size_t workers, const Job& job) {
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) job(i);
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < std::min(workers, count); ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
}

}  // namespace graspsim::pipeline
