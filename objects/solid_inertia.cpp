#include "objects/solid_inertia.hpp"

namespace graspsim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

SolidInertia scaled(SolidInertia p, double factor) {
  p.mass_kg *= factor;
  p.inertia *= factor;
  return p;
}

}  // namespace

SolidInertia solid_inertia(const Primitive& primitive, double density) {
  const double m = density * volume(primitive);
  const double r = primitive.radius, h = primitive.height;
  Vector3d com_local = Vector3d::Zero();
  Vector3d diagonal;  // principal moments in the primitive frame, about the COM
  switch (primitive.kind) {
    case PrimitiveKind::box: {
      const Vector3d e = primitive.half_extents.cwiseProduct(primitive.half_extents);
      diagonal = m / 3 * Vector3d(e.y() + e.z(), e.x() + e.z(), e.x() + e.y());
      break;
    }
    case PrimitiveKind::sphere: diagonal = Vector3d::Constant(0.4 * m * r * r); break;
    case PrimitiveKind::cylinder: {
      const double lateral = m * (3 * r * r + h * h) / 12;
      diagonal = Vector3d(lateral, lateral, m * r * r / 2);
      break;
    }
    case PrimitiveKind::cone: {
      // The COM is a quarter of the height above the base (base at -h/2).
      com_local.z() = -h / 4;
      const double lateral = m * (3 * r * r / 20 + 3 * h * h / 80);
      diagonal = Vector3d(lateral, lateral, 0.3 * m * r * r);
      break;
    }
  }
  const Matrix3d R = primitive.pose.linear();
  SolidInertia out;
  out.mass_kg = m;
  out.com = primitive.pose * com_local;
  out.inertia = R * diagonal.asDiagonal() * R.transpose();
  return out;
}

SolidInertia solid_inertia(const TriangleMesh& mesh, double density) {
  // Tetrahedra (o, a, b, c) from a reference point o near the mesh, to keep the sums well conditioned.
  Vector3d o = Vector3d::Zero();
  for (const Vector3d& v : mesh.vertices) o += v;
  if (!mesh.vertices.empty()) o /= static_cast<double>(mesh.vertices.size());
  double volume = 0.0;
  Vector3d first = Vector3d::Zero();     // integral of x dV, relative to o
  Matrix3d second = Matrix3d::Zero();    // integral of x x^T dV, relative to o
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]] - o, b = mesh.vertices[t[1]] - o, c = mesh.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6;
    const Vector3d s = a + b + c;
    volume += v;
    first += v / 4 * s;
    // Integral over a tetrahedron with one corner at the origin: V/20 (sum of v v^T over corners + s s^T).
    second += v / 20 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  SolidInertia out;
  if (!(volume > 0)) return out;
  const Vector3d centroid = first / volume;
  const Matrix3d covariance = density * (second - volume * centroid * centroid.transpose());
  out.mass_kg = density * volume;
  out.com = o + centroid;
  out.inertia = covariance.trace() * Matrix3d::Identity() - covariance;
  return out;
}

SolidInertia object_inertia(const ObjectModel& object, double default_density) {
  const double density = object.density_kg_m3.value_or(default_density);
  SolidInertia p = object.primitive ? solid_inertia(*object.primitive, density)
                     : object.mesh    ? solid_inertia(*object.mesh, density)
                                      : SolidInertia{};
  if (object.mass_kg && p.mass_kg > 0) p = scaled(p, *object.mass_kg / p.mass_kg);
  return p;
}

}  // namespace graspsim
