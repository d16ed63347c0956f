#include "objects/primitive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "objects/error.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;

Ray ray_from(const Vector3d& origin, const Vector3d& target) {
  return Ray{origin, (target - origin).normalized()};
}

TEST(Primitive, BoxHitMatchesFacePlane) {
  const Primitive box = Primitive::box(Vector3d(0.1, 0.2, 0.3));
  const auto hit = intersect(box, ray_from(Vector3d(1, 0.05, -0.1), Vector3d(0, 0.05, -0.1)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 0.9, 1e-12);
  EXPECT_TRUE(hit->point.isApprox(Vector3d(0.1, 0.05, -0.1), 1e-12));
  EXPECT_TRUE(hit->normal.isApprox(Vector3d::UnitX(), 1e-12));
}

TEST(Primitive, SphereHitOnRayTowardCentreIsRadiusAway) {
  const Primitive sphere = Primitive::sphere(0.04);
  const Vector3d dir = Vector3d(1, 2, -3).normalized();
  const auto hit = intersect(sphere, ray_from(0.5 * dir, Vector3d::Zero()));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.norm(), 0.04, 1e-12);
  EXPECT_TRUE(hit->normal.isApprox(dir, 1e-12));
}

TEST(Primitive, CylinderSideAndCapNormals) {
  const Primitive cyl = Primitive::cylinder(0.03, 0.1);
  const auto side = intersect(cyl, ray_from(Vector3d(0, 0.5, 0.02), Vector3d(0, 0, 0.02)));
  ASSERT_TRUE(side);
  EXPECT_TRUE(side->point.isApprox(Vector3d(0, 0.03, 0.02), 1e-12));
  EXPECT_TRUE(side->normal.isApprox(Vector3d::UnitY(), 1e-12));
  const auto cap = intersect(cyl, ray_from(Vector3d(0.01, 0, 1), Vector3d(0.01, 0, 0)));
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->point.z(), 0.05, 1e-12);
  EXPECT_TRUE(cap->normal.isApprox(Vector3d::UnitZ(), 1e-12));
}

TEST(Primitive, ConeSideHitHasAnalyticRadiusAndNormal) {
  const double R = 0.05, h = 0.12;
  const Primitive cone = Primitive::cone(R, h);
  // A horizontal ray at height z hits the side at radius R (h/2 - z) / h.
  const double z = 0.01;
  const auto hit = intersect(cone, ray_from(Vector3d(1, 0, z), Vector3d(0, 0, z)));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), R * (h / 2 - z) / h, 1e-12);
  // The outward normal leans up by the half-angle: n ~ (h, 0, R) normalized.
  EXPECT_TRUE(hit->normal.isApprox(Vector3d(h, 0, R).normalized(), 1e-12));
  const auto base = intersect(cone, ray_from(Vector3d(0.01, 0.01, -1), Vector3d(0.01, 0.01, 0)));
  ASSERT_TRUE(base);
  EXPECT_NEAR(base->point.z(), -h / 2, 1e-12);
  EXPECT_TRUE(base->normal.isApprox(-Vector3d::UnitZ(), 1e-12));
}

TEST(Primitive, PoseTransformsHitsAndNormals) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Vector3d(1, 2, 3));
  pose.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vector3d::UnitX()));  // local z -> world -y
  const Primitive cyl = Primitive::cylinder(0.03, 0.1, pose);
  const auto hit = intersect(cyl, ray_from(Vector3d(1, 0, 3), Vector3d(1, 2, 3)));
  ASSERT_TRUE(hit);  // enters the flat cap at y = 2 - 0.05
  EXPECT_TRUE(hit->point.isApprox(Vector3d(1, 1.95, 3), 1e-12));
  EXPECT_TRUE(hit->normal.isApprox(-Vector3d::UnitY(), 1e-12));
}

TEST(Primitive, MissAndMaxDistance) {
  const Primitive sphere = Primitive::sphere(0.1);
  EXPECT_FALSE(intersect(sphere, Ray{Vector3d(1, 1, 0), Vector3d::UnitX()}));
  EXPECT_FALSE(intersect(sphere, Ray{Vector3d(1, 0, 0), -Vector3d::UnitX(), 0.5}));
}

TEST(Primitive, VolumesAndContainment) {
  EXPECT_NEAR(volume(Primitive::box(Vector3d(1, 2, 3))), 48.0, 1e-12);
  EXPECT_NEAR(volume(Primitive::cone(1, 3)), std::numbers::pi, 1e-12);
  const Primitive cone = Primitive::cone(0.05, 0.1);
  EXPECT_TRUE(contains(cone, Vector3d(0.049, 0, -0.05)));
  EXPECT_FALSE(contains(cone, Vector3d(0.03, 0, 0.04)));
}

TEST(Primitive, ValidateRejectsNonPositiveAndNaN) {
  EXPECT_THROW(validate(Primitive::sphere(-1), "obj.yaml"), InputError);
  EXPECT_THROW(validate(Primitive::cylinder(std::nan(""), 1), "obj.yaml"), InputError);
  try {
    validate(Primitive::box(Vector3d(1, 0, 1)), "obj.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "obj.yaml");
    EXPECT_NE(std::string(e.what()).find("half_extents[1]"), std::string::npos);
  }
}

}  // namespace
}  // namespace graspsim
