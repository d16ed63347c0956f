#include "pipeline/trial_start.hpp"

#include <vector>

#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pipeline {

int hand_root_link(const RobotDescription& d) {
  if (d.arm_joints.empty()) return d.model.root_link;
  return d.model.joints[d.arm_joints.back()].child_link;
}

TrialGrasp hand_structure(const RobotDescription& desc) {
  TrialGrasp g;
  g.palm_link = desc.palm.link;
  g.closing_sign.assign(desc.model.joints.size(), 0);
  for (const FingerDescription& f : desc.fingers) {
    g.fingers.push_back(f.joints);
    for (std::size_t k = 0; k < f.joints.size(); ++k)
      if (f.closing_sign[k] != 0) g.closing_sign[f.joints[k]] = f.closing_sign[k];
  }
  return g;
}

TrialStart make_trial_start(const RobotDescription& desc, const GraspPose& pose, const Eigen::Isometry3d& X_WO,
                            bool floating, const Eigen::VectorXd& q_home, double pre_grasp_opening_rad) {
  TrialStart start;
  TrialGrasp& g = start.grasp;
  g = hand_structure(desc);
  g.X_OP = X_WO.inverse() * pose.X_WP;
  g.approach_P = pose.X_WP.linear().transpose() * pose.approach_W;
  g.q = pose.q;
  if (pose.q_touch_approach.size() == pose.q.size()) {
    g.q_touch_approach = pose.q_touch_approach;
    const std::vector<Eigen::Isometry3d> X_grasp = forward_kinematics(desc.model, pose.q);
    const std::vector<Eigen::Isometry3d> X_approach = forward_kinematics(desc.model, pose.q_touch_approach);
    for (int f = 0; f < static_cast<int>(desc.fingers.size()); ++f) {
      Eigen::Vector3d p_grasp, p_approach, n;
      finger_pad_in_world(desc, f, X_grasp, p_grasp, n);
      finger_pad_in_world(desc, f, X_approach, p_approach, n);
      g.touch_approach_distance_m.push_back((p_approach - p_grasp).norm());
    }
  }
  g.pre_grasp_distance_m = pose.pre_grasp_distance_m;
  g.pre_grasp_opening_rad = pre_grasp_opening_rad;
  start.world.q = pose.q;
  if (!floating) {
    g.arm_joints = desc.arm_joints;
    g.q_arm_home.resize(desc.arm_joints.size());
    g.q_arm_pregrasp.resize(desc.arm_joints.size());
    for (std::size_t i = 0; i < desc.arm_joints.size(); ++i) {
      const int qi = desc.model.joints[desc.arm_joints[i]].q_index;
      g.q_arm_home[i] = q_home.size() == desc.model.nq ? q_home[qi] : 0.0;
      g.q_arm_pregrasp[i] = pose.q_pre_grasp[qi];
    }
  } else {
    // The hand root starts at the pre-grasp: palm pose times the fixed palm-to-root transform.
    const std::vector<Eigen::Isometry3d> X = forward_kinematics(desc.model, pose.q);
    const int root = hand_root_link(desc);
    start.world.X_WB0 = pose.pre_grasp_X_WP * X[desc.palm.link].inverse() * X[root];
  }
  return start;
}

}  // namespace graspsim::pipeline
