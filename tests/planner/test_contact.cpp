// The wrench conventions of planner/contact.hpp (a contract used by tests outside the project).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "planner/contact.hpp"

namespace graspsim {
namespace {

// The least-aligned axis, written independently: the first axis whose |component| is the minimum.
int least_aligned_axis(const Eigen::Vector3d& n) {
  const double smallest = n.cwiseAbs().minCoeff();
  for (int i = 0; i < 3; ++i)
    if (std::abs(n[i]) == smallest) return i;
  return -1;
}

TEST(Contact, TangentBasisFollowsTheConvention) {
  // Hand-computed from the contract: n = +z -> e = x (tie x/y: lowest), t1 = x cross z = -y, t2 = z cross -y = x.
  Eigen::Vector3d t1, t2;
  tangent_basis(Eigen::Vector3d::UnitZ(), t1, t2);
  EXPECT_TRUE(t1.isApprox(-Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(t2.isApprox(Eigen::Vector3d::UnitX()));
  // n = +y -> e = x (tie x/z), t1 = x cross y = z, t2 = y cross z = x.
  tangent_basis(Eigen::Vector3d::UnitY(), t1, t2);
  EXPECT_TRUE(t1.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(t2.isApprox(Eigen::Vector3d::UnitX()));
  // n = +x -> e = y (tie y/z), t1 = y cross x = -z, t2 = x cross -z = y.
  tangent_basis(Eigen::Vector3d::UnitX(), t1, t2);
  EXPECT_TRUE(t1.isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(t2.isApprox(Eigen::Vector3d::UnitY()));
  // A three-way tie picks x.
  const Eigen::Vector3d diagonal = Eigen::Vector3d::Ones().normalized();
  tangent_basis(diagonal, t1, t2);
  EXPECT_TRUE(t1.isApprox(Eigen::Vector3d::UnitX().cross(diagonal).normalized()));

  std::mt19937 rng(3);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d n = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    tangent_basis(n, t1, t2);
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(least_aligned_axis(n));
    EXPECT_NEAR(t1.norm(), 1.0, 1e-12);
    EXPECT_NEAR(t1.dot(n), 0.0, 1e-12);
    EXPECT_NEAR(t1.dot(e), 0.0, 1e-12) << "t1 is perpendicular to the least aligned axis";
    EXPECT_GT(t1.dot(e.cross(n)), 0.0) << "and points along e x n";
    EXPECT_TRUE(t2.isApprox(n.cross(t1), 1e-12));
    EXPECT_NEAR(t1.cross(t2).dot(n), 1.0, 1e-12) << "right-handed (t1, t2, n)";
  }
}

TEST(Contact, ConeEdgesAndTorquesFollowTheConvention) {
  Contact c;
  c.position = {0.03, -0.01, 0.02};
  c.normal = Eigen::Vector3d(-1.0, 0.2, -0.3);  // not unit: primitive_wrenches normalizes
  c.friction = 0.7;
  const WrenchSettings settings{7, Eigen::Vector3d(0.01, 0.0, -0.005), 0.04};
  const Eigen::Matrix<double, 6, Eigen::Dynamic> W = primitive_wrenches(std::vector<Contact>{c}, settings);
  ASSERT_EQ(W.cols(), 7);
  const Eigen::Vector3d n = c.normal.normalized();
  Eigen::Vector3d t1, t2;
  tangent_basis(n, t1, t2);
  for (int j = 0; j < 7; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / 7;
    const Eigen::Vector3d f = n + 0.7 * (std::cos(angle) * t1 + std::sin(angle) * t2);
    EXPECT_TRUE(W.col(j).head<3>().isApprox(f, 1e-12)) << j;
    EXPECT_TRUE(W.col(j).tail<3>().isApprox((c.position - settings.center).cross(f) / 0.04, 1e-12)) << j;
    // Physical meaning: the edge leans from the normal by atan(mu), and its normal component is 1.
    EXPECT_NEAR(f.dot(n), 1.0, 1e-12);
    EXPECT_NEAR((f - n).norm(), 0.7, 1e-12);
  }
  // Edge 0 leans along t1, edge m/4 (for m = 8) along t2.
  const auto W8 = primitive_wrenches(std::vector<Contact>{c}, {8, settings.center, 0.04});
  EXPECT_TRUE(W8.col(0).head<3>().isApprox(n + 0.7 * t1, 1e-12));
  EXPECT_TRUE(W8.col(2).head<3>().isApprox(n + 0.7 * t2, 1e-12));
}

TEST(Contact, GraspMapMapsContactForcesToTheSameWrenches) {
  // Two ways: a cone edge's wrench equals G applied to the edge's contact-frame force (1, mu cos, mu sin).
  std::mt19937 rng(11);
  std::normal_distribution<double> gauss;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Contact> contacts(3);
    for (Contact& c : contacts) {
      c.position = 0.05 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      c.normal = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      c.friction = 0.1 + std::abs(gauss(rng));
    }
    contacts[2].model = ContactModel::soft;
    contacts[2].torsional_friction = 0.01;
    const WrenchSettings settings{5, Eigen::Vector3d(0.01, 0.02, 0.03), 0.07};
    const auto G = grasp_map(contacts, settings);
    const auto W = primitive_wrenches(contacts, settings);
    ASSERT_EQ(G.cols(), 3 + 3 + 4);
    ASSERT_EQ(W.cols(), 5 + 5 + 10);
    int w = 0;
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 5; ++j) {
        const double angle = 2.0 * std::numbers::pi * j / 5;
        const Eigen::Vector3d local(1.0, contacts[k].friction * std::cos(angle), contacts[k].friction * std::sin(angle));
        Eigen::Matrix<double, 6, 1> expected = G.middleCols(3 * k, 3) * local;
        if (contacts[k].model == ContactModel::soft) {
          // Soft: each edge twice, with +- the largest torsion (G's fourth column is the unit torsion).
          EXPECT_TRUE(W.col(w++).isApprox(expected + 0.01 * G.col(3 * k + 3), 1e-12));
          EXPECT_TRUE(W.col(w++).isApprox(expected - 0.01 * G.col(3 * k + 3), 1e-12));
        } else {
          EXPECT_TRUE(W.col(w++).isApprox(expected, 1e-12));
        }
      }
    }
    EXPECT_TRUE(G.col(9).head<3>().isZero());
    EXPECT_TRUE(G.col(9).tail<3>().isApprox(contacts[2].normal / 0.07, 1e-12));
  }
}

TEST(Contact, FrictionlessContactIsItsNormal) {
  Contact c;
  c.position = {0, 0, 0.05};
  c.normal = {0, 1, 0};
  c.model = ContactModel::frictionless;
  const auto W = primitive_wrenches(std::vector<Contact>{c}, {8, Eigen::Vector3d::Zero(), 0.05});
  ASSERT_EQ(W.cols(), 1);
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0, 1, 0, -1, 0, 0;  // (0,0,0.05) x (0,1,0) = (-0.05, 0, 0), / 0.05
  EXPECT_TRUE(W.col(0).isApprox(expected, 1e-12));
  EXPECT_EQ(grasp_map(std::vector<Contact>{c}, {}).cols(), 1);
}

TEST(Contact, ModelNamesRoundTrip) {
  for (ContactModel m : {ContactModel::frictionless, ContactModel::point, ContactModel::soft})
    EXPECT_EQ(contact_model_from_string(to_string(m)), m);
  EXPECT_FALSE(contact_model_from_string("sticky").has_value());
}

}  // namespace
}  // namespace graspsim
