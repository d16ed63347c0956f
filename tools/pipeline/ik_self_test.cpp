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

namespace {

ErrorSummary summary(const std::vector<double>& v) {
  if (v.empty()) return {};
  double sum = 0.0;
  for (double x : v) sum += x;
  return {quantile(v, 0.5), sum / static_cast<double>(v.size()), *std::max_element(v.begin(), v.end())};
}

}  // namespace

IkSelfTest run_ik_self_test(const RobotDescription& d, int ik_trials, std::uint64_t seed, const ArmIkOptions& options) {
  const RobotModel& m = d.model;
  std::vector<double> position_errors, orientation_errors, times_us;
  int converged = 0, converged_tight = 0;
  long restarts = 0;
  ArmIkOptions tight = options;
  tight.position_tolerance_m = kIkTightToleranceM;
  const std::vector<int> arm = d.arm_q_indices();
  const int trials = arm.empty() ? 0 : ik_trials;
  for (int t = 0; t < trials; ++t) {
    std::seed_seq seq{seed, static_cast<std::uint64_t>(t)};
    std::mt19937_64 rng(seq);
    const Eigen::VectorXd q_goal = random_configuration(m, rng, arm);
    const Eigen::Isometry3d X_target = forward_kinematics(m, q_goal)[d.arm_tool_link];
    const Eigen::VectorXd q_seed = random_configuration(m, rng, arm);
    const auto start = std::chrono::steady_clock::now();
    std::mt19937_64 tight_rng = rng;  // the same restarts for the tight solve
    const IkResult r = solve_arm_ik(d, X_target, q_seed, options, rng);
    times_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    converged_tight += solve_arm_ik(d, X_target, q_seed, tight, tight_rng).converged;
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
  out.position_error_m = summary(position_errors);
  out.orientation_error_rad = summary(orientation_errors);
  out.solve_time_median_us = quantile(times_us, 0.5);
  out.solve_time_p99_us = quantile(times_us, 0.99);
  out.solve_time_mean_us = summary(times_us).mean;
  out.position_tolerance_m = options.position_tolerance_m;
  out.max_restarts = options.max_restarts;
  out.converged_tight = converged_tight;
  out.success_rate_tight = trials > 0 ? converged_tight / n : 0.0;
  out.mean_restarts = restarts / n;
  return out;
}

}  // namespace graspsim::pipeline
