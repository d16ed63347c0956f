#include "pipeline/grip_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "planner/force_limited.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pipeline {
namespace {

const char* kAxis[3] = {"x", "y", "z"};

std::vector<Contact> with_friction_factor(std::span<const Contact> contacts, double factor) {
  std::vector<Contact> out(contacts.begin(), contacts.end());
  for (Contact& c : out) c.friction *= factor;
  return out;
}

// Normal force limits: the finger targets, the palm's a passive support's.
std::vector<double> limits_of(std::span<const Contact> contacts, std::span<const double> finger_targets) {
  double largest = 0.0;
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (contacts[i].part != HandPart::palm) largest = std::max(largest, finger_targets[i]);
  std::vector<double> limits(finger_targets.begin(), finger_targets.end());
  for (std::size_t i = 0; i < contacts.size(); ++i)
    if (contacts[i].part == HandPart::palm) limits[i] = kPassiveSupportFactor * largest;
  return limits;
}

// The largest multiple of a net push (world frame, z up) that the object bears on the table, with the margin
// unbalanced_push_fraction: lifted by at most that fraction of its weight, slid by at most that fraction of the
// friction under its weight and the push's downward part. Torques are left to the table's support and friction.
double scale_the_table_holds(const Eigen::Vector3d& push_W, double weight_n, const GripPolicy& policy) {
  const double margin = policy.unbalanced_push_fraction;
  double scale = std::numeric_limits<double>::infinity();
  if (push_W.z() > 0.0) scale = std::min(scale, margin * weight_n / push_W.z());
  // s |F_h| <= margin mu (m g + s max(-F_z, 0))
  const double sliding = push_W.head<2>().norm() - margin * policy.table_friction * std::max(-push_W.z(), 0.0);
  if (sliding > 0.0) scale = std::min(scale, margin * policy.table_friction * weight_n / sliding);
  return scale;
}

}  // namespace

std::vector<TestLoad> default_test_loads(const Eigen::Isometry3d& X_OP, double mass_kg, double gravity_mps2,
                                         double lever_m) {
  const double weight = mass_kg * gravity_mps2;
  std::vector<TestLoad> loads;
  for (const char* kind : {"gravity", "torque"})
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) {
        TestLoad load;
        load.name = std::string(kind) + (sign > 0 ? "_+" : "_-") + kAxis[axis] + "_palm";
        const Eigen::Vector3d e_O = sign * X_OP.linear().col(axis);
        if (std::string(kind) == "gravity") load.w_O.head<3>() = weight * e_O;
        else load.w_O.tail<3>() = weight * lever_m * e_O;
        loads.push_back(load);
      }
  return loads;
}

double torque_lever(std::span<const Contact> contacts, const Eigen::Vector3d& p_OC, const GripPolicy& policy) {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const Contact& c : contacts) sum += (c.position - p_OC).norm();
  return policy.torque_lever_fraction * sum / static_cast<double>(contacts.size());
}

std::optional<Wrench> weak_direction_load(std::span<const Contact> contacts, const Eigen::Vector3d& p_OC,
                                          double weight_n, double lever_m, int cone_edges) {
  if (!(lever_m > 0.0)) return std::nullopt;
  // Torques divided by the lever make force and torque commensurate; a positive span is unchanged by that.
  const Eigen::Matrix<double, 6, Eigen::Dynamic> W = primitive_wrenches(contacts, WrenchSettings{cone_edges, p_OC, lever_m});
  const std::optional<Wrench> u = weak_direction(W);
  if (!u) return std::nullopt;
  const double size = std::max(u->head<3>().norm(), u->tail<3>().norm());
  if (!(size > 0.0)) return std::nullopt;
  Wrench load;
  load.head<3>() = weight_n / size * u->head<3>();
  load.tail<3>() = weight_n * lever_m / size * u->tail<3>();
  return load;
}

GripPrediction predict_grip(std::span<const Contact> contacts, const GraspPose& pose, const RobotDescription& robot,
                            const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& p_OC, double mass_kg,
                            double gravity_mps2, std::span<const double> joint_effort, const GripPolicy& policy) {
  if (contacts.empty()) throw std::invalid_argument("predict_grip: no contacts");
  if (pose.residuals.size() != contacts.size())
    throw std::invalid_argument("predict_grip: the grasp pose has no residual per contact");
  const std::size_t n = contacts.size();
  const double weight = mass_kg * gravity_mps2;
  const Eigen::Isometry3d X_OP = X_WO.inverse() * pose.X_WP;
  const double lever = torque_lever(contacts, p_OC, policy);
  GripPrediction out;
  out.loads = default_test_loads(X_OP, mass_kg, gravity_mps2, lever);
  const std::optional<Wrench> weak = weak_direction_load(contacts, p_OC, weight, lever, policy.cone_edges);

  // The squeeze's shape: forces that cancel (or, if none does, come nearest), every finger pressing at least 1
  // (relative units).
  std::vector<double> minimum(n, 1.0);
  for (std::size_t i = 0; i < n; ++i)
    if (contacts[i].part == HandPart::palm) minimum[i] = 0.0;
  const std::vector<Contact> reduced = with_friction_factor(contacts, policy.friction_factor);
  std::vector<double> shape(minimum);
  Eigen::Vector3d net_push_W = Eigen::Vector3d::Zero();  // of the shape, when it does not cancel [relative units]
  if (std::any_of(minimum.begin(), minimum.end(), [](double m) { return m > 0.0; })) {
    const std::optional<BalancingForces> squeeze = internal_squeeze(reduced, minimum, policy.cone_edges, p_OC);
    // A squeeze that cancels only with some finger pressing far harder than another (a finger whose push the
    // others can only meet through a lever of a fraction of a millimetre) is none a hand gives.
    double hardest = 0.0;  // the hardest-pressing finger (the palm presses as balance needs)
    for (std::size_t i = 0; squeeze && i < n; ++i)
      if (minimum[i] > 0.0) hardest = std::max(hardest, squeeze->normal_forces[i]);
    if (squeeze && hardest <= policy.max_squeeze_ratio) {
      shape = squeeze->normal_forces;
      out.squeeze_cancels = true;
    } else {
      // None cancels: the forces that push the object least, so that the fingers do not shove it along the
      // table before the lift tests what they can hold.
      const BalancingForces push = least_push_squeeze(reduced, minimum, policy.cone_edges, p_OC);
      shape = push.normal_forces;
      for (const Eigen::Vector3d& f : push.forces) net_push_W += X_WO.linear() * f;
    }
  }
  // Scaled so that the weakest resisted load is resisted at safety_factor (friction reduced).
  std::vector<Wrench> wrenches;
  for (const TestLoad& l : out.loads) wrenches.push_back(l.w_O);
  const std::vector<double> reduced_scales =
      resisted_scales(reduced, limits_of(contacts, shape), wrenches, policy.cone_edges, p_OC);
  double weakest = std::numeric_limits<double>::infinity();
  std::string unresisted;  // a load the contacts cannot resist at all with the reduced friction
  for (std::size_t k = 0; k < reduced_scales.size(); ++k) {
    if (reduced_scales[k] > 0.0) weakest = std::min(weakest, reduced_scales[k]);
    else if (unresisted.empty()) unresisted = out.loads[k].name;
  }
  double scale = std::isfinite(weakest) ? policy.safety_factor / weakest : weight;
  if (policy.table_friction > 0.0) scale = std::min(scale, scale_the_table_holds(net_push_W, weight, policy));
  out.contact_normal_force_n.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.contact_normal_force_n[i] = scale * shape[i];

  // The prediction: the real friction, the targets as limits, and the weak direction where there is one.
  if (weak) {
    out.loads.push_back({"weak_direction", *weak});
    wrenches.push_back(*weak);
  }
  out.resisted_scale = resisted_scales(contacts, limits_of(contacts, out.contact_normal_force_n), wrenches,
                                       policy.cone_edges, p_OC);
  out.min_resisted_scale = min_resisted_scale(out.resisted_scale);

  // Per finger, and the joint torques J^T f at the grasp configuration (the pad points, the contact normals).
  // Forward kinematics from the root puts the palm where q puts it, which for a floating hand (arm not solved)
  // is not pose.X_WP: the pads and normals go into that frame through the palm (X_KW, K the kinematics frame).
  const std::vector<Eigen::Isometry3d> X_KL = forward_kinematics(robot.model, pose.q);
  const Eigen::Isometry3d X_KW = X_KL[robot.palm.link] * pose.X_WP.inverse();
  // A closing finger's pad slides a little along the surface before it stalls, and friction up to mu N resists
  // that: the torque that guarantees a normal force N is J^T (N n) plus mu N |J_t| (the pad's motion along the
  // surface per joint), the most the contact's friction can take from it.
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(robot.model.nq);
  Eigen::VectorXd tau_friction = Eigen::VectorXd::Zero(robot.model.nq);
  out.finger_normal_force_n.assign(robot.fingers.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const int f = robot.finger_of(pose.residuals[i].part);
    if (f < 0 || contacts[i].part == HandPart::palm) continue;
    const FingerDescription& finger = robot.fingers[static_cast<std::size_t>(f)];
    out.finger_normal_force_n[static_cast<std::size_t>(f)] += out.contact_normal_force_n[i];
    const Eigen::Vector3d p_L = X_KL[finger.tip_link].inverse() * (X_KW * pose.residuals[i].p_W_pad);
    const Eigen::MatrixXd J = geometric_jacobian(robot.model, X_KL, finger.tip_link, p_L);
    const Eigen::Vector3d n_K = X_KW.linear() * X_WO.linear() * contacts[i].normal;
    const double N = out.contact_normal_force_n[i];
    tau += J.topRows<3>().transpose() * (N * n_K);
    for (int j = 0; j < robot.model.nq; ++j) {
      const Eigen::Vector3d column = J.block<3, 1>(0, j);
      tau_friction[j] += contacts[i].friction * N * (column - column.dot(n_K) * n_K).norm();
    }
  }
  std::string weakest_joint;
  double weakest_effort = 0.0, weakest_torque = 0.0;
  for (const FingerDescription& finger : robot.fingers)
    for (std::size_t k = 0; k < finger.joints.size(); ++k) {
      if (finger.closing_sign[k] == 0) continue;
      const Joint& joint = robot.model.joints[static_cast<std::size_t>(finger.joints[k])];
      if (joint.mimic) continue;
      const double effort = joint_effort[static_cast<std::size_t>(finger.joints[k])];
      const double torque = std::abs(tau[joint.q_index]) + tau_friction[joint.q_index];
      const double ratio = effort > 0.0 ? torque / effort : 0.0;
      if (ratio > out.strength_ratio) {
        out.strength_ratio = ratio;
        weakest_joint = joint.name;
        weakest_effort = effort;
        weakest_torque = torque;
      }
    }
  const double largest = *std::max_element(out.finger_normal_force_n.begin(), out.finger_normal_force_n.end());
  const double excess = std::max(out.strength_ratio, largest / policy.max_normal_force_n);
  if (!unresisted.empty() && !weak) {
    // Force closure at mu but not at friction_factor x mu: no finger forces, however large, give the margin (the
    // squeeze alone needs more than that share of each pad's friction), so, like a grip that needs more torque
    // than the joints have, the grasp is beyond what the hand can give it.
    out.beyond_hand_strength = true;
    std::ostringstream why;
    why << "no finger forces resist " << unresisted << " with friction taken as " << policy.friction_factor
        << " x mu: the grasp is force closure only with more of its friction";
    out.strength_reason = why.str();
    return out;
  }
  if (excess > 1.0) {
    // The hand cannot give the safety margin. A force-closure grasp is then beyond its strength: at its limits
    // the fingers deliver a fraction of the scaled targets (pads land off plan and need more torque than the
    // plan's Jacobians say, and the most loaded joint is already at its limit), so a prediction for that grip
    // would be tested against forces the hand does not give. A grasp that is not force closure is predicted to
    // drop whatever the forces; it is still simulated, with the targets scaled down to the hand's limits.
    const double down = 1.0 / excess;
    for (double& f : out.contact_normal_force_n) f *= down;
    for (double& f : out.finger_normal_force_n) f *= down;
    for (double& s : out.resisted_scale) s *= down;
    out.min_resisted_scale *= down;
    out.scaled_to_strength = true;
    std::ostringstream why;
    why.precision(3);
    if (out.strength_ratio >= largest / policy.max_normal_force_n)
      why << "joint " << weakest_joint << " would need " << weakest_torque << " of its " << weakest_effort
          << " effort limit for the safety margin";
    else
      why << "a finger would need " << largest << " N for the safety margin, above the " << policy.max_normal_force_n
          << " N bound";
    out.strength_reason = why.str();
    const bool force_closure = !weak;
    if (force_closure) {
      out.beyond_hand_strength = true;
      std::ostringstream s;
      s.precision(3);
      s << "; at the hand's limits the weakest load is resisted at " << out.min_resisted_scale << " x";
      out.strength_reason += s.str();
    }
  }
  return out;
}

}  // namespace graspsim::pipeline
