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

// The planner's hand geometry measured on the robot (pinch preshape, each finger's closing joints swept over a
// grid within their limits), so that preforms ask for what the fingers can reach:
//   finger_length  the depth below the palm patch that the thumb and every finger reach with the pad facing
//                  sideways and inward (|pad normal . palm normal| < 0.5, pressing toward the palm's centre
//                  line), i.e. how far down a hand from the top pinches;
//   max_aperture   the widest distance between the thumb's pad and a finger's pad facing each other;
//   finger_spacing the distance between the two fingers' pads, straight;
//   palm_width     twice the largest distance of a finger's base from the palm patch centre, across the palm;
//   fingertip_width the closest the two fingers' pads come over their spread range (at least the default).
// Deterministic.
HandGeometry hand_geometry(const RobotDescription& robot);

// Summary of a solved grasp pose for JSON output (feasibility, reason, residuals, margins, palm pose, joints).
nlohmann::json grasp_pose_json(const RobotDescription& robot, const GraspPose& pose);

}  // namespace graspsim::cli
