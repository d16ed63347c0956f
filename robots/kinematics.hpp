#pragma once
// Kinematics of a RobotModel as free functions over (model, q) that return values.
//
// Frames: W is the world frame = the URDF root link frame (X_WL of the root is the identity unless a base pose
// X_WR is given). X_WL is link L's frame in W. Units: metres, radians.
//
// Configuration q: one entry per non-fixed joint (RobotModel::nq, Joint::q_index), mimic joints included.
// Mimic joints: a follower's value is always derived from its leader, q_f = multiplier * q_leader + offset
// (expand_mimic); forward kinematics and the Jacobians ignore whatever q holds in follower entries.
// Joint motion: revolute/continuous rotate the child by q about `axis` (unit, joint frame), prismatic translate
// it by q along `axis`: X_PC(q) = X_PJ * motion(q).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "robots/robot_model.hpp"

namespace graspsim {

// q with every mimic follower entry set from its leader (chains of mimics resolved in topological order).
Eigen::VectorXd expand_mimic(const RobotModel& model, const Eigen::VectorXd& q);

// The joint's motion transform for joint value `value` (identity for fixed joints): child frame in joint frame.
Eigen::Isometry3d joint_motion(const Joint& joint, double value);

// Pose of every link in W, indexed like model.links. q.size() must be model.nq (checked, std::invalid_argument).
std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const Eigen::VectorXd& q,
                                                  const Eigen::Isometry3d& X_WR = Eigen::Isometry3d::Identity());

// How mimic joints appear in a Jacobian's columns.
enum class MimicColumns {
  // Follower columns are zero; each follower's motion (its column times its multiplier) is added to its
  // leader's column. J * dq is then the exact velocity for a change dq of the independent entries.
  fold,
  // Every joint keeps its own column, as if the joints were independent.
  separate,
};

// Geometric Jacobian of point p_L (in link L's frame) fixed on `link`: a 6 x nq matrix whose rows 0-2 are the
// point's translational velocity and rows 3-5 the link's angular velocity, both in W, per unit rate of each q
// entry. Columns of joints not between the root and `link` are zero.
Eigen::MatrixXd geometric_jacobian(const RobotModel& model, const Eigen::VectorXd& q, int link,
                                   const Eigen::Vector3d& p_L = Eigen::Vector3d::Zero(),
                                   MimicColumns mimic = MimicColumns::fold);
// Same, reusing link poses already computed by forward_kinematics(model, q, ...).
Eigen::MatrixXd geometric_jacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL,
                                   int link, const Eigen::Vector3d& p_L = Eigen::Vector3d::Zero(),
                                   MimicColumns mimic = MimicColumns::fold);

// Joints from `ancestor` down to `descendant` (every joint on the path, fixed ones included, ancestor side
// first). Empty when they are the same link; std::invalid_argument when `ancestor` is not an ancestor.
std::vector<int> joint_path(const RobotModel& model, int ancestor, int descendant);

// Joint limits per q entry: [lower, upper] from the URDF; continuous joints -inf / +inf.
Eigen::VectorXd lower_limits(const RobotModel& model);
Eigen::VectorXd upper_limits(const RobotModel& model);
// q clamped into the limits, entry by entry.
Eigen::VectorXd clamp_to_limits(const RobotModel& model, const Eigen::VectorXd& q);
// True when every entry lies within its limits widened by `tolerance`.
bool within_limits(const RobotModel& model, const Eigen::VectorXd& q, double tolerance = 1e-9);
// Smallest distance of an entry of q to one of its limits (negative when outside), over the given q entries
// (all when empty). +inf if every entry considered is unlimited.
double limit_margin(const RobotModel& model, const Eigen::VectorXd& q, const std::vector<int>& q_indices = {});

// Uniformly random q within limits (continuous joints in [-pi, pi]), mimic followers derived. Only the entries
// listed in q_indices are drawn (all when empty); the others are taken from `base` (zeros when empty).
Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& rng,
                                     const std::vector<int>& q_indices = {},
                                     const Eigen::VectorXd& base = Eigen::VectorXd());

// Rotation error as a rotation vector: axis * angle of R_target * R^T (in W), |result| = angle in [0, pi].
Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R);

}  // namespace graspsim
