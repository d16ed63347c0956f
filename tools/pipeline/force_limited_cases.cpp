#include "pipeline/force_limited_cases.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

namespace graspsim::pipeline {

std::vector<std::optional<ForceLimitedResult>> evaluate_force_limited_cases(
    std::span<const std::optional<ForceLimitedCase>> cases,
    std::span<const Eigen::Matrix<double, 6, Eigen::Dynamic>> wrenches, std::span<const Quality> qualities, int jobs) {
  std::vector<std::optional<ForceLimitedResult>> results(cases.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i]) todo.push_back(i);
  // The same split as evaluate_quality_cases: results land by index, so they do not depend on the thread count.
  const std::size_t workers = std::clamp<std::size_t>(
      jobs > 0 ? static_cast<std::size_t>(jobs) : std::max(1u, std::thread::hardware_concurrency()), 1,
      std::max<std::size_t>(1, todo.size() / 8));
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t t; (t = next.fetch_add(1)) < todo.size();) {
      const std::size_t i = todo[t];
      const ForceLimitedCase& c = *cases[i];
      ForceLimitedResult r;
      if (!c.test_wrenches.empty())
        r.resisted_scale = resisted_scales(c.contacts, c.max_normal_force, c.test_wrenches, c.cone_edges, c.center);
      if (!qualities[i].force_closure) r.weak_direction = weak_direction(wrenches[i]);
      results[i] = std::move(r);
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < workers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  return results;
}

}  // namespace graspsim::pipeline
