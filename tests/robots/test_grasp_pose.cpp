// Grasp pose solver on graspsim's own robot: planner-like pinch and spherical grasps reach their contacts, respect
// the joint limits and do not penetrate; unreachable grasps are rejected with the reason.
#include "robots/grasp_pose.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "robot_test_util.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

const std::string kDir = std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/";

const RobotDescription& robot() {
  static const RobotDescription desc = load_robot_description(kDir + "graspsim_arm_hand.yaml");
  return desc;
}

// Contact in the object frame (inward normal), as the planner gives it.
Contact contact(HandPart part, const Eigen::Vector3d& p_O, const Eigen::Vector3d& n_O) {
  Contact c;
  c.part = part;
  c.position = p_O;
  c.normal = n_O.normalized();
  return c;
}

// Pinch as the planner lays it on a box: the thumb on one face, F1 and F2 side by side on the opposite face, all at
// one depth (here the box's mid height).
std::vector<Contact> box_pinch(double half, double spacing, double depth) {
  return {contact(HandPart::thumb, {0, half, depth}, {0, -1, 0}),
          contact(HandPart::finger1, {-0.5 * spacing, -half, depth}, {0, 1, 0}),
          contact(HandPart::finger2, {0.5 * spacing, -half, depth}, {0, 1, 0})};
}

// Spherical as the planner lays it on a cylinder: three fingertips 120 degrees apart around the axis at one depth.
std::vector<Contact> cylinder_spherical(double radius, double depth,
                                                 double phase = 0.0) {
  std::vector<Contact> out;
  const HandPart parts[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2};
  for (int k = 0; k < 3; ++k) {
    const double t = phase + M_PI / 2 + 2 * M_PI * k / 3;
    const Eigen::Vector3d r(std::cos(t), std::sin(t), 0);
    out.push_back(contact(parts[k], radius * r + Eigen::Vector3d(0, 0, depth), -r));
  }
  return out;
}

void expect_good_grasp(const GraspPose& g, const RobotDescription& d, std::span<const Contact> contacts,
                       bool with_arm) {
  EXPECT_TRUE(g.feasible) << g.reason;
  ASSERT_EQ(g.residuals.size(), contacts.size());
  for (const ContactResidual& r : g.residuals) {
    EXPECT_LE(r.distance_m, 0.002) << to_string(r.part);
    EXPECT_LT(r.normal_error_rad, 0.6) << to_string(r.part);  // the pads face their contacts (within ~35 degrees)
  }
  EXPECT_TRUE(within_limits(d.model, g.q, 1e-9));
  EXPECT_TRUE(within_limits(d.model, g.q_pre_grasp, 1e-9));
  EXPECT_GE(g.min_margin, 0.0);
  EXPECT_LE(g.penetration_m, 0.002) << g.deepest_link;
  EXPECT_EQ(g.arm_solved, with_arm);
  // The pads computed from the returned configuration agree with the residuals.
  const auto X = forward_kinematics(d.model, g.q);
  if (with_arm) {
    EXPECT_LT((X[d.palm.link].translation() - g.X_WP.translation()).norm(), 0.001);
    EXPECT_LT(rotation_error(g.X_WP.linear(), X[d.palm.link].linear()).norm(), 0.5 * M_PI / 180 + 1e-9);
    const auto Xpre = forward_kinematics(d.model, g.q_pre_grasp);
    EXPECT_LT((Xpre[d.palm.link].translation() - g.pre_grasp_X_WP.translation()).norm(), 0.001);
  }
  // Pre-grasp: the palm backed off along the approach direction (the palm normal at the grasp).
  EXPECT_GE(g.pre_grasp_distance_m, 0.03 - 1e-12);
  EXPECT_NEAR((g.X_WP.translation() - g.pre_grasp_X_WP.translation()).dot(g.approach_W), g.pre_grasp_distance_m, 1e-9);
  EXPECT_NEAR((g.X_WP.translation() - g.pre_grasp_X_WP.translation()).norm(), g.pre_grasp_distance_m, 1e-9);
  EXPECT_LT((g.X_WP.linear() * d.palm.normal - g.approach_W).norm(), 1e-9);
}

// The touch approach: every flexion joint opened or kept (never closed), within its limits, the arm and the palm as
// at the grasp; each finger's pad backed off from its grasp position along its contact's normal by
// touch_approach_m, and across the normal by at most max_sideways of that (a straight finger's pad moves across
// its link, which may meet a face at a slant). In the palm frame, which holds for a floating hand too.
void expect_touch_approach(const GraspPose& g, const RobotDescription& d, std::span<const Contact> contacts,
                           const Eigen::Isometry3d& X_WO, double max_sideways, const GraspPoseOptions& options = {}) {
  ASSERT_EQ(g.q_touch_approach.size(), d.model.nq);
  EXPECT_TRUE(within_limits(d.model, g.q_touch_approach, 1e-9));
  for (int qi : d.arm_q_indices()) EXPECT_EQ(g.q_touch_approach[qi], g.q[qi]);
  for (const FingerDescription& f : d.fingers)
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const int qi = d.model.joints[f.joints[k]].q_index;
      if (f.closing_sign[k] == 0) EXPECT_EQ(g.q_touch_approach[qi], g.q[qi]) << "a spread joint moved";
      else EXPECT_LE(f.closing_sign[k] * (g.q_touch_approach[qi] - g.q[qi]), 1e-12) << f.name << " closed";
    }
  const auto X = forward_kinematics(d.model, g.q), X_approach = forward_kinematics(d.model, g.q_touch_approach);
  const Eigen::Isometry3d X_PK = X[d.palm.link].inverse();
  EXPECT_TRUE(X_PK.isApprox(X_approach[d.palm.link].inverse(), 1e-12));
  const double length = options.touch_approach_m;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (g.residuals[i].part == HandPart::palm) continue;
    const int f = d.finger_of(g.residuals[i].part);
    Eigen::Vector3d p, p_approach, n;
    finger_pad_in_world(d, f, X, p, n);
    finger_pad_in_world(d, f, X_approach, p_approach, n);
    const Eigen::Vector3d moved_P = X_PK.linear() * (p_approach - p);
    const Eigen::Vector3d n_P = g.X_WP.linear().transpose() * (X_WO.linear() * contacts[i].normal);
    const double back = -moved_P.dot(n_P);
    EXPECT_NEAR(back, length, 1e-4) << to_string(g.residuals[i].part);
    EXPECT_LE((moved_P + back * n_P).norm(), max_sideways * length) << to_string(g.residuals[i].part);
  }
}

TEST(GraspPose, PinchOnASixCentimetreBoxReachesEveryContact) {
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(box, table);
  EXPECT_NEAR(X_WO.translation().z(), table.table_top_z + 0.03, 1e-9);
  const auto contacts = box_pinch(0.03, 0.03, 0.0);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  expect_good_grasp(g, d, contacts, true);
  expect_touch_approach(g, d, contacts, X_WO, 1.0, options);
  // Approached from above or the side, never from under the table.
  EXPECT_LT(g.approach_W.z(), 0.3);
}

TEST(GraspPose, AnArmLinkNearerTheTableThanItsClearanceMakesTheGraspInfeasible) {
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(box, table);
  const auto contacts = box_pinch(0.03, 0.03, 0.0);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose clear = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  ASSERT_TRUE(clear.feasible) << clear.reason;
  // The lowest arm link sample at the grasp, of the links standing over the table at the seed posture.
  const auto in_hand = [&d](int link) {  // the palm or below it
    for (;;) {
      if (link == d.palm.link) return true;
      const auto parent = std::find_if(d.model.joints.begin(), d.model.joints.end(),
                                       [link](const Joint& j) { return j.child_link == link; });
      if (parent == d.model.joints.end()) return false;
      link = parent->parent_link;
    }
  };
  const auto X_seed = forward_kinematics(d.model, default_arm_posture(d));
  const auto X_grasp = forward_kinematics(d.model, clear.q);
  double wrist_z = std::numeric_limits<double>::infinity();
  for (int l = 0; l < static_cast<int>(d.model.links.size()); ++l) {
    if (in_hand(l)) continue;
    const std::vector<LinkSample> samples = sample_links(d.model, {l}, 2 * options.sample_spacing_m);
    int link = -1;
    if (samples.empty() || lowest_sample_z(samples, X_seed, &link) <= table.table_top_z + 0.005) continue;  // pedestal
    wrist_z = std::min(wrist_z, lowest_sample_z(samples, X_grasp, &link));
  }
  ASSERT_GT(wrist_z, table.table_top_z + options.arm_table_clearance_m);
  // A clearance the arm cannot keep at this grasp: every pose the solver finds brings some arm link nearer.
  options.arm_table_clearance_m = wrist_z - table.table_top_z + 0.15;
  const GraspPose near = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  EXPECT_FALSE(near.feasible);
  EXPECT_NE(near.reason.find("table: at the "), std::string::npos) << near.reason;
  EXPECT_NE(near.reason.find("above the table top (min"), std::string::npos) << near.reason;
}

TEST(GraspPose, SphericalOnACylinderReachesEveryContact) {
  const RobotDescription& d = robot();
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.035, 0.10), "can");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(can, table);
  const auto contacts = cylinder_spherical(0.035, 0.02);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::spherical, contacts, can, X_WO, options);
  expect_good_grasp(g, d, contacts, true);
  expect_touch_approach(g, d, contacts, X_WO, 0.2, options);
  // The palm normal runs along the cylinder's axis, down onto its top.
  EXPECT_LT(g.approach_W.z(), -0.95);
}

TEST(GraspPose, PinchOnACylinderSideways) {
  const RobotDescription& d = robot();
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.035, 0.10), "can");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(can, table);
  // thumb at +y, F1/F2 at -y one above the other (the planner's pinch on a cylinder's side)
  const double r = 0.035;
  const std::vector<Contact> contacts = {contact(HandPart::thumb, {0, r, 0.0}, {0, -1, 0}),
                                                  contact(HandPart::finger1, {0, -r, 0.015}, {0, 1, 0}),
                                                  contact(HandPart::finger2, {0, -r, -0.015}, {0, 1, 0})};
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, can, X_WO, options);
  expect_good_grasp(g, d, contacts, true);
}

TEST(GraspPose, ThumbSupportedPinchOnABox) {
  // F1 and F2 oppose each other across the box (faces -y, +y), the thumb presses on the face between (-x: the
  // robot's side), all at one depth below the top.
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(box, table);
  const std::vector<Contact> contacts = {contact(HandPart::thumb, {-0.03, 0, 0.005}, {1, 0, 0}),
                                                  contact(HandPart::finger1, {0, 0.03, 0.005}, {0, -1, 0}),
                                                  contact(HandPart::finger2, {0, -0.03, 0.005}, {0, 1, 0})};
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::thumb_supported_pinch, contacts, box, X_WO, options);
  expect_good_grasp(g, d, contacts, true);
  expect_touch_approach(g, d, contacts, X_WO, 1.0, options);
}

// Palm-supported pinch as the planner lays it on a cylinder: the palm against the side in u (two palm contacts,
// above and below the depth), the thumb at angle(u) + 180 deg - wrap, F1 and F2 at angle(u) + 180 deg + wrap one
// above the other.
std::vector<Contact> cylinder_palm_pinch(double radius, double depth,
                                                  double u_angle, double wrap, double spacing) {
  auto side = [&](double angle, double z) {
    const Eigen::Vector3d r(std::cos(angle), std::sin(angle), 0);
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(radius * r + Eigen::Vector3d(0, 0, z), -r);
  };
  std::vector<Contact> out;
  const auto [pt, nt] = side(u_angle + M_PI - wrap, depth);
  out.push_back(contact(HandPart::thumb, pt, nt));
  const auto [p1, n1] = side(u_angle + M_PI + wrap, depth + 0.5 * spacing);
  out.push_back(contact(HandPart::finger1, p1, n1));
  const auto [p2, n2] = side(u_angle + M_PI + wrap, depth - 0.5 * spacing);
  out.push_back(contact(HandPart::finger2, p2, n2));
  for (double dz : {-0.01, 0.01}) {
    const auto [pp, np] = side(u_angle, depth + dz);
    out.push_back(contact(HandPart::palm, pp, np));
  }
  return out;
}

TEST(GraspPose, PalmSupportedPinchOnACylinderTouchesThePalm) {
  const RobotDescription& d = robot();
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.034, 0.102), "can");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(can, table);
  // The palm on the side facing the robot (u = -x), the fingertips wrapping round to 145 degrees from it (wrap
  // 35 degrees; on this 3.4 cm can the thumb's tip cannot curl back to the deepest wraps, 50-80 degrees).
  const auto contacts = cylinder_palm_pinch(0.034, 0.0, M_PI, 35 * M_PI / 180, 0.03);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::palm_supported_pinch, contacts, can, X_WO, options);
  expect_good_grasp(g, d, contacts, true);
  ASSERT_EQ(g.residuals.size(), 5u);
  EXPECT_EQ(g.residuals[3].part, HandPart::palm);
  EXPECT_LE(std::min(std::abs(g.residuals[3].distance_m), std::abs(g.residuals[4].distance_m)), 0.003);
  // Both palm contacts lie on one line of the can's side: the palm lies flat along it, not tilted onto one end.
  EXPECT_NEAR(g.residuals[3].distance_m, g.residuals[4].distance_m, 1e-4);
  EXPECT_GT(g.approach_W.x(), 0.9);  // the palm comes from the robot's side, along +x
}

TEST(GraspPose, MostPlannerLikePinchesOfASmallBoxAreFeasible) {
  // Pinch samples as the planner draws them on a 6 cm box: angle about the axis, depth below the top, F1-F2
  // spacing in [2, 5] cm. The hand opens and reaches for every one.
  const RobotDescription& d = robot();
  const double half = 0.03;
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(half, half, half)), "box");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO0 = place_object_on_table(box, table);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI), spacing(0.02, 0.05), depth(0.01, 0.05);
  int feasible = 0;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    Eigen::Isometry3d X_WO = X_WO0;
    X_WO.linear() = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const auto contacts = box_pinch(half, spacing(rng), half - depth(rng));
    GraspPoseOptions options;
    options.floor_z_W = table.table_top_z;
    const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
    feasible += g.feasible;
    if (g.feasible) {
      EXPECT_LE(g.max_residual_m, 0.002);
      EXPECT_LE(g.penetration_m, 0.002);
    }
  }
  EXPECT_GE(feasible, n - 1);
}

TEST(GraspPose, LinksThatPlanNoContactKeepTheirClearanceFromTheObject) {
  // Pinches of a tall, 7 cm wide box (a cereal box) 4-7 cm below its top, as the planner draws them: the proximal
  // links pass over the top edge. With the clearance none of them (nor the palm) comes nearer than most of it, as
  // they would otherwise take the squeeze meant for the pads; without it they are only kept out of the object.
  const RobotDescription& d = robot();
  const double half = 0.035, top = 0.1, kClearance_m = 0.003;
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.08, half, top)), "box");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(box, table);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> spacing(0.02, 0.05), depth(0.04, 0.075);
  double nearest_with = 1.0, nearest_without = 1.0;
  int compared = 0;
  for (int i = 0; i < 6; ++i) {
    const auto contacts = box_pinch(half, spacing(rng), top - depth(rng));
    GraspPoseOptions without;
    without.floor_z_W = table.table_top_z;
    GraspPoseOptions with = without;
    with.unplanned_clearance_m = kClearance_m;
    const GraspPose a = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, with);
    const GraspPose b = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, without);
    if (!a.feasible || !b.feasible) continue;
    ++compared;
    EXPECT_LE(a.max_residual_m, 0.002);
    EXPECT_TRUE(std::isfinite(a.unplanned_clearance_m));  // a primitive, links near it: distances are known
    EXPECT_FALSE(a.closest_unplanned_link.empty());
    EXPECT_EQ(a.closest_unplanned_link.find("pad"), std::string::npos) << "a pad is part of its fingertip";
    nearest_with = std::min(nearest_with, a.unplanned_clearance_m);
    nearest_without = std::min(nearest_without, b.unplanned_clearance_m);
  }
  ASSERT_GE(compared, 4);
  EXPECT_GE(nearest_with, 0.5 * kClearance_m);
  EXPECT_LT(nearest_without, nearest_with);
}

TEST(GraspPose, HandOnlyModeNeedsOnlyThePalmPose) {
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WO.translation() << 2.0, -1.0, 0.5;  // far out of the arm's reach: the hand floats
  const auto contacts = box_pinch(0.03, 0.03, 0.0);
  GraspPoseOptions options;
  options.solve_arm = false;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  expect_good_grasp(g, d, contacts, false);
}

TEST(GraspPose, HandOnlyDescriptionFloatsThePalm) {
  // graspsim_hand.yaml: the hand alone, palm_link the root (free-floating base), no arm joints.
  const RobotDescription hand = load_robot_description(kDir + "graspsim_hand.yaml");
  ASSERT_TRUE(hand.arm_joints.empty());
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.035, 0.10), "can");
  const Eigen::Isometry3d X_WO = place_object_on_table(can);
  const auto contacts = cylinder_spherical(0.035, 0.02, 0.7);
  const GraspPose g = solve_grasp_pose(hand, GraspType::spherical, contacts, can, X_WO);
  expect_good_grasp(g, hand, contacts, false);
  expect_touch_approach(g, hand, contacts, X_WO, 0.2);
  ASSERT_EQ(g.q.size(), 8);
  // The root is the palm: FK from the palm pose puts every pad on its contact.
  const auto X = forward_kinematics(hand.model, g.q, g.X_WP);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    Eigen::Vector3d p, n;
    finger_pad_in_world(hand, hand.finger_of(g.residuals[i].part), X, p, n);
    EXPECT_LE((p - X_WO * contacts[i].position).norm(), 0.002) << to_string(g.residuals[i].part);
  }
}

TEST(GraspPose, ContactsThirtyCentimetresApartAreRejectedAsUnreachable) {
  const RobotDescription& d = robot();
  const ObjectModel big = make_primitive_object(Primitive::box(Eigen::Vector3d(0.15, 0.15, 0.05)), "big");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(big, table);
  const auto contacts = box_pinch(0.15, 0.03, 0.0);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, big, X_WO, options);
  EXPECT_FALSE(g.feasible);
  EXPECT_NE(g.reason.find("contact"), std::string::npos) << g.reason;
  EXPECT_TRUE(g.reason.rfind("unreachable contact", 0) == 0 || g.reason.rfind("joint limit", 0) == 0) << g.reason;
  EXPECT_GT(g.max_residual_m, 0.02);  // the hand opens to about 20 cm: far beyond the 2 mm tolerance
}

TEST(GraspPose, ArmOutOfReachIsSaidApartFromAnIkFailure) {
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  TablePlacement far;
  far.object_xy_W = Eigen::Vector2d(1.5, 0.0);  // 1.5 m ahead: the arm reaches about 0.75 m
  const Eigen::Isometry3d X_WO = place_object_on_table(box, far);
  const auto contacts = box_pinch(0.03, 0.03, 0.0);
  GraspPoseOptions options;
  options.floor_z_W = far.table_top_z;
  options.arm_ik.max_restarts = 5;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  EXPECT_FALSE(g.feasible);
  // The target's distance from the arm's first joint beats the sum of the chain's offsets: no IK is tried.
  EXPECT_EQ(g.reason.rfind("out of reach: the palm target is ", 0), 0u) << g.reason;
  EXPECT_NE(g.reason.find("from the arm's first joint, which reaches "), std::string::npos) << g.reason;
  EXPECT_LE(g.max_residual_m, 0.002);  // the hand itself was fine
}

TEST(GraspPose, PenetratingGraspIsRejected) {
  // Contacts inside the box's faces by 1.5 cm: the pads can reach them only by sinking the fingers into the box.
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  const Eigen::Isometry3d X_WO = place_object_on_table(box);
  const auto contacts = box_pinch(0.015, 0.03, 0.0);
  GraspPoseOptions options;
  options.solve_arm = false;
  const GraspPose g = solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO, options);
  EXPECT_FALSE(g.feasible);
  EXPECT_TRUE(g.reason.rfind("penetration", 0) == 0 || g.reason.rfind("unreachable", 0) == 0) << g.reason;
}

TEST(GraspPose, IsDeterministic) {
  const RobotDescription& d = robot();
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.035, 0.10), "can");
  const Eigen::Isometry3d X_WO = place_object_on_table(can);
  const auto contacts = cylinder_spherical(0.035, 0.02, 0.3);
  const GraspPose a = solve_grasp_pose(d, GraspType::spherical, contacts, can, X_WO);
  const GraspPose b = solve_grasp_pose(d, GraspType::spherical, contacts, can, X_WO);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.X_WP.matrix(), b.X_WP.matrix());
  EXPECT_EQ(a.reason, b.reason);
}

TEST(GraspPose, UnknownPartsAndTypesAreErrors) {
  const RobotDescription& d = robot();
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.03, 0.03)), "box");
  const Eigen::Isometry3d X_WO = place_object_on_table(box);
  auto contacts = box_pinch(0.03, 0.03, 0.0);
  EXPECT_THROW(solve_grasp_pose(d, static_cast<GraspType>(99), contacts, box, X_WO), std::invalid_argument);
  contacts[1].part = HandPart::none;  // a part no finger is: the error names the contact and its (empty) part
  try {
    solve_grasp_pose(d, GraspType::pinch, contacts, box, X_WO);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact 1 names part ''"), std::string::npos) << e.what();
  }
}

// The BarrettHand (WAM testdata): each finger one flexion DOF, F1 and F2 parallel 5 cm apart at spread 0 and only
// farther apart with spread. Pinching a soup can (6.8 cm) the pads reach their contacts only tilted about 58
// degrees, so the 2 cm of distal link beyond each pad sinks 15 mm into the can; fingertips closer than 5 cm are
// beyond the spread's lower limit. The reasons say so (not "unreachable contact: the T pad 16 mm ...").
std::vector<Contact> can_pinch(double radius, double spacing, double z) {
  const double b = std::sqrt(radius * radius - 0.25 * spacing * spacing);
  return {contact(HandPart::thumb, {radius, 0, z}, {-1, 0, 0}),
          contact(HandPart::finger1, {-b, 0.5 * spacing, z}, {b, -0.5 * spacing, 0}),
          contact(HandPart::finger2, {-b, -0.5 * spacing, z}, {b, 0.5 * spacing, 0})};
}

TEST(GraspPose, BarrettHandPinchOfACanNamesThePenetrationAndTheSpreadLimit) {
  GRASPSIM_REQUIRE_WAM();
  const RobotDescription d = load_robot_description(test::wam_yaml());
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.034, 0.102), "can");
  const TablePlacement table;
  const Eigen::Isometry3d X_WO = place_object_on_table(can, table);
  GraspPoseOptions options;
  options.floor_z_W = table.table_top_z;
  options.solve_arm = false;
  const GraspPose wide = solve_grasp_pose(d, GraspType::pinch, can_pinch(0.034, 0.05, 0.01), can, X_WO, options);
  EXPECT_FALSE(wide.feasible);
  EXPECT_EQ(wide.reason.rfind("penetration: with every pad on its contact /finger", 0), 0u) << wide.reason;
  EXPECT_GT(wide.max_residual_m, 0.01);  // kept out of the can, a pad is far from its contact
  const GraspPose narrow = solve_grasp_pose(d, GraspType::pinch, can_pinch(0.034, 0.03, 0.01), can, X_WO, options);
  EXPECT_FALSE(narrow.feasible);
  EXPECT_EQ(narrow.reason.rfind("joint limit: /j00 at its lower limit", 0), 0u) << narrow.reason;
}

}  // namespace
}  // namespace graspsim
