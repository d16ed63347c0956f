#pragma once
// Inverse kinematics: the arm to a 6-D pose of its tool frame, a finger's pad onto a contact point.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "robots/hand_description.hpp"

namespace graspsim {

struct ArmIkOptions {
  // Tool frame T in the arm's tool link (RobotDescription::arm_tool_link): the target is X_WT.
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  double position_tolerance_m = 1e-3;                   // converged: |p_WT - p_target| <= this
  double orientation_tolerance_rad = 0.5 * 3.14159265358979323846 / 180.0;  // and rotation angle <= this
  int max_iterations = 60;   // per attempt
  int max_restarts = 40;     // random restarts after the attempt from the seed (the budget that counts)
  // Optional wall-clock budget [s] (<= 0: none). It can only cut restarts short (checked between attempts,
  // never inside one), so a result may depend on machine speed only when it is set; IkResult says if it hit.
  double time_budget_s = 0.0;
  // Levenberg-Marquardt damping lambda = error_damping * |e|^2 + damping, e = [position error m; rotation rad].
  double damping = 1e-4;
  double error_damping = 0.1;
  // Null-space pull toward the posture (fraction of the offset per iteration). It keeps solutions away from
  // the limits but costs convergence when large (0.05 lowered WAM success from the seed), hence small.
  double posture_gain = 0.01;
  // Posture for the null-space term, size nq (only arm entries used); empty: the middle of each joint's range.
  Eigen::VectorXd q_posture;
};

struct IkResult {
  Eigen::VectorXd q;                 // full nq vector: arm entries solved, all others as in the seed
  bool converged = false;
  double position_error_m = 0.0;     // of the returned q
  double orientation_error_rad = 0.0;
  int iterations = 0;                // summed over all attempts
  int restarts = 0;                  // random restarts used (0: converged from the seed)
  bool time_budget_hit = false;      // restarts were cut by ArmIkOptions::time_budget_s
};

// Solves the arm joints (desc.arm_joints) so the tool frame reaches X_W_target, starting from q_seed (size nq;
// entries outside the arm kept; the arm base may sit below moving joints, whose seed values fix it). Damped
// least squares (Levenberg-Marquardt) with the analytic Jacobian, joint limits by projection, a null-space
// posture term; then random restarts drawn from `rng` within limits until converged or the budget is spent.
// Returns the best attempt (smallest position + orientation error) when none converges. Deterministic for a
// given rng state unless time_budget_s is set. A description without an arm (base link = tool link) moves
// nothing: the result reports the tool's current error.
IkResult solve_arm_ik(const RobotDescription& desc, const Eigen::Isometry3d& X_W_target,
                      const Eigen::VectorXd& q_seed, const ArmIkOptions& options, std::mt19937_64& rng);

// Contact normal convention: n_W_target is the planner's inward contact normal (unit, pointing INTO the object,
// the direction the finger pushes). The pad's outward normal (FingerDescription::pad_normal, pointing out of the
// finger toward the object) faces the contact when it equals n_W_target. normal_error_rad is the angle between
// the pad's outward normal in W and n_W_target (0 = facing the contact squarely, pi = facing away).
struct FingerIkOptions {
  double position_tolerance_m = 1e-3;  // reachable: pad point within this of the target
  // Weight of the normal in the least squares, in metres per unit of normal difference |n_pad - n_target|:
  // the cost is |p_pad - p_target|^2 + w^2 |n_pad - n_target|^2, so position comes first; 0.005 weighs 5 mm
  // of position like a unit difference (60 degrees).
  double normal_weight_m = 0.005;
  int max_iterations = 100;   // per start
  int starts = 4;             // deterministic starts: the given q, then spread over the joint ranges
  bool lock_spread = false;   // keep joints with closing sign 0 (spread) at their value in q
};

struct FingerIkResult {
  Eigen::VectorXd q;            // full nq vector: the finger's free entries solved, mimic followers derived
  bool reachable = false;       // position_error_m <= tolerance
  double position_error_m = 0.0;
  double normal_error_rad = 0.0;
  Eigen::Vector3d p_W_pad = Eigen::Vector3d::Zero();   // pad point in W at the returned q
  Eigen::Vector3d n_W_pad = Eigen::Vector3d::UnitZ();  // pad outward normal in W at the returned q
  int iterations = 0;
};

// The q entries finger IK moves: the leaders of the finger's joints (a mimic follower moves through its
// leader; a leader shared with another finger, such as the BarrettHand spread, moves that finger too).
// Spread joints (closing sign 0) are left out when lock_spread.
std::vector<int> finger_free_q_indices(const RobotDescription& desc, int finger, bool lock_spread = false);

// Pad point and outward pad normal of a finger in W, from link poses of forward_kinematics.
void finger_pad_in_world(const RobotDescription& desc, int finger, const std::vector<Eigen::Isometry3d>& X_WL,
                         Eigen::Vector3d& p_W_pad, Eigen::Vector3d& n_W_pad);

// Moves the finger's free joints (finger_free_q_indices) within limits so its pad point reaches p_W_target with
// its outward normal as close as possible to n_W_target (see the convention above); the rest of q (arm, palm
// pose, other fingers) stays. Deterministic. Unreachable points give the closest pad position found.
FingerIkResult solve_finger_ik(const RobotDescription& desc, int finger, const Eigen::VectorXd& q,
                               const Eigen::Vector3d& p_W_target, const Eigen::Vector3d& n_W_target,
                               const FingerIkOptions& options = {});

// `base` with the description's `ik` settings (RobotDescription::ik_position_tolerance_m, ik_max_restarts) where
// it has them.
ArmIkOptions arm_ik_options(const RobotDescription& robot, ArmIkOptions base = {});

}  // namespace graspsim
