#include "grasp_feasibility.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace graspsim::cli {

std::string default_robot_path() {
  if (const char* env = std::getenv("GRASPSIM_ROBOT")) return env;
  return (std::filesystem::path(GRASPSIM_ROBOTS_DIR) / "graspsim_arm_hand" / "graspsim_arm_hand.yaml").string();
}

GraspPose solve_planned_grasp(const RobotDescription& robot, const GraspCandidate& candidate, const ObjectModel& object,
                              const Eigen::Isometry3d& X_WO, const GraspPoseOptions& options) {
  std::vector<GraspPoseContact> contacts;
  for (const Contact& c : candidate.contacts) contacts.push_back({c.part, X_WO * c.position, X_WO.linear() * c.normal});
  GraspPose pose;
  try {
    pose = solve_grasp_pose(robot, std::string(to_string(candidate.type)), contacts, object, X_WO, options);
  } catch (const std::invalid_argument& e) {  // the robot has no preshape or part for this grasp
    pose.feasible = false;
    pose.reason = e.what();
    return pose;
  }
  const bool arm_wanted = options.solve_arm && !robot.arm_joints.empty();
  if (pose.feasible && arm_wanted && !pose.arm_solved) {
    pose.feasible = false;
    pose.reason = "arm IK did not converge";
  }
  return pose;
}

nlohmann::json grasp_pose_json(const RobotDescription& robot, const GraspPose& pose) {
  using nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json residuals = json::array();
  for (const ContactResidual& r : pose.residuals)
    residuals.push_back({{"part", r.part}, {"distance_m", r.distance_m}, {"normal_error_rad", r.normal_error_rad}});
  json joints = json::object();
  if (pose.q.size() == robot.model.nq)
    for (const Joint& j : robot.model.joints)
      if (j.q_index >= 0) joints[j.name] = pose.q[j.q_index];
  const Eigen::Quaterniond rotation(pose.X_WP.linear());
  return {{"feasible", pose.feasible},
          {"reason", pose.reason.empty() ? json(nullptr) : json(pose.reason)},
          {"max_residual_m", pose.max_residual_m},
          {"min_joint_margin", pose.min_margin},
          {"penetration_m", pose.penetration_m},
          {"arm_solved", pose.arm_solved},
          {"palm_pose", {{"xyz", vec(pose.X_WP.translation())},
                         {"quaternion_wxyz", json::array({rotation.w(), rotation.x(), rotation.y(), rotation.z()})}}},
          {"approach", vec(pose.approach_W)},
          {"residuals", residuals},
          {"joints", joints}};
}

}  // namespace graspsim::cli
