// The candidate adapter: a hand-made GraspPose for our robot gives the TrialGrasp expected (palm pose in the
// object frame, finger joint values, closing signs, arm joints) and, floating, the hand root's start pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "pipeline/trial_start.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pipeline {
namespace {

const RobotDescription& our_robot() {
  static const RobotDescription robot = load_robot_description(
      std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  return robot;
}

// A pose as the solver would return it, with every value distinct so that a mix-up shows.
GraspPose hand_made_pose(const RobotDescription& robot) {
  GraspPose pose;
  pose.feasible = true;
  pose.X_WP = Eigen::Translation3d(0.4, 0.1, 0.9) * Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized());
  pose.approach_W = Eigen::Vector3d(0.0, 0.6, -0.8);
  pose.pre_grasp_distance_m = 0.06;
  pose.pre_grasp_X_WP = Eigen::Translation3d(-0.06 * pose.approach_W) * pose.X_WP;
  pose.q = Eigen::VectorXd::LinSpaced(robot.model.nq, 0.01, 0.01 * robot.model.nq);
  pose.q_pre_grasp = Eigen::VectorXd::LinSpaced(robot.model.nq, -0.02, -0.02 * robot.model.nq);
  return pose;
}

const Eigen::Isometry3d X_WO(Eigen::Translation3d(0.5, 0.0, 0.75) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));

TEST(TrialStart, ArmGraspCarriesThePalmFingersAndArm) {
  const RobotDescription& robot = our_robot();
  ASSERT_FALSE(robot.arm_joints.empty());
  const GraspPose pose = hand_made_pose(robot);
  const Eigen::VectorXd q_home = Eigen::VectorXd::Constant(robot.model.nq, 0.5);
  const TrialStart start = make_trial_start(robot, pose, X_WO, false, q_home, 0.35);
  const TrialGrasp& g = start.grasp;

  EXPECT_EQ(g.palm_link, robot.palm.link);
  // The palm in the object frame puts it back at X_WP in the world.
  EXPECT_TRUE((X_WO * g.X_OP).isApprox(pose.X_WP, 1e-12));
  EXPECT_TRUE((pose.X_WP.linear() * g.approach_P).isApprox(pose.approach_W, 1e-12));
  EXPECT_NEAR(g.approach_P.norm(), 1.0, 1e-12);
  EXPECT_EQ(g.pre_grasp_distance_m, 0.06);
  EXPECT_EQ(g.pre_grasp_opening_rad, 0.35);
  EXPECT_EQ(start.world.q, pose.q);

  ASSERT_EQ(g.fingers.size(), robot.fingers.size());
  std::size_t finger_joints = 0, closing = 0;
  for (std::size_t f = 0; f < robot.fingers.size(); ++f) {
    const FingerDescription& finger = robot.fingers[f];
    EXPECT_EQ(g.fingers[f], finger.joints);
    for (std::size_t k = 0; k < finger.joints.size(); ++k) {
      const int j = finger.joints[k];
      ++finger_joints;
      EXPECT_EQ(g.q[robot.model.joints[j].q_index], pose.q[robot.model.joints[j].q_index]);
      if (finger.closing_sign[k] != 0) {
        ++closing;
        EXPECT_EQ(g.closing_sign.at(j), finger.closing_sign[k]);
      } else {
        EXPECT_EQ(g.closing_sign.at(j), 0) << "a spread joint does not close";
      }
    }
  }
  EXPECT_EQ(g.q.size(), robot.model.nq);
  EXPECT_GE(finger_joints, closing);
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(g.closing_sign.begin(), g.closing_sign.end(),
                                                   [](int sign) { return sign != 0; })),
            closing);
  EXPECT_GT(closing, 0u);

  EXPECT_EQ(g.arm_joints, robot.arm_joints);
  ASSERT_EQ(g.q_arm_home.size(), static_cast<Eigen::Index>(robot.arm_joints.size()));
  ASSERT_EQ(g.q_arm_pregrasp.size(), static_cast<Eigen::Index>(robot.arm_joints.size()));
  for (std::size_t i = 0; i < robot.arm_joints.size(); ++i) {
    const int qi = robot.model.joints[robot.arm_joints[i]].q_index;
    EXPECT_EQ(g.q_arm_home[static_cast<Eigen::Index>(i)], 0.5);
    EXPECT_EQ(g.q_arm_pregrasp[static_cast<Eigen::Index>(i)], pose.q_pre_grasp[qi]);
  }
}

TEST(TrialStart, ArmHomeIsZeroWithoutAPosture) {
  const RobotDescription& robot = our_robot();
  const TrialStart start = make_trial_start(robot, hand_made_pose(robot), X_WO, false, Eigen::VectorXd(), 0.35);
  EXPECT_TRUE(start.grasp.q_arm_home.isZero());
}

// Floating: no arm joints, and the hand root starts where the palm is at the pre-grasp, computed here by forward
// kinematics the other way round (root pose times root-to-palm).
TEST(TrialStart, FloatingHandStartsAtThePreGrasp) {
  const RobotDescription& robot = our_robot();
  const GraspPose pose = hand_made_pose(robot);
  const TrialStart start = make_trial_start(robot, pose, X_WO, true, default_arm_posture(robot), 0.35);
  EXPECT_TRUE(start.grasp.arm_joints.empty());
  EXPECT_EQ(start.grasp.q_arm_home.size(), 0);
  const int root = hand_root_link(robot);
  EXPECT_EQ(root, robot.model.joints[robot.arm_joints.back()].child_link);
  const std::vector<Eigen::Isometry3d> X = forward_kinematics(robot.model, pose.q);
  const Eigen::Isometry3d X_WP_start = start.world.X_WB0 * X[root].inverse() * X[robot.palm.link];
  EXPECT_TRUE(X_WP_start.isApprox(pose.pre_grasp_X_WP, 1e-12));
  EXPECT_TRUE((X_WO * start.grasp.X_OP).isApprox(pose.X_WP, 1e-12));
}

TEST(TrialStart, HandWithoutArmIsRootedAtTheModelRoot) {
  const RobotDescription hand =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_hand.yaml");
  ASSERT_TRUE(hand.arm_joints.empty());
  EXPECT_EQ(hand_root_link(hand), hand.model.root_link);
}

}  // namespace
}  // namespace graspsim::pipeline
