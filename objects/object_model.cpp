#include "objects/object_model.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <set>

#include "objects/error.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// Reads one object YAML file; every error names the file and, where yaml-cpp knows it, the line.
class ObjectFileReader {
 public:
  explicit ObjectFileReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw InputError(path_, what, line);
  }

  void require_map(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, what + " must be a mapping");
  }

  void allow_keys(const YAML::Node& map, std::initializer_list<const char*> keys, const std::string& where) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; })) {
        std::string message = "unknown key '" + key + "' in " + where + " (allowed:";
        for (const char* k : keys) message.append(" ").append(k);
        fail(entry.first, message + ")");
      }
    }
  }

  double number(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    double value;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value))
      fail(node, what + " must be a finite number, got '" + node.Scalar() + "'");
    return value;
  }

  double positive(const YAML::Node& node, const std::string& what) const {
    const double value = number(node, what);
    if (!(value > 0)) fail(node, what + " must be positive, got " + node.Scalar());
    return value;
  }

  Vector3d vector3(const YAML::Node& node, const std::string& what) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, what + " must be a list of 3 numbers");
    return Vector3d(number(node[0], what + "[0]"), number(node[1], what + "[1]"), number(node[2], what + "[2]"));
  }

  std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, what + " must be a string");
    return node.Scalar();
  }

  YAML::Node required(const YAML::Node& map, const char* key, const std::string& where) const {
    const YAML::Node node = map[key];
    if (!node) fail(map, where + " needs '" + key + "'");
    return node;
  }

  Eigen::Isometry3d pose(const YAML::Node& node) const {
    require_map(node, "pose");
    allow_keys(node, {"xyz", "rpy"}, "pose");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    if (node["xyz"]) X.translation() = vector3(node["xyz"], "pose.xyz");
    if (node["rpy"]) {
      // URDF convention: fixed-axis roll about x, then pitch about y, then yaw about z [rad].
      const Vector3d rpy = vector3(node["rpy"], "pose.rpy");
      X.linear() = (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
                       .toRotationMatrix();
    }
    return X;
  }

  Primitive primitive(const YAML::Node& node) const {
    require_map(node, "primitive");
    const YAML::Node type_node = required(node, "type", "primitive");
    const std::string type = text(type_node, "primitive.type");
    const auto kind = primitive_kind_from_string(type);
    if (!kind) fail(type_node, "unknown primitive type '" + type + "' (expected box, sphere, cylinder or cone)");
    const Eigen::Isometry3d X = node["pose"] ? pose(node["pose"]) : Eigen::Isometry3d::Identity();
    Primitive p;
    switch (*kind) {
      case PrimitiveKind::box: {
        allow_keys(node, {"type", "half_extents", "pose"}, "box");
        const YAML::Node h = required(node, "half_extents", "box");
        const Vector3d half = vector3(h, "half_extents");
        for (int k = 0; k < 3; ++k)
          if (!(half[k] > 0)) fail(h, "half_extents[" + std::to_string(k) + "] must be positive");
        p = Primitive::box(half, X);
        break;
      }
      case PrimitiveKind::sphere:
        allow_keys(node, {"type", "radius", "pose"}, "sphere");
        p = Primitive::sphere(positive(required(node, "radius", "sphere"), "radius"), X);
        break;
      case PrimitiveKind::cylinder:
      case PrimitiveKind::cone:
        allow_keys(node, {"type", "radius", "height", "pose"}, type);
        p = *kind == PrimitiveKind::cylinder
                ? Primitive::cylinder(positive(required(node, "radius", type), "radius"),
                                      positive(required(node, "height", type), "height"), X)
                : Primitive::cone(positive(required(node, "radius", type), "radius"),
                                  positive(required(node, "height", type), "height"), X);
        break;
    }
    validate(p, path_);
    return p;
  }

  ObjectModel read() const {
    std::error_code ec;
    if (!fs::is_regular_file(path_, ec)) throw InputError(path_, "object file not found");
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_);
    } catch (const YAML::ParserException& e) {
      throw InputError(path_, "malformed YAML: " + e.msg, e.mark.line >= 0 ? e.mark.line + 1 : 0);
    } catch (const YAML::Exception& e) {
      throw InputError(path_, std::string("cannot read: ") + e.what());
    }
    if (!root.IsMap()) throw InputError(path_, "an object file must be a YAML mapping (primitive: or mesh:)");
    allow_keys(root, {"name", "primitive", "mesh", "mass", "density", "friction"}, "object file");
    if (static_cast<bool>(root["primitive"]) == static_cast<bool>(root["mesh"]))
      throw InputError(path_, "an object file needs exactly one of 'primitive' and 'mesh'");

    const std::string name = root["name"] ? text(root["name"], "name") : fs::path(path_).stem().string();
    ObjectModel object;
    if (root["primitive"]) {
      object = make_primitive_object(primitive(root["primitive"]), name);
    } else {
      const YAML::Node m = root["mesh"];
      require_map(m, "mesh");
      allow_keys(m, {"path", "scale", "virtual_primitive"}, "mesh");
      const YAML::Node path_node = required(m, "path", "mesh");
      const fs::path relative = text(path_node, "mesh.path");
      const fs::path mesh_path = relative.is_absolute() ? relative : fs::path(path_).parent_path() / relative;
      Vector3d scale = Vector3d::Ones();
      if (const YAML::Node s = m["scale"]) {
        if (s.IsSequence()) {
          scale = vector3(s, "mesh.scale");
          for (int k = 0; k < 3; ++k)
            if (!(scale[k] > 0)) fail(s, "mesh.scale[" + std::to_string(k) + "] must be positive");
        } else {
          scale = Vector3d::Constant(positive(s, "mesh.scale"));
        }
      }
      std::optional<PrimitiveKind> forced;
      if (const YAML::Node vp = m["virtual_primitive"]) {
        const std::string kind = text(vp, "mesh.virtual_primitive");
        forced = primitive_kind_from_string(kind);
        if (!forced) fail(vp, "unknown virtual_primitive '" + kind + "' (expected box, sphere, cylinder or cone)");
      }
      if (!fs::is_regular_file(mesh_path, ec))
        fail(path_node, "mesh file '" + mesh_path.string() + "' not found");
      auto mesh = std::make_shared<const TriangleMesh>(load_mesh(mesh_path.string(), scale));
      object = make_mesh_object(std::move(mesh), name, forced);
    }
    object.source = path_;
    if (const YAML::Node n = root["mass"]) object.mass_kg = positive(n, "mass");
    if (const YAML::Node n = root["density"]) object.density_kg_m3 = positive(n, "density");
    if (const YAML::Node n = root["friction"]) {
      const double mu = number(n, "friction");
      if (mu < 0) fail(n, "friction must not be negative, got " + n.Scalar());
      object.friction = mu;
    }
    return object;
  }

 private:
  std::string path_;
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

double object_volume(const ObjectModel& object) {
  if (object.primitive) return volume(*object.primitive);
  if (object.mesh) return mesh_volume(*object.mesh);
  return 0.0;
}

}  // namespace graspsim
