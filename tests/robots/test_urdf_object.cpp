// Objects described by URDF: one link's visual is the surface, its collision the collision mesh, its mass kept.
#include "robots/urdf_object.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "objects/error.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

std::string write_urdf(const std::string& name, const std::string& xml) {
  const fs::path dir = fs::path(testing::TempDir()) / "graspsim_test_urdf_object";
  fs::create_directories(dir);
  std::ofstream(dir / name) << xml;
  return (dir / name).string();
}

TEST(UrdfObject, ABoxLinkIsABoxPrimitiveWithItsMass) {
  const std::string path = write_urdf("box.urdf", R"(<robot name="block"><link name="base_link">
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.04 0.06 0.1"/></geometry></visual>
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.04 0.06 0.1"/></geometry></collision>
    <inertial><mass value="0.25"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
    </link></robot>)");
  EXPECT_TRUE(is_urdf_path(path));
  const ObjectModel o = load_urdf_object(path);
  EXPECT_EQ(o.name, "block");
  ASSERT_TRUE(o.primitive);
  EXPECT_EQ(o.primitive->kind, PrimitiveKind::box);
  EXPECT_TRUE(o.primitive->half_extents.isApprox(Eigen::Vector3d(0.02, 0.03, 0.05)));
  EXPECT_NEAR(o.primitive->pose.translation().z(), 0.05, 1e-12);  // the <origin> applies
  ASSERT_TRUE(o.mass_kg);
  EXPECT_DOUBLE_EQ(*o.mass_kg, 0.25);
}

TEST(UrdfObject, TwoLinksWithGeometryAreBadInput) {
  const std::string path = write_urdf("two.urdf", R"(<robot name="two">
    <link name="a"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
    <link name="b"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
    <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)");
  try {
    load_urdf_object(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.detail().find("exactly one link"), std::string::npos) << e.what();
  }
}

TEST(UrdfObject, AYcbUrdfGivesItsScanWithTheShippedPiecesAtTheCentroid) {
  const fs::path urdf = fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb/005_tomato_soup_can/tomato_soup_can.relative.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << "no YCB soup can URDF at " << urdf;
  const ObjectModel o = load_urdf_object(urdf.string());
  ASSERT_TRUE(o.mesh);
  ASSERT_TRUE(o.collision_mesh);
  EXPECT_GT(o.mesh->triangles.size(), 16000u);  // the visual scan (16,384 less collapsed ones), not the pieces
  EXPECT_LT(o.collision_mesh->triangles.size(), 3000u);
  EXPECT_EQ(fs::path(o.visual_mesh_path).filename(), "textured.obj");
  EXPECT_DOUBLE_EQ(o.mass_kg.value_or(0), 0.349);
  // The <origin> is minus the mesh centroid: the link frame sits in the middle of the can.
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : o.mesh->vertices) box.extend(v);
  EXPECT_LT(box.center().norm(), 0.005);
}

}  // namespace
}  // namespace graspsim
