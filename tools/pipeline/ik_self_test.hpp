#pragma once
// The arm IK self-test of `graspsim robot`: targets are FK of random arm configurations within the limits (the
// hand at zero), each solved from another random configuration. Trial t draws from a generator seeded with
// (seed, t), so a trial's result does not depend on the trial count. A description without an arm (arm base
// link = tool link) has nothing to test: 0 trials, skipped.
// Units: m, rad, microseconds for solve times (wall clock: reported, never decides anything else).
#include <cstdint>
#include <vector>

#include "robots/hand_description.hpp"
#include "robots/ik.hpp"

namespace graspsim::pipeline {

inline constexpr double kIkRequiredSuccessRate = 0.995;

struct ErrorSummary {
  double median = 0.0, mean = 0.0, max = 0.0;  // 0 without trials
};

// The tight tolerance the self-test also reports success at (a model check, not a grasping need) [m].
inline constexpr double kIkTightToleranceM = 1e-5;

struct IkSelfTest {
  int trials = 0;
  bool skipped = false;  // the description has no arm
  std::uint64_t seed = 1;
  int converged = 0;
  double success_rate = 0.0;  // converged / trials; 0 without trials
  ErrorSummary position_error_m, orientation_error_rad;
  double solve_time_median_us = 0.0, solve_time_mean_us = 0.0, solve_time_p99_us = 0.0;
  double mean_restarts = 0.0;
  double position_tolerance_m = 0.0;  // the grasping tolerance used (ArmIkOptions)
  int max_restarts = 0;               // the restart budget used
  // Each target solved again at kIkTightToleranceM (same seed): its success rate.
  int converged_tight = 0;
  double success_rate_tight = 0.0;
  // A self-test below the required success rate is a run whose checks fail (status 1).
  bool passed() const { return !(trials > 0 && success_rate < kIkRequiredSuccessRate); }
};

// Runs `trials` (>= 0) random reachable targets with the IK options (tolerances, restart budget); the pass mark is
// the success rate at options' tolerance.
IkSelfTest run_ik_self_test(const RobotDescription& robot, int trials, std::uint64_t seed,
                            const ArmIkOptions& options = {});

// The q-quantile of values by linear interpolation between order statistics; 0 for none.
double quantile(std::vector<double> values, double q);

}  // namespace graspsim::pipeline
