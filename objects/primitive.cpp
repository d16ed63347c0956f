#include "objects/primitive.hpp"

#include <cmath>
#include <numbers>

#include "objects/error.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;

struct LocalHit {
  double t;
  Vector3d normal;  // local frame, not necessarily unit
};

void keep_nearest(std::optional<LocalHit>& best, double t, const Vector3d& normal, double t_max) {
  if (!(t >= 0.0) || t > t_max) return;
  if (!best || t < best->t) best = LocalHit{t, normal};
}

// Solutions of a t^2 + b t + c = 0, written to avoid cancellation.
int solve_quadratic(double a, double b, double c, double& t0, double& t1) {
  if (std::abs(a) < 1e-300) {
    if (std::abs(b) < 1e-300) return 0;
    t0 = t1 = -c / b;
    return 1;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  t0 = q / a;
  t1 = (q != 0.0) ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return 2;
}

std::optional<LocalHit> intersect_box(const Vector3d& h, const Vector3d& o, const Vector3d& d, double t_max) {
  std::optional<LocalHit> best;
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) < 1e-300) continue;
    for (double side : {-1.0, 1.0}) {
      const double t = (side * h[axis] - o[axis]) / d[axis];
      const Vector3d p = o + t * d;
      bool on_face = true;
      for (int k = 0; k < 3; ++k)
        if (k != axis && std::abs(p[k]) > h[k] * (1 + 1e-12)) on_face = false;
      if (on_face) keep_nearest(best, t, side * Vector3d::Unit(axis), t_max);
    }
  }
  return best;
}

std::optional<LocalHit> intersect_sphere(double r, const Vector3d& o, const Vector3d& d, double t_max) {
  double t0, t1;
  if (solve_quadratic(d.squaredNorm(), 2 * o.dot(d), o.squaredNorm() - r * r, t0, t1) == 0) return std::nullopt;
  std::optional<LocalHit> best;
  keep_nearest(best, t0, o + t0 * d, t_max);
  keep_nearest(best, t1, o + t1 * d, t_max);
  return best;
}

// Intersections with the disc z = z_cap, radius r, outward normal (0,0,sign).
void intersect_cap(double z_cap, double r, double sign, const Vector3d& o, const Vector3d& d, double t_max,
                   std::optional<LocalHit>& best) {
  if (std::abs(d.z()) < 1e-300) return;
  const double t = (z_cap - o.z()) / d.z();
  const Vector3d p = o + t * d;
  if (p.head<2>().squaredNorm() <= r * r * (1 + 1e-12)) keep_nearest(best, t, Vector3d(0, 0, sign), t_max);
}

std::optional<LocalHit> intersect_cylinder(double r, double height, const Vector3d& o, const Vector3d& d,
                                           double t_max) {
  const double half = height / 2;
  std::optional<LocalHit> best;
  double t0, t1;
  const int n = solve_quadratic(d.head<2>().squaredNorm(), 2 * o.head<2>().dot(d.head<2>()),
                                o.head<2>().squaredNorm() - r * r, t0, t1);
  for (int i = 0; i < n; ++i) {
    const double t = i == 0 ? t0 : t1;
    const Vector3d p = o + t * d;
    if (std::abs(p.z()) <= half * (1 + 1e-12)) keep_nearest(best, t, Vector3d(p.x(), p.y(), 0), t_max);
  }
  intersect_cap(half, r, 1, o, d, t_max, best);
  intersect_cap(-half, r, -1, o, d, t_max, best);
  return best;
}

std::optional<LocalHit> intersect_cone(double r, double height, const Vector3d& o, const Vector3d& d,
                                       double t_max) {
  // Side: x^2 + y^2 = k^2 (apex_z - z)^2 with k = r / h, for z in [-h/2, h/2].
  const double half = height / 2;
  const double apex_z = half;
  const double k2 = (r / height) * (r / height);
  const double oz = apex_z - o.z();  // distance below the apex
  const double a = d.x() * d.x() + d.y() * d.y() - k2 * d.z() * d.z();
  const double b = 2 * (o.x() * d.x() + o.y() * d.y() + k2 * oz * d.z());
  const double c = o.x() * o.x() + o.y() * o.y() - k2 * oz * oz;
  std::optional<LocalHit> best;
  double t0, t1;
  const int n = solve_quadratic(a, b, c, t0, t1);
  for (int i = 0; i < n; ++i) {
    const double t = i == 0 ? t0 : t1;
    const Vector3d p = o + t * d;
    if (p.z() >= -half * (1 + 1e-12) && p.z() <= apex_z) {
      keep_nearest(best, t, Vector3d(p.x(), p.y(), k2 * (apex_z - p.z())), t_max);
    }
  }
  intersect_cap(-half, r, -1, o, d, t_max, best);
  return best;
}

}  // namespace

std::string_view to_string(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::box: return "box";
    case PrimitiveKind::sphere: return "sphere";
    case PrimitiveKind::cylinder: return "cylinder";
    case PrimitiveKind::cone: return "cone";
  }
  return "unknown";
}

std::optional<PrimitiveKind> primitive_kind_from_string(std::string_view name) {
  for (PrimitiveKind kind : kAllPrimitiveKinds)
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

Primitive Primitive::box(const Eigen::Vector3d& half_extents, const Eigen::Isometry3d& pose) {
  Primitive p;
  p.kind = PrimitiveKind::box;
  p.half_extents = half_extents;
  p.pose = pose;
  return p;
}
Primitive Primitive::sphere(double radius, const Eigen::Isometry3d& pose) {
  Primitive p;
  p.kind = PrimitiveKind::sphere;
  p.radius = radius;
  p.pose = pose;
  return p;
}
Primitive Primitive::cylinder(double radius, double height, const Eigen::Isometry3d& pose) {
  Primitive p;
  p.kind = PrimitiveKind::cylinder;
  p.radius = radius;
  p.height = height;
  p.pose = pose;
  return p;
}
Primitive Primitive::cone(double base_radius, double height, const Eigen::Isometry3d& pose) {
  Primitive p;
  p.kind = PrimitiveKind::cone;
  p.radius = base_radius;
  p.height = height;
  p.pose = pose;
  return p;
}

std::optional<RayHit> intersect(const Primitive& primitive, const Ray& ray) {
  const Eigen::Isometry3d X_PO = primitive.pose.inverse();
  const Vector3d o = X_PO * ray.origin;
  const Vector3d d = X_PO.linear() * ray.direction;
  std::optional<LocalHit> hit;
  switch (primitive.kind) {
    case PrimitiveKind::box: hit = intersect_box(primitive.half_extents, o, d, ray.max_distance); break;
    case PrimitiveKind::sphere: hit = intersect_sphere(primitive.radius, o, d, ray.max_distance); break;
    case PrimitiveKind::cylinder:
      hit = intersect_cylinder(primitive.radius, primitive.height, o, d, ray.max_distance);
      break;
    case PrimitiveKind::cone: hit = intersect_cone(primitive.radius, primitive.height, o, d, ray.max_distance); break;
  }
  if (!hit) return std::nullopt;
  RayHit out;
  out.distance = hit->t;
  out.point = ray.origin + hit->t * ray.direction;
  out.normal = (primitive.pose.linear() * hit->normal).normalized();
  return out;
}

double volume(const Primitive& primitive) {
  constexpr double pi = std::numbers::pi;
  switch (primitive.kind) {
    case PrimitiveKind::box: return 8.0 * primitive.half_extents.prod();
    case PrimitiveKind::sphere: return 4.0 / 3.0 * pi * std::pow(primitive.radius, 3);
    case PrimitiveKind::cylinder: return pi * primitive.radius * primitive.radius * primitive.height;
    case PrimitiveKind::cone: return pi * primitive.radius * primitive.radius * primitive.height / 3.0;
  }
  return 0.0;
}

bool contains(const Primitive& primitive, const Eigen::Vector3d& p_O, double tolerance) {
  const Vector3d p = primitive.pose.inverse() * p_O;
  switch (primitive.kind) {
    case PrimitiveKind::box: return ((p.cwiseAbs() - primitive.half_extents).array() <= tolerance).all();
    case PrimitiveKind::sphere: return p.norm() <= primitive.radius + tolerance;
    case PrimitiveKind::cylinder:
      return std::abs(p.z()) <= primitive.height / 2 + tolerance && p.head<2>().norm() <= primitive.radius + tolerance;
    case PrimitiveKind::cone: {
      const double half = primitive.height / 2;
      if (p.z() < -half - tolerance || p.z() > half + tolerance) return false;
      const double r_at_z = primitive.radius * (half - p.z()) / primitive.height;
      return p.head<2>().norm() <= std::max(r_at_z, 0.0) + tolerance;
    }
  }
  return false;
}

void validate(const Primitive& primitive, const std::string& file) {
  auto require_positive = [&](double value, const char* name) {
    if (!std::isfinite(value) || value <= 0.0)
      throw InputError(file, std::string(to_string(primitive.kind)) + ": " + name +
                                 " must be a finite positive number, got " + std::to_string(value));
  };
  switch (primitive.kind) {
    case PrimitiveKind::box:
      require_positive(primitive.half_extents.x(), "half_extents[0]");
      require_positive(primitive.half_extents.y(), "half_extents[1]");
      require_positive(primitive.half_extents.z(), "half_extents[2]");
      break;
    case PrimitiveKind::sphere: require_positive(primitive.radius, "radius"); break;
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone:
      require_positive(primitive.radius, "radius");
      require_positive(primitive.height, "height");
      break;
  }
  if (!primitive.pose.matrix().allFinite()) throw InputError(file, "primitive pose is not finite");
}

}  // namespace graspsim
