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

namespace graspsim::pipeline {

struct TrialStart {
  TrialGrasp grasp;
  Eigen::Isometry3d X_WB0 = Eigen::Isometry3d::Identity();  // floating hand: the hand root's start pose in W
  double pre_grasp_distance_m = 0.0;  // the solver's back-off for this grasp (shortened where the arm needs it)
};

// The link just below the last arm joint: the hand's root in floating-hand mode (the model root without an arm).
int hand_root_link(const RobotDescription& robot);

// pose: a feasible GraspPose of `robot` for the object at X_WO. floating_hand: no arm joints in the grasp; the
// hand root starts at the pre-grasp (palm at pose.pre_grasp_X_WP). q_arm_home: size nq (default_arm_posture),
// or empty for zeros at home.
TrialStart make_trial_start(const RobotDescription& robot, const GraspPose& pose, const Eigen::Isometry3d& X_WO,
                            bool floating_hand, const Eigen::VectorXd& q_arm_home);

}  // namespace graspsim::pipeline
