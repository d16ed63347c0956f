#include "robots/kinematics.hpp"

#include <gtest/gtest.h>

#include "robot_test_util.hpp"
#include "robots/urdf_loader.hpp"

namespace graspsim {
namespace {

RobotModel test_robot() {
  UrdfLoadOptions o;
  o.package_paths = {"test_robot_meshes=" + test::robots_data("meshes")};
  return load_urdf(test::robots_data("test_arm_hand.urdf"), o);
}

RobotModel wam() {
  UrdfLoadOptions o;
  o.package_paths = {"herb_description=" + test::wam_dir()};
  o.load_collision_meshes = o.load_visual_meshes = false;
  return load_urdf(test::wam_dir() + "/wam_bh282.urdf", o);
}

// Central differences of the point's position and of the link's orientation (as a rotation vector), varying
// each independent q entry (followers derived by FK).
Eigen::MatrixXd numeric_jacobian(const RobotModel& m, const Eigen::VectorXd& q, int link, const Eigen::Vector3d& p_L) {
  const double h = 1e-6;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, m.nq);
  const auto X0 = forward_kinematics(m, q);
  for (int i = 0; i < m.nq; ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const auto Xp = forward_kinematics(m, qp), Xm = forward_kinematics(m, qm);
    J.col(i).head<3>() = (Xp[link] * p_L - Xm[link] * p_L) / (2 * h);
    J.col(i).tail<3>() = rotation_error(Xp[link].linear(), Xm[link].linear()) / (2 * h);
  }
  return J;
}

void check_jacobians(const RobotModel& m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_configuration(m, rng);
    for (int link = 0; link < static_cast<int>(m.links.size()); ++link) {
      const Eigen::Vector3d p_L(u(rng), u(rng), u(rng));
      const Eigen::MatrixXd J = geometric_jacobian(m, q, link, p_L, MimicColumns::fold);
      const Eigen::MatrixXd Jn = numeric_jacobian(m, q, link, p_L);
      ASSERT_EQ(J.rows(), 6);
      ASSERT_EQ(J.cols(), m.nq);
      EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-6) << "link " << m.links[link].name << "\n" << J << "\n\n" << Jn;
    }
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesOnTestRobot) { check_jacobians(test_robot(), 1); }

TEST(Kinematics, JacobianMatchesFiniteDifferencesOnWam) {
  GRASPSIM_REQUIRE_WAM();
  check_jacobians(wam(), 2);
}

TEST(Kinematics, MimicColumnsFoldedOrSeparate) {
  GRASPSIM_REQUIRE_WAM();
  const RobotModel m = wam();
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q = random_configuration(m, rng);
  const int tip = m.link_index("/finger0_2");
  const Eigen::Vector3d p(0.04, 0.0117, 0);
  const Eigen::MatrixXd Jf = geometric_jacobian(m, q, tip, p, MimicColumns::fold);
  const Eigen::MatrixXd Js = geometric_jacobian(m, q, tip, p, MimicColumns::separate);
  const Joint& j01 = m.joints[m.joint_index("/j01")];
  const Joint& j02 = m.joints[m.joint_index("/j02")];
  EXPECT_TRUE(Jf.col(j02.q_index).isZero());
  EXPECT_GT(Js.col(j02.q_index).norm(), 1e-3);
  EXPECT_TRUE(Jf.col(j01.q_index).isApprox(Js.col(j01.q_index) + j02.mimic->multiplier * Js.col(j02.q_index)));
  // Finger 0 does not move with finger 1's or the thumb's joints.
  EXPECT_TRUE(Jf.col(m.joints[m.joint_index("/j11")].q_index).isZero());
  EXPECT_TRUE(Jf.col(m.joints[m.joint_index("/j21")].q_index).isZero());
}

TEST(Kinematics, LimitsHelpers) {
  const RobotModel m = test_robot();
  const Eigen::VectorXd lo = lower_limits(m), hi = upper_limits(m);
  const int j4 = m.joints[m.joint_index("j4")].q_index;
  EXPECT_DOUBLE_EQ(lo[j4], -2.4);
  EXPECT_DOUBLE_EQ(hi[j4], 2.4);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m.nq);
  q[j4] = 3.0;
  EXPECT_FALSE(within_limits(m, q));
  EXPECT_NEAR(limit_margin(m, q, {j4}), -0.6, 1e-12);
  const Eigen::VectorXd c = clamp_to_limits(m, q);
  EXPECT_DOUBLE_EQ(c[j4], 2.4);
  EXPECT_TRUE(within_limits(m, c));
  std::mt19937_64 rng(5);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(within_limits(m, random_configuration(m, rng)));
  // Only the listed entries are drawn.
  const Eigen::VectorXd base = Eigen::VectorXd::Constant(m.nq, 0.1);
  const Eigen::VectorXd r = random_configuration(m, rng, {j4}, base);
  const int follower = m.joints[m.joint_index("t_distal_joint")].q_index;
  for (int i = 0; i < m.nq; ++i)
    if (i != j4 && i != follower) {
      EXPECT_DOUBLE_EQ(r[i], 0.1);
    }
  EXPECT_DOUBLE_EQ(r[follower], 0.05);  // mimics t_proximal_joint x 0.5
  EXPECT_THROW(forward_kinematics(m, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(Kinematics, JointPath) {
  const RobotModel m = test_robot();
  const auto path = joint_path(m, m.link_index("base_link"), m.link_index("palm_link"));
  ASSERT_EQ(path.size(), 8u);
  EXPECT_EQ(m.joints[path.front()].name, "j1");
  EXPECT_EQ(m.joints[path.back()].name, "palm_mount");
  EXPECT_THROW(joint_path(m, m.link_index("palm_link"), m.link_index("base_link")), std::invalid_argument);
}

}  // namespace
}  // namespace graspsim
