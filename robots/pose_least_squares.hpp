#pragma once
// Private to the grasp pose solver: the least-squares problem over the palm pose X_WP (6) and the hand's free
// joints, and its Levenberg-Marquardt solver.
//
// Residual rows, in order: per finger target 3 rows pad point - contact point [m] and 3 rows
// normal_weight_m * (pad outward normal - n_W); with palm contacts 6 rows (the gap of the palm contact highest
// above the patch plane, the contacts' centroid outside the patch in ex and ey, normal_weight_m * (palm normal -
// mean contact normal)) and one per palm contact (flat_palm_weight * its gap less the nearest one's for a contact
// whose normal is within 5 degrees of the mean, else 0); per free joint posture_weight_m * (q - q_ref); with link
// samples (stage 2) one row per sample, penetration_weight * (depth in the object or below floor_z, minus a dead
// zone of max_penetration_m / 4); a sample of a link that is to stay clear (keep_clear) is penalised from
// unplanned_clearance_m outside the object on (on a primitive; a mesh gives no distance outside, so there only
// its depth counts).
// Frames: W world, P palm link. Contact normals n_W point into the object.
#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/signed_distance.hpp"
#include "robots/hand_chain.hpp"
#include "robots/link_samples.hpp"

namespace graspsim::pose_detail {

// One planned contact moved to W: p_W = X_WO * position, n_W = X_WO.linear() * normal (as given, not renormalised).
struct WorldContact {
  HandPart part = HandPart::none;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
};

struct FingerTarget {
  int finger = -1;   // index into RobotDescription::fingers
  int contact = -1;  // index into the contacts
  Eigen::Vector3d p_W, n_W;  // n_W unit
};

struct LeastSquaresWeights {
  double normal_weight_m = 0.01;     // see GraspPoseOptions
  double posture_weight_m = 0.0005;
  double penetration_weight = 3.0;
  double max_penetration_m = 0.002;  // sets the dead zone of the sample rows
  double unplanned_clearance_m = 0.0;  // see GraspPoseOptions
  double flat_palm_weight = 10.0;
};

struct PoseProblem {
  const HandChain* hand = nullptr;
  std::vector<FingerTarget> fingers;
  std::vector<int> palm_contacts;                   // indices into contacts
  std::span<const WorldContact> contacts;
  const PosedObjectDistance* object = nullptr;
  const std::vector<LinkSample>* samples = nullptr;  // stage 2 only
  const std::vector<SampleGroup>* groups = nullptr;
  double floor_z = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd q_ref;                            // posture reference (the seed)
  LeastSquaresWeights weights;
  // Per RobotModel link: the link plans no contact (a proximal finger link, the palm of a pinch), so its samples
  // keep weights.unplanned_clearance_m from the object. Empty: none.
  std::vector<bool> keep_clear;

  // Rows of the residual: all, or with the sample rows restricted to `active`.
  int size(const std::vector<int>* active = nullptr) const;
  double dead_zone() const { return 0.25 * weights.max_penetration_m; }  // contacts touching are not pushed off
  // Samples near the object's surface or the floor (within 3 mm of being penalised): the rows the Jacobian needs.
  std::vector<int> active_samples(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q) const;
  Eigen::VectorXd residual(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q,
                           const std::vector<int>* active = nullptr) const;

  bool kept_clear(int link) const { return !keep_clear.empty() && keep_clear[static_cast<std::size_t>(link)]; }
  // A sample of this link is penalised from weights.unplanned_clearance_m outside the object on.
  bool clears(int link) const { return kept_clear(link) && weights.unplanned_clearance_m > 0.0; }

 private:
  double sample_penalty(const Eigen::Vector3d& p_W, int link) const;

};

// Finger targets and palm contacts of the contacts (in order). thumb_contact gets the thumb's contact index (-1:
// none). Throws std::invalid_argument for a part that is neither a finger of desc nor the palm, two contacts for
// one finger, or no finger contact.
PoseProblem make_pose_problem(const HandChain& hand, std::span<const WorldContact> contacts, int* thumb_contact);

struct PoseState {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
  double cost = std::numeric_limits<double>::infinity();  // squared norm of the full residual
};

// X * (a translation d[0..2], then a rotation by the rotation vector d[3..5]): a step in the palm frame.
Eigen::Isometry3d perturb(const Eigen::Isometry3d& X, const Eigen::Matrix<double, 6, 1>& d);

// Levenberg-Marquardt from s for at most `iterations` iterations: forward-difference Jacobian (1e-6 steps; link
// sample rows only for active samples), steps limited to 2 cm and 0.3 rad, joint limits by projection, stopping
// after 3 iterations improving the cost by less than 1e-6 relatively. Deterministic.
PoseState levenberg_marquardt(const PoseProblem& problem, PoseState s, int iterations);

}  // namespace graspsim::pose_detail
