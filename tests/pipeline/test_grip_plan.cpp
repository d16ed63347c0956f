// The grip's targets and the hand-strength check: a pinch on a can with our arm's hand (the arm not solved), the
// grasp pose solved once. Targets scale with the weight and resist every test load with the safety margin; a hand
// too weak for them makes a force-closure grasp beyond its strength, while one that is not force closure is only
// scaled down.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "objects/scene.hpp"
#include "pipeline/grip_plan.hpp"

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
                       const std::vector<Contact>& contacts) {
  return predict_grip(contacts, s.pose, s.robot, s.X_WO, s.can.virtual_primitive.primitive.pose.translation(), mass_kg,
                      9.81, effort, GripPolicy{});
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

}  // namespace
}  // namespace graspsim::pipeline
