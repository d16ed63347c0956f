#pragma once
// What a user writes for a robot (one YAML file per robot): how its URDF is an arm carrying a three-finger hand.
// Loading it checks it against the URDF and says exactly what does not match.
//
// YAML schema (paths relative to the YAML file):
//   name: graspsim_arm_hand
//   urdf: graspsim_arm_hand.urdf
//   mount: {urdf: hand.urdf, link: arm_link7, xyz: [0, 0, 0.02], rpy: [0, 0, 0], joint: hand_mount}
//                            # optional: a hand from a URDF of its own fixed to link `link` of `urdf` (the arm),
//                            # its root at xyz / rpy (URDF convention) in that link; the fixed joint is named
//                            # `joint` (default hand_mount). No combined URDF needed.
//   arm: {base_link: base_link, tool_link: palm_link}     # the chain the arm IK drives; tool_link = the palm
//                                                          # (base_link = tool_link: a hand without an arm)
//   palm: {link: palm_link, normal: [0,0,1], approach_offset: 0.0,  # palm normal (pointing out of the palm
//          patch: {center: [0,0,0.01], half_size: [0.04, 0.04]}}   # toward the object), patch in the palm link
//                                                          # (optional for an arm alone: its tool link, +z)
//   fingers:                                               # exactly three, one of them role thumb; or none
//                                                          # (absent): an arm alone, for `graspsim robot`'s
//                                                          # IK self-test, which cannot grasp
//     - name: F1
//       role: finger           # finger | thumb
//       joints: [f1_spread, f1_proximal, f1_distal]      # base to tip
//       closing: [0, 1, 1]      # per joint: +1 / -1 the sign that closes the finger, 0 for spread (no closing)
//       tip_link: f1_distal_link
//       pad: {offset: [0.03, 0, 0.008], normal: [0, 0, 1]}   # pad point and outward pad normal in tip_link
//   preshapes:                  # spread joint angles per grasp type (rad); joints not named stay at 0
//     pinch: {f1_spread: 0.0, f2_spread: 0.0}
//   couplings:                  # optional: finger joints driven by another finger joint, as URDF <mimic>
//     f1_distal: {leader: f1_proximal, ratio: 0.8, offset: 0.0}   # q_follower = ratio * q_leader + offset
//   effort_overrides: {/j01: 1.5}   # optional: N m limits replacing the URDF's (e.g. URDFs declaring 0)
//   package_paths: [..]              # optional extra package:// roots
//   ik: {position_tolerance: 0.001, max_restarts: 40}   # optional: the arm IK's grasping tolerance [m] and
//                                    # restart budget (ArmIkOptions; flags of `graspsim robot` override them)
//
// Grasp type names (preshape keys): pinch, spherical, thumb_supported_pinch, palm_supported_pinch (as parsed by
// grasp_type_from_string in objects/grasp.hpp, so hyphens may stand for underscores).
// A finger's joints may include mimic joints (the BarrettHand distal joints and its second spread joint).
// A finger's DOF is the number of its joints that are not mimic followers.
// Couplings are installed as mimics (Mimic::from_description), so forward kinematics, the solvers (which move
// leaders only), joint limits and the simulator (a gear between follower and leader) honour both alike. On load
// every mimic chain is resolved to follow an independent joint directly, and each leader's limits are narrowed
// to the values that keep all its followers within theirs (none: an error naming the coupling; for a URDF
// <mimic>, a warning, the limits left as given).
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "robots/robot_model.hpp"
#include "robots/urdf_loader.hpp"

namespace graspsim {

enum class FingerRole { finger, thumb };

struct FingerDescription {
  std::string name;
  FingerRole role = FingerRole::finger;
  std::vector<int> joints;       // indices into RobotModel::joints, base to tip
  std::vector<int> closing_sign; // +1 / -1 per joint: the direction that closes; 0 for spread joints
  int tip_link = -1;
  Eigen::Vector3d pad_offset = Eigen::Vector3d::Zero();  // pad point in the tip link frame [m]
  Eigen::Vector3d pad_normal = Eigen::Vector3d::UnitZ(); // unit outward pad normal in the tip link frame
};

struct PalmDescription {
  int link = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();       // unit, out of the palm toward the object, palm frame
  Eigen::Vector3d patch_center = Eigen::Vector3d::Zero();  // palm link frame [m]
  // Half extents [m] of the rectangular patch, in the plane through patch_center normal to `normal`, along
  // ex = the palm link's x axis projected onto that plane (its y axis when x is parallel to the normal) and
  // ey = normal x ex.
  Eigen::Vector2d patch_half_size = Eigen::Vector2d::Zero();
  double approach_offset = 0.0;  // [m] stand-off of the palm surface along normal (YAML palm.approach_offset)
};

struct RobotDescription {
  std::string name;
  std::string file;          // the YAML it was loaded from
  RobotModel model;
  int arm_base_link = -1;
  int arm_tool_link = -1;
  std::vector<int> arm_joints;  // moving joints from base to tool, in order
  PalmDescription palm;
  std::vector<FingerDescription> fingers;  // three, exactly one with role thumb
  std::map<GraspType, std::map<int, double>> preshapes;  // grasp type -> joint index -> angle
  // Loading went on despite these (e.g. a moving link without mass or inertia, which the simulator gives 1 g and
  // 1e-7 kg m^2, as ROS tools give a small default); the commands print them as warnings.
  std::vector<std::string> warnings;
  // The description's `ik` settings (unset: ArmIkOptions' defaults).
  std::optional<double> ik_position_tolerance_m;
  std::optional<int> ik_max_restarts;

  // False for an arm alone (no fingers): it has an IK self-test but cannot grasp.
  bool has_hand() const { return !fingers.empty(); }
  int thumb() const;                                  // index into fingers of the role-thumb finger
  int finger_index(const std::string& finger_name) const;  // -1 if absent
  // The finger a planner's hand part is: thumb = the role-thumb finger; finger1 / finger2 = the first / second
  // of the other two in description order. -1 for palm and none.
  int finger_of(HandPart part) const;
  // The inverse of finger_of: the hand part finger index `finger` plays (none for an index out of range).
  HandPart part_of_finger(int finger) const;
  // The robot's own name of a hand part: its finger's name (e.g. "T" for the WAM's thumb), "palm", or "".
  std::string part_name(HandPart part) const;
  std::vector<int> arm_q_indices() const;             // q entries of arm_joints, in order
  std::vector<int> hand_q_indices() const;            // q entries of all finger joints (mimic ones included)
  // q (size nq) with the preshape of grasp_type applied on top of `q` (unnamed joints keep their value; a type
  // without a preshape changes nothing), mimic followers derived. std::invalid_argument for a value that is no
  // GraspType.
  Eigen::VectorXd apply_preshape(GraspType grasp_type, const Eigen::VectorXd& q) const;
};

// Loads a robot description YAML and its URDF (urdf: relative to the YAML file). package_paths (e.g. the
// --package-path flags) are searched before the description's own package_paths and GRASPSIM_PACKAGE_PATH.
// effort_overrides replace model.joints[i].effort. Validation against the URDF: every link and joint named
// exists, the arm base is an ancestor of the tool link and the chain has moving joints, the palm link is the
// tool link or below it, exactly three fingers with unique names and exactly one thumb, each finger has joints
// that form a connected chain below the palm ending at tip_link, sizes of closing match joints, closing signs
// are -1/0/+1, normals are non-zero (normalised on load), preshape keys are known grasp types naming joints,
// couplings name finger joints (a follower no URDF mimic drives, a leader other than itself, a non-zero ratio)
// and form no cycle, a mount names an existing URDF and arm link and shares no link or joint name with the arm.
// Throws InputError(yaml file, what, line) naming the key and the offending value; URDF errors come as
// InputError naming the URDF.
// InputError(desc.file) unless the description has a hand: for the commands that grasp (plan --robot, validate).
void require_hand(const RobotDescription& desc);

RobotDescription load_robot_description(const std::string& path,
                                        const std::vector<std::string>& package_paths = {},
                                        const UrdfLoadOptions& urdf_options = {});

}  // namespace graspsim
