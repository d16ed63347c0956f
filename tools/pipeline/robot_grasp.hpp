#pragma once
// Planning for a robot: the two places where the planner's world meets a robot description.
//  - hand_geometry: the planner's HandGeometry measured on the robot, so preforms ask for what the fingers reach;
//  - solve_planned_grasp: a planned grasp (contacts in the object frame O) through the robot's grasp pose solver,
//    for the object at X_WO. This is the one call into robots/grasp_pose.hpp from the pipeline.
// Frames: W world (the robot's root link frame), O object, P palm link. Units: m, rad.
// Deterministic: hand_geometry sweeps a fixed grid; the solver's arm IK restarts come from options.seed.
#include "planner/planning.hpp"
#include "robots/grasp_pose.hpp"

namespace graspsim::pipeline {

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
//   cannot_make    unmakeable_grasp_types(robot).
HandGeometry hand_geometry(const RobotDescription& robot);

// The grasp types whose finger pattern the hand's joint ranges (couplings included) cannot set, with why. A
// pattern is the angles between the thumb's, F1's and F2's closing directions (each pad's outward normal in the
// palm plane, closing joints a quarter into their range): pinch and palm-supported pinch F1 and F2 at 180 degrees
// from the thumb; spherical all three 120 degrees apart; thumb-supported pinch F1 and F2 at 180 degrees, the
// thumb at 90 from each. A type whose best angle error over a grid of the spread joints' range exceeds 30
// degrees cannot be made. Deterministic.
std::vector<std::pair<GraspType, std::string>> unmakeable_grasp_types(const RobotDescription& robot);

}  // namespace graspsim::pipeline
