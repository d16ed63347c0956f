#pragma once
// Joins the planner and the robot for the command line: is a planned grasp feasible for a robot, and how.
// (Neither library knows the other; only tools/ sees both.)
#include <nlohmann/json.hpp>
#include <string>

#include "planner/planning.hpp"
#include "robots/grasp_pose.hpp"

namespace graspsim::cli {

// graspsim's own arm + hand description: $GRASPSIM_ROBOT if set, else the one in this source tree.
std::string default_robot_path();

// Solves the grasp pose of a planned candidate for the object at X_WO. Infeasibility (including an arm IK that
// did not converge when the arm is solved, or a contact naming a part the robot lacks) is a value with a reason.
GraspPose solve_planned_grasp(const RobotDescription& robot, const GraspCandidate& candidate, const ObjectModel& object,
                              const Eigen::Isometry3d& X_WO, const GraspPoseOptions& options);

// Summary of a solved grasp pose for JSON output (feasibility, reason, residuals, margins, palm pose, joints).
nlohmann::json grasp_pose_json(const RobotDescription& robot, const GraspPose& pose);

}  // namespace graspsim::cli
