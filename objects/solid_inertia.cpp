#include "objects/solid_inertia.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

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

PrimitiveInertia primitive_inertia(const Primitive& p) {
  PrimitiveInertia out;
  switch (p.kind) {
    case PrimitiveKind::box: {
      const Vector3d e = 2 * p.half_extents;
      out.volume_m3 = e.prod();
      out.unit_moments_m2 =
          Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y()) / 12.0;
      break;
    }
    case PrimitiveKind::sphere:
      out.volume_m3 = 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius, 3);
      out.unit_moments_m2 = Vector3d::Constant(0.4 * p.radius * p.radius);
      break;
    case PrimitiveKind::cylinder: {
      out.volume_m3 = std::numbers::pi * p.radius * p.radius * p.height;
      const double side = (3 * p.radius * p.radius + p.height * p.height) / 12.0;
      out.unit_moments_m2 = Vector3d(side, side, 0.5 * p.radius * p.radius);
      break;
    }
    case PrimitiveKind::cone: {
      out.volume_m3 = std::numbers::pi * p.radius * p.radius * p.height / 3.0;
      out.com_P = Vector3d(0, 0, -p.height / 4.0);  // a quarter of the height above the base at -h/2
      const double side = 3.0 / 20.0 * p.radius * p.radius + 3.0 / 80.0 * p.height * p.height;
      out.unit_moments_m2 = Vector3d(side, side, 0.3 * p.radius * p.radius);
      break;
    }
  }
  return out;
}

SolidInertia solid_inertia(const Primitive& primitive, double density) {
  const PrimitiveInertia local = primitive_inertia(primitive);
  const Matrix3d R = primitive.pose.linear();
  SolidInertia out;
  out.volume_m3 = local.volume_m3;
  out.mass_kg = density * local.volume_m3;
  out.com = primitive.pose * local.com_P;
  out.inertia = R * (out.mass_kg * local.unit_moments_m2).asDiagonal() * R.transpose();
  return out;
}

SolidInertia solid_inertia(const TriangleMesh& mesh, double density) {
  // Signed tetrahedra from a reference point (the first vertex, for conditioning) to each triangle.
  SolidInertia out;
  if (mesh.vertices.empty() || mesh.triangles.empty()) return out;
  const Vector3d ref = mesh.vertices.front();
  double volume = 0.0;
  Vector3d first = Vector3d::Zero();
  Matrix3d second = Matrix3d::Zero();  // integral of p p^T dV (relative to ref)
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3d a = mesh.vertices[t[0]] - ref, b = mesh.vertices[t[1]] - ref, c = mesh.vertices[t[2]] - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    // Integral over the tetrahedron (0, a, b, c) of p p^T = v/20 (sum x x^T + (sum x)(sum x)^T).
    const Vector3d s = a + b + c;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  out.volume_m3 = volume;
  if (volume <= 0.0) return out;
  const Vector3d com_rel = first / volume;
  out.mass_kg = density * volume;
  out.com = ref + com_rel;
  const Matrix3d cov = second - volume * com_rel * com_rel.transpose();  // about the centroid
  out.inertia = density * (cov.trace() * Matrix3d::Identity() - cov);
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

void principal_axes(const Matrix3d& inertia, Matrix3d& R, Vector3d& diagonal) {
  const Matrix3d sym = 0.5 * (inertia + inertia.transpose());
  const double off = std::abs(sym(0, 1)) + std::abs(sym(0, 2)) + std::abs(sym(1, 2));
  if (off <= 1e-15 * std::max(1e-30, sym.diagonal().cwiseAbs().maxCoeff())) {
    R.setIdentity();
    diagonal = sym.diagonal();
    return;
  }
  Eigen::SelfAdjointEigenSolver<Matrix3d> solver(sym);
  R = solver.eigenvectors();
  diagonal = solver.eigenvalues();
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
}

}  // namespace graspsim
