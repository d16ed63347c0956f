#include "robots/urdf_object.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "objects/error.hpp"
#include "robots/urdf_loader.hpp"

namespace graspsim {
namespace {

// The geometry as a primitive in the link frame, or nullopt for a mesh.
std::optional<Primitive> as_primitive(const Geometry& g) {
  switch (g.type) {
    case Geometry::Type::box: return Primitive::box(g.box_size / 2, g.X_LG);
    case Geometry::Type::sphere: return Primitive::sphere(g.radius, g.X_LG);
    case Geometry::Type::cylinder: return Primitive::cylinder(g.radius, g.length, g.X_LG);
    case Geometry::Type::mesh: return std::nullopt;
  }
  return std::nullopt;
}

// Every geometry's surface in the link frame, merged into one mesh.
std::shared_ptr<const TriangleMesh> merged(const std::vector<Geometry>& geometries, const std::string& file) {
  auto out = std::make_shared<TriangleMesh>();
  out->source = file;
  for (const Geometry& g : geometries) {
    TriangleMesh part;
    if (const std::optional<Primitive> p = as_primitive(g)) part = primitive_mesh(*p, 64);
    else if (g.mesh) part = *g.mesh;
    const int offset = static_cast<int>(out->vertices.size());
    for (const Eigen::Vector3d& v : part.vertices)
      out->vertices.push_back(g.type == Geometry::Type::mesh ? g.X_LG * v : v);  // primitives carry their pose
    for (const Eigen::Vector3i& t : part.triangles) out->triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  }
  return out;
}

}  // namespace

bool is_urdf_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".urdf";
}

ObjectModel load_urdf_object(const std::string& path) {
  const RobotModel model = load_urdf(path);
  std::vector<const Link*> with_geometry;
  for (const Link& link : model.links)
    if (!link.visuals.empty() || !link.collisions.empty()) with_geometry.push_back(&link);
  if (with_geometry.size() != 1)
    throw InputError(path, "an object URDF needs exactly one link with a visual or collision geometry; this one has " +
                               std::to_string(with_geometry.size()));
  const Link& link = *with_geometry.front();
  const std::vector<Geometry>& surface = link.visuals.empty() ? link.collisions : link.visuals;
  const std::string name = model.name.empty() ? std::filesystem::path(path).stem().string() : model.name;
  ObjectModel object;
  const std::optional<Primitive> primitive = surface.size() == 1 ? as_primitive(surface.front()) : std::nullopt;
  if (primitive) {
    object = make_primitive_object(*primitive, name);
  } else {
    object = make_mesh_object(merged(surface, path), name);
    if (!link.visuals.empty() && !link.collisions.empty()) object.collision_mesh = merged(link.collisions, path);
    for (const Geometry& g : link.visuals)
      if (g.type == Geometry::Type::mesh) {
        object.visual_mesh_path = g.mesh_path;
        break;
      }
  }
  object.source = path;
  if (link.inertial && link.inertial->mass > 0.0) object.mass_kg = link.inertial->mass;
  return object;
}

}  // namespace graspsim
