#pragma once
// Private to the grasp pose solver: the hand as the solver moves it, i.e. the palm link and every link below it,
// placed from a palm pose X_WP and hand joints q without the arm.
//
// Frames: W world, P the palm link (RobotDescription::palm.link). Units: m, rad.
#include <Eigen/Geometry>
#include <vector>

#include "robots/hand_description.hpp"

namespace graspsim::pose_detail {

struct HandChain {
  const RobotDescription* desc = nullptr;  // outlives the chain
  int palm = -1;                // link index of the palm
  std::vector<int> links;       // the palm and every link below it, in link order
  std::vector<int> free_q;      // hand q entries the solver moves (mimic leaders), in finger order
  std::vector<int> free_joint;  // joint index of each free_q entry
  std::vector<int> closing;     // closing sign of each free_q entry (0: spread)
  Eigen::VectorXd lower, upper; // joint limits per q entry (all of q)
};

HandChain make_hand_chain(const RobotDescription& desc);

// Link poses in W with the palm at X_WP; only the hand's links are moved there (the arm's joint values in q do
// not matter to them), the other entries are forward kinematics of q.
std::vector<Eigen::Isometry3d> hand_poses(const HandChain& hand, const Eigen::VectorXd& q,
                                          const Eigen::Isometry3d& X_WP);

// q with free entry i set to value clamped into its limits (mimic followers not derived).
Eigen::VectorXd set_free(const HandChain& hand, Eigen::VectorXd q, int i, double value);

}  // namespace graspsim::pose_detail
