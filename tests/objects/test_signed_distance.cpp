// Signed distance to objects: analytic distances of each primitive, in and out, and the sign for a mesh.
#include "objects/signed_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "objects/mesh.hpp"

namespace graspsim {
namespace {

TEST(SignedDistance, OfPrimitivesAndTheSignOfAMesh) {
  const Eigen::Isometry3d X_WO(Eigen::Translation3d(1, 2, 3));
  const ObjectModel box = make_primitive_object(Primitive::box(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_NEAR(object_signed_distance(box, X_WO, {1.15, 2, 3}), 0.05, 1e-12);
  EXPECT_NEAR(object_signed_distance(box, X_WO, {1.05, 2, 3}), -0.05, 1e-12);
  const ObjectModel cyl = make_primitive_object(Primitive::cylinder(0.1, 0.4));
  EXPECT_NEAR(object_signed_distance(cyl, X_WO, {1.0, 2.0, 3.25}), 0.05, 1e-12);
  EXPECT_NEAR(object_signed_distance(cyl, X_WO, {1.08, 2.0, 3.0}), -0.02, 1e-12);
  const ObjectModel cone = make_primitive_object(Primitive::cone(0.1, 0.2));
  EXPECT_NEAR(object_signed_distance(cone, X_WO, {1.0, 2.0, 3.0 - 0.12}), 0.02, 1e-12);  // below the base
  EXPECT_LT(object_signed_distance(cone, X_WO, {1.0, 2.0, 3.0}), 0.0);                    // on the axis
  EXPECT_GT(object_signed_distance(cone, X_WO, {1.09, 2.0, 3.05}), 0.0);                  // beside the slant
  // a mesh of the same box agrees in sign
  const ObjectModel mesh = make_mesh_object(std::make_shared<TriangleMesh>(primitive_mesh(*box.primitive)));
  EXPECT_GT(object_signed_distance(mesh, X_WO, {1.15, 2, 3}), 0.0);
  EXPECT_NEAR(object_signed_distance(mesh, X_WO, {1.05, 2, 3}), -0.05, 1e-9);
}

TEST(SignedDistance, PrimitivesAgreeWithAnalyticDistances) {
  // Primitive frame: distances to the nearest face, side, cap, rim or slant worked out by hand.
  const Primitive box = Primitive::box(Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_NEAR(primitive_signed_distance(box, {0.0, 0.0, 0.0}), -0.1, 1e-12);          // centre: nearest x faces
  EXPECT_NEAR(primitive_signed_distance(box, {0.0, 0.25, 0.0}), 0.05, 1e-12);         // beside a face
  EXPECT_NEAR(primitive_signed_distance(box, {0.13, 0.24, 0.3}), 0.05, 1e-12);        // beside an edge: 3-4-5
  EXPECT_NEAR(primitive_signed_distance(box, {0.1, 0.0, 0.0}), 0.0, 1e-12);           // on a face
  const Primitive sphere = Primitive::sphere(0.05);
  EXPECT_NEAR(primitive_signed_distance(sphere, {0.0, 0.0, 0.0}), -0.05, 1e-12);
  EXPECT_NEAR(primitive_signed_distance(sphere, {0.03, 0.04, 0.12}), 0.08, 1e-12);    // |p| = 0.13
  const Primitive cylinder = Primitive::cylinder(0.1, 0.4);
  EXPECT_NEAR(primitive_signed_distance(cylinder, {0.06, 0.08, 0.0}), 0.0, 1e-12);    // on the side
  EXPECT_NEAR(primitive_signed_distance(cylinder, {0.0, 0.0, 0.15}), -0.05, 1e-12);   // nearer the cap
  EXPECT_NEAR(primitive_signed_distance(cylinder, {0.13, 0.0, 0.24}), 0.05, 1e-12);   // beside the rim: 3-4-5
  // Cone of radius 0.1 and height 0.2 (base z = -0.1, apex z = 0.1): the slant's outward normal is (2, 1)/sqrt 5.
  const Primitive cone = Primitive::cone(0.1, 0.2);
  EXPECT_NEAR(primitive_signed_distance(cone, {0.0, 0.0, -0.12}), 0.02, 1e-12);       // below the base
  EXPECT_NEAR(primitive_signed_distance(cone, {0.0, 0.0, -0.09}), -0.01, 1e-12);      // above the base, inside
  const double s5 = std::sqrt(5.0);
  const Eigen::Vector2d on_slant(0.05, 0.0), out(2 / s5, 1 / s5);
  for (double d : {0.01, -0.01}) {
    const Eigen::Vector2d x = on_slant + d * out;
    EXPECT_NEAR(primitive_signed_distance(cone, {x.x(), 0.0, x.y()}), d, 1e-12) << d;
  }
  EXPECT_NEAR(primitive_signed_distance(cone, {0.0, 0.0, 0.13}), 0.03, 1e-12);        // above the apex
}

TEST(SignedDistance, MeshSignAndBoundingSphere) {
  // A tessellated sphere: the sign from ray casts, the depth inside at most the true one plus the facets' sag.
  const ObjectModel mesh = make_mesh_object(std::make_shared<TriangleMesh>(primitive_mesh(Primitive::sphere(0.05), 64)));
  const Eigen::Isometry3d X_WO(Eigen::Translation3d(0.5, 0.0, 0.7));
  const PosedObjectDistance sd(mesh, X_WO);
  EXPECT_LT(sd.signed_distance({0.5, 0.0, 0.7}), -0.049);
  EXPECT_GE(sd.signed_distance({0.5, 0.0, 0.7}), -0.05 - 1e-9);
  EXPECT_GT(sd.signed_distance({0.5, 0.0, 0.8}), 0.0);
  EXPECT_EQ(sd.depth({0.5, 0.0, 0.8}), 0.0);
  EXPECT_NEAR(sd.depth({0.5, 0.0, 0.69}), 0.04, 0.001);
  EXPECT_LT((sd.center_W() - Eigen::Vector3d(0.5, 0.0, 0.7)).norm(), 1e-9);
  EXPECT_NEAR(sd.radius(), 0.05, 1e-9);
}

}  // namespace
}  // namespace graspsim
