#include "robots/kinematics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace graspsim {
namespace {

void check_q(const RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.nq)
    throw std::invalid_argument("configuration has " + std::to_string(q.size()) + " entries, robot '" +
                                model.name + "' has nq = " + std::to_string(model.nq));
}

// Value of a joint given q, resolving mimic chains (leaders may be mimics themselves).
double joint_value(const RobotModel& model, const Joint& joint, const Eigen::VectorXd& q) {
  if (joint.q_index < 0) return 0.0;
  if (!joint.mimic) return q[joint.q_index];
  return joint.mimic->multiplier * joint_value(model, model.joints[joint.mimic->joint], q) + joint.mimic->offset;
}

// The independent joint a mimic chain ends in, and the total factor d q_joint / d q_leader.
int mimic_root(const RobotModel& model, int joint, double& factor) {
  factor = 1.0;
  while (model.joints[joint].mimic) {
    factor *= model.joints[joint].mimic->multiplier;
    joint = model.joints[joint].mimic->joint;
  }
  return joint;
}

}  // namespace

Eigen::VectorXd expand_mimic(const RobotModel& model, const Eigen::VectorXd& q) {
  check_q(model, q);
  Eigen::VectorXd out = q;
  for (const Joint& joint : model.joints)
    if (joint.mimic && joint.q_index >= 0) out[joint.q_index] = joint_value(model, joint, q);
  return out;
}

Eigen::Isometry3d joint_motion(const Joint& joint, double value) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::revolute:
    case JointType::continuous:
      X.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
      break;
    case JointType::prismatic:
      X.translation() = value * joint.axis;
      break;
    case JointType::fixed:
      break;
  }
  return X;
}

std::vector<Eigen::Isometry3d> forward_kinematics(const RobotModel& model, const Eigen::VectorXd& q,
                                                  const Eigen::Isometry3d& X_WR) {
  check_q(model, q);
  std::vector<Eigen::Isometry3d> X_WL(model.links.size(), Eigen::Isometry3d::Identity());
  X_WL[model.root_link] = X_WR;
  for (int j : model.joints_in_topological_order) {
    const Joint& joint = model.joints[j];
    X_WL[joint.child_link] = X_WL[joint.parent_link] * joint.X_PJ * joint_motion(joint, joint_value(model, joint, q));
  }
  return X_WL;
}

Eigen::MatrixXd geometric_jacobian(const RobotModel& model, const std::vector<Eigen::Isometry3d>& X_WL, int link,
                                   const Eigen::Vector3d& p_L, MimicColumns mimic) {
  if (X_WL.size() != model.links.size() || link < 0 || link >= static_cast<int>(model.links.size()))
    throw std::invalid_argument("geometric_jacobian: bad link index or pose count");
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, model.nq);
  const Eigen::Vector3d p_WP = X_WL[link] * p_L;
  for (int j = model.links[link].parent_joint; j >= 0; j = model.links[model.joints[j].parent_link].parent_joint) {
    const Joint& joint = model.joints[j];
    if (joint.type == JointType::fixed) continue;
    // The joint frame coincides with the child frame up to the motion, which keeps the axis fixed.
    const Eigen::Isometry3d& X_WC = X_WL[joint.child_link];
    const Eigen::Vector3d a_W = X_WC.linear() * joint.axis;
    Eigen::Matrix<double, 6, 1> column;
    if (joint.type == JointType::prismatic) {
      column << a_W, Eigen::Vector3d::Zero();
    } else {
      column << a_W.cross(p_WP - X_WC.translation()), a_W;
    }
    if (mimic == MimicColumns::fold && joint.mimic) {
      double factor = 1.0;
      const int leader = mimic_root(model, j, factor);
      J.col(model.joints[leader].q_index) += factor * column;
    } else {
      J.col(joint.q_index) += column;
    }
  }
  return J;
}

Eigen::MatrixXd geometric_jacobian(const RobotModel& model, const Eigen::VectorXd& q, int link,
                                   const Eigen::Vector3d& p_L, MimicColumns mimic) {
  return geometric_jacobian(model, forward_kinematics(model, q), link, p_L, mimic);
}

std::vector<int> joint_path(const RobotModel& model, int ancestor, int descendant) {
  const int n = static_cast<int>(model.links.size());
  if (ancestor < 0 || ancestor >= n || descendant < 0 || descendant >= n)
    throw std::invalid_argument("joint_path: bad link index");
  std::vector<int> path;
  int link = descendant;
  while (link != ancestor) {
    const int j = model.links[link].parent_joint;
    if (j < 0)
      throw std::invalid_argument("link '" + model.links[ancestor].name + "' is not an ancestor of link '" +
                                  model.links[descendant].name + "'");
    path.push_back(j);
    link = model.joints[j].parent_link;
  }
  return {path.rbegin(), path.rend()};
}

Eigen::VectorXd lower_limits(const RobotModel& model) {
  Eigen::VectorXd lo(model.nq);
  for (const Joint& joint : model.joints)
    if (joint.q_index >= 0) lo[joint.q_index] = joint.lower;
  return lo;
}

Eigen::VectorXd upper_limits(const RobotModel& model) {
  Eigen::VectorXd hi(model.nq);
  for (const Joint& joint : model.joints)
    if (joint.q_index >= 0) hi[joint.q_index] = joint.upper;
  return hi;
}

Eigen::VectorXd clamp_to_limits(const RobotModel& model, const Eigen::VectorXd& q) {
  check_q(model, q);
  return q.cwiseMax(lower_limits(model)).cwiseMin(upper_limits(model));
}

bool within_limits(const RobotModel& model, const Eigen::VectorXd& q, double tolerance) {
  check_q(model, q);
  const Eigen::VectorXd lo = lower_limits(model), hi = upper_limits(model);
  for (int i = 0; i < model.nq; ++i)
    if (!(q[i] >= lo[i] - tolerance && q[i] <= hi[i] + tolerance)) return false;
  return true;
}

double limit_margin(const RobotModel& model, const Eigen::VectorXd& q, const std::vector<int>& q_indices) {
  check_q(model, q);
  const Eigen::VectorXd lo = lower_limits(model), hi = upper_limits(model);
  double margin = std::numeric_limits<double>::infinity();
  auto visit = [&](int i) { margin = std::min({margin, q[i] - lo[i], hi[i] - q[i]}); };
  if (q_indices.empty())
    for (int i = 0; i < model.nq; ++i) visit(i);
  else
    for (int i : q_indices) visit(i);
  return margin;
}

Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937_64& rng, const std::vector<int>& q_indices,
                                     const Eigen::VectorXd& base) {
  Eigen::VectorXd q = base.size() == 0 ? Eigen::VectorXd::Zero(model.nq) : base;
  check_q(model, q);
  std::vector<int> indices = q_indices;
  if (indices.empty())
    for (int i = 0; i < model.nq; ++i) indices.push_back(i);
  const Eigen::VectorXd lo = lower_limits(model), hi = upper_limits(model);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i : indices) {
    const double a = std::isfinite(lo[i]) ? lo[i] : -M_PI;
    const double b = std::isfinite(hi[i]) ? hi[i] : M_PI;
    q[i] = a + (b - a) * unit(rng);
  }
  return expand_mimic(model, q);
}

Eigen::Vector3d rotation_error(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_target * R.transpose());
  return aa.axis() * aa.angle();
}

}  // namespace graspsim
