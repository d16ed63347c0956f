#include "objects/solid_inertia.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace graspsim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Vector3d(0.3, -0.1, 0.2));
  pose.rotate(Eigen::AngleAxisd(0.9, Vector3d(1, -2, 0.5).normalized()));
  return pose;
}

// Analytic and polyhedral integrals agree: exactly for a box, to the tessellation error for round shapes.
TEST(SolidInertia, MeshIntegralsMatchAnalyticPrimitives) {
  struct Case {
    Primitive primitive;
    double tolerance;  // relative
  };
  const Case cases[] = {{Primitive::box(Vector3d(0.02, 0.05, 0.1), some_pose()), 1e-10},
                        {Primitive::sphere(0.04, some_pose()), 5e-3},
                        {Primitive::cylinder(0.03, 0.12, some_pose()), 5e-3},
                        {Primitive::cone(0.05, 0.1, some_pose()), 5e-3}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.primitive.kind)));
    const SolidInertia analytic = solid_inertia(c.primitive, 800);
    const SolidInertia mesh = solid_inertia(primitive_mesh(c.primitive, 256), 800);
    EXPECT_NEAR(mesh.mass_kg, analytic.mass_kg, c.tolerance * analytic.mass_kg);
    const double size = std::cbrt(volume(c.primitive));
    EXPECT_LT((mesh.com - analytic.com).norm(), c.tolerance * size);
    EXPECT_LT((mesh.inertia - analytic.inertia).norm(), 2 * c.tolerance * analytic.inertia.norm());
  }
}

TEST(SolidInertia, ConeCentreOfMassIsAQuarterUpFromTheBase) {
  const SolidInertia p = solid_inertia(Primitive::cone(0.05, 0.2), 1000);
  EXPECT_NEAR(p.com.z(), -0.1 + 0.05, 1e-15);
  EXPECT_NEAR(p.mass_kg, 1000 * M_PI * 0.05 * 0.05 * 0.2 / 3, 1e-12);
}

TEST(SolidInertia, InertiaIsSymmetricPositiveAndObeysTriangleInequality) {
  const SolidInertia p = solid_inertia(primitive_mesh(Primitive::cylinder(0.02, 0.3, some_pose()), 64), 1000);
  EXPECT_TRUE(p.inertia.isApprox(p.inertia.transpose(), 1e-12));
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Matrix3d>(p.inertia).eigenvalues();
  EXPECT_GT(moments.minCoeff(), 0);
  EXPECT_LE(moments[2], moments[0] + moments[1] + 1e-15);
}

TEST(SolidInertia, ObjectMassComesFromFileThenDensityThenDefault) {
  ObjectModel object = make_primitive_object(Primitive::box(Vector3d(0.05, 0.05, 0.05)));  // 1e-3 m^3
  EXPECT_NEAR(object_inertia(object, 500).mass_kg, 0.5, 1e-12);
  object.density_kg_m3 = 2000;
  EXPECT_NEAR(object_inertia(object, 500).mass_kg, 2.0, 1e-12);
  object.mass_kg = 0.3;
  const SolidInertia p = object_inertia(object, 500);
  EXPECT_NEAR(p.mass_kg, 0.3, 1e-12);
  EXPECT_NEAR(p.inertia(0, 0), 0.3 / 3 * (0.05 * 0.05 * 2), 1e-15);
}

TEST(SolidInertia, UnitCubeMeshMatchesTheAnalyticValues) {
  const TriangleMesh cube = primitive_mesh(Primitive::box(Vector3d::Constant(0.5), Eigen::Isometry3d(Eigen::Translation3d(0.5, 0.5, 0.5))), 8);
  const SolidInertia mp = solid_inertia(cube, 6.0);
  EXPECT_NEAR(mp.volume_m3, 1.0, 1e-12);
  EXPECT_NEAR((mp.com - Eigen::Vector3d::Constant(0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(mp.inertia(0, 0), 6.0 * 2.0 / 12.0, 1e-12);  // m (a^2 + b^2) / 12
  EXPECT_NEAR(mp.inertia(0, 1), 0.0, 1e-12);
}

TEST(SolidInertia, PrincipalAxesRecoverTheTensor) {
  Eigen::Matrix3d I;
  I << 0.3, 0.05, -0.02, 0.05, 0.2, 0.01, -0.02, 0.01, 0.1;
  Eigen::Matrix3d R;
  Eigen::Vector3d d;
  principal_axes(I, R, d);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_LT((R * d.asDiagonal() * R.transpose() - I).norm(), 1e-14);
}

}  // namespace
}  // namespace graspsim
