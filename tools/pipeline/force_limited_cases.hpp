#pragma once
// The force-limited part of a `graspsim quality` case (a contract, see tools/README.md): per-contact normal
// force limits and test wrenches in physical units, read beside the contacts by pipeline/quality_cases.cpp and
// evaluated with planner/force_limited.hpp.
#include <optional>
#include <span>
#include <vector>

#include "planner/force_limited.hpp"
#include "planner/quality.hpp"

namespace graspsim::pipeline {

// Present when a contacts case has "max_normal_force" (and maybe "test_wrenches").
struct ForceLimitedCase {
  std::vector<Contact> contacts;
  int cone_edges = 8;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  std::vector<double> max_normal_force;  // [N], one per contact
  std::vector<Wrench> test_wrenches;     // [N, N m] about center; may be empty
};

struct ForceLimitedResult {
  std::vector<double> resisted_scale;    // one per test wrench; +infinity for a zero wrench
  std::optional<Wrench> weak_direction;  // non-force-closure cases: unit, torque_scale'd coordinates like PO
};

// The results of the cases that have a force-limited part (nullopt elsewhere), in order; the weak direction
// from each case's primitive wrenches (W, as evaluated) when its quality is not force closure.
std::vector<std::optional<ForceLimitedResult>> evaluate_force_limited_cases(
    std::span<const std::optional<ForceLimitedCase>> cases,
    std::span<const Eigen::Matrix<double, 6, Eigen::Dynamic>> wrenches, std::span<const Quality> qualities, int jobs);

}  // namespace graspsim::pipeline
