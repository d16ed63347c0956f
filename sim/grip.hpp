#pragma once
// How hard each finger squeezes once it touches: normal forces that cancel on the object, so that a grasp held
// on the table does not shove the object when the table goes away (a thumb opposing two fingers pushes twice as
// hard as each of them), turned into joint torques through the fingers' contact Jacobians.
#include <Eigen/Core>
#include <vector>

namespace graspsim {

struct GripContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit, into the object
  bool passive = false;  // a support (the palm) that pushes only as much as balance needs, possibly not at all
};

// Normal force magnitudes, one per contact, that minimise the net force and torque (about the contacts'
// centroid, torque divided by their RMS distance from it) of sum_i lambda_i n_i on the object. Active contacts
// push at least min_share of their mean; the result is scaled so active contacts average 1. Deterministic. At
// most 12 contacts (all zero beyond).
std::vector<double> balanced_squeeze(const std::vector<GripContact>& contacts, double min_share = 0.25);

// Net force and torque (as balanced_squeeze weighs them) of the given magnitudes, relative to their sum:
// 0 when they cancel, 1 when they all push the same way.
double squeeze_imbalance(const std::vector<GripContact>& contacts, const std::vector<double>& lambda);

// What a grip drives each finger's normal force to while it calibrates: its target, but no more than `slack`
// above the share of its own target that the weakest finger makes (fingers without a target, or not touching,
// measured 0, take no part). Targets that cancel on the object cancel only in their proportions: a finger short
// of its target while the others make theirs pushes the object, and squeezes a grasp that is not force closure
// into holding. The weakest finger's own target is `slack` above what it makes, so it leads the others up.
std::vector<double> balanced_grip_targets(const std::vector<double>& target_n, const std::vector<double>& measured_n,
                                          double slack = 0.1);

}  // namespace graspsim
