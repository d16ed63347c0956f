#include "robots/mount.hpp"

#include <stdexcept>

namespace graspsim {

RobotModel mount_model(const RobotModel& arm, int arm_link, const RobotModel& hand, const Eigen::Isometry3d& X_AH,
                       const std::string& mount_joint) {
  if (arm_link < 0 || arm_link >= static_cast<int>(arm.links.size()))
    throw std::invalid_argument("the mount link is no link of the arm");
  for (const Link& link : hand.links)
    if (arm.link_index(link.name) >= 0)
      throw std::invalid_argument("link '" + link.name + "' is in both the arm's and the hand's URDF");
  for (const Joint& joint : hand.joints)
    if (arm.joint_index(joint.name) >= 0 || joint.name == mount_joint)
      throw std::invalid_argument("joint '" + joint.name + "' is in both the arm's and the hand's URDF");
  if (arm.joint_index(mount_joint) >= 0)
    throw std::invalid_argument("joint '" + mount_joint + "' (the mount joint) is already in the arm's URDF");

  RobotModel out = arm;
  out.name = arm.name + "+" + hand.name;
  out.urdf_path = arm.urdf_path + " + " + hand.urdf_path;
  const int link_shift = static_cast<int>(arm.links.size());
  const int mount = static_cast<int>(arm.joints.size());
  const int joint_shift = mount + 1;

  Joint fixed;
  fixed.name = mount_joint;
  fixed.type = JointType::fixed;
  fixed.parent_link = arm_link;
  fixed.child_link = link_shift + hand.root_link;
  fixed.X_PJ = X_AH;
  out.joints.push_back(fixed);
  out.links[arm_link].child_joints.push_back(mount);
  out.joints_in_topological_order.push_back(mount);

  for (Link link : hand.links) {
    if (link.parent_joint >= 0) link.parent_joint += joint_shift;
    for (int& j : link.child_joints) j += joint_shift;
    out.links.push_back(std::move(link));
  }
  out.links[link_shift + hand.root_link].parent_joint = mount;
  for (Joint joint : hand.joints) {
    joint.parent_link += link_shift;
    joint.child_link += link_shift;
    if (joint.q_index >= 0) joint.q_index += arm.nq;
    if (joint.mimic) joint.mimic->joint += joint_shift;
    out.joints.push_back(std::move(joint));
  }
  for (int j : hand.joints_in_topological_order) out.joints_in_topological_order.push_back(j + joint_shift);
  out.nq = arm.nq + hand.nq;
  return out;
}

}  // namespace graspsim
