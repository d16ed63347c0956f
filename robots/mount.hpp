#pragma once
// Composing robot models: a hand's model fixed to a link of an arm's model, so that a hand and an arm from two
// URDFs make one robot without a combined URDF written by hand (a robot description's `mount` key).
//
// Frames: A the arm link the hand is mounted on, H the hand model's root link; X_AH the hand root's pose in A
// (the mount offset). The result's root is the arm's root; W stays the arm's root frame. Units: m, rad.
#include <Eigen/Geometry>
#include <string>

#include "robots/robot_model.hpp"

namespace graspsim {

// The arm's links and joints, a fixed joint `mount_joint` from arm link `arm_link` to the hand's root link at
// X_AH, then the hand's links and joints; q is the arm's entries followed by the hand's (their q_index shifted
// by arm.nq), mimic leaders remapped. urdf_path is "<arm urdf> + <hand urdf>". std::invalid_argument when
// arm_link is no link of the arm, or a link or joint name (mount_joint included) occurs in both.
RobotModel mount_model(const RobotModel& arm, int arm_link, const RobotModel& hand, const Eigen::Isometry3d& X_AH,
                       const std::string& mount_joint);

}  // namespace graspsim
