#pragma once
// From the planner's and the robot's values to the renderer's GraspScene (sim/render/grasp_scene.hpp): the one
// place where plans, robot poses and pictures meet. Pure functions.
//
// Frames: W the world (the robot's root link frame), O the object frame at X_WO, P the palm link. Contacts come
// in O and go to W. Units: m, rad.
#include <Eigen/Geometry>
#include <vector>

#include "objects/scene.hpp"
#include "planner/planning.hpp"
#include "planner/preformed_grasp.hpp"
#include "robots/hand_description.hpp"
#include "sim/render/grasp_scene.hpp"

namespace graspsim::pipeline {

// The planner's view of a grasp (paper Fig. 5): the object at X_WO on its table, the virtual primitive as a
// wireframe, the preformed grasp's finger-prints (laid again from the candidate's parameters on the virtual
// primitive with `hand`) with their rays to the contacts, and the contacts with friction cones and normals.
GraspScene planned_grasp_scene(const PlannedGrasp& grasp, const Primitive& virtual_primitive, const HandGeometry& hand,
                               const Eigen::Isometry3d& X_WO, const TablePlacement& table);

// Links at and below the palm link: the hand (what a hand view frames, and what a floating hand draws).
std::vector<int> hand_links(const RobotDescription& robot);

// Link poses of the robot at q. With the arm solved this is forward kinematics and every link is drawn; otherwise
// (a floating hand, or a description without an arm) the hand links are moved so that the palm lands at its pose
// X_WP and only they are drawn.
struct RobotPoses {
  std::vector<Eigen::Isometry3d> X_WL;  // indexed like RobotModel::links
  std::vector<int> drawn_links;         // every link, or the hand links of a floating hand
};
RobotPoses robot_poses(const RobotDescription& robot, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                       bool arm_solved);

}  // namespace graspsim::pipeline
