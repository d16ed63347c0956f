// Plans and robot poses as grasp scenes: prints laid again from a planned grasp, rays ending at its contacts,
// the hand's links, a floating hand moved to its palm pose.
#include "pipeline/grasp_pictures.hpp"

#include <gtest/gtest.h>

#include "support/shipped_robot.hpp"

#include <algorithm>
#include <random>

#include "planner/taxonomy.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pipeline {
namespace {

TEST(PlannedGraspScene, PrintsLieOnTheVirtualPrimitiveAndRaysEndAtTheContactsInTheWorld) {
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.03, 0.04, 0.06)));
  PlanOptions options;
  options.grasps = 2;
  std::mt19937_64 rng(3);
  const PlanResult plan = plan_grasps(box, default_taxonomy(), options, rng);
  ASSERT_FALSE(plan.grasps.empty());
  const Eigen::Isometry3d X_WO(Eigen::Translation3d(0.5, 0.1, 0.76));
  for (const PlannedGrasp& grasp : plan.grasps) {
    const GraspScene scene = planned_grasp_scene(grasp, plan.virtual_primitive.primitive, options.hand, X_WO, TablePlacement{});
    ASSERT_EQ(scene.planned_contacts.size(), grasp.candidate.contacts.size());
    ASSERT_EQ(scene.prints.size(), grasp.candidate.contacts.size());
    for (std::size_t i = 0; i < scene.prints.size(); ++i) {
      const Eigen::Vector3d p_O = X_WO.inverse() * scene.prints[i].p_W;
      EXPECT_TRUE(contains(plan.virtual_primitive.primitive, p_O, 1e-9));
      EXPECT_FALSE(contains(plan.virtual_primitive.primitive, p_O, -1e-6));  // on the surface, not inside
      ASSERT_TRUE(scene.prints[i].ray_end_W.has_value());
      EXPECT_TRUE(scene.prints[i].ray_end_W->isApprox(X_WO * grasp.candidate.contacts[i].position));
      EXPECT_TRUE(scene.planned_contacts[i].n_W.isApprox(grasp.candidate.contacts[i].normal));  // no rotation
      EXPECT_EQ(scene.planned_contacts[i].part, grasp.candidate.contacts[i].part);
    }
  }
}


TEST(ShippedRobotPictures, HandLinksAreThePalmAndEverythingBelowIt) {
  const std::vector<int> links = hand_links(test::shipped_robot());
  EXPECT_EQ(links.front(), test::shipped_robot().palm.link);
  for (const FingerDescription& finger : test::shipped_robot().fingers)
    EXPECT_NE(std::find(links.begin(), links.end(), finger.tip_link), links.end()) << finger.name;
  EXPECT_EQ(std::find(links.begin(), links.end(), test::shipped_robot().arm_base_link), links.end());
}

TEST(ShippedRobotPictures, FloatingHandIsMovedToItsPalmPoseAndArmSolvedIsForwardKinematics) {
  const RobotModel& model = test::shipped_robot().model;
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq, 0.2);
  const std::vector<Eigen::Isometry3d> fk = forward_kinematics(model, q);
  const RobotPoses solved = robot_poses(test::shipped_robot(), q, Eigen::Isometry3d::Identity(), true);
  EXPECT_EQ(solved.drawn_links.size(), model.links.size());
  EXPECT_TRUE(solved.X_WL[3].isApprox(fk[3]));
  Eigen::Isometry3d X_WP = Eigen::Isometry3d(Eigen::Translation3d(0.4, -0.2, 0.9));
  X_WP.rotate(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  const RobotPoses floating = robot_poses(test::shipped_robot(), q, X_WP, false);
  EXPECT_EQ(floating.drawn_links, hand_links(test::shipped_robot()));
  const auto palm = static_cast<std::size_t>(test::shipped_robot().palm.link);
  EXPECT_TRUE(floating.X_WL[palm].isApprox(X_WP, 1e-12));
  // The hand keeps its shape: a fingertip relative to the palm is as forward kinematics puts it.
  const auto tip = static_cast<std::size_t>(test::shipped_robot().fingers[0].tip_link);
  EXPECT_TRUE((floating.X_WL[palm].inverse() * floating.X_WL[tip]).isApprox(fk[palm].inverse() * fk[tip], 1e-12));
}

}  // namespace
}  // namespace graspsim::pipeline
