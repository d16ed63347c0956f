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

// Rays come down from this far above the top, so that they start outside a mesh that pokes above its fit.
double clearance_above(const Primitive& p) { return 0.25 * top_height(p) + 0.01; }

// Farther than this from the axis, a horizontal ray starts outside the object.
double characteristic_reach(const Primitive& p) {
  const double across = p.kind == PrimitiveKind::box ? p.half_extents.head<2>().norm() : p.radius;
  return 1.5 * across + 0.02;
}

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

// Where the surface is sampled inward of a face: kInwardOffsets from kNearestInward (at most half the overhang) to
// where the straight fingers stand. The nearest is 2 mm in: the wall just above a contact is the fingertip's to
// clear, and a wall that leans out by a millimetre is not an edge.
constexpr int kInwardOffsets = 6;
constexpr double kNearestInward = 0.002;   // [m]
constexpr double kLeastOverhang = 0.0005;  // [m] a face this near the straight fingers is passed beside
constexpr double kCapCosine = 0.5;         // a normal within 60 degrees of the axis: a cap contact

std::string millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f mm", 1000.0 * metres);
  return text;
}

}  // namespace

double deepest_reachable_depth(const ObjectModel& object, const Primitive& p, const HandGeometry& hand,
                               double max_depth) {
  constexpr int kDirections = 12;
  constexpr double kDepthStep = 0.002;  // [m]
  if (hand.edge_reach.empty() || !std::isfinite(hand.straight_half_width))
    return std::numeric_limits<double>::infinity();
  const double top = top_height(p);
  const double outside = characteristic_reach(p);
  // Whether a side contact in direction k at this depth is within reach (false where the ray meets no side).
  auto reachable = [&](int k, double depth) {
    const double angle = 2.0 * std::numbers::pi * k / kDirections;
    const Vector3d u_O = p.pose.linear() * Vector3d(std::cos(angle), std::sin(angle), 0.0);
    const Vector3d axis_point = p.origin() + (top - depth) * p.axis();
    const std::optional<RayHit> hit = cast_ray(object, Ray{axis_point + outside * u_O, -u_O, outside});
    if (!hit || std::abs(hit->normal.dot(p.axis())) >= kCapCosine) return false;  // no side there
    Contact c;
    c.part = HandPart::thumb;
    c.position = hit->point;
    c.normal = -hit->normal;
    return beyond_edge_reach(object, p, std::span<const Contact>(&c, 1), hand).empty();
  };
  // Every pattern from the top opposes fingers across the object: the deepest depth with a pair of opposite
  // directions both within reach.
  for (double depth = max_depth; depth > 0.0; depth -= kDepthStep)
    for (int k = 0; k < kDirections / 2; ++k)
      if (reachable(k, depth) && reachable(k + kDirections / 2, depth)) return depth;
  return 0.0;
}

std::string beyond_edge_reach(const ObjectModel& object, const Primitive& p, std::span<const Contact> contacts,
                              const HandGeometry& hand) {
  if (hand.edge_reach.empty() || !std::isfinite(hand.straight_half_width)) return {};
  const Vector3d axis = p.axis(), origin = p.origin();
  for (const Contact& c : contacts) {
    if (c.part == HandPart::palm || c.part == HandPart::none) continue;
    Vector3d inward = c.normal - c.normal.dot(axis) * axis;
    if (inward.norm() < std::sqrt(1.0 - kCapCosine * kCapCosine)) continue;
    inward.normalize();
    const Vector3d offset = c.position - origin;
    const double height = offset.dot(axis);
    const double beyond_straight = -offset.dot(inward) - hand.straight_half_width;
    if (beyond_straight <= kLeastOverhang) continue;
    const double nearest = std::min(kNearestInward, 0.5 * beyond_straight);
    const double reach = edge_reach_at(hand, beyond_straight);
    auto too_deep = [&](double depth, double at, const char* side) {
      return std::string(to_string(c.part)) + " lies " + millimetres(depth) + " below the surface " + millimetres(at) +
             " " + side + " of it, which its finger passes over: on a face " + millimetres(beyond_straight) +
             " beyond the straight fingers the fingertips reach " + millimetres(reach) + " below an edge";
    };
    std::array<double, kInwardOffsets> offsets{}, above{};  // inward of the contact; the surface's height above it
    double highest = reach;
    for (int k = 0; k < kInwardOffsets; ++k) {
      offsets[k] = nearest + (beyond_straight - nearest) * k / (kInwardOffsets - 1);
      above[k] = surface_height(object, p, c.position + offsets[k] * inward, height) - height;
      highest = std::max(highest, above[k]);
    }
    // The finger's links run from its knuckle, edge_reach above the contact, up to where the straight fingers
    // stand, above the highest surface there: the surface in between must stay below that line.
    for (int k = 0; k < kInwardOffsets; ++k) {
      const double line = reach + (highest - reach) * offsets[k] / beyond_straight;
      if (above[k] > line + 1e-9) return too_deep(above[k], offsets[k], "inward");
    }
    // A rim that leans out over the contact (a tapered cup's) is passed over too: just outward of the contact,
    // the surface above it stays below the knuckle.
    for (const double s : {kNearestInward, 2.0 * kNearestInward}) {
      const double over = surface_height(object, p, c.position - s * inward, height) - height;
      if (over > reach + 1e-9) return too_deep(over, s, "outward");
    }
  }
  return {};
}

}  // namespace graspsim
