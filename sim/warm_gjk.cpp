#include "sim/warm_gjk.hpp"

#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>

namespace graspsim::world_detail {

namespace {

// Bullet's double-precision GJK tolerance: relative, on the squared core distance.
constexpr double kRelativeError2 = 1e-12;
// A query that has not ended by then is not converging (Bullet's own catch is at 1000).
constexpr int kMaxIterations = 64;

// The simplex's closest point to the origin, its simplex reduced to the points that span it. Bullet's solver
// calls every tetrahedron flat whose volume is below about 1e-5 m^3 (its degeneracy threshold is absolute, so
// every tetrahedron of centimetre shapes is), and its GJK then ends with the triangle it had: up to 9 um
// beyond the distance and 0.2 degrees off the normal on a pad against a can. The origin lies outside the
// tetrahedron here (the cores are apart), so the closest point is on one of its faces: the nearest face's.
bool reduce_to_closest(btVoronoiSimplexSolver& simplex, btVector3& v) {
  if (simplex.closest(v)) return true;
  if (simplex.numVertices() != 4) return false;
  btVector3 P[VORONOI_SIMPLEX_MAX_VERTS], Q[VORONOI_SIMPLEX_MAX_VERTS], W[VORONOI_SIMPLEX_MAX_VERTS];
  simplex.getSimplex(P, Q, W);
  btVoronoiSimplexSolver best;
  double best2 = BT_LARGE_FLOAT;
  for (int left_out = 0; left_out < 4; ++left_out) {
    btVoronoiSimplexSolver face;
    face.reset();
    for (int i = 0; i < 4; ++i)
      if (i != left_out) face.addVertex(W[i], P[i], Q[i]);
    btVector3 u;
    if (face.closest(u) && u.length2() < best2) best = face, best2 = u.length2(), v = u;
  }
  if (best2 == BT_LARGE_FLOAT) return false;
  simplex = best;
  return true;
}

}  // namespace

GjkAnswer warm_started_gjk(const btConvexShape& A, const btTransform& X_WA, const btConvexShape& B,
                           const btTransform& X_WB, double max_distance_m, GjkWarmStart& warm) {
  GjkAnswer answer;
  auto fail = [&] {
    warm.count = 0;
    answer.kind = GjkAnswer::Kind::failed;
    return answer;
  };
  // About the midpoint of the two origins, as Bullet does, so the support points' differences keep their digits.
  const btVector3 offset_W = (X_WA.getOrigin() + X_WB.getOrigin()) * 0.5;
  btTransform X_CA = X_WA, X_CB = X_WB;
  X_CA.getOrigin() -= offset_W;
  X_CB.getOrigin() -= offset_W;
  const double margin_A = A.getMargin(), margin_B = B.getMargin();
  const double margin = margin_A + margin_B;
  const double max_core2 = (max_distance_m + margin) * (max_distance_m + margin);

  btVoronoiSimplexSolver simplex;
  simplex.reset();
  btVector3 v(0, 1, 0);  // the simplex's closest point to the origin: the search axis
  double squared = BT_LARGE_FLOAT;
  if (warm.count > 0) {
    for (int i = 0; i < warm.count; ++i) {
      const btVector3 p = X_CA(warm.on_A_A[i]), q = X_CB(warm.on_B_B[i]);
      const btVector3 w = p - q;
      if (!simplex.inSimplex(w)) simplex.addVertex(w, p, q);
    }
    if (!simplex.closest(v)) return fail();
    squared = v.length2();
    if (squared < kRelativeError2) return fail();
  }

  bool ended = false;
  for (int iteration = 0; iteration < kMaxIterations && !ended; ++iteration) {
    ++answer.iterations;
    const btVector3 p = X_CA(A.localGetSupportVertexWithoutMarginNonVirtual((-v) * X_CA.getBasis()));
    const btVector3 q = X_CB(B.localGetSupportVertexWithoutMarginNonVirtual(v * X_CB.getBasis()));
    const btVector3 w = p - q;
    const double delta = v.dot(w);
    // delta / |v| bounds the core distance from below: beyond the maximum, no contact.
    if (delta > 0.0 && delta * delta > squared * max_core2) {
      answer.kind = GjkAnswer::Kind::apart;
      break;
    }
    // The support point adds nothing: v is the closest point to the tolerance.
    if (simplex.inSimplex(w) || squared - delta <= squared * kRelativeError2) break;
    simplex.addVertex(w, p, q);
    if (!reduce_to_closest(simplex, v)) return fail();
    if (v.length2() < kRelativeError2) return fail();  // the cores (nearly) touch: Bullet's penetration solver
    const double previous = squared;
    squared = v.length2();
    ended = previous - squared <= SIMD_EPSILON * previous;  // no progress at machine precision
    if (simplex.fullSimplex()) return fail();               // the origin inside: penetration
    if (iteration + 1 == kMaxIterations) return fail();
  }

  btVector3 on_A[VORONOI_SIMPLEX_MAX_VERTS], on_B[VORONOI_SIMPLEX_MAX_VERTS], w_of[VORONOI_SIMPLEX_MAX_VERTS];
  const int n = simplex.getSimplex(on_A, on_B, w_of);
  if (n < 1 || n > 3) return fail();
  warm.count = n;
  for (int i = 0; i < n; ++i) {
    warm.on_A_A[i] = X_CA.invXform(on_A[i]);
    warm.on_B_B[i] = X_CB.invXform(on_B[i]);
  }
  if (answer.kind == GjkAnswer::Kind::apart) return answer;

  btVector3 closest_A, closest_B;
  simplex.compute_points(closest_A, closest_B);
  const double length = v.length();
  const double distance = length - margin;
  if (distance >= 0.0 && distance * distance >= max_core2) {
    answer.kind = GjkAnswer::Kind::apart;
    return answer;
  }
  answer.kind = GjkAnswer::Kind::contact;
  answer.normal_W = (closest_A - closest_B) / length;
  answer.point_on_B_W = closest_B + v * (margin_B / length) + offset_W;
  answer.distance_m = distance;
  return answer;
}

}  // namespace graspsim::world_detail
