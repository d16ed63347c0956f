#include "sim/flat_patch.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace graspsim::world_detail {

namespace {

// The box face must face the round shape to within this (beyond it the contact is on an edge of the box).
constexpr double kMinFaceAlignment = 0.9;
// Support points nearer each other than this are one point of the feature (a smooth surface tilted by
// kFeatureTilt_rad moves its support by a few micrometres).
constexpr double kSamePoint_m = 5e-4;

struct FacePoint {
  btVector3 p_W;
  double x = 0, y = 0;  // in the face's axes
};

double cross(const FacePoint& o, const FacePoint& a, const FacePoint& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain, counter-clockwise; collinear points give the segment's two ends.
std::vector<FacePoint> convex_hull(std::vector<FacePoint> points) {
  std::sort(points.begin(), points.end(),
            [](const FacePoint& a, const FacePoint& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  std::vector<FacePoint> hull(2 * points.size());
  std::size_t k = 0;
  for (const FacePoint& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Sutherland-Hodgman against the half-plane side * coordinate <= limit (coordinate: x or y).
std::vector<FacePoint> clip(const std::vector<FacePoint>& polygon, bool along_x, double side, double limit) {
  std::vector<FacePoint> out;
  const auto value = [&](const FacePoint& p) { return side * (along_x ? p.x : p.y) - limit; };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const FacePoint& a = polygon[i];
    const FacePoint& b = polygon[(i + 1) % polygon.size()];
    const double va = value(a), vb = value(b);
    if (va <= 0) out.push_back(a);
    if ((va < 0 && vb > 0) || (va > 0 && vb < 0)) {
      const double t = va / (va - vb);
      out.push_back({a.p_W.lerp(b.p_W, t), a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

template <typename Points, typename Position>
bool near_any(const Points& points, const btVector3& p, Position position) {
  return std::any_of(points.begin(), points.end(), [&](const auto& q) { return (position(q) - p).length() < kSamePoint_m; });
}

btVector3 support_W(const btConvexShape& shape, const btTransform& X_WS, const btVector3& direction_W) {
  return X_WS * shape.localGetSupportingVertex(direction_W * X_WS.getBasis());
}

}  // namespace

bool has_flat_features(const btConvexShape& shape) {
  const int type = shape.getShapeType();
  return type == CYLINDER_SHAPE_PROXYTYPE || type == CONE_SHAPE_PROXYTYPE;
}

std::vector<PatchPoint> flat_patch(const btBoxShape& box, const btTransform& X_W_box, const btConvexShape& round,
                                   const btTransform& X_W_round, const btVector3& n_W, double flat_tolerance_m,
                                   double max_distance_m) {
  // The face whose outward normal points most nearly at the round shape (along -n_W).
  const btMatrix3x3& R = X_W_box.getBasis();
  const btVector3 toward_L = (-n_W) * R;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(toward_L[i]) > std::abs(toward_L[k])) k = i;
  if (std::abs(toward_L[k]) < kMinFaceAlignment * toward_L.length()) return {};
  const double side = toward_L[k] > 0 ? 1.0 : -1.0;
  const btVector3 half = box.getHalfExtentsWithMargin();
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const btVector3 N_W = side * R.getColumn(k), U_W = R.getColumn(a), V_W = R.getColumn(b);
  const btVector3 c_W = X_W_box.getOrigin() + N_W * half[k];

  // The round shape's support points toward the face, the direction tilted about the face's axes.
  const btVector3 d_W = n_W;
  std::array<btVector3, 5> support = {
      support_W(round, X_W_round, d_W),
      support_W(round, X_W_round, d_W.rotate(U_W, kFeatureTilt_rad)),
      support_W(round, X_W_round, d_W.rotate(U_W, -kFeatureTilt_rad)),
      support_W(round, X_W_round, d_W.rotate(V_W, kFeatureTilt_rad)),
      support_W(round, X_W_round, d_W.rotate(V_W, -kFeatureTilt_rad))};
  double nearest = std::numeric_limits<double>::infinity();
  for (const btVector3& q : support) nearest = std::min(nearest, (q - c_W).dot(N_W));
  std::vector<FacePoint> feature;
  for (const btVector3& q : support) {
    const double distance = (q - c_W).dot(N_W);
    if (distance > nearest + flat_tolerance_m || distance > max_distance_m) continue;
    if (!near_any(feature, q, [](const FacePoint& f) { return f.p_W; }))
      feature.push_back({q, (q - c_W).dot(U_W), (q - c_W).dot(V_W)});
  }
  if (feature.size() < 2) return {};

  std::vector<FacePoint> patch = convex_hull(feature);
  patch = clip(patch, true, 1.0, half[a]);
  patch = clip(patch, true, -1.0, half[a]);
  patch = clip(patch, false, 1.0, half[b]);
  patch = clip(patch, false, -1.0, half[b]);
  std::vector<PatchPoint> out;
  for (const FacePoint& f : patch) {
    if (!near_any(out, f.p_W, [](const PatchPoint& p) { return p.on_round_W; }))
      out.push_back({f.p_W, (f.p_W - c_W).dot(N_W)});
  }
  if (out.size() < 2) return {};
  return out;
}

}  // namespace graspsim::world_detail
