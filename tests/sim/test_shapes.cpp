// The simulator's shape helpers: support points of prepared shapes against their analytic values, convex hulls,
// and the exact simplification of URDF capsules and token colliders.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "sim/shapes.hpp"

namespace graspsim {
namespace {

SimShape shape(SimShape::Kind kind, const Eigen::Isometry3d& X_FS = Eigen::Isometry3d::Identity()) {
  SimShape s;
  s.kind = kind;
  s.X_FS = X_FS;
  return s;
}

Eigen::Isometry3d at(double x, double y, double z) { return Eigen::Isometry3d(Eigen::Translation3d(x, y, z)); }

TEST(MinAlong, UprightShapesGiveTheirAnalyticLowestPoint) {
  const Eigen::Isometry3d X_WF = at(0.4, -0.2, 0.7);
  SimShape box = shape(SimShape::Kind::box);
  box.half_extents = Eigen::Vector3d(0.1, 0.2, 0.3);
  EXPECT_NEAR(min_along(box, X_WF, Eigen::Vector3d::UnitZ()), 0.7 - 0.3, 1e-12);
  EXPECT_NEAR(min_along(box, X_WF, Eigen::Vector3d::UnitX()), 0.4 - 0.1, 1e-12);
  SimShape sphere = shape(SimShape::Kind::sphere);
  sphere.radius = 0.05;
  EXPECT_NEAR(min_along(sphere, X_WF, Eigen::Vector3d::UnitZ()), 0.65, 1e-12);
  SimShape cylinder = shape(SimShape::Kind::cylinder);
  cylinder.radius = 0.03;
  cylinder.height = 0.1;
  EXPECT_NEAR(min_along(cylinder, X_WF, Eigen::Vector3d::UnitZ()), 0.65, 1e-12);
  EXPECT_NEAR(min_along(cylinder, X_WF, Eigen::Vector3d::UnitY()), -0.23, 1e-12);
  SimShape cone = shape(SimShape::Kind::cone);
  cone.radius = 0.04;
  cone.height = 0.12;
  EXPECT_NEAR(min_along(cone, X_WF, Eigen::Vector3d::UnitZ()), 0.7 - 0.06, 1e-12);   // the base
  EXPECT_NEAR(min_along(cone, X_WF, -Eigen::Vector3d::UnitZ()), -(0.7 + 0.06), 1e-12);  // the apex
  SimShape capsule = shape(SimShape::Kind::capsule);
  capsule.radius = 0.01;
  capsule.height = 0.08;
  EXPECT_NEAR(min_along(capsule, X_WF, Eigen::Vector3d::UnitZ()), 0.7 - 0.04 - 0.01, 1e-12);
}

TEST(MinAlong, ConvexPointsGiveTheirLowestPoint) {
  SimShape hull = shape(SimShape::Kind::convex);
  hull.points = {{0, 0, 0.1}, {0.2, 0, -0.05}, {0, 0.3, 0.0}, {0.1, 0.1, 0.2}};
  EXPECT_NEAR(min_along(hull, at(0, 0, 1.0), Eigen::Vector3d::UnitZ()), 0.95, 1e-12);
}

TEST(ConvexHull, InteriorPointsAreNotHullVertices) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  points.emplace_back(0.5, 0.5, 0.5);
  points.emplace_back(0.2, 0.7, 0.4);
  EXPECT_EQ(convex_hull_vertices(points).size(), 8u);
  const TriangleMesh hull = convex_hull_mesh(points);
  EXPECT_NEAR(solid_inertia(hull, 1.0).volume_m3, 1.0, 1e-12);
}

TEST(SimplifyShapes, ACylinderCappedBySpheresOfItsRadiusIsOneCapsule) {
  SimShape cylinder = shape(SimShape::Kind::cylinder, at(0, 0, 0.05));
  cylinder.radius = 0.01;
  cylinder.height = 0.06;
  SimShape low = shape(SimShape::Kind::sphere, at(0, 0, 0.02)), high = shape(SimShape::Kind::sphere, at(0, 0, 0.08));
  low.radius = high.radius = 0.01;
  const std::vector<SimShape> out = simplify_shapes({cylinder, low, high});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, SimShape::Kind::capsule);
  EXPECT_EQ(out[0].height, 0.06);
  EXPECT_EQ(out[0].radius, 0.01);
}

TEST(SimplifyShapes, SpheresOfAnotherRadiusOrInTheWrongPlaceStay) {
  SimShape cylinder = shape(SimShape::Kind::cylinder);
  cylinder.radius = 0.01;
  cylinder.height = 0.06;
  SimShape wider = shape(SimShape::Kind::sphere, at(0, 0, -0.03)), off = shape(SimShape::Kind::sphere, at(0, 0.05, 0.03));
  wider.radius = 0.02;
  off.radius = 0.01;
  const std::vector<SimShape> out = simplify_shapes({cylinder, wider, off});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].kind, SimShape::Kind::cylinder);
}

TEST(SimplifyShapes, ATokenSphereInsideABoxIsDropped) {
  SimShape box = shape(SimShape::Kind::box);
  box.half_extents = Eigen::Vector3d(0.05, 0.05, 0.05);
  SimShape token = shape(SimShape::Kind::sphere, at(0.01, 0.0, 0.02));
  token.radius = 0.005;
  SimShape outside = shape(SimShape::Kind::sphere, at(0.2, 0.0, 0.0));
  outside.radius = 0.005;
  const std::vector<SimShape> out = simplify_shapes({box, token, outside});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].kind, SimShape::Kind::box);
  EXPECT_EQ(out[1].X_FS.translation().x(), 0.2);
}

}  // namespace
}  // namespace graspsim
