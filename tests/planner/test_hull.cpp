// The fast 6-D hull against Qhull (and both against known polytopes), on generic and degenerate inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/contact.hpp"
#include "planner/fast_hull.hpp"
#include "planner/hull.hpp"

namespace graspsim {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

TEST(Hull, CrossPolytopeAndCube) {
  // The cross-polytope conv(+-e_i): 64 facets at distance 1/sqrt(6) from the origin.
  Matrix6X cross(6, 12);
  cross.setZero();
  for (int i = 0; i < 6; ++i) cross(i, 2 * i) = 1.0, cross(i, 2 * i + 1) = -1.0;
  FastHullStats stats;
  EXPECT_NEAR(*fast_hull_min_facet_distance(cross, Vector6::Zero(), 1e-11, &stats), 1.0 / std::sqrt(6.0), 1e-14);
  EXPECT_EQ(stats.facets, 64);
  EXPECT_NEAR(*hull_min_facet_distance(cross, Vector6::Zero()), 1.0 / std::sqrt(6.0), 1e-14);
  const std::optional<HullFacets> facets = hull_facets(cross);
  ASSERT_TRUE(facets.has_value());
  EXPECT_EQ(facets->offsets.size(), 64);
  // The cube [-1, 1]^6 (64 vertices, maximally degenerate: every facet holds 32 of them), seen off-centre.
  Matrix6X cube(6, 64);
  for (int v = 0; v < 64; ++v)
    for (int i = 0; i < 6; ++i) cube(i, v) = (v >> i & 1) ? 1.0 : -1.0;
  Vector6 x;
  x << 0.5, -0.2, 0.1, 0.0, 0.3, -0.7;
  EXPECT_NEAR(*fast_hull_min_facet_distance(cube, x), 0.3, 1e-12);
  EXPECT_NEAR(*hull_min_facet_distance(cube, x), 0.3, 1e-12);
}

TEST(Hull, FlatInputIsRejected) {
  Matrix6X flat = Matrix6X::Random(6, 20);
  flat.row(5).setConstant(0.25);  // all on a hyperplane
  EXPECT_FALSE(fast_hull_min_facet_distance(flat, Vector6::Zero()).has_value());
  EXPECT_FALSE(hull_min_facet_distance(flat, Vector6::Zero()).has_value());
  EXPECT_FALSE(fast_hull_min_facet_distance(Matrix6X::Random(6, 6), Vector6::Zero()).has_value());
  EXPECT_FALSE(fast_hull_min_facet_distance(Matrix6X::Random(6, 65), Vector6::Zero()).has_value()) << "> 64 points";
}

TEST(Hull, FastHullAgreesWithQhull) {
  std::mt19937 rng(17);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> unit(-1.0, 1.0), mu(0.1, 1.2);
  for (int trial = 0; trial < 400; ++trial) {
    Matrix6X W;
    const int kind = trial % 4;
    if (kind == 0) {  // generic random points, 7 to 64
      W.resize(6, 7 + trial % 58);
      for (Eigen::Index j = 0; j < W.cols(); ++j)
        for (int i = 0; i < 6; ++i) W(i, j) = gauss(rng);
    } else {  // grasps: coplanar cone edges, soft fingers, symmetric pinches, repeated points
      std::vector<Contact> contacts(2 + trial % 4);
      for (Contact& c : contacts) {
        Eigen::Vector3d p(unit(rng), unit(rng), unit(rng));
        c.position = 0.04 * p.normalized();
        c.normal = (-p.normalized() + 0.5 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng))).normalized();
        c.friction = mu(rng);
        if (kind == 2) c.model = ContactModel::soft, c.torsional_friction = 0.004;
      }
      if (kind == 3) {  // the paper's pinch, thumb shifted, plus a repeated contact
        contacts = {Contact{{0.01 * unit(rng), -0.02, 0}, {0, 1, 0}, 0.5, ContactModel::point, 0, HandPart::none},
                    Contact{{-0.015, 0.02, 0}, {0, -1, 0}, 0.5, ContactModel::point, 0, HandPart::none},
                    Contact{{0.015, 0.02, 0}, {0, -1, 0}, 0.5, ContactModel::point, 0, HandPart::none},
                    Contact{{0.015, 0.02, 0}, {0, -1, 0}, 0.5, ContactModel::point, 0, HandPart::none}};
      }
      W = primitive_wrenches(contacts, {4 + trial % 5, Eigen::Vector3d::Zero(), 0.04});
      if (W.cols() > 64) continue;
    }
    Vector6 x = 0.3 * W.rowwise().mean();
    const std::optional<double> reference = hull_min_facet_distance(W, x);
    const std::optional<double> fast = fast_hull_min_facet_distance(W, x);
    ASSERT_EQ(fast.has_value(), reference.has_value()) << trial;
    if (!fast) continue;
    const double size = W.colwise().norm().maxCoeff();
    EXPECT_NEAR(*fast, *reference, 1e-10 * size) << "trial " << trial << " kind " << kind;
  }
}

TEST(Hull, QhullFacetsSupportTheHull) {
  std::mt19937 rng(4);
  std::normal_distribution<double> gauss;
  Matrix6X W(6, 30);
  for (Eigen::Index j = 0; j < W.cols(); ++j)
    for (int i = 0; i < 6; ++i) W(i, j) = gauss(rng);
  const std::optional<HullFacets> facets = hull_facets(W);
  ASSERT_TRUE(facets.has_value());
  for (Eigen::Index f = 0; f < facets->offsets.size(); ++f) {
    EXPECT_NEAR(facets->normals.col(f).norm(), 1.0, 1e-12);
    const Eigen::RowVectorXd heights = facets->normals.col(f).transpose() * W;
    EXPECT_LE(heights.maxCoeff(), facets->offsets[f] + 1e-12);
    EXPECT_GE((heights.array() > facets->offsets[f] - 1e-9).count(), 6) << "a facet holds at least 6 points";
  }
}

}  // namespace
}  // namespace graspsim
