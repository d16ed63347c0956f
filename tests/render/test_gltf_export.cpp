// glTF scenes load back with tinygltf: nodes, meshes, names, poses and materials as written.
#include "sim/render/gltf_export.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>

#include "objects/error.hpp"
#include "sim/render/grasp_scene.hpp"

namespace graspsim {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("graspsim_test_gltf_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

tinygltf::Model load(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path)) << error;
  return model;
}

TEST(GlbExport, LoadsBackWithOneNodePerItemUnderAZupToYupRootAndSharedMeshes) {
  auto sphere = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::sphere(0.02), 16));
  RenderScene scene;
  scene.items.push_back({"contact/planned/0", sphere, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.2, 0.3)), {1, 0, 0, 1}, true});
  scene.items.push_back({"contact/planned/1", sphere, Eigen::Isometry3d::Identity(), {1, 0, 0, 1}, true});  // shares
  scene.items.push_back({"contact/planned/2", sphere, Eigen::Isometry3d::Identity(), {0, 1, 0, 0.4}, true});
  scene.items.push_back({"empty", std::make_shared<const TriangleMesh>(), Eigen::Isometry3d::Identity(), {1, 1, 1, 1}, true});
  const auto path = scratch("scene.glb");
  const GltfCounts counts = write_glb(path.string(), scene);
  EXPECT_EQ(counts.nodes, 4);
  EXPECT_EQ(counts.meshes, 2);
  const tinygltf::Model model = load(path.string());
  ASSERT_EQ(model.nodes.size(), 4u);
  EXPECT_EQ(model.meshes.size(), 2u);
  ASSERT_EQ(model.scenes.size(), 1u);
  const tinygltf::Node& root = model.nodes[static_cast<std::size_t>(model.scenes[0].nodes.at(0))];
  EXPECT_EQ(root.name, "graspsim");
  EXPECT_EQ(root.children.size(), 3u);
  ASSERT_EQ(root.rotation.size(), 4u);
  // Rotating z = (0, 0, 1) by the root's rotation gives glTF's up, y.
  const Eigen::Quaterniond r(root.rotation[3], root.rotation[0], root.rotation[1], root.rotation[2]);
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  const tinygltf::Node& first = model.nodes[static_cast<std::size_t>(root.children[0])];
  EXPECT_EQ(first.name, "contact/planned/0");
  ASSERT_EQ(first.translation.size(), 3u);
  EXPECT_DOUBLE_EQ(first.translation[1], 0.2);
  const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(first.mesh)];
  const tinygltf::Accessor& positions = model.accessors[static_cast<std::size_t>(mesh.primitives[0].attributes.at("POSITION"))];
  EXPECT_EQ(positions.count, sphere->vertices.size());
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(mesh.primitives[0].indices)].count, 3 * sphere->triangles.size());
  const tinygltf::Mesh& veiled = model.meshes[static_cast<std::size_t>(model.nodes[static_cast<std::size_t>(root.children[2])].mesh)];
  EXPECT_EQ(model.materials[static_cast<std::size_t>(veiled.primitives[0].material)].alphaMode, "BLEND");
}

TEST(GlbExport, GraspSceneExportsRobotlessPlanWithItsOverlays) {
  const ObjectModel ball = make_primitive_object(Primitive::sphere(0.04));
  GraspScene scene;
  scene.X_WO = Eigen::Isometry3d::Identity();
  scene.virtual_primitive = *ball.primitive;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * M_PI * i / 3;
    const Eigen::Vector3d n(-std::cos(a), -std::sin(a), 0);
    scene.planned_contacts.push_back({-0.04 * n, n, 0.5, kHandFingers[i]});
  }
  const RenderScene composed = compose(scene, nullptr, object_surface(ball));
  const auto path = scratch("plan.glb");
  const GltfCounts counts = write_glb(path.string(), composed);
  // The object, the wireframe, and per contact its marker, normal and cone.
  EXPECT_EQ(counts.nodes, 1 + 2 + 3 * 3);
  EXPECT_EQ(counts.meshes, 2 + 3 * 3);
  const tinygltf::Model model = load(path.string());
  EXPECT_EQ(static_cast<int>(model.nodes.size()), counts.nodes);
  EXPECT_EQ(static_cast<int>(model.meshes.size()), counts.meshes);
}

TEST(GlbExport, UnwritablePathIsAnInputErrorNamingIt) {
  const auto path = scratch("no_such_folder") / "x.glb";
  try {
    write_glb(path.string(), RenderScene{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

}  // namespace
}  // namespace graspsim
