#pragma once
// Shape primitives of the paper (box, sphere, cylinder, cone) with a pose, exact ray intersection and outward
// normals.
//
// Local frame of every primitive: z is its axis; the origin is the object origin that preformed-grasp rays aim
// at. Box: centred, half extents along x, y, z. Sphere: centred. Cylinder: centred, z in [-h/2, h/2]. Cone: the
// origin is on the axis at half height, the base disc (radius R) at z = -h/2 and the apex at z = +h/2.
// Units are metres.
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>

namespace graspsim {

enum class PrimitiveKind { box, sphere, cylinder, cone };

inline constexpr PrimitiveKind kAllPrimitiveKinds[] = {PrimitiveKind::box, PrimitiveKind::sphere,
                                                       PrimitiveKind::cylinder, PrimitiveKind::cone};

std::string_view to_string(PrimitiveKind kind);
// Parses "box", "sphere", "cylinder", "cone"; nullopt for anything else.
std::optional<PrimitiveKind> primitive_kind_from_string(std::string_view name);

struct Primitive {
  PrimitiveKind kind = PrimitiveKind::box;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box only [m]
  double radius = 0.0;  // sphere, cylinder; cone: base radius [m]
  double height = 0.0;  // cylinder, cone: full height along z [m]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // X_OP: primitive frame P in the object frame O

  static Primitive box(const Eigen::Vector3d& half_extents, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Primitive sphere(double radius, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Primitive cylinder(double radius, double height, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Primitive cone(double base_radius, double height, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

  // Origin of the primitive (the ray target), in the object frame.
  Eigen::Vector3d origin() const { return pose.translation(); }
  // Unit axis (local z), in the object frame.
  Eigen::Vector3d axis() const { return pose.linear().col(2); }
};

// A ray p(t) = origin + t * direction, t in [0, max_distance]. direction must be unit length.
struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
  double max_distance = std::numeric_limits<double>::infinity();
};

struct RayHit {
  double distance = 0.0;                              // t along the ray [m]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // hit point, same frame as the ray
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();   // unit OUTWARD surface normal, same frame as the ray
};

// First intersection of the ray with the primitive's surface (t >= 0). A ray starting inside hits where it leaves.
std::optional<RayHit> intersect(const Primitive& primitive, const Ray& ray);

// Volume [m^3].
double volume(const Primitive& primitive);
// Whether a point (object frame) lies inside or on the surface, within tolerance [m].
bool contains(const Primitive& primitive, const Eigen::Vector3d& p_O, double tolerance = 1e-9);

// Checks dimensions are finite and positive; throws InputError(file, ...) otherwise.
void validate(const Primitive& primitive, const std::string& file);

}  // namespace graspsim
