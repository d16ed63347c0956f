#include "pipeline/force_limited_cases.hpp"

#include "pipeline/parallel.hpp"

namespace graspsim::pipeline {

std::vector<std::optional<ForceLimitedResult>> evaluate_force_limited_cases(
    std::span<const std::optional<ForceLimitedCase>> cases,
    std::span<const Eigen::Matrix<double, 6, Eigen::Dynamic>> wrenches, std::span<const Quality> qualities, int jobs) {
  std::vector<std::optional<ForceLimitedResult>> results(cases.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i]) todo.push_back(i);
  // The same split as evaluate_quality_cases: results land by index, so they do not depend on the thread count.
  for_each_index(todo.size(), worker_count(jobs, todo.size() / 8), [&](std::size_t t) {
    const std::size_t i = todo[t];
    const ForceLimitedCase& c = *cases[i];
    ForceLimitedResult r;
    if (!c.test_wrenches.empty())
      r.resisted_scale = resisted_scales(c.contacts, c.max_normal_force, c.test_wrenches, c.cone_edges, c.center);
    if (!qualities[i].force_closure) r.weak_direction = weak_direction(wrenches[i]);
    results[i] = std::move(r);
  });
  return results;
}

}  // namespace graspsim::pipeline
