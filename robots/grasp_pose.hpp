#pragma once
// Grasp pose solver: turns a planned grasp (contacts naming hand parts, on an object at a known pose) into a
// palm pose and every finger joint such that the finger pads reach their contacts, then the arm joints for that
// palm pose, plus a pre-grasp pose backed off along the approach direction.
//
// Frames (monograms): W world (= the robot's root link frame; for a hand-only description, the frame the free palm
// moves in), P the palm link frame (RobotDescription::palm.link), O the object frame. Units: m, rad.
// Contacts come in O (objects/grasp.hpp) and are moved to W inside. Contact convention (as the planner's): n_W is
// the unit INWARD normal, pointing into the object (the direction the finger pushes). A finger pad faces its
// contact when its outward pad normal equals n_W; the palm patch faces a palm contact when the palm normal equals
// n_W.
//
// Method:
//  1. Seeds: palm orientations from the contacts (the palm normal along the palm contacts' mean normal; for
//     spherical grasps perpendicular to the contacts' plane; otherwise round the thumb's normal, which sets the
//     palm's finger-to-thumb axis), ranked top-down first, then from the arm's side; never from under the table
//     (floor_z_W). The palm is placed so the pads' mean meets the contacts' centroid; fingers at the preshape,
//     straight, half-closed (and wrapped for palm grasps). Symmetric fingers (F1, F2) swap contacts when the
//     contacts lie mirrored to the hand.
//  2. Stage 1: Levenberg-Marquardt (forward-difference Jacobian) over the palm pose (6) and the hand's free
//     joints, joint limits by projection: pads onto contacts, pad normals facing n_W (weight normal_weight_m),
//     palm onto the palm contacts (flat on those that share a plane), a weak pull to the seed posture.
//  3. Stage 2, in order of cost, for seeds whose pads came within 2 x max_residual_m: a penalty on link surface
//     samples inside the object or below the floor (with a dead zone of max_penetration_m / 4), then a polish
//     with the normal and posture weights divided by 10.
//  4. Checks, in this order, giving the reason of the first failure: pad residuals (with the joint at its limit,
//     if one is), the palm touching, penetration, the table, self-collision of the hand, arm IK of the grasp
//     and of the pre-grasp (backed off 100%, 60% or 30% of pre_grasp_distance_m), arm links in the object, arm
//     links over the table at the grasp and the pre-grasp (arm_table_clearance_m). A pad
//     off its contact is explained by a polish without the penetration penalty: a pad that does not reach even so
//     names the limit (a joint at its limit, a spread a finger mimics included); when every pad reaches, the hand
//     was kept out of the object at the pads' expense and the reason is "penetration: with every pad on its
//     contact LINK is D inside the object ...". The
//     first seed passing every check wins; otherwise the first one refined is reported, infeasible.
//  5. The touch approach the fingers close through (q_touch_approach): each finger's pad backed off
//     touch_approach_m along its contact's normal, its flexion joints opened only (robots/README.md).
// Deterministic (the arm IK's restarts come from a generator seeded with options.seed).
// Each stage is a file of its own: grasp_seeds (1), pose_least_squares (2, 3), grasp_checks (4 up to the arm),
// link_samples (the surface samples of 3 and 4); grasp_pose.cpp runs them, the pre-grasp, the touch approach and
// the arm IK.
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/object_model.hpp"
#include "objects/scene.hpp"  // TablePlacement, place_object_on_table: the scene callers place objects in
#include "robots/hand_description.hpp"
#include "robots/ik.hpp"
#include "robots/link_samples.hpp"  // robot_penetration, hand_self_collision

namespace graspsim {

// Arm posture used to seed the arm IK and as its null-space posture: the hand held above the table, palm down
// (our robot: {0, 0.6, 0, 1.6, 0, 0.9, 0}). Size nq; hand entries zero. Empty when the description has no arm.
Eigen::VectorXd default_arm_posture(const RobotDescription& desc);

struct GraspPoseOptions {
  double max_residual_m = 0.002;      // feasible: every finger pad within this of its contact
  double max_penetration_m = 0.002;   // feasible: no link surface sample deeper than this inside the object
  double palm_gap_tolerance_m = 0.003;  // palm contacts: the nearest one within this of the patch plane
  double normal_weight_m = 0.01;      // least-squares weight of a unit normal difference, in metres
  double posture_weight_m = 0.0005;   // pull of the hand joints toward the seed, metres per radian
  double penetration_weight = 3.0;    // stage 2: residual per metre of depth of a link sample inside the object
  // Palm contacts sharing a normal (a face, a cylinder's side): residual per metre by which one's gap above the
  // palm patch exceeds the nearest one's, so the palm lies flat on them (within a few hundredths of a degree).
  double flat_palm_weight = 10.0;
  // Stage 2: links that plan no contact (the proximal finger links, the palm of a pinch) are kept this far from
  // the object (on primitives; meshes give no distance outside), so that they do not reach it first when the
  // fingers close and take the squeeze meant for the pads. Off (0) by default: on our hand, 3 mm makes the
  // proximal links stay off, and the spring grip alone on the fingertips then holds fewer box pinches.
  double unplanned_clearance_m = 0.0;
  int max_iterations = 150;           // per seed (stage 1); stage 2 uses a third of it
  int max_seeds = 12;                 // palm orientations x 2 finger starts; refined in order of stage-1 cost until
                                      // one passes every check
  int max_refined = 4;                // seeds taken through the penetration stage and the checks, at most
  double sample_spacing_m = 0.004;    // link surface samples for the penetration checks (final check: half)
  // A horizontal plane (e.g. the table top, TablePlacement::table_top_z) that no hand link may go below; -inf: none.
  double floor_z_W = -std::numeric_limits<double>::infinity();
  // Arm links over the table stay this far above floor_z_W at the grasp and at the pre-grasp: the approach
  // between the two, tracked with some lag, must not drag the wrist over the table.
  double arm_table_clearance_m = 0.005;
  double pre_grasp_distance_m = 0.10; // pre-grasp: palm backed off along the approach direction by this
  double pre_grasp_opening_rad = 0.35;  // pre-grasp: flexion joints opened by this (within limits)
  // Touch approach: each finger's pad backed off from where it is at the grasp by this along its contact's
  // normal. Closing through it, a pad meets the object along the normal, where planned, rather than sweeping
  // across the surface and touching it early, millimetres off (with a joint at its limit, often).
  double touch_approach_m = 0.01;
  bool solve_arm = true;              // run the arm IK (ignored when the description has no arm joints)
  ArmIkOptions arm_ik;                // X_LT is set by the solver (tool link to palm link)
  Eigen::VectorXd q_arm_seed;         // size nq: arm seed and posture; empty: default_arm_posture
  std::uint64_t seed = 1;             // arm IK restarts
};

struct ContactResidual {
  HandPart part = HandPart::none; // the part that reaches the contact: a finger (F1 and F2 exchanged when the
                                  // contacts lie mirrored to the hand) or palm; its robot name: desc.part_name(part)
  double distance_m = 0.0;        // finger: pad point to contact [m]; palm: signed height of the contact above
                                  // the patch plane (0 touching, > 0 a gap; the nearest palm contact must touch)
  double normal_error_rad = 0.0;  // angle between the pad outward normal (palm normal) and n_W
  Eigen::Vector3d p_W_pad = Eigen::Vector3d::Zero();  // where the pad (patch point nearest the contact) is
};

struct JointMargin {
  std::string joint;
  double value = 0.0;    // [rad or m]
  double margin = 0.0;   // distance to the nearer limit (negative: outside) [rad or m]
};

struct GraspPose {
  bool feasible = false;
  std::string reason;                 // empty when feasible; otherwise why not (the first failed check)
  GraspType grasp_type = GraspType::pinch;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();   // palm link pose at the grasp
  Eigen::VectorXd q;                  // full configuration (nq): arm joints (if solved) and hand joints
  Eigen::Vector3d approach_W = Eigen::Vector3d::UnitZ();    // unit direction the palm moves in along the approach
  Eigen::Isometry3d pre_grasp_X_WP = Eigen::Isometry3d::Identity();  // X_WP moved by -pre_grasp_distance * approach
  double pre_grasp_distance_m = 0.0;  // options.pre_grasp_distance_m, or 60% / 30% of it where the arm needs that
  Eigen::VectorXd q_pre_grasp;        // hand opened by pre_grasp_opening_rad, arm (if solved) for pre_grasp_X_WP
  // q with each finger's flexion joints opened (never closed; within limits; spread joints kept) so that its pad
  // lies touch_approach_m back from its grasp position along its contact's normal, as near as opening alone
  // brings it; the arm and so the palm as at the grasp.
  Eigen::VectorXd q_touch_approach;
  std::vector<ContactResidual> residuals;  // one per input contact, in input order (palm contacts included)
  double max_residual_m = 0.0;        // over finger contacts
  std::vector<JointMargin> margins;   // hand joints (free, in finger order), then arm joints
  double min_margin = 0.0;            // smallest of margins
  double penetration_m = 0.0;         // deepest link surface sample inside the object at the grasp [m]
  std::string deepest_link;           // link of that sample (empty if none inside)
  double self_collision_m = 0.0;      // deepest hand link sample inside another hand link (not parent-child) [m]
  std::string self_collision_links;   // "A inside B" for that sample
  double approach_penetration_m = 0.0;  // same for the opened hand along the full approach line (informative)
  // Nearest a link planning no contact comes to the object at the grasp [m] (negative: inside; +inf when nothing
  // is measurable: a mesh object gives only depths), and that link's name.
  double unplanned_clearance_m = std::numeric_limits<double>::infinity();
  std::string closest_unplanned_link;
  bool arm_solved = false;            // arm IK converged (always false without an arm or when not asked)
  double arm_position_error_m = 0.0, arm_orientation_error_rad = 0.0;
  double cost = 0.0;                  // final least-squares cost of the chosen seed
  int seeds_tried = 0;
};

// Solves the grasp: the planner's contacts (object frame O, normals into the object, each naming its hand part)
// on the object at X_WO. Contacts go to W as p_W = X_WO * position, n_W = X_WO.linear() * normal. Hand parts map
// to fingers by RobotDescription::finger_of. Never throws on an infeasible grasp: the result says why. Throws
// std::invalid_argument for a grasp_type value that is no GraspType, a part that is neither a finger nor the palm
// (HandPart::none), two contacts for one finger or no finger contact.
GraspPose solve_grasp_pose(const RobotDescription& desc, GraspType grasp_type, std::span<const Contact> contacts,
                           const ObjectModel& object, const Eigen::Isometry3d& X_WO,
                           const GraspPoseOptions& options = {});

}  // namespace graspsim
