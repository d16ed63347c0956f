#pragma once
// Private to sim/ (includes Bullet): the closest points of two convex shapes by GJK, started from the simplex
// that answered the same pair at the previous step.
//
// Why: in a hand-only trial nearly every convex pair test that reaches Bullet has contact points (99.9%), and
// Bullet's btGjkPairDetector starts each from the same axis, (0, 1, 0): 9.8 GJK iterations per touching pair, a
// quarter of the trial's instructions. Between two 2 ms steps a touching pair barely moves, so the support
// points that bounded last step's answer bound this one's too, and a pair at rest ends after one support query.
//
// Contract: the same problem as Bullet's GJK on the shapes' cores (the shapes without their margins), with its
// exits and tolerances (relative 1e-12 on the squared core distance, a support point within Bullet's equal-vertex
// threshold of the simplex, no progress at machine precision) and its answer's form: a unit normal from B to A,
// the point on B (its margin included) and the distance between the shapes with margins (negative: overlap).
// Two things differ: the start, and a tetrahedron Bullet's simplex solver calls flat (its threshold is an
// absolute volume, which every tetrahedron of centimetre shapes is under) is replaced by its nearest face instead
// of ending the query. So the answer is at least as close to the exact one as Bullet's
// (tests/sim/test_warm_gjk.cpp), and not Bullet's bit for bit. Whenever the cores come within 1 um of each other (where Bullet hands over to its
// penetration solver) or the simplex encloses the origin, the answer is `failed` and the caller asks Bullet. The
// warm start holds the simplex's points in each shape's own frame: a rigid motion of either shape keeps them
// points of its core.
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

namespace graspsim::world_detail {

// Support points of the simplex that ended the last query, in each shape's frame (count 0: start cold).
struct GjkWarmStart {
  int count = 0;
  btVector3 on_A_A[3], on_B_B[3];
};

struct GjkAnswer {
  enum class Kind { contact, apart, failed };
  Kind kind = Kind::failed;
  btVector3 normal_W{0, 0, 0};      // unit, from B towards A (contact only)
  btVector3 point_on_B_W{0, 0, 0};  // on B's surface, margin included (contact only)
  double distance_m = 0.0;          // between the surfaces, margins included; negative: overlap (contact only)
  int iterations = 0;               // support queries made
};

// `max_distance_m`: a pair farther apart than this (between the surfaces) is `apart`, as Bullet's maximum distance.
// `warm` is read as the start and replaced by this query's simplex (cleared when the answer is `failed`).
GjkAnswer warm_started_gjk(const btConvexShape& A, const btTransform& X_WA, const btConvexShape& B,
                           const btTransform& X_WB, double max_distance_m, GjkWarmStart& warm);

}  // namespace graspsim::world_detail
