// The scene: objects rest on the table top.
#include "objects/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace graspsim {
namespace {

TEST(Scene, PlacementRestsTheObjectOnTheTable) {
  const ObjectModel cone = make_primitive_object(Primitive::cone(0.05, 0.14));
  const Eigen::Isometry3d X_WO = place_object_on_table(cone);
  EXPECT_NEAR(X_WO.translation().z(), 0.70 + 0.07, 1e-9);
  const Eigen::Matrix3d lying = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const ObjectModel can = make_primitive_object(Primitive::cylinder(0.035, 0.10));
  EXPECT_NEAR(place_object_on_table(can, {}, lying).translation().z(), 0.70 + 0.035, 1e-6);
}

}  // namespace
}  // namespace graspsim
