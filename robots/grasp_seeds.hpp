#pragma once
// Private to the grasp pose solver: where the least squares starts. Palm orientations from the contacts, the palm
// placed over them, fingers at the preshape straight, half-closed (and wrapped for palm grasps), and which of the
// two non-thumb fingers takes which contact.
//
// Frames: W world, P palm link. Normals n_W point into the object.
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "objects/grasp.hpp"
#include "robots/hand_chain.hpp"
#include "robots/pose_least_squares.hpp"

namespace graspsim::pose_detail {

// The hand at its preshape, in the palm frame.
struct PalmLayout {
  Eigen::Vector3d n_P = Eigen::Vector3d::UnitZ();  // unit palm normal
  Eigen::Vector3d u_P = Eigen::Vector3d::UnitX();  // unit finger-to-thumb direction (from the other fingers' bases
                                                   // to the thumb's), perpendicular to n_P
  Eigen::Vector3d y_P = Eigen::Vector3d::UnitY();  // n_P x u_P
  std::vector<Eigen::Vector3d> base_P;             // per finger: the origin of its first joint
  int thumb = -1;                                  // finger index of the thumb
  std::vector<int> non_thumb;                      // the other fingers, in description order
};

PalmLayout palm_layout(const HandChain& hand, const Eigen::VectorXd& q_preshape);

struct PalmOrientation {
  Eigen::Vector3d a_W;  // palm normal in W (the approach direction)
  Eigen::Vector3d x_W;  // finger-to-thumb direction wanted in W
};

// Palm orientations to start from, most promising first, none within 10 degrees of an earlier one: the palm
// normal along the palm contacts' summed normal; for spherical grasps +-the normal of the first three finger
// contacts' plane (these lowest z first); then 8 directions round the finger-to-thumb axis (the thumb contact's
// outward direction), from above first, then from the arm's side. With a floor (floor_z_W finite) none pointing up
// (a_W.z > 0.2). Never empty.
std::vector<PalmOrientation> palm_orientations(const PoseProblem& problem, int thumb_contact, GraspType grasp_type,
                                               double floor_z_W);

// Up to max(1, max_seeds) starts: each orientation with the fingers straight and half-closed (palm grasps: also
// fully closed), the palm placed so that the pads' mean meets the finger contacts' centroid.
std::vector<PoseState> seed_states(const PoseProblem& problem, std::span<const PalmOrientation> orientations,
                                   const PalmLayout& layout, const Eigen::VectorXd& q_preshape, int max_seeds);

// One problem per seed, its posture reference the seed; the two non-thumb fingers swap contacts when the contacts
// lie mirrored to the hand at that seed (symmetric fingers such as F1 and F2 of a BarrettHand-like hand).
std::vector<PoseProblem> assign_fingers(const PoseProblem& problem, std::span<const PoseState> seeds,
                                        const PalmLayout& layout);

}  // namespace graspsim::pose_detail
