#include "robots/hand_chain.hpp"

#include <algorithm>

#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pose_detail {
namespace {

bool is_ancestor_link(const RobotModel& model, int ancestor, int link) {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = model.links[l].parent_joint;
    if (j < 0) return false;
    l = model.joints[j].parent_link;
  }
  return false;
}

}  // namespace

HandChain make_hand_chain(const RobotDescription& desc) {
  HandChain hand;
  hand.desc = &desc;
  const RobotModel& model = desc.model;
  hand.palm = desc.palm.link;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    if (is_ancestor_link(model, hand.palm, l)) hand.links.push_back(l);
  hand.lower = lower_limits(model);
  hand.upper = upper_limits(model);
  for (int f = 0; f < static_cast<int>(desc.fingers.size()); ++f)
    for (int qi : finger_free_q_indices(desc, f, false)) {
      if (std::find(hand.free_q.begin(), hand.free_q.end(), qi) != hand.free_q.end()) continue;
      int joint = -1;
      for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
        if (model.joints[j].q_index == qi) joint = j;
      int sign = 0;
      const FingerDescription& finger = desc.fingers[f];
      for (std::size_t k = 0; k < finger.joints.size(); ++k)
        if (finger.joints[k] == joint) sign = finger.closing_sign[k];
      hand.free_q.push_back(qi);
      hand.free_joint.push_back(joint);
      hand.closing.push_back(sign);
    }
  return hand;
}

std::vector<Eigen::Isometry3d> hand_poses(const HandChain& hand, const Eigen::VectorXd& q,
                                          const Eigen::Isometry3d& X_WP) {
  std::vector<Eigen::Isometry3d> X = forward_kinematics(hand.desc->model, q);
  const Eigen::Isometry3d X_WPfk_inv = X[hand.palm].inverse();
  const Eigen::Isometry3d correction = X_WP * X_WPfk_inv;
  for (int l : hand.links) X[l] = correction * X[l];
  return X;
}

Eigen::VectorXd set_free(const HandChain& hand, Eigen::VectorXd q, int i, double value) {
  q[hand.free_q[i]] = std::clamp(value, hand.lower[hand.free_q[i]], hand.upper[hand.free_q[i]]);
  return q;
}

}  // namespace graspsim::pose_detail
