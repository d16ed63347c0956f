#pragma once
// The candidate adapter: a solved grasp pose (robots/) turned into what the simulator executes (sim/): the palm
// pose in the object frame, finger joint values and closing signs, the arm joints at home and at the pre-grasp,
// and for a floating hand the base's start pose. The one place that fills a sim TrialGrasp.
//
// Frames: W world (the robot's root link frame), O object, P palm link, B the hand's root link (the floating base).
// Units: m, rad. A pure function of its arguments.
#include <Eigen/Geometry>

#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"
#include "sim/trial.hpp"
#include "sim/world_model.hpp"

namespace graspsim::pipeline {

struct TrialStart {
  TrialGrasp grasp;  // with the solver's pre-grasp (its distance shortened where the arm needs it)
  WorldStart world;  // the floating hand root's start pose in W; the grasp's joint values (welded spread joints)
};

// The link just below the last arm joint: the hand's root in floating-hand mode (the model root without an arm).
int hand_root_link(const RobotDescription& robot);

// The hand's structure as the simulator needs it, the same for every grasp: the palm link, each finger's joints
// and the closing sign of every joint (0: spread or not a finger joint).
TrialGrasp hand_structure(const RobotDescription& robot);

// pose: a feasible GraspPose of `robot` for the object at X_WO, solved with pre_grasp_opening_rad (the
// GraspPoseOptions value). floating_hand: no arm joints in the grasp; the hand root starts at the pre-grasp (palm
// at pose.pre_grasp_X_WP). q_arm_home: size nq (default_arm_posture), or empty for zeros at home.
TrialStart make_trial_start(const RobotDescription& robot, const GraspPose& pose, const Eigen::Isometry3d& X_WO,
                            bool floating_hand, const Eigen::VectorXd& q_arm_home, double pre_grasp_opening_rad);

}  // namespace graspsim::pipeline
