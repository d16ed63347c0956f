// The hull shape whose support function scans a few candidates: its support points, bounding boxes and contacts
// must be btConvexHullShape's, bit for bit, for any direction, including ties and degenerate directions.
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "sim/hull_shape.hpp"

namespace graspsim::world_detail {
namespace {

std::unique_ptr<btConvexHullShape> bullet_hull(const std::vector<Eigen::Vector3d>& points, double margin) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Eigen::Vector3d& p : points) hull->addPoint(btVector3(p.x(), p.y(), p.z()), false);
  hull->recalcLocalAabb();
  hull->setMargin(margin);
  return hull;
}

std::unique_ptr<HullShape> our_hull(const std::vector<Eigen::Vector3d>& points, double margin) {
  auto hull = std::make_unique<HullShape>(points);
  hull->setMargin(margin);
  return hull;
}

bool same_bits(const btVector3& a, const btVector3& b) {
  for (int i = 0; i < 3; ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
  return true;
}

// Point sets with the ties a support function must break as Bullet does (the first point of largest dot).
std::vector<std::vector<Eigen::Vector3d>> point_sets() {
  std::vector<std::vector<Eigen::Vector3d>> sets;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> blob;  // a scan's piece: 43 points on a lumpy ellipsoid, off the origin
  for (int i = 0; i < 43; ++i) {
    Eigen::Vector3d d(gauss(rng), gauss(rng), gauss(rng));
    blob.push_back(Eigen::Vector3d(0.09, -0.08, 0.05) + (0.03 + 0.004 * gauss(rng)) * d.normalized().cwiseProduct(Eigen::Vector3d(1.0, 1.2, 1.6)));
  }
  sets.push_back(blob);
  std::vector<Eigen::Vector3d> cube;  // every axis direction ties four corners
  for (int i = 0; i < 8; ++i) cube.push_back(0.02 * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  sets.push_back(cube);
  std::vector<Eigen::Vector3d> prism;  // a 16-gon can: the axis ties a whole cap, every side direction two points
  for (int k = 0; k < 16; ++k)
    for (double z : {-0.05, 0.05}) prism.push_back(Eigen::Vector3d(0.034 * std::cos(M_PI * k / 8), 0.034 * std::sin(M_PI * k / 8), z));
  sets.push_back(prism);
  sets.push_back({Eigen::Vector3d(0.01, 0.02, 0.03)});
  std::vector<Eigen::Vector3d> repeated = cube;  // the same corners again, and an interior point
  repeated.insert(repeated.end(), cube.begin(), cube.end());
  repeated.push_back(Eigen::Vector3d::Zero());
  sets.push_back(repeated);
  return sets;
}

std::vector<btVector3> directions() {
  std::vector<btVector3> dirs;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) dirs.emplace_back(gauss(rng), gauss(rng), gauss(rng));
  for (int i = 0; i < 2000; ++i) dirs.emplace_back(1e-7 * gauss(rng), 1e-7 * gauss(rng), 1e-7 * gauss(rng));
  // Axes, diagonals and the edges between cube faces and bins (u or v a multiple of 1/8).
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) dirs.emplace_back(x, y, z);  // includes (0, 0, 0)
  for (int k = -8; k <= 8; ++k)
    for (int l = -8; l <= 8; ++l) {
      dirs.emplace_back(1.0, k / 8.0, l / 8.0);
      dirs.emplace_back(k / 8.0, -1.0, l / 8.0);
      dirs.emplace_back(std::nextafter(k / 8.0, 2.0), l / 8.0, -1.0);
    }
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  dirs.emplace_back(nan, 0, 0);
  dirs.emplace_back(inf, 1, 0);
  dirs.emplace_back(-inf, inf, 0);
  dirs.emplace_back(1e-300, 0, 0);
  dirs.emplace_back(1e300, -1e300, 1e300);
  return dirs;
}

TEST(HullShape, SupportPointsAreBulletsOwnForEveryDirection) {
  for (const auto& points : point_sets()) {
    const auto bullet = bullet_hull(points, 0.001);
    const auto ours = our_hull(points, 0.001);
    int differing = 0;
    for (const btVector3& d : directions()) {
      differing += !same_bits(bullet->localGetSupportVertexWithoutMarginNonVirtual(d),
                              ours->localGetSupportVertexWithoutMarginNonVirtual(d));
      differing += !same_bits(bullet->localGetSupportVertexNonVirtual(d), ours->localGetSupportVertexNonVirtual(d));
      // btConvexHullShape's virtual query reads before its array when no dot product beats -infinity.
      if (std::isfinite(d.length2()))
        differing += !same_bits(bullet->localGetSupportingVertex(d), ours->localGetSupportingVertex(d));
    }
    EXPECT_EQ(differing, 0) << points.size() << " points";
  }
}

TEST(HullShape, BoundsAndMarginAreBulletsOwn) {
  const btTransform X(btQuaternion(btVector3(1, 2, 3).normalized(), 0.7), btVector3(0.3, -0.2, 0.9));
  for (const auto& points : point_sets()) {
    const auto bullet = bullet_hull(points, 0.001);
    const auto ours = our_hull(points, 0.001);
    btVector3 lo_b, hi_b, lo_o, hi_o;
    bullet->getAabb(X, lo_b, hi_b);
    ours->getAabb(X, lo_o, hi_o);
    EXPECT_TRUE(same_bits(lo_b, lo_o) && same_bits(hi_b, hi_o));
    bullet->getAabbNonVirtual(X, lo_b, hi_b);
    ours->getAabbNonVirtual(X, lo_o, hi_o);
    EXPECT_TRUE(same_bits(lo_b, lo_o) && same_bits(hi_b, hi_o));
    EXPECT_EQ(bullet->getMarginNonVirtual(), ours->getMarginNonVirtual());
    btVector3 c_b, c_o;
    btScalar r_b, r_o;
    bullet->getBoundingSphere(c_b, r_b);
    ours->getBoundingSphere(c_o, r_o);
    EXPECT_TRUE(same_bits(c_b, c_o));
    EXPECT_EQ(r_b, r_o);
  }
}

TEST(HullShape, AQueryScansAFewOfAScannedPiecesPoints) {
  const std::vector<Eigen::Vector3d> blob = point_sets().front();
  const HullShape hull(blob);
  EXPECT_LT(hull.mean_candidates(), blob.size() / 4.0);
  EXPECT_GE(hull.mean_candidates(), 1.0);
}

TEST(HullShape, RefusesScalingAndEmptyPointSets) {
  EXPECT_THROW(HullShape(std::vector<Eigen::Vector3d>{}), std::invalid_argument);
  HullShape hull(point_sets()[1]);
  EXPECT_NO_THROW(hull.setLocalScaling(btVector3(1, 1, 1)));
  EXPECT_THROW(hull.setLocalScaling(btVector3(2, 1, 1)), std::invalid_argument);
}

// A capsule link and a box pressing into, sliding along and leaving an object of two hull pieces: Bullet's
// collision detection gives the same manifolds, point for point and bit for bit, with either hull class.
struct PairScene {
  explicit PairScene(bool ours) {
    const double pieces[2][2] = {{-0.03, 0.01}, {-0.01, 0.03}};
    for (const auto& x : pieces) {
      std::vector<Eigen::Vector3d> points;
      for (int k = 0; k < 16; ++k) {
        const double a = 2.0 * M_PI * k / 16.0;
        for (double z : {0.0, 0.1})
          points.push_back(Eigen::Vector3d(x[0] + (x[1] - x[0]) * (0.5 + 0.5 * std::cos(a)), 0.03 * std::sin(a), z));
      }
      shapes.push_back(ours ? std::unique_ptr<btConvexShape>(our_hull(points, 0.001))
                            : std::unique_ptr<btConvexShape>(bullet_hull(points, 0.001)));
      object_shape.addChildShape(btTransform::getIdentity(), shapes.back().get());
    }
    object.setCollisionShape(&object_shape);
    link_shape.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.0, 0.0, 0.02)), &capsule);
    link.setCollisionShape(&link_shape);
    block.setCollisionShape(&block_box);
    world.addCollisionObject(&object);
    world.addCollisionObject(&link);
    world.addCollisionObject(&block);
  }
  ~PairScene() {
    world.removeCollisionObject(&block);
    world.removeCollisionObject(&link);
    world.removeCollisionObject(&object);
  }

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btConvexShape>> shapes;
  btCompoundShape object_shape;
  btCapsuleShapeZ capsule{0.008, 0.04};
  btCompoundShape link_shape;
  btBoxShape block_box{btVector3(0.01, 0.02, 0.01)};
  btCollisionObject object, link, block;
};

TEST(HullShape, ContactsAreBulletsOwnBitForBit) {
  PairScene bullet(false), ours(true);
  int touching = 0;
  for (int k = 0; k <= 400; ++k) {
    const double s = k / 400.0;
    // The link comes in along x to 0.5 mm inside the side and slides down it turning; the box presses the top.
    const btTransform X_link(btQuaternion(btVector3(1, 0, 0), 0.4 * s),
                             btVector3(0.0375 + 0.05 * std::abs(1.0 - 2.0 * s), 0.002, 0.07 - 0.04 * s));
    const btTransform X_block(btQuaternion(btVector3(0, 1, 1).normalized(), 0.5 * s),
                              btVector3(0.0, 0.0, 0.1 + 0.0105 - 0.002 * std::sin(M_PI * s)));
    for (PairScene* scene : {&bullet, &ours}) {
      scene->link.setWorldTransform(X_link);
      scene->block.setWorldTransform(X_block);
      scene->world.performDiscreteCollisionDetection();
    }
    ASSERT_EQ(bullet.dispatcher.getNumManifolds(), ours.dispatcher.getNumManifolds()) << "step " << k;
    for (int m = 0; m < bullet.dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* a = bullet.dispatcher.getManifoldByIndexInternal(m);
      const btPersistentManifold* b = ours.dispatcher.getManifoldByIndexInternal(m);
      ASSERT_EQ(a->getNumContacts(), b->getNumContacts()) << "step " << k << " manifold " << m;
      for (int p = 0; p < a->getNumContacts(); ++p) {
        const btManifoldPoint& pa = a->getContactPoint(p);
        const btManifoldPoint& pb = b->getContactPoint(p);
        EXPECT_EQ(pa.getDistance(), pb.getDistance());
        EXPECT_TRUE(same_bits(pa.getPositionWorldOnA(), pb.getPositionWorldOnA()));
        EXPECT_TRUE(same_bits(pa.getPositionWorldOnB(), pb.getPositionWorldOnB()));
        EXPECT_TRUE(same_bits(pa.m_normalWorldOnB, pb.m_normalWorldOnB));
        touching += pa.getDistance() < 0.0;
      }
    }
  }
  EXPECT_GT(touching, 100);  // both the link and the box pressed into the object for a while
}

}  // namespace
}  // namespace graspsim::world_detail
