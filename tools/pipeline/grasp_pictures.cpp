#include "pipeline/grasp_pictures.hpp"

#include <algorithm>

#include "robots/kinematics.hpp"

namespace graspsim::pipeline {

GraspScene planned_grasp_scene(const PlannedGrasp& grasp, const Primitive& virtual_primitive, const HandGeometry& hand,
                               const Eigen::Isometry3d& X_WO, const TablePlacement& table) {
  const GraspCandidate& candidate = grasp.candidate;
  GraspScene scene;
  scene.X_WO = X_WO;
  scene.table = table;
  scene.virtual_primitive = virtual_primitive;
  for (const Contact& c : candidate.contacts)
    scene.planned_contacts.push_back({X_WO * c.position, X_WO.linear() * c.normal, c.friction, c.part});

  // The prints again, from the candidate's parameters in the pattern's order.
  const PreformedGrasp pattern = make_preformed_grasp(candidate.type, virtual_primitive, hand);
  std::vector<double> values;
  for (const ParameterRange& range : pattern.parameters) {
    const auto it = std::find_if(candidate.params.begin(), candidate.params.end(),
                                 [&](const GraspParameter& p) { return p.name == range.name; });
    if (it == candidate.params.end()) return scene;  // not this pattern's sample: no prints to show
    values.push_back(it->value);
  }
  const FingerPrints prints = lay_finger_prints(pattern, values);
  if (!prints.valid()) return scene;
  for (std::size_t i = 0; i < prints.prints.size(); ++i) {
    const FingerPrint& print = prints.prints[i];
    PrintMark mark{print.part, X_WO * print.point, std::nullopt};
    // Prints and contacts come in the same order (thumb, F1, F2, then the palm's).
    if (i < candidate.contacts.size() && candidate.contacts[i].part == print.part)
      mark.ray_end_W = X_WO * candidate.contacts[i].position;
    scene.prints.push_back(mark);
  }
  return scene;
}

std::vector<int> hand_links(const RobotDescription& robot) {
  const RobotModel& model = robot.model;
  std::vector<int> links{robot.palm.link};
  for (std::size_t i = 0; i < links.size(); ++i)
    for (int joint : model.links[static_cast<std::size_t>(links[i])].child_joints)
      links.push_back(model.joints[static_cast<std::size_t>(joint)].child_link);
  return links;
}

RobotPoses robot_poses(const RobotDescription& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                       bool arm_solved) {
  RobotPoses poses;
  poses.X_WL = forward_kinematics(robot.model, q);
  if (arm_solved) {
    for (std::size_t l = 0; l < poses.X_WL.size(); ++l) poses.drawn_links.push_back(static_cast<int>(l));
    return poses;
  }
  const Eigen::Isometry3d shift = X_WP * poses.X_WL[static_cast<std::size_t>(robot.palm.link)].inverse();
  poses.drawn_links = hand_links(robot);
  for (int l : poses.drawn_links) poses.X_WL[static_cast<std::size_t>(l)] = shift * poses.X_WL[static_cast<std::size_t>(l)];
  return poses;
}

}  // namespace graspsim::pipeline
