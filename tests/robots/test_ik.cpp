#include "robots/ik.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "robot_test_util.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

RobotDescription test_robot() { return load_robot_description(test::robots_data("test_arm_hand.yaml")); }

RobotDescription wam() {
  UrdfLoadOptions o;
  o.load_collision_meshes = o.load_visual_meshes = false;
  return load_robot_description(test::wam_yaml(), {}, o);
}

struct Stats {
  int trials = 0, converged = 0;
  double max_position = 0, max_orientation = 0;
};

// Random reachable targets: FK of random arm joints within limits; the seed is another random configuration.
Stats arm_ik_stats(const RobotDescription& d, int trials, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Stats s;
  const std::vector<int> arm = d.arm_q_indices();
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q_goal = random_configuration(d.model, rng, arm);
    const Eigen::Isometry3d X_target = forward_kinematics(d.model, q_goal)[d.arm_tool_link];
    const Eigen::VectorXd q_seed = random_configuration(d.model, rng, arm);
    const IkResult r = solve_arm_ik(d, X_target, q_seed, ArmIkOptions{}, rng);
    ++s.trials;
    EXPECT_TRUE(within_limits(d.model, r.q));
    // The reported errors are those of the returned q.
    const Eigen::Isometry3d X = forward_kinematics(d.model, r.q)[d.arm_tool_link];
    EXPECT_NEAR((X.translation() - X_target.translation()).norm(), r.position_error_m, 1e-9);
    EXPECT_NEAR(rotation_error(X_target.linear(), X.linear()).norm(), r.orientation_error_rad, 1e-9);
    if (r.converged) {
      ++s.converged;
      s.max_position = std::max(s.max_position, r.position_error_m);
      s.max_orientation = std::max(s.max_orientation, r.orientation_error_rad);
    }
    // Hand entries are left as they were.
    for (int i : d.hand_q_indices()) EXPECT_EQ(r.q[i], q_seed[i]);
  }
  return s;
}

TEST(ArmIk, ReachesRandomReachablePosesOnTestRobot) {
  const Stats s = arm_ik_stats(test_robot(), 400, 42);
  EXPECT_GE(s.converged, 0.995 * s.trials) << s.converged << " / " << s.trials;
  EXPECT_LE(s.max_position, 1e-3);
  EXPECT_LE(s.max_orientation, 0.5 * M_PI / 180);
}

TEST(ArmIk, ReachesRandomReachablePosesOnWam) {
  GRASPSIM_REQUIRE_WAM();
  const Stats s = arm_ik_stats(wam(), 400, 43);
  EXPECT_GE(s.converged, 0.995 * s.trials) << s.converged << " / " << s.trials;
  EXPECT_LE(s.max_position, 1e-3);
  EXPECT_LE(s.max_orientation, 0.5 * M_PI / 180);
}

TEST(ArmIk, SameSeedSameAnswer) {
  const RobotDescription d = test_robot();
  std::mt19937_64 goal_rng(9);
  const Eigen::VectorXd q_goal = random_configuration(d.model, goal_rng, d.arm_q_indices());
  const Eigen::Isometry3d X_target = forward_kinematics(d.model, q_goal)[d.arm_tool_link];
  std::mt19937_64 a(5), b(5);
  const Eigen::VectorXd seed = Eigen::VectorXd::Zero(d.model.nq);
  const IkResult ra = solve_arm_ik(d, X_target, seed, {}, a);
  const IkResult rb = solve_arm_ik(d, X_target, seed, {}, b);
  EXPECT_EQ(ra.q, rb.q);
  EXPECT_EQ(ra.restarts, rb.restarts);
}

TEST(ArmIk, UnreachablePoseIsNotConvergedAndReportsBest) {
  const RobotDescription d = test_robot();
  Eigen::Isometry3d X_target = Eigen::Isometry3d::Identity();
  X_target.translation() << 3.0, 0, 0.5;  // far beyond the arm's 1 m reach
  std::mt19937_64 rng(1);
  ArmIkOptions o;
  o.max_restarts = 5;
  const IkResult r = solve_arm_ik(d, X_target, Eigen::VectorXd::Zero(d.model.nq), o, rng);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.restarts, 5);
  EXPECT_GT(r.position_error_m, 1.5);
  EXPECT_LT(r.position_error_m, 2.75);  // stretched toward it (3.03 m away at the seed, reach ~0.7 m)
}

TEST(ArmIk, TimeBudgetOnlyCutsRestarts) {
  const RobotDescription d = test_robot();
  Eigen::Isometry3d X_target = Eigen::Isometry3d::Identity();
  X_target.translation() << 3.0, 0, 0.5;  // unreachable: every restart would be tried
  std::mt19937_64 rng(1);
  ArmIkOptions o;
  o.time_budget_s = 1e-9;  // spent before the first restart; the attempt from the seed still runs in full
  const IkResult r = solve_arm_ik(d, X_target, Eigen::VectorXd::Zero(d.model.nq), o, rng);
  EXPECT_TRUE(r.time_budget_hit);
  EXPECT_EQ(r.restarts, 0);
  EXPECT_GT(r.iterations, 0);
  o.time_budget_s = 0;
  o.max_restarts = 3;
  const IkResult all = solve_arm_ik(d, X_target, Eigen::VectorXd::Zero(d.model.nq), o, rng);
  EXPECT_FALSE(all.time_budget_hit);
  EXPECT_EQ(all.restarts, 3);
}

TEST(ArmIk, ToolFrameOffset) {
  const RobotDescription d = test_robot();
  ArmIkOptions o;
  o.X_LT.translation() << 0, 0, 0.1;  // a point 10 cm in front of the palm
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q_goal = random_configuration(d.model, rng, d.arm_q_indices());
  const Eigen::Isometry3d X_target = forward_kinematics(d.model, q_goal)[d.arm_tool_link] * o.X_LT;
  const IkResult r = solve_arm_ik(d, X_target, Eigen::VectorXd::Zero(d.model.nq), o, rng);
  ASSERT_TRUE(r.converged);
  const Eigen::Isometry3d X = forward_kinematics(d.model, r.q)[d.arm_tool_link] * o.X_LT;
  EXPECT_LT((X.translation() - X_target.translation()).norm(), 1e-3);
}

// Finger IK: targets made by FK of random finger joints are reachable, with the pad normal as at the goal.
void finger_reachable(const RobotDescription& d, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int reached = 0, total = 0;
  for (int f = 0; f < 3; ++f) {
    const std::vector<int> free = finger_free_q_indices(d, f);
    for (int t = 0; t < 30; ++t) {
      const Eigen::VectorXd q0 = random_configuration(d.model, rng, d.arm_q_indices());
      const Eigen::VectorXd q_goal = random_configuration(d.model, rng, free, q0);
      Eigen::Vector3d p, n;
      finger_pad_in_world(d, f, forward_kinematics(d.model, q_goal), p, n);
      const FingerIkResult r = solve_finger_ik(d, f, q0, p, n);
      ++total;
      reached += r.reachable;
      if (r.reachable) {
        EXPECT_LT(r.position_error_m, 1e-3);
        EXPECT_LT(r.normal_error_rad, 0.05) << "finger " << d.fingers[f].name;
      }
      // Only the finger's free entries moved (and followers).
      for (int i : d.arm_q_indices()) EXPECT_EQ(r.q[i], q0[i]);
      Eigen::Vector3d pr, nr;
      finger_pad_in_world(d, f, forward_kinematics(d.model, r.q), pr, nr);
      EXPECT_TRUE(pr.isApprox(r.p_W_pad, 1e-12));
      EXPECT_NEAR((pr - p).norm(), r.position_error_m, 1e-12);
      EXPECT_TRUE(within_limits(d.model, r.q));
    }
  }
  EXPECT_GE(reached, 0.95 * total) << reached << " / " << total;
}

TEST(FingerIk, ReachablePointsOnTestRobot) { finger_reachable(test_robot(), 21); }

TEST(FingerIk, ReachablePointsOnWam) {
  GRASPSIM_REQUIRE_WAM();
  finger_reachable(wam(), 22);
}

TEST(FingerIk, UnreachablePointReportsResidual) {
  const RobotDescription d = test_robot();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(d.model.nq);
  const auto X = forward_kinematics(d.model, q);
  const int f = d.finger_index("F1");
  Eigen::Vector3d p, n;
  finger_pad_in_world(d, f, X, p, n);
  // 40 cm beyond the palm along its normal: far out of the 12 cm finger's reach.
  const Eigen::Vector3d target = X[d.palm.link] * Eigen::Vector3d(0, 0, 0.4);
  const FingerIkResult r = solve_finger_ik(d, f, q, target, -X[d.palm.link].linear().col(2));
  EXPECT_FALSE(r.reachable);
  const double reach = (target - X[d.palm.link].translation()).norm();
  EXPECT_GT(r.position_error_m, reach - 0.15);
  EXPECT_LT(r.position_error_m, reach);  // it stretched toward the point
  // A point inside the finger's reach with an impossible normal is reachable; the normal error says how far.
  const FingerIkResult r2 = solve_finger_ik(d, f, q, p, -n);
  EXPECT_TRUE(r2.reachable);
  EXPECT_GT(r2.normal_error_rad, 1.0);
}

TEST(FingerIk, WamSpreadLeaderIsShared) {
  GRASPSIM_REQUIRE_WAM();
  const RobotDescription d = wam();
  const std::vector<int> f1 = finger_free_q_indices(d, d.finger_index("F2"));
  const int j00 = d.model.joints[d.model.joint_index("/j00")].q_index;
  const int j11 = d.model.joints[d.model.joint_index("/j11")].q_index;
  EXPECT_EQ(f1, (std::vector<int>{j00, j11}));  // /j10 moves through /j00, /j12 through /j11
  EXPECT_EQ(finger_free_q_indices(d, d.finger_index("F2"), true), (std::vector<int>{j11}));
  EXPECT_EQ(finger_free_q_indices(d, d.thumb()).size(), 1u);
}

}  // namespace
}  // namespace graspsim
