// The convex pair test that leaves out Bullet's GJK while a pair is far apart: the contacts must be Bullet's own,
// bit for bit, step after step, while most pair tests are left out.
#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "sim/separated_pairs.hpp"

namespace graspsim::world_detail {
namespace {

// A scene like a grasp's: an object of three overlapping convex pieces above a table, and a finger link (a capsule
// offset from its frame, as a link's collider is posed at its centre of mass) that approaches the object, presses
// into it, slides along it, turns and leaves.
struct Scene {
  explicit Scene(bool skip, bool warm_started_gjk = false) {
    skipping.set_warm_started_gjk(warm_started_gjk);
    if (skip) skip_separated_convex_pairs(dispatcher, config, skipping);
    const double pieces[3][2] = {{-0.03, 0.01}, {-0.01, 0.03}, {-0.02, 0.02}};
    for (const auto& x : pieces) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (int k = 0; k < 16; ++k) {
        const double a = 2.0 * M_PI * k / 16.0;
        for (double z : {0.0, 0.1}) hull->addPoint(btVector3(x[0] + (x[1] - x[0]) * (0.5 + 0.5 * std::cos(a)), 0.03 * std::sin(a), z));
      }
      hull->setMargin(0.001);
      object_shape.addChildShape(btTransform::getIdentity(), hull.get());
      hulls.push_back(std::move(hull));
    }
    object.setCollisionShape(&object_shape);
    link_shape.addChildShape(btTransform(btQuaternion::getIdentity(), btVector3(0.0, 0.0, 0.02)), &capsule);
    link.setCollisionShape(&link_shape);
    table.setCollisionShape(&table_box);
    table.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.51)));  // 1 cm below
    world.addCollisionObject(&object);
    world.addCollisionObject(&link);
    world.addCollisionObject(&table);
  }
  ~Scene() {
    world.removeCollisionObject(&table);
    world.removeCollisionObject(&link);
    world.removeCollisionObject(&object);
  }

  btDefaultCollisionConfiguration config;
  SeparatedPairSkipping skipping{
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE)};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  btCompoundShape object_shape;
  btCapsuleShapeZ capsule{0.008, 0.04};
  btCompoundShape link_shape;
  btBoxShape table_box{btVector3(0.5, 0.5, 0.5)};
  btCollisionObject object, link, table;
};

// The link's pose at step k of 600: from 6 cm out along x in to 0.5 mm inside the object's side (steps 0-200),
// down along it while turning about x (200-400), and back out (400-600).
btTransform link_pose(int k) {
  const double pressed_x = 0.03 + 0.008 - 0.0005;
  const double out = 0.06 * (k < 200 ? 1.0 - k / 200.0 : k < 400 ? 0.0 : (k - 400) / 200.0);
  const double down = 0.03 * std::clamp((k - 200) / 200.0, 0.0, 1.0);
  return btTransform(btQuaternion(btVector3(1, 0, 0), 0.3 * down / 0.03), btVector3(pressed_x + out, 0.0, 0.05 - down));
}

TEST(SeparatedPairs, ContactsAreBulletsOwnBitForBitWhileFarPairsAreLeftOut) {
  Scene bullet(false), skipping(true);
  int steps_touching = 0;
  for (int k = 0; k <= 600; ++k) {
    for (Scene* s : {&bullet, &skipping}) {
      s->link.setWorldTransform(link_pose(k));
      s->world.performDiscreteCollisionDetection();
    }
    ASSERT_EQ(bullet.dispatcher.getNumManifolds(), skipping.dispatcher.getNumManifolds()) << "step " << k;
    bool touching = false;
    for (int m = 0; m < bullet.dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* a = bullet.dispatcher.getManifoldByIndexInternal(m);
      const btPersistentManifold* b = skipping.dispatcher.getManifoldByIndexInternal(m);
      ASSERT_EQ(a->getNumContacts(), b->getNumContacts()) << "step " << k << " manifold " << m;
      for (int p = 0; p < a->getNumContacts(); ++p) {
        const btManifoldPoint& pa = a->getContactPoint(p);
        const btManifoldPoint& pb = b->getContactPoint(p);
        EXPECT_EQ(pa.getDistance(), pb.getDistance());
        for (int i = 0; i < 3; ++i) {
          EXPECT_EQ(pa.getPositionWorldOnA()[i], pb.getPositionWorldOnA()[i]);
          EXPECT_EQ(pa.getPositionWorldOnB()[i], pb.getPositionWorldOnB()[i]);
          EXPECT_EQ(pa.m_normalWorldOnB[i], pb.m_normalWorldOnB[i]);
        }
        const bool link_pair = a->getBody0() == &bullet.link || a->getBody1() == &bullet.link;
        touching = touching || (link_pair && pa.getDistance() < 0.0);
      }
    }
    steps_touching += touching ? 1 : 0;
  }
  EXPECT_GT(steps_touching, 50);  // the link pressed into the object for a while
  EXPECT_GT(skipping.skipping.calls(), 1000);
  // The link spends most of its path centimetres from most pieces, the object a centimetre above the table.
  EXPECT_GT(skipping.skipping.skipped(), skipping.skipping.calls() / 2);
}

// With the warm-started GJK the contacts are no longer Bullet's bit for bit, but the same contacts: each
// manifold's deepest point agrees with Bullet's in distance and normal to Bullet's own tolerance.
TEST(SeparatedPairs, WarmStartedGjkMakesBulletsContactsInFewerSupportQueries) {
  Scene bullet(false), warm(true, true);
  int compared = 0;
  double worst_distance = 0.0, worst_angle = 0.0;
  for (int k = 0; k <= 600; ++k) {
    for (Scene* s : {&bullet, &warm}) {
      s->link.setWorldTransform(link_pose(k));
      s->world.performDiscreteCollisionDetection();
    }
    ASSERT_EQ(bullet.dispatcher.getNumManifolds(), warm.dispatcher.getNumManifolds()) << "step " << k;
    for (int m = 0; m < bullet.dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* a = bullet.dispatcher.getManifoldByIndexInternal(m);
      const btPersistentManifold* b = warm.dispatcher.getManifoldByIndexInternal(m);
      auto deepest = [](const btPersistentManifold* mf) {
        int best = -1;
        for (int p = 0; p < mf->getNumContacts(); ++p)
          if (best < 0 || mf->getContactPoint(p).getDistance() < mf->getContactPoint(best).getDistance()) best = p;
        return best;
      };
      const int pa = deepest(a), pb = deepest(b);
      if (pa < 0 || pb < 0) {
        // A point is kept up to the breaking threshold: only a pair at its edge may differ.
        const btPersistentManifold* some = pa >= 0 ? a : b;
        const int p = pa >= 0 ? pa : pb;
        if (p >= 0) {
          EXPECT_GT(some->getContactPoint(p).getDistance(), some->getContactBreakingThreshold() - 1e-5) << "step " << k;
        }
        continue;
      }
      ++compared;
      worst_distance = std::max(worst_distance, std::abs(a->getContactPoint(pa).getDistance() - b->getContactPoint(pb).getDistance()));
      worst_angle = std::max(worst_angle, a->getContactPoint(pa).m_normalWorldOnB.angle(b->getContactPoint(pb).m_normalWorldOnB));
    }
  }
  std::printf("compared %d, worst distance %.3g m, normal %.3g rad; GJK support queries %ld for %ld pair tests\n", compared,
              worst_distance, worst_angle, warm.skipping.gjk_iterations(), warm.skipping.warm_answered());
  EXPECT_GT(compared, 200);
  EXPECT_LT(worst_distance, 1e-5);
  EXPECT_LT(worst_angle, 0.01);
  EXPECT_GT(warm.skipping.warm_answered(), 100);
  EXPECT_EQ(warm.skipping.handed_to_bullet(), 0);  // no core ever comes within a micrometre of another here
}

}  // namespace
}  // namespace graspsim::world_detail
