#pragma once
// Private to the grasp pose solver: how far a refined hand pose is from its grasp, and the checks that decide it,
// each failure with a reason a person can act on.
//
// Checks, in order (the reason is the first failure's): 1. every pad within max_residual_m of its contact (a pad
// off its contact is explained by a polish without the penetration penalty: a pad that does not reach even so
// names the joint at its limit, if one is; when every pad reaches, the hand was kept out of the object at the
// pads' expense and the reason is that penetration); 2. the palm touching its nearest palm contact; 3. no hand
// link sample deeper than max_penetration_m in the object; 4. none below the floor; 5. the hand clear of itself.
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "robots/grasp_pose.hpp"
#include "robots/hand_chain.hpp"
#include "robots/link_samples.hpp"
#include "robots/pose_least_squares.hpp"

namespace graspsim::pose_detail {

// "12.3 mm": how the reasons print lengths given in metres.
std::string format_mm(double metres);

// What the checks of every candidate share.
struct CheckContext {
  const HandChain* hand = nullptr;
  std::span<const WorldContact> contacts;
  const PosedObjectDistance* object = nullptr;
  const std::vector<LinkSample>* coarse = nullptr;  // samples at options.sample_spacing_m
  const std::vector<LinkSample>* fine = nullptr;    // at half of it
  const std::vector<SampleGroup>* fine_groups = nullptr;
  const GraspPoseOptions* options = nullptr;
  Eigen::Vector3d n_P = Eigen::Vector3d::UnitZ();  // unit palm normal, palm frame
};

// Checks the hand of g (g.X_WP and g.q set, problem its finger assignment, stage1 its stage-1 solution) and fills
// g.residuals (input order), max_residual_m, margins and min_margin of the hand joints, penetration_m and
// deepest_link, self_collision_m and self_collision_links. Returns the first failure's reason, empty when every
// check passes.
std::string check_hand(const CheckContext& context, const PoseProblem& problem, const PoseState& stage1,
                       GraspPose& g);

}  // namespace graspsim::pose_detail
