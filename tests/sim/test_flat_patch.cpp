// The contact patch of a box face lying flat on a cylinder or cone, against the geometry worked out by hand.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConeShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>
#include <cmath>

#include "sim/flat_patch.hpp"

namespace graspsim::world_detail {
namespace {

constexpr double kMargin = 0.001;
constexpr double kTolerance = 2e-4;
constexpr double kFar = 0.02;

// A palm cushion 4 x 7 cm, 12 mm thick, its top face at z = 0 facing +z.
struct Cushion {
  btBoxShape shape{btVector3(0.02, 0.035, 0.006)};
  btTransform X_W{btMatrix3x3::getIdentity(), btVector3(0, 0, -0.006)};
  Cushion() { shape.setMargin(kMargin); }
};

btCylinderShapeZ can(double radius, double height) {
  btCylinderShapeZ c(btVector3(radius, radius, height / 2));
  c.setMargin(kMargin);
  return c;
}

// A can lying on the cushion along its y axis, its side touching the face at z = 0 (rotated about x, then
// tilted about x by tilt_rad more).
btTransform lying_along_y(double radius, double tilt_rad = 0.0) {
  btTransform X;
  X.setBasis(btMatrix3x3(btQuaternion(btVector3(1, 0, 0), M_PI / 2 + tilt_rad)));
  X.setOrigin(btVector3(0, 0, radius));
  return X;
}

const btVector3 kUp(0, 0, -1);  // from the round shape (above) toward the box (below)

TEST(FlatPatch, ACanLyingAlongAPalmTouchesItAlongTheWholePalm) {
  const Cushion palm;
  const auto c = can(0.034, 0.102);  // longer than the 7 cm cushion: the line is clipped to the face
  const auto patch = flat_patch(palm.shape, palm.X_W, c, lying_along_y(0.034), kUp, kTolerance, kFar);
  ASSERT_EQ(patch.size(), 2u);
  std::vector<double> y;
  for (const PatchPoint& p : patch) {
    EXPECT_NEAR(p.distance_m, 0.0, 1e-6);
    EXPECT_NEAR(p.on_round_W.x(), 0.0, 1e-4);
    EXPECT_NEAR(p.on_round_W.z(), 0.0, 1e-6);
    y.push_back(p.on_round_W.y());
  }
  std::sort(y.begin(), y.end());
  EXPECT_NEAR(y[0], -0.035, 1e-6);
  EXPECT_NEAR(y[1], 0.035, 1e-6);
}

TEST(FlatPatch, AShortCanLyingOnAPalmTouchesItFromRimToRim) {
  const Cushion palm;
  const auto c = can(0.02, 0.04);
  const auto patch = flat_patch(palm.shape, palm.X_W, c, lying_along_y(0.02), kUp, kTolerance, kFar);
  ASSERT_EQ(patch.size(), 2u);
  // The ends of the side's straight line: the core cylinder's rim, the margin rounding the edge.
  for (const PatchPoint& p : patch) EXPECT_NEAR(std::abs(p.on_round_W.y()), 0.02 - kMargin, 1e-5);
}

TEST(FlatPatch, ACanTiltedPastTheToleranceKeepsItsSinglePoint) {
  const Cushion palm;
  const auto c = can(0.034, 0.102);
  // Over the 10 cm line, 0.3 degrees raise one end 0.5 mm above the other: more than the 0.2 mm tolerance.
  const double tilt = 0.3 * M_PI / 180;
  btTransform X = lying_along_y(0.034, tilt);
  EXPECT_TRUE(flat_patch(palm.shape, palm.X_W, c, X, kUp, kTolerance, kFar).empty());
  // 0.05 degrees (0.09 mm) is flat.
  X = lying_along_y(0.034, 0.05 * M_PI / 180);
  EXPECT_EQ(flat_patch(palm.shape, palm.X_W, c, X, kUp, kTolerance, kFar).size(), 2u);
}

TEST(FlatPatch, ACanStandingOnATableRestsOnFourPointsOfItsRim) {
  btBoxShape table(btVector3(0.3, 0.4, 0.02));
  table.setMargin(kMargin);
  const btTransform X_table(btMatrix3x3::getIdentity(), btVector3(0, 0, -0.02));
  const auto c = can(0.034, 0.102);
  const btTransform X_can(btMatrix3x3::getIdentity(), btVector3(0.05, -0.1, 0.051));
  const auto patch = flat_patch(table, X_table, c, X_can, kUp, kTolerance, kFar);
  ASSERT_EQ(patch.size(), 4u);
  for (const PatchPoint& p : patch) {
    EXPECT_NEAR(p.distance_m, 0.0, 1e-6);
    const double r = std::hypot(p.on_round_W.x() - 0.05, p.on_round_W.y() + 0.1);
    EXPECT_NEAR(r, 0.034 - kMargin, 1e-4);
  }
}

TEST(FlatPatch, AConeLyingOnItsSideTouchesAlongItsSlantLine) {
  btBoxShape table(btVector3(0.3, 0.4, 0.02));
  table.setMargin(kMargin);
  const btTransform X_table(btMatrix3x3::getIdentity(), btVector3(0, 0, -0.02));
  const double r = 0.03, h = 0.05;
  btConeShapeZ cone(r, h);
  cone.setMargin(kMargin);
  // Turned about x until the slant line from the apex to the rim's -y point is level, underneath the cone.
  btTransform X;
  X.setBasis(btMatrix3x3(btQuaternion(btVector3(1, 0, 0), M_PI + std::atan2(h, r))));
  X.setOrigin(btVector3(0, 0, 0));
  const btVector3 lowest = X * cone.localGetSupportingVertex(btVector3(0, 0, -1) * X.getBasis());
  X.setOrigin(btVector3(0, 0, -lowest.z()));
  const auto patch = flat_patch(table, X_table, cone, X, kUp, kTolerance, kFar);
  ASSERT_EQ(patch.size(), 2u);
  const double length = (patch[0].on_round_W - patch[1].on_round_W).length();
  EXPECT_NEAR(length, std::hypot(r, h), 0.004);  // the slant line, less what the margin rounds off its ends
  for (const PatchPoint& p : patch) EXPECT_NEAR(p.distance_m, 0.0, 1e-5);
}

TEST(FlatPatch, ASphereHasNoPatch) {
  const Cushion palm;
  btSphereShape ball(0.03);
  const btTransform X(btMatrix3x3::getIdentity(), btVector3(0, 0, 0.03));
  EXPECT_TRUE(flat_patch(palm.shape, palm.X_W, ball, X, kUp, kTolerance, kFar).empty());
}

TEST(FlatPatch, AnEdgeContactHasNoPatch) {
  // The cushion turned 45 degrees about y: its edge, not a face, meets the can.
  Cushion palm;
  palm.X_W.setBasis(btMatrix3x3(btQuaternion(btVector3(0, 1, 0), M_PI / 4)));
  const auto c = can(0.034, 0.102);
  EXPECT_TRUE(flat_patch(palm.shape, palm.X_W, c, lying_along_y(0.034), kUp, kTolerance, kFar).empty());
}

TEST(FlatPatch, OnlyCylindersAndConesHaveFlatFeatures) {
  const auto c = can(0.03, 0.1);
  btConeShapeZ cone(0.03, 0.05);
  btSphereShape ball(0.03);
  btBoxShape box(btVector3(0.1, 0.1, 0.1));
  EXPECT_TRUE(has_flat_features(c));
  EXPECT_TRUE(has_flat_features(cone));
  EXPECT_FALSE(has_flat_features(ball));
  EXPECT_FALSE(has_flat_features(box));  // boxes against boxes: Bullet clips polytopes itself
}

}  // namespace
}  // namespace graspsim::world_detail
