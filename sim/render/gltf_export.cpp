#include "sim/render/gltf_export.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <tuple>

#include "objects/error.hpp"
#include "sim/render/shading_mesh.hpp"

namespace graspsim {
namespace {

// Appends raw bytes to the single buffer and makes a view of them.
int add_view(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), begin, begin + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int add_accessor(tinygltf::Model& model, int view, int component, int type, std::size_t count,
                 std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = component;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

int add_mesh(tinygltf::Model& model, const TriangleMesh& triangles, int material, const std::string& name) {
  const ShadingMesh mesh = shading_mesh(triangles);
  const std::vector<float>& positions = mesh.positions;
  const std::vector<float>& normals = mesh.normals;
  const std::vector<std::uint32_t>& indices = mesh.indices;
  std::vector<double> min(3, INFINITY), max(3, -INFINITY);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    min[i % 3] = std::min<double>(min[i % 3], positions[i]);
    max[i % 3] = std::max<double>(max[i % 3], positions[i]);
  }
  const std::size_t count = positions.size() / 3;
  const int p = add_accessor(model, add_view(model, positions.data(), positions.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count, min, max);
  const int q = add_accessor(model, add_view(model, normals.data(), normals.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  const int i = add_accessor(model, add_view(model, indices.data(), indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = p;
  primitive.attributes["NORMAL"] = q;
  primitive.indices = i;
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = name;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  return static_cast<int>(model.meshes.size()) - 1;
}

}  // namespace

GltfCounts write_glb(const std::string& path, const RenderScene& scene) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "graspsim";
  model.buffers.emplace_back();
  tinygltf::Node root;
  root.name = "graspsim";
  root.rotation = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};  // x, y, z, w: z up becomes y up
  model.nodes.push_back(root);

  std::map<std::array<double, 4>, int> materials;
  std::map<std::tuple<const TriangleMesh*, std::array<double, 4>>, int> meshes;
  for (const RenderItem& item : scene.items) {
    if (!item.mesh || item.mesh->triangles.empty()) continue;
    const std::array<double, 4> rgba{item.rgba[0], item.rgba[1], item.rgba[2], item.rgba[3]};
    auto material = materials.find(rgba);
    if (material == materials.end()) {
      tinygltf::Material m;
      m.pbrMetallicRoughness.baseColorFactor = {rgba.begin(), rgba.end()};
      m.pbrMetallicRoughness.metallicFactor = 0.0;
      m.pbrMetallicRoughness.roughnessFactor = 0.6;
      m.doubleSided = true;
      if (rgba[3] < 1.0) m.alphaMode = "BLEND";
      model.materials.push_back(m);
      material = materials.emplace(rgba, static_cast<int>(model.materials.size()) - 1).first;
    }
    auto mesh = meshes.find({item.mesh.get(), rgba});
    if (mesh == meshes.end())
      mesh = meshes.emplace(std::make_tuple(item.mesh.get(), rgba), add_mesh(model, *item.mesh, material->second, item.name)).first;
    tinygltf::Node node;
    node.name = item.name;
    node.mesh = mesh->second;
    const Eigen::Quaterniond rotation(item.X_WM.linear());
    const Eigen::Vector3d t = item.X_WM.translation();
    if (t.squaredNorm() > 0) node.translation = {t.x(), t.y(), t.z()};
    if (!rotation.isApprox(Eigen::Quaterniond::Identity())) node.rotation = {rotation.x(), rotation.y(), rotation.z(), rotation.w()};
    model.nodes.push_back(node);
    model.nodes[0].children.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  tinygltf::Scene gltf_scene;
  gltf_scene.name = "graspsim";
  gltf_scene.nodes = {0};
  model.scenes.push_back(gltf_scene);
  model.defaultScene = 0;

  const std::string temporary = path + ".tmp";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, temporary, true, true, false, true)) {
    std::remove(temporary.c_str());
    throw InputError(path, "cannot write the glTF scene");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw InputError(path, "cannot write the glTF scene: " + ec.message());
  }
  return {static_cast<int>(model.nodes.size()), static_cast<int>(model.meshes.size())};
}

}  // namespace graspsim
