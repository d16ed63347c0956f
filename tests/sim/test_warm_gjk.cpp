// The warm-started GJK against Bullet's own: the same contacts (distance, normal, point) to Bullet's tolerance
// along motions a grasp makes, in far fewer support queries.
#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <memory>
#include <vector>

#include "sim/hull_shape.hpp"
#include "sim/warm_gjk.hpp"

namespace graspsim::world_detail {
namespace {

struct BulletAnswer {
  bool valid = false;
  btVector3 normal, point_on_B;
  double distance = 0;
  int iterations = 0;
};

struct Collector : btDiscreteCollisionDetectorInterface::Result {
  BulletAnswer a;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& n, const btVector3& p, btScalar d) override {
    a.valid = true, a.normal = n, a.point_on_B = p, a.distance = d;
  }
};

BulletAnswer bullet_gjk(const btConvexShape& A, const btTransform& X_WA, const btConvexShape& B, const btTransform& X_WB,
                        double max_distance) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&A, &B, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = X_WA;
  input.m_transformB = X_WB;
  const double m = A.getMargin() + B.getMargin() + max_distance;
  input.m_maximumDistanceSquared = m * m;
  Collector out;
  gjk.getClosestPoints(input, out, nullptr);
  out.a.iterations = gjk.m_curIter;
  return out.a;
}

// The core distance of two convex shapes by the separating axis: for disjoint convex sets it is the largest
// min_a n.a - max_b n.b over unit n, a concave function of n maximised here by a shrinking pattern search from
// `start`. Returns the distance between the shapes (margins subtracted) and the axis.
std::pair<double, btVector3> separation(const btConvexShape& A, const btTransform& X_WA, const btConvexShape& B,
                                        const btTransform& X_WB, btVector3 n) {
  auto gap = [&](const btVector3& u) {
    const btVector3 a = X_WA(A.localGetSupportVertexWithoutMarginNonVirtual((-u) * X_WA.getBasis()));
    const btVector3 b = X_WB(B.localGetSupportVertexWithoutMarginNonVirtual(u * X_WB.getBasis()));
    return u.dot(a) - u.dot(b);
  };
  n.normalize();
  double best = gap(n);
  for (double step = 0.05; step > 1e-10; step *= 0.5) {
    for (bool improved = true; improved;) {
      improved = false;
      btVector3 t1 = n.cross(std::abs(n.x()) < 0.9 ? btVector3(1, 0, 0) : btVector3(0, 1, 0)).normalized();
      btVector3 t2 = n.cross(t1);
      for (const btVector3& d : {t1, -t1, t2, -t2, t1 + t2, t1 - t2, -t1 + t2, -t1 - t2}) {
        const btVector3 u = (n + d * step).normalized();
        const double g = gap(u);
        if (g > best) best = g, n = u, improved = true;
      }
    }
  }
  return {best - A.getMargin() - B.getMargin(), n};
}

// A fingertip pad (a rounded hull) pressed on a cylinder's side, rolled and slid along it.
std::vector<Eigen::Vector3d> pad_points() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 4; ++k) {
      const double a = 2 * M_PI * i / 8, b = 0.5 * M_PI * k / 4;
      p.emplace_back(0.008 * std::cos(a) * std::cos(b), 0.008 * std::sin(a) * std::cos(b), 0.004 * std::sin(b));
    }
  return p;
}

TEST(WarmGjk, MatchesBulletsGjkAlongAPressRollAndSlide) {
  HullShape pad(pad_points());
  pad.setMargin(0.001);
  btCylinderShapeZ can(btVector3(0.033, 0.033, 0.05));
  can.setMargin(0.001);
  GjkWarmStart warm;
  int contacts = 0, queries = 0, bullet_iterations = 0;
  double worst_distance = 0, worst_angle = 0, worst_point = 0;
  double err_warm = -1, err_bullet = -1, ang_warm = 0, ang_bullet = 0;
  for (int k = 0; k <= 600; ++k) {
    const double t = k / 600.0;
    // Pad faces -x (its z axis), approaching from 2.3 mm out to 0.3 mm in, then rolling 0.2 rad and sliding 2 cm.
    const double gap = 0.033 + 0.004 + 0.001 + 0.002 - 0.0026 * std::min(1.0, 3 * t);
    const double roll = 0.2 * std::max(0.0, t - 0.33), slide = 0.02 * std::max(0.0, t - 0.66);
    btQuaternion q(btVector3(0, 1, 0), -M_PI / 2);
    q = btQuaternion(btVector3(0, 0, 1), roll) * q;
    const btTransform X_WA(q, btVector3(gap * std::cos(roll), gap * std::sin(roll), slide));
    const btTransform X_WB(btQuaternion(btVector3(1, 0, 0), 0.01), btVector3(0, 0, 0));
    const BulletAnswer ref = bullet_gjk(pad, X_WA, can, X_WB, 0.02);
    const GjkAnswer ans = warm_started_gjk(pad, X_WA, can, X_WB, 0.02, warm);
    ASSERT_NE(ans.kind, GjkAnswer::Kind::failed) << "step " << k;
    ASSERT_EQ(ans.kind == GjkAnswer::Kind::contact, ref.valid) << "step " << k;
    if (!ref.valid) continue;
    ++contacts;
    queries += ans.iterations;
    bullet_iterations += ref.iterations;
    const auto [exact, axis] = separation(pad, X_WA, can, X_WB, ref.normal);
    worst_distance = std::max(worst_distance, std::abs(ans.distance_m - ref.distance));
    err_warm = std::max(err_warm, ans.distance_m - exact), err_bullet = std::max(err_bullet, ref.distance - exact);
    ang_warm = std::max(ang_warm, ans.normal_W.angle(axis)), ang_bullet = std::max(ang_bullet, ref.normal.angle(axis));
    worst_angle = std::max(worst_angle, ans.normal_W.angle(ref.normal));
    worst_point = std::max(worst_point, (ans.point_on_B_W - ref.point_on_B).length());
  }
  std::printf("contacts %d; support queries per contact: warm %.2f, Bullet's iterations %.2f\n", contacts,
              static_cast<double>(queries) / contacts, static_cast<double>(bullet_iterations) / contacts);
  std::printf("beyond the exact distance: warm %.3g m, Bullet %.3g m; normal off the exact axis: warm %.3g rad, "
              "Bullet %.3g rad; Bullet against warm: distance %.3g m, normal %.3g rad, point %.3g m\n",
              err_warm, err_bullet, ang_warm, ang_bullet, worst_distance, worst_angle, worst_point);
  EXPECT_GT(contacts, 500);
  // Never short of the distance (GJK's answer is a point of the Minkowski difference), and closer to it than
  // Bullet's (which ends each query with a triangle when it finds every centimetre tetrahedron flat).
  EXPECT_GT(err_warm, -1e-12);
  EXPECT_LT(err_warm, 1e-7);
  EXPECT_LE(err_warm, err_bullet);
  EXPECT_LE(ang_warm, ang_bullet);
  EXPECT_LT(queries, contacts * 6);  // moving every step; a pair at rest takes one query (below)
}

TEST(WarmGjk, APairAtRestTakesOneSupportQuery) {
  HullShape pad(pad_points());
  pad.setMargin(0.001);
  btCylinderShapeZ can(btVector3(0.033, 0.033, 0.05));
  can.setMargin(0.001);
  const double tip = 0.004 * std::sin(0.5 * M_PI * 3 / 4);  // the pad's flat top, its last ring
  const btTransform X_WA(btQuaternion(btVector3(0, 1, 0), -M_PI / 2), btVector3(0.033 + tip + 0.001 - 0.0005, 0, 0));
  GjkWarmStart warm;
  const GjkAnswer first = warm_started_gjk(pad, X_WA, can, btTransform::getIdentity(), 0.02, warm);
  ASSERT_EQ(first.kind, GjkAnswer::Kind::contact);
  EXPECT_NEAR(first.distance_m, -0.0005, 1e-9);  // the pad's tip is a flat face: 0.5 mm into the can's side
  EXPECT_LT(first.normal_W.angle(btVector3(1, 0, 0)), 1e-6);
  for (int k = 0; k < 10; ++k) {
    const GjkAnswer again = warm_started_gjk(pad, X_WA, can, btTransform::getIdentity(), 0.02, warm);
    ASSERT_EQ(again.kind, GjkAnswer::Kind::contact);
    EXPECT_EQ(again.iterations, 1);
    EXPECT_NEAR(again.distance_m, first.distance_m, 1e-12);
  }
}

TEST(WarmGjk, FarPairsAreApartAndOverlappingCoresAreLeftToBullet) {
  btSphereShape ball(0.02);  // a point core with a 2 cm margin
  btBoxShape box(btVector3(0.05, 0.05, 0.05));
  box.setMargin(0.001);
  GjkWarmStart warm;
  const btTransform far(btQuaternion::getIdentity(), btVector3(0, 0, 0.05 + 0.02 + 0.03));  // 3 cm above
  EXPECT_EQ(warm_started_gjk(ball, far, box, btTransform::getIdentity(), 0.02, warm).kind, GjkAnswer::Kind::apart);
  const btTransform near(btQuaternion::getIdentity(), btVector3(0, 0, 0.05 + 0.02 + 0.01));  // 1 cm above
  const GjkAnswer touching = warm_started_gjk(ball, near, box, btTransform::getIdentity(), 0.02, warm);
  ASSERT_EQ(touching.kind, GjkAnswer::Kind::contact);
  EXPECT_NEAR(touching.distance_m, 0.01, 1e-12);
  EXPECT_LT(touching.normal_W.angle(btVector3(0, 0, 1)), 1e-9);
  EXPECT_NEAR(touching.point_on_B_W.z(), 0.05, 1e-12);
  // The ball's centre inside the box: the cores overlap, which is Bullet's penetration solver's case.
  const btTransform deep(btQuaternion::getIdentity(), btVector3(0, 0, 0.04));
  EXPECT_EQ(warm_started_gjk(ball, deep, box, btTransform::getIdentity(), 0.02, warm).kind, GjkAnswer::Kind::failed);
  EXPECT_EQ(warm.count, 0);
}

}  // namespace
}  // namespace graspsim::world_detail
