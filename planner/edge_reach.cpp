#include "planner/edge_reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace graspsim {
namespace {

using Eigen::Vector3d;

// The primitive's top above its origin, along its axis [m].
double top_height(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::box: return p.half_extents.z();
    case PrimitiveKind::sphere: return p.radius;
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone: return p.height / 2;
  }
  return 0.0;
}

// Rays come down from this far above the top, so that they start outside a mesh that pokes above its fit.
double clearance_above(const Primitive& p) { return 0.25 * top_height(p) + 0.01; }

// Height above the origin (along the axis) of the first surface a ray down the axis meets at the horizontal
// position of point_O; -infinity when it meets none above stop_height.
double surface_height(const ObjectModel& object, const Primitive& p, const Vector3d& point_O, double stop_height) {
  const Vector3d axis = p.axis(), origin = p.origin();
  const Vector3d offset = point_O - origin;
  const double start = top_height(p) + clearance_above(p);
  const Vector3d from = origin + (offset - offset.dot(axis) * axis) + start * axis;
  const std::optional<RayHit> hit = cast_ray(object, Ray{from, -axis, start - stop_height});
  return hit ? (hit->point - origin).dot(axis) : -std::numeric_limits<double>::infinity();
}

// Where the surface is sampled inward of a face: kInwardOffsets from kNearestInward to where the straight fingers
// stand. The nearest is 2 mm in: the wall just above a contact is the fingertip's to clear, and a wall that leans
// out by a millimetre is not an edge.
constexpr int kInwardOffsets = 6;
constexpr double kNearestInward = 0.002;  // [m]

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", 1000.0 * metres);
  return text;
}

}  // namespace

double rim_depth(const ObjectModel& object, const Primitive& p, const HandGeometry& hand) {
  constexpr int kDirections = 12;
  if (!std::isfinite(hand.straight_half_width)) return 0.0;
  const double top = top_height(p);
  Primitive local = p;
  local.pose = Eigen::Isometry3d::Identity();
  double deepest = 0.0;
  for (int k = 0; k < kDirections; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / kDirections;
    const Vector3d u(std::cos(angle), std::sin(angle), 0.0);
    const Vector3d below_top(0.0, 0.0, top - kNearestInward);
    const std::optional<RayHit> side = intersect(local, Ray{below_top, u, std::numeric_limits<double>::infinity()});
    if (!side) continue;
    const double beyond_straight = side->distance - hand.straight_half_width;
    if (beyond_straight <= kNearestInward) continue;
    double highest = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < kInwardOffsets; ++i) {
      const double s = kNearestInward + (beyond_straight - kNearestInward) * i / (kInwardOffsets - 1);
      highest = std::max(highest, surface_height(object, p, p.pose * (below_top + (side->distance - s) * u), -top));
    }
    if (std::isfinite(highest)) deepest = std::max(deepest, top - highest);
  }
  return deepest;
}

std::string beyond_edge_reach(const ObjectModel& object, const Primitive& p, std::span<const Contact> contacts,
                              const HandGeometry& hand) {
  constexpr double kCapCosine = 0.5;  // a normal within 60 degrees of the axis: a cap contact
  if (!std::isfinite(hand.edge_reach) || !std::isfinite(hand.straight_half_width)) return {};
  const Vector3d axis = p.axis(), origin = p.origin();
  for (const Contact& c : contacts) {
    if (c.part == HandPart::palm || c.part == HandPart::none) continue;
    Vector3d inward = c.normal - c.normal.dot(axis) * axis;
    if (inward.norm() < std::sqrt(1.0 - kCapCosine * kCapCosine)) continue;
    inward.normalize();
    const Vector3d offset = c.position - origin;
    const double height = offset.dot(axis);
    const double beyond_straight = -offset.dot(inward) - hand.straight_half_width;
    if (beyond_straight <= kNearestInward) continue;
    std::array<double, kInwardOffsets> offsets{}, above{};  // inward of the contact; the surface's height above it
    double highest = hand.edge_reach;
    for (int k = 0; k < kInwardOffsets; ++k) {
      offsets[k] = kNearestInward + (beyond_straight - kNearestInward) * k / (kInwardOffsets - 1);
      above[k] = surface_height(object, p, c.position + offsets[k] * inward, height) - height;
      highest = std::max(highest, above[k]);
    }
    // The finger's links run from its knuckle, edge_reach above the contact, up to where the straight fingers
    // stand, above the highest surface there: the surface in between must stay below that line.
    for (int k = 0; k < kInwardOffsets; ++k) {
      const double line = hand.edge_reach + (highest - hand.edge_reach) * offsets[k] / beyond_straight;
      if (above[k] > line + 1e-9)
        return std::string(to_string(c.part)) + " lies " + millimetres(above[k]) + " below the surface " +
               millimetres(offsets[k]) + " inward of it, which its finger passes over: the fingertips reach " +
               millimetres(hand.edge_reach) + " below an edge";
    }
  }
  return {};
}

}  // namespace graspsim
