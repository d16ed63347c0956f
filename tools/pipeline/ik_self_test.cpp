#include "pipeline/ik_self_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pipeline {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

IkSelfTest run_ik_self_test(const RobotDescription& d, int ik_trials, std::uint64_t seed) {
  const RobotModel& m = d.model;
  std::vector<double> position_errors, orientation_errors, times_us;
  int converged = 0;
  long restarts = 0;
  const std::vector<int> arm = d.arm_q_indices();
  const int trials = arm.empty() ? 0 : ik_trials;
  for (int t = 0; t < trials; ++t) {
    std::seed_seq seq{seed, static_cast<std::uint64_t>(t)};
    std::mt19937_64 rng(seq);
    const Eigen::VectorXd q_goal = random_configuration(m, rng, arm);
    const Eigen::Isometry3d X_target = forward_kinematics(m, q_goal)[d.arm_tool_link];
    const Eigen::VectorXd q_seed = random_configuration(m, rng, arm);
    const auto start = std::chrono::steady_clock::now();
    const IkResult r = solve_arm_ik(d, X_target, q_seed, ArmIkOptions{}, rng);
    times_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    converged += r.converged;
    restarts += r.restarts;
    position_errors.push_back(r.position_error_m);
    orientation_errors.push_back(r.orientation_error_rad);
  }
  const double n = std::max(1, trials);
  IkSelfTest out;
  out.trials = trials;
  out.skipped = arm.empty();
  out.seed = seed;
  out.converged = converged;
  out.success_rate = trials > 0 ? converged / n : 0.0;
  out.position_error_m = {quantile(position_errors, 0.5),
                          position_errors.empty() ? 0.0 : *std::max_element(position_errors.begin(), position_errors.end())};
  out.orientation_error_rad = {
      quantile(orientation_errors, 0.5),
      orientation_errors.empty() ? 0.0 : *std::max_element(orientation_errors.begin(), orientation_errors.end())};
  out.solve_time_median_us = quantile(times_us, 0.5);
  out.solve_time_p99_us = quantile(times_us, 0.99);
  out.mean_restarts = restarts / n;
  return out;
}

}  // namespace graspsim::pipeline
