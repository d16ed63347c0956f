#include "objects/signed_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspsim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double primitive_signed_distance(const Primitive& prim, const Eigen::Vector3d& p) {
  switch (prim.kind) {
    case PrimitiveKind::sphere:
      return p.norm() - prim.radius;
    case PrimitiveKind::box: {
      const Eigen::Vector3d q = p.cwiseAbs() - prim.half_extents;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case PrimitiveKind::cylinder: {
      const Eigen::Vector2d d(std::sqrt(p.x() * p.x() + p.y() * p.y()) - prim.radius, std::abs(p.z()) - 0.5 * prim.height);
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case PrimitiveKind::cone: {
      // In the (rho, z) half plane the cone is the triangle (0, -h/2), (R, -h/2), (0, h/2); its surface is the
      // base segment and the slanted segment (the axis edge is interior).
      const double h = prim.height, R = prim.radius;
      const Eigen::Vector2d x(std::sqrt(p.x() * p.x() + p.y() * p.y()), p.z());
      const Eigen::Vector2d a(0, -0.5 * h), b(R, -0.5 * h), c(0, 0.5 * h);
      auto segment = [&](const Eigen::Vector2d& s0, const Eigen::Vector2d& s1) {
        const Eigen::Vector2d e = s1 - s0;
        const double t = std::clamp((x - s0).dot(e) / e.squaredNorm(), 0.0, 1.0);
        return (x - (s0 + t * e)).norm();
      };
      const double d = std::min(segment(a, b), segment(b, c));
      // inside: above the base and below the slant
      const Eigen::Vector2d slant = c - b;
      const double side = slant.x() * (x.y() - b.y()) - slant.y() * (x.x() - b.x());  // > 0: toward the axis
      const bool inside = x.y() >= -0.5 * h && side >= 0.0;
      return inside ? -d : d;
    }
  }
  return kInf;
}

PosedObjectDistance::PosedObjectDistance(const ObjectModel& o, const Eigen::Isometry3d& X_WO)
    : object_(&o), X_OW_(X_WO.inverse()) {
  Eigen::Vector3d center_O = Eigen::Vector3d::Zero();
  if (o.primitive) {
    const Primitive& p = *o.primitive;
    center_O = p.origin();
    switch (p.kind) {
      case PrimitiveKind::box: radius_ = p.half_extents.norm(); break;
      case PrimitiveKind::sphere: radius_ = p.radius; break;
      case PrimitiveKind::cylinder:
      case PrimitiveKind::cone: radius_ = std::hypot(p.radius, 0.5 * p.height); break;
    }
  } else if (o.mesh && !o.mesh->vertices.empty()) {
    Eigen::Vector3d lo = o.mesh->vertices.front(), hi = lo;
    for (const auto& v : o.mesh->vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    center_O = 0.5 * (lo + hi);
    for (const auto& v : o.mesh->vertices) radius_ = std::max(radius_, (v - center_O).norm());
  }
  center_W_ = X_WO * center_O;
}

double PosedObjectDistance::signed_distance(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_O = X_OW_ * p_W;
  if (object_->primitive) {
    const Primitive& prim = *object_->primitive;
    return primitive_signed_distance(prim, prim.pose.inverse() * p_O);
  }
  if (!object_->mesh) return kInf;
  // A ray leaving an inside point first meets the surface from behind (outward normal along the ray). The first
  // direction is skewed so that it rarely runs along a face or through an edge of an axis-aligned mesh.
  static const Eigen::Vector3d kSkew = Eigen::Vector3d(0.2113, 0.5774, 0.7887).normalized();
  Ray ray{p_O, kSkew, kInf};
  const auto hit = cast_ray(*object_, ray);
  if (!hit || hit->normal.dot(kSkew) <= 0.0) return kInf;
  double depth = hit->distance;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      ray.direction = Eigen::Vector3d::Unit(axis) * sign;
      const auto h = cast_ray(*object_, ray);
      if (h && h->normal.dot(ray.direction) > 0.0) depth = std::min(depth, h->distance);
    }
  return -depth;
}

double object_signed_distance(const ObjectModel& object, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& p_W) {
  return PosedObjectDistance(object, X_WO).signed_distance(p_W);
}

}  // namespace graspsim
