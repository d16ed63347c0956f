// Grip forces that cancel on the object, and the collision-shape simplification of robot links.
#include "sim/grip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/shapes.hpp"

namespace graspsim {
namespace {

TEST(BalancedSqueeze, ThumbOpposingTwoFingersPushesAsHardAsBoth) {
  // A pinch on a box: F1 and F2 side by side on one face, the thumb opposite, between them.
  const std::vector<GripContact> contacts = {{{0.03, 0.012, 0}, {-1, 0, 0}},
                                             {{0.03, -0.012, 0}, {-1, 0, 0}},
                                             {{-0.03, 0, 0}, {1, 0, 0}}};
  const std::vector<double> l = balanced_squeeze(contacts);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_NEAR(l[0], 0.75, 1e-6);
  EXPECT_NEAR(l[1], 0.75, 1e-6);
  EXPECT_NEAR(l[2], 1.5, 1e-6);
  EXPECT_LT(squeeze_imbalance(contacts, l), 1e-6);
  // Equal forces would push the object toward the thumb.
  EXPECT_GT(squeeze_imbalance(contacts, {1.0, 1.0, 1.0}), 0.2);
}

TEST(BalancedSqueeze, ThreeFingersAHundredAndTwentyDegreesApartPushEqually) {
  std::vector<GripContact> contacts;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    const Eigen::Vector3d p(0.04 * std::cos(a), 0.04 * std::sin(a), 0.0);
    contacts.push_back({p, -p.normalized()});
  }
  const std::vector<double> l = balanced_squeeze(contacts);
  for (double v : l) EXPECT_NEAR(v, 1.0, 1e-6);
}

TEST(BalancedSqueeze, EveryActiveContactPushesAtLeastItsMinimumShare) {
  // Two fingers side by side and nothing opposite: no balance exists; both still press, equally.
  const std::vector<GripContact> contacts = {{{0.03, 0.01, 0}, {-1, 0, 0}}, {{0.03, -0.01, 0}, {-1, 0, 0}}};
  const std::vector<double> l = balanced_squeeze(contacts, 0.25);
  EXPECT_NEAR(l[0], 1.0, 1e-6);
  EXPECT_NEAR(l[1], 1.0, 1e-6);
}

TEST(BalancedSqueeze, APassivePalmTakesWhatTheFingersCannotBalance) {
  // Two fingers pressing the object down onto the palm from 45 degrees: the palm carries the vertical sum.
  const double c = std::sqrt(0.5);
  const std::vector<GripContact> contacts = {{{0.03, 0, 0.02}, {-c, 0, -c}},
                                             {{-0.03, 0, 0.02}, {c, 0, -c}},
                                             {{0, 0, 0}, {0, 0, 1}, true}};
  const std::vector<double> l = balanced_squeeze(contacts);
  EXPECT_NEAR(l[0], 1.0, 1e-6);
  EXPECT_NEAR(l[1], 1.0, 1e-6);
  EXPECT_NEAR(l[2], 2.0 * c, 1e-6);
  EXPECT_LT(squeeze_imbalance(contacts, l), 1e-6);
}

SimShape sphere_at(const Eigen::Vector3d& c, double r) {
  SimShape s;
  s.kind = SimShape::Kind::sphere;
  s.radius = r;
  s.X_FS.translation() = c;
  return s;
}

SimShape cylinder_along_z(double z_center, double r, double h) {
  SimShape s;
  s.kind = SimShape::Kind::cylinder;
  s.radius = r;
  s.height = h;
  s.X_FS.translation() = Eigen::Vector3d(0, 0, z_center);
  return s;
}

// A thumb opposing two fingers, targets 10, 5 and 5 N.
TEST(BalancedGripTargets, FingersThatMakeTheirTargetsKeepThem) {
  const std::vector<double> t = balanced_grip_targets({10, 5, 5}, {10, 5, 5});
  EXPECT_EQ(t, (std::vector<double>{10, 5, 5}));
  EXPECT_EQ(balanced_grip_targets({10, 5, 5}, {9.5, 4.6, 5.2}), (std::vector<double>{10, 5, 5}));  // 0.92 + 0.1 > 1
}

TEST(BalancedGripTargets, AFingerShortOfItsTargetHoldsTheOthersAtItsShareAndLeadsThemUp) {
  // F1 makes 40% of its target: every finger is driven to 50% of its own, F1 above what it makes, the others
  // below, so the forces keep the proportions in which they cancel.
  const std::vector<double> t = balanced_grip_targets({10, 5, 5}, {10, 2, 5});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[0], 5.0);
  EXPECT_DOUBLE_EQ(t[1], 2.5);
  EXPECT_DOUBLE_EQ(t[2], 2.5);
  EXPECT_GT(t[1], 2.0);
  // A wider slack lets the others run further ahead.
  EXPECT_DOUBLE_EQ(balanced_grip_targets({10, 5, 5}, {10, 2, 5}, 0.3)[0], 7.0);
}

TEST(BalancedGripTargets, FingersNotTouchingOrWithoutATargetTakeNoPart) {
  // F2 touches nothing (measured 0) and the palm-side finger has no target: the thumb and F1 make theirs.
  EXPECT_EQ(balanced_grip_targets({10, 5, 5}, {10, 5, 0}), (std::vector<double>{10, 5, 5}));
  const std::vector<double> t = balanced_grip_targets({10, 0, 5}, {6, 3, 3});
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[0], 7.0);
  EXPECT_EQ(t[1], 0.0);
  EXPECT_DOUBLE_EQ(t[2], 3.5);
}

TEST(SimplifyShapes, ACylinderCappedByTwoSpheresOfItsRadiusIsOneCapsule) {
  const std::vector<SimShape> out =
      simplify_shapes({sphere_at({0, 0, 0}, 0.01), cylinder_along_z(0.035, 0.01, 0.07), sphere_at({0, 0, 0.07}, 0.01)});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, SimShape::Kind::capsule);
  EXPECT_DOUBLE_EQ(out[0].radius, 0.01);
  EXPECT_DOUBLE_EQ(out[0].height, 0.07);
  // Its extent along z is the union's: from -r to 0.07 + r.
  EXPECT_NEAR(min_along(out[0], Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ()), -0.01, 1e-12);
  EXPECT_NEAR(-min_along(out[0], Eigen::Isometry3d::Identity(), -Eigen::Vector3d::UnitZ()), 0.08, 1e-12);
}

TEST(SimplifyShapes, OneCapOrAnotherRadiusStaysAsItIs) {
  EXPECT_EQ(simplify_shapes({sphere_at({0, 0, 0}, 0.01), cylinder_along_z(0.035, 0.01, 0.07)}).size(), 2u);
  EXPECT_EQ(simplify_shapes({sphere_at({0, 0, 0}, 0.012), cylinder_along_z(0.035, 0.01, 0.07),
                             sphere_at({0, 0, 0.07}, 0.012)})
                .size(),
            3u);
}

TEST(SimplifyShapes, ASphereInsideAnotherShapeIsDropped) {
  SimShape box;
  box.kind = SimShape::Kind::box;
  box.half_extents = Eigen::Vector3d(0.02, 0.02, 0.01);
  const std::vector<SimShape> inside = simplify_shapes({box, sphere_at({0.01, 0, 0}, 0.005)});
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_EQ(inside[0].kind, SimShape::Kind::box);
  // Poking out by a millimetre: kept.
  EXPECT_EQ(simplify_shapes({box, sphere_at({0.016, 0, 0}, 0.005)}).size(), 2u);
}

}  // namespace
}  // namespace graspsim
