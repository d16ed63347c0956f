// Surface samples of link geometry: the hand's self-collision check on graspsim's own robot.
#include "robots/link_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace graspsim {
namespace {

const RobotDescription& robot() {
  static const RobotDescription desc =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  return desc;
}

TEST(LinkSamples, FingersClosingIntoEachOtherCollide) {
  const RobotDescription& d = robot();
  const RobotModel& m = d.model;
  auto q_of = [&](double spread, double flexion) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
    for (const char* j : {"f1_spread", "f2_spread"}) q[m.joints[m.joint_index(j)].q_index] = spread;
    for (const char* j : {"f1_proximal", "f2_proximal"}) q[m.joints[m.joint_index(j)].q_index] = flexion;
    return q;
  };
  // Preshapes with straight fingers are clear of themselves.
  for (GraspType type : {GraspType::pinch, GraspType::spherical, GraspType::thumb_supported_pinch})
    EXPECT_EQ(hand_self_collision(d, d.apply_preshape(type, Eigen::VectorXd::Zero(m.nq))), 0.0) << to_string(type);
  // F1 and F2 facing each other (spread pi/2), 5 cm apart, flexed 1 rad: their tips cross.
  std::string links;
  EXPECT_GT(hand_self_collision(d, q_of(M_PI / 2, 1.0), 0.002, &links), 0.005);
  EXPECT_TRUE(links.find("f1_") != std::string::npos && links.find("f2_") != std::string::npos) << links;
}

}  // namespace
}  // namespace graspsim
