// The grip's targets and the hand-strength check: a pinch on a can with our arm's hand (the arm not solved), the
// grasp pose solved once. Targets scale with the weight and resist every test load with the safety margin; a hand
// too weak for them makes a force-closure grasp beyond its strength, while one that is not force closure is only
// scaled down.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "objects/scene.hpp"
#include "pipeline/grip_plan.hpp"
#include "planner/force_limited.hpp"

namespace graspsim::pipeline {
namespace {

struct CanPinch {
  RobotDescription robot;
  ObjectModel can;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  std::vector<Contact> contacts;
  GraspPose pose;
  std::vector<double> effort;  // per joint, the URDF's limits
};

// The thumb on one side of the can, F1 and F2 side by side on the other, 2 cm below its middle.
const CanPinch& can_pinch() {
  static const CanPinch setup = [] {
    CanPinch s;
    s.robot = load_robot_description(std::string(GRASPSIM_SOURCE_DIR) +
                                     "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
    s.can = make_primitive_object(Primitive::cylinder(0.034, 0.102), "can");
    const TablePlacement placement;
    s.X_WO = place_object_on_table(s.can, placement);
    const double r = 0.034;
    const Eigen::Vector3d c = s.can.virtual_primitive.primitive.pose.translation();
    const HandPart parts[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2};
    const Eigen::Vector3d offsets[] = {{-r, 0, -0.02}, {r * 0.94, 0.012, -0.02}, {r * 0.94, -0.012, -0.02}};
    for (int i = 0; i < 3; ++i) {
      Contact k;
      k.part = parts[i];
      k.position = c + offsets[i];
      k.normal = i == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d(-Eigen::Vector3d::UnitX());  // into the can
      k.friction = 0.5;
      s.contacts.push_back(k);
    }
    GraspPoseOptions options;
    options.floor_z_W = placement.table_top_z;
    options.solve_arm = false;
    s.pose = solve_grasp_pose(s.robot, GraspType::pinch, s.contacts, s.can, s.X_WO, options);
    for (const Joint& j : s.robot.model.joints) s.effort.push_back(j.effort);
    return s;
  }();
  return setup;
}

GripPrediction predict(const CanPinch& s, double mass_kg, const std::vector<double>& effort,
                       const std::vector<Contact>& contacts, const GripPolicy& policy = {}) {
  return predict_grip(contacts, s.pose, s.robot, s.X_WO, s.can.virtual_primitive.primitive.pose.translation(), mass_kg,
                      9.81, effort, policy);
}

// The contacts with one of them turned by `degrees` about the can's axis (a probe of the planner's kind).
std::vector<Contact> turned(const CanPinch& s, std::size_t which, double degrees) {
  std::vector<Contact> out = s.contacts;
  const Eigen::Vector3d c = s.can.virtual_primitive.primitive.pose.translation();
  const Eigen::AngleAxisd turn(degrees * M_PI / 180.0, Eigen::Vector3d::UnitZ());
  out[which].position = c + turn * (out[which].position - c);
  out[which].normal = turn * out[which].normal;
  return out;
}

TEST(PredictGrip, TargetsScaleWithTheWeightAndResistEveryLoadWithTheMargin) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  const GripPrediction light = predict(s, 0.1, s.effort, s.contacts);
  const GripPrediction heavy = predict(s, 0.2, s.effort, s.contacts);
  ASSERT_FALSE(light.scaled_to_strength) << light.strength_reason;
  ASSERT_FALSE(heavy.scaled_to_strength) << heavy.strength_reason;
  EXPECT_FALSE(heavy.beyond_hand_strength);
  EXPECT_TRUE(light.squeeze_cancels);
  ASSERT_EQ(light.contact_normal_force_n.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GT(light.contact_normal_force_n[i], 0.0);
    EXPECT_NEAR(heavy.contact_normal_force_n[i], 2.0 * light.contact_normal_force_n[i], 1e-9);
  }
  EXPECT_NEAR(heavy.strength_ratio, 2.0 * light.strength_ratio, 1e-9);  // torques are linear in the forces
  // The margin is 2 at 0.8 mu; at the real mu every load is resisted at least that well.
  EXPECT_GE(light.min_resisted_scale, 2.0 - 1e-9);
  EXPECT_NEAR(heavy.min_resisted_scale, light.min_resisted_scale, 1e-6);
}

TEST(PredictGrip, AForceClosureGraspWhoseTargetsTheHandCannotGiveIsBeyondItsStrength) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  const GripPrediction within = predict(s, 0.1, s.effort, s.contacts);
  ASSERT_GT(within.strength_ratio, 0.0);
  // A hand at 0.8 of the strength these targets need.
  std::vector<double> weak = s.effort;
  for (double& e : weak) e *= 0.8 * within.strength_ratio;
  const GripPrediction p = predict(s, 0.1, weak, s.contacts);
  EXPECT_TRUE(p.scaled_to_strength);
  EXPECT_TRUE(p.beyond_hand_strength);
  EXPECT_NE(p.strength_reason.find("effort limit"), std::string::npos) << p.strength_reason;
  // Scaled down to the hand's limits: the forces and the prediction by the same factor.
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(p.contact_normal_force_n[i], 0.8 * within.contact_normal_force_n[i], 1e-9);
  EXPECT_NEAR(p.min_resisted_scale, 0.8 * within.min_resisted_scale, 1e-9);
}

TEST(PredictGrip, AGraspThatIsNotForceClosureIsScaledToTheHandButStillSimulated) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  std::vector<Contact> frictionless = s.contacts;  // three frictionless contacts cannot resist a torque
  for (Contact& c : frictionless) c.friction = 0.0;
  std::vector<double> weak = s.effort;
  for (double& e : weak) e *= 1e-3;
  const GripPrediction p = predict(s, 0.1, weak, frictionless);
  EXPECT_TRUE(p.scaled_to_strength);
  EXPECT_FALSE(p.beyond_hand_strength);
  ASSERT_EQ(p.loads.back().name, "weak_direction");
  EXPECT_EQ(p.resisted_scale.back(), 0.0);
  EXPECT_EQ(p.min_resisted_scale, 0.0);
}

// Every pad pressing `degrees` downward: the squeeze alone needs tan(degrees) of friction on each pad.
std::vector<Contact> pressing_down(const std::vector<Contact>& contacts, double degrees) {
  std::vector<Contact> out = contacts;
  const double a = degrees * M_PI / 180.0;
  for (Contact& c : out) c.normal = Eigen::Vector3d(c.normal.x() * std::cos(a), 0.0, -std::sin(a));
  return out;
}

TEST(PredictGrip, AForceClosureGraspWhoseSqueezeNeedsMoreThanTheReducedFrictionIsBeyondTheHand) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  std::vector<double> strong = s.effort;  // a hand a hundred times as strong: only friction can be short
  for (double& e : strong) e *= 100.0;
  // 24 degrees: tan 24 = 0.45 is within mu = 0.5 (force closure) but beyond 0.8 mu = 0.4, where every pad can
  // only push the can down and nothing holds it up: no grip, however strong, has the margin.
  const GripPrediction steep = predict(s, 0.1, strong, pressing_down(s.contacts, 24.0));
  EXPECT_FALSE(steep.squeeze_cancels);
  EXPECT_NE(steep.loads.back().name, "weak_direction");  // force closure
  EXPECT_TRUE(steep.beyond_hand_strength);
  EXPECT_NE(steep.strength_reason.find("friction taken as 0.8 x mu"), std::string::npos) << steep.strength_reason;
  // 15 degrees: tan 15 = 0.27 leaves the reduced friction room for the squeeze and the loads.
  const GripPrediction shallow = predict(s, 0.1, strong, pressing_down(s.contacts, 15.0));
  EXPECT_TRUE(shallow.squeeze_cancels);
  EXPECT_FALSE(shallow.beyond_hand_strength) << shallow.strength_reason;
  EXPECT_GE(shallow.min_resisted_scale, 2.0 - 1e-9);
}

TEST(PredictGrip, ASqueezeThatCannotCancelPushesTheObjectNoMoreThanTheTableHolds) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  // The thumb turned 60 degrees: its push along the can's side is more than the pads' friction can take.
  const std::vector<Contact> contacts = turned(s, 0, 60.0);
  const double mass = 0.1, weight = mass * 9.81;
  GripPolicy on_table;
  on_table.table_friction = 0.5;
  const GripPrediction free = predict(s, mass, s.effort, contacts);
  const GripPrediction held = predict(s, mass, s.effort, contacts, on_table);
  ASSERT_EQ(held.loads.back().name, "weak_direction");  // not force closure
  EXPECT_FALSE(held.squeeze_cancels);
  // The net push of the targets, as the forces that push least with those normal forces.
  const auto net_push = [&](const GripPrediction& p) {
    std::vector<Contact> reduced = contacts;
    for (Contact& c : reduced) c.friction *= on_table.friction_factor;
    const BalancingForces b = least_push_squeeze(reduced, p.contact_normal_force_n, on_table.cone_edges,
                                                 s.can.virtual_primitive.primitive.pose.translation());
    Eigen::Vector3d net_W = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& f : b.forces) net_W += s.X_WO.linear() * f;
    return net_W;
  };
  const Eigen::Vector3d push_held = net_push(held), push_free = net_push(free);
  const double slides = on_table.unbalanced_push_fraction * on_table.table_friction *
                        (weight + std::max(-push_held.z(), 0.0));
  EXPECT_LE(push_held.head<2>().norm(), slides * (1.0 + 1e-6));
  EXPECT_LE(push_held.z(), on_table.unbalanced_push_fraction * weight * (1.0 + 1e-6));
  EXPECT_GT(push_free.head<2>().norm(), 2.0 * push_held.head<2>().norm());  // without the table: a harder shove
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(held.contact_normal_force_n[i] / free.contact_normal_force_n[i],
                held.contact_normal_force_n[0] / free.contact_normal_force_n[0], 1e-9);  // the same shape
}

TEST(PredictGrip, EveryFingerOfTheSqueezePressesAShareOfTheGrip) {
  const CanPinch& s = can_pinch();
  ASSERT_TRUE(s.pose.feasible) << s.pose.reason;
  // A probe the planner made on this can: the thumb and F1 nearly opposed, F2 turned 105 degrees towards F1 and
  // 13 mm lower. Its push cancels only through the others' friction about a lever of a fraction of a millimetre.
  const Eigen::Vector3d c = s.can.virtual_primitive.primitive.pose.translation();
  std::vector<Contact> probe = s.contacts;
  const Eigen::Vector3d p[] = {{0.031020616615883085, -0.013918381542779983, 0.02689175992958057},
                               {-0.033874163379505134, -0.002922508398378628, 0.026891759929580577},
                               {-0.02112920017282103, -0.026637509269015012, 0.014206537628361996}};
  const Eigen::Vector3d n[] = {{-0.9123710769377378, 0.40936416302294065, 0.0},
                               {0.9962989229266215, 0.08595612936407729, 0.0},
                               {0.6214470639065005, 0.7834561549710294, 0.0}};
  for (std::size_t i = 0; i < 3; ++i) {
    probe[i].position = c + p[i];
    probe[i].normal = n[i];
  }
  const GripPolicy policy;
  GripPolicy unbounded;
  unbounded.max_squeeze_ratio = std::numeric_limits<double>::infinity();
  const GripPrediction bounded = predict(s, 0.1, s.effort, probe, policy);
  const GripPrediction lopsided = predict(s, 0.1, s.effort, probe, unbounded);
  const auto spread = [](const GripPrediction& g) {
    const auto [least, most] = std::minmax_element(g.contact_normal_force_n.begin(), g.contact_normal_force_n.end());
    return *most / *least;
  };
  EXPECT_TRUE(lopsided.squeeze_cancels);
  EXPECT_GT(spread(lopsided), policy.max_squeeze_ratio);  // F2 would press with next to nothing
  EXPECT_FALSE(bounded.squeeze_cancels);
  EXPECT_LE(spread(bounded), policy.max_squeeze_ratio);
}

}  // namespace
}  // namespace graspsim::pipeline
