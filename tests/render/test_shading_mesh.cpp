// Drawing normals: flat across creases, smooth across gentle bends.
#include "sim/render/shading_mesh.hpp"

#include <gtest/gtest.h>

namespace graspsim {
namespace {

Eigen::Vector3f normal_of(const ShadingMesh& m, std::uint32_t v) { return {m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]}; }
Eigen::Vector3d position_of(const ShadingMesh& m, std::uint32_t v) {
  return Eigen::Vector3f(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]).cast<double>();
}

TEST(ShadingMesh, BoxFacesStayFlatWithFourVerticesEach) {
  const TriangleMesh box = primitive_mesh(Primitive::box(Eigen::Vector3d(0.1, 0.2, 0.3)));
  const ShadingMesh m = shading_mesh(box);
  EXPECT_EQ(m.indices.size(), 3 * box.triangles.size());
  EXPECT_EQ(m.positions.size() / 3, 24u);  // 8 corners x 3 faces
  for (std::size_t t = 0; t < box.triangles.size(); ++t) {
    const Eigen::Vector3d& a = box.vertices[box.triangles[t][0]];
    const Eigen::Vector3d face = (box.vertices[box.triangles[t][1]] - a).cross(box.vertices[box.triangles[t][2]] - a).normalized();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[3 * t + static_cast<std::size_t>(k)];
      EXPECT_TRUE(normal_of(m, v).cast<double>().isApprox(face, 1e-6));
      EXPECT_TRUE(position_of(m, v).isApprox(box.vertices[box.triangles[t][k]], 1e-6));
    }
  }
}

TEST(ShadingMesh, SphereNormalsAreSmoothAndPointOutward) {
  const TriangleMesh sphere = primitive_mesh(Primitive::sphere(1.0), 48);
  const ShadingMesh m = shading_mesh(sphere);
  EXPECT_LE(m.positions.size() / 3, sphere.vertices.size() + 48);  // poles aside, one vertex per vertex
  for (std::size_t v = 0; v < m.positions.size() / 3; ++v) {
    const Eigen::Vector3d radial = position_of(m, static_cast<std::uint32_t>(v)).normalized();
    EXPECT_GT(normal_of(m, static_cast<std::uint32_t>(v)).cast<double>().dot(radial), 0.995);
  }
}

TEST(SimplifiedForDrawing, BigMeshFitsTheBudgetAndKeepsItsShape) {
  const TriangleMesh sphere = primitive_mesh(Primitive::sphere(0.05), 400);
  ASSERT_GT(sphere.triangles.size(), 100000u);
  const TriangleMesh drawn = simplified_for_drawing(sphere, 20000);
  EXPECT_LE(drawn.triangles.size(), 20000u);
  EXPECT_GT(drawn.triangles.size(), 2000u);
  for (const Eigen::Vector3d& v : drawn.vertices) EXPECT_NEAR(v.norm(), 0.05, 0.05 * 0.02);
  const TriangleMesh small = primitive_mesh(Primitive::sphere(0.05), 16);
  EXPECT_EQ(simplified_for_drawing(small, 20000).triangles, small.triangles);
}

TEST(ClosedAndOriented, HoldsForPrimitivesAndFailsForAnOpenOrFlippedSurface) {
  TriangleMesh box = primitive_mesh(Primitive::box(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(is_closed_and_oriented(box));
  EXPECT_TRUE(is_closed_and_oriented(primitive_mesh(Primitive::cone(1, 2), 12)));
  TriangleMesh open = box;
  open.triangles.pop_back();
  EXPECT_FALSE(is_closed_and_oriented(open));
  std::swap(box.triangles[0][1], box.triangles[0][2]);
  EXPECT_FALSE(is_closed_and_oriented(box));
}

}  // namespace
}  // namespace graspsim
