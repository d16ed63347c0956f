#include "objects/object_model.hpp"

#include <algorithm>
#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <set>

#include "objects/error.hpp"
#include "objects/grasp.hpp"
#include "objects/yaml_reader.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// Reads one object YAML file; every error names the file and, where yaml-cpp knows it, the line.
class ObjectFileReader {
 public:
  explicit ObjectFileReader(std::string path) : y_(std::move(path)) {}

  Eigen::Isometry3d pose(const YAML::Node& node) const {
    y_.require_map(node, "pose");
    y_.allow_keys(node, {"xyz", "rpy"}, "pose");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (node["xyz"]) X.translation() = y_.vector<3>(node["xyz"], "pose.xyz");
    if (node["rpy"]) {
      // URDF convention: fixed-axis roll about x, then pitch about y, then yaw about z [rad].
      const Vector3d rpy = y_.vector<3>(node["rpy"], "pose.rpy");
      X.linear() = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                       .toRotationMatrix();
    }
    return X;
  }

  Primitive primitive(const YAML::Node& node) const {
    y_.require_map(node, "primitive");
    const YAML::Node type_node = y_.required(node, "type", "primitive");
    const std::string type = y_.text(type_node, "primitive.type");
    const auto kind = primitive_kind_from_string(type);
    if (!kind) y_.fail(type_node, "unknown primitive type '" + type + "' (expected box, sphere, cylinder or cone)");
    const Eigen::Isometry3d X = node["pose"] ? pose(node["pose"]) : Eigen::Isometry3d::Identity();
    Primitive p;
    switch (*kind) {
      case PrimitiveKind::box: {
        y_.allow_keys(node, {"type", "half_extents", "pose"}, "box");
        const YAML::Node h = y_.required(node, "half_extents", "box");
        const Vector3d half = y_.vector<3>(h, "half_extents");
        for (int k = 0; k < 3; ++k)
          if (!(half[k] > 0)) y_.fail(h, "half_extents[" + std::to_string(k) + "] must be positive");
        p = Primitive::box(half, X);
        break;
      }
      case PrimitiveKind::sphere:
        y_.allow_keys(node, {"type", "radius", "pose"}, "sphere");
        p = Primitive::sphere(y_.positive(y_.required(node, "radius", "sphere"), "radius"), X);
        break;
      case PrimitiveKind::cylinder:
      case PrimitiveKind::cone:
        y_.allow_keys(node, {"type", "radius", "height", "pose"}, type);
        p = *kind == PrimitiveKind::cylinder
                ? Primitive::cylinder(y_.positive(y_.required(node, "radius", type), "radius"),
                                      y_.positive(y_.required(node, "height", type), "height"), X)
                : Primitive::cone(y_.positive(y_.required(node, "radius", type), "radius"),
                                  y_.positive(y_.required(node, "height", type), "height"), X);
        break;
    }
    validate(p, y_.file());
    return p;
  }

  // A mesh scale: a positive number or [sx, sy, sz].
  Vector3d scale(const YAML::Node& s, const std::string& key) const {
    if (!s.IsSequence()) return Vector3d::Constant(y_.positive(s, key));
    const Vector3d v = y_.vector<3>(s, key);
    for (int k = 0; k < 3; ++k)
      if (!(v[k] > 0)) y_.fail(s, key + "[" + std::to_string(k) + "] must be positive");
    return v;
  }

  // A path relative to the object file, which must name an existing file.
  std::string existing_file(const YAML::Node& node, const std::string& key) const {
    const fs::path relative = y_.text(node, key);
    const fs::path path = relative.is_absolute() ? relative : fs::path(y_.file()).parent_path() / relative;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) y_.fail(node, "mesh file '" + path.string() + "' not found");
    return path.string();
  }

  CollisionShape collision_shape(const YAML::Node& node, const std::string& key) const {
    const std::string kind = y_.text(node, key);
    if (kind == "auto") return CollisionShape::automatic;
    if (kind == "convex_hull") return CollisionShape::convex_hull;
    if (kind == "decomposition") return CollisionShape::decomposition;
    if (kind == "convex_pieces") return CollisionShape::convex_pieces;
    y_.fail(node, "unknown " + key + " '" + kind + "' (expected auto, convex_hull, decomposition or convex_pieces)");
  }

  ObjectModel read() const {
    const YAML::Node root = y_.load("object file not found");
    if (!root.IsMap()) throw InputError(y_.file(), "an object file must be a YAML mapping (primitive: or mesh:)");
    y_.allow_keys(root, {"name", "primitive", "mesh", "collision", "visual", "mass", "density", "friction"},
                  "object file");
    if (static_cast<bool>(root["primitive"]) == static_cast<bool>(root["mesh"]))
      throw InputError(y_.file(), "an object file needs exactly one of 'primitive' and 'mesh'");
    if (root["primitive"] && (root["collision"] || root["visual"]))
      throw InputError(y_.file(), "'collision' and 'visual' go with a 'mesh', not a 'primitive'");

    const std::string name = root["name"] ? y_.text(root["name"], "name") : fs::path(y_.file()).stem().string();
    ObjectModel object;
    if (root["primitive"]) {
      object = make_primitive_object(primitive(root["primitive"]), name);
    } else {
      const YAML::Node m = root["mesh"];
      y_.require_map(m, "mesh");
      y_.allow_keys(m, {"path", "scale", "virtual_primitive", "collision", "pose"}, "mesh");
      const YAML::Node path_node = y_.required(m, "path", "mesh");
      const Vector3d scale = m["scale"] ? this->scale(m["scale"], "mesh.scale") : Vector3d::Ones();
      std::optional<PrimitiveKind> forced;
      if (const YAML::Node vp = m["virtual_primitive"]) {
        const std::string kind = y_.text(vp, "mesh.virtual_primitive");
        forced = primitive_kind_from_string(kind);
        if (!forced) y_.fail(vp, "unknown virtual_primitive '" + kind + "' (expected box, sphere, cylinder or cone)");
      }
      CollisionShape collision = CollisionShape::automatic;
      if (const YAML::Node c = m["collision"]) collision = collision_shape(c, "mesh.collision");
      // The mesh file's frame in the object frame (a scan's registration): applied to the mesh and the collision mesh.
      const bool posed = static_cast<bool>(m["pose"]);
      const Eigen::Isometry3d X_OM = posed ? pose(m["pose"]) : Eigen::Isometry3d::Identity();
      auto placed = [&](TriangleMesh mesh) {
        if (posed)
          for (Vector3d& v : mesh.vertices) v = X_OM * v;
        return std::make_shared<const TriangleMesh>(std::move(mesh));
      };
      auto mesh = placed(load_mesh(existing_file(path_node, "mesh.path"), scale));
      object = make_mesh_object(std::move(mesh), name, forced);
      object.collision = collision;
      // A separate collision mesh (e.g. convex pieces that ship with the object), by default at the mesh's scale.
      if (const YAML::Node c = root["collision"]) {
        y_.require_map(c, "collision");
        y_.allow_keys(c, {"path", "scale", "type"}, "collision");
        const Vector3d collision_scale = c["scale"] ? this->scale(c["scale"], "collision.scale") : scale;
        object.collision_mesh =
            placed(load_mesh(existing_file(y_.required(c, "path", "collision"), "collision.path"), collision_scale));
        if (c["type"]) object.collision = collision_shape(c["type"], "collision.type");
      }
      if (const YAML::Node v = root["visual"]) {
        y_.require_map(v, "visual");
        y_.allow_keys(v, {"path"}, "visual");
        // A display mesh is drawn as its file gives it: it would stand apart from a posed mesh.
        if (posed) y_.fail(v, "'visual' cannot go with 'mesh.pose' (the display mesh is drawn in its file's frame)");
        object.visual_mesh_path = existing_file(y_.required(v, "path", "visual"), "visual.path");
      }
    }
    object.source = y_.file();
    if (const YAML::Node n = root["mass"]) object.mass_kg = y_.positive(n, "mass");
    if (const YAML::Node n = root["density"]) object.density_kg_m3 = y_.positive(n, "density");
    if (const YAML::Node n = root["friction"]) object.friction = y_.non_negative(n, "friction");
    return object;
  }

 private:
  YamlReader y_;
};

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

ObjectModel load_object(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".yaml" || ext == ".yml") return ObjectFileReader(path).read();
  // Anything else is handed to assimp, which names what it cannot read.
  auto mesh = std::make_shared<const TriangleMesh>(load_mesh(path));
  ObjectModel object = make_mesh_object(std::move(mesh), fs::path(path).stem().string());
  object.source = path;
  return object;
}

ObjectModel make_primitive_object(const Primitive& primitive, std::string name) {
  ObjectModel object;
  object.name = std::move(name);
  object.primitive = primitive;
  object.virtual_primitive = PrimitiveFit{primitive, 1.0, 1.0};
  return object;
}

ObjectModel make_mesh_object(std::shared_ptr<const TriangleMesh> mesh, std::string name,
                             std::optional<PrimitiveKind> virtual_kind) {
  if (!mesh) throw std::invalid_argument("make_mesh_object: null mesh");
  // A mesh without area (no triangles, or every vertex on one line) has no surface to grasp or fit.
  double area = 0.0;
  Eigen::AlignedBox3d box;
  for (const Vector3d& v : mesh->vertices) box.extend(v);
  for (const Eigen::Vector3i& t : mesh->triangles) {
    const Vector3d& a = mesh->vertices[t[0]];
    area += 0.5 * (mesh->vertices[t[1]] - a).cross(mesh->vertices[t[2]] - a).norm();
  }
  if (mesh->triangles.empty() || !(area > 1e-12 * box.diagonal().squaredNorm()))
    throw InputError(mesh->source, "the mesh is degenerate (zero area / all vertices collinear)");
  ObjectModel object;
  object.name = std::move(name);
  object.source = mesh->source;
  object.virtual_primitive = virtual_kind ? fit_primitive(*mesh, *virtual_kind) : fit_best_primitive(*mesh).best;
  object.forced_kind = virtual_kind;
  object.ray_caster = std::make_shared<const MeshRayCaster>(mesh);
  object.mesh = std::move(mesh);
  return object;
}

std::optional<RayHit> cast_ray(const ObjectModel& object, const Ray& ray) {
  if (object.primitive) return intersect(*object.primitive, ray);
  if (object.ray_caster) return object.ray_caster->intersect(ray);
  return std::nullopt;
}

double surface_friction(const ObjectModel& object) { return object.friction.value_or(kDefaultFriction); }

double object_volume(const ObjectModel& object) {
  if (object.primitive) return volume(*object.primitive);
  if (object.mesh) return mesh_volume(*object.mesh);
  return 0.0;
}

}  // namespace graspsim
