#include "sim/separated_pairs.hpp"

#include "sim/flat_patch.hpp"
#include "sim/warm_gjk.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <cmath>
#include <new>

namespace graspsim::world_detail {

namespace {

// Upper bound on how far any point of a shape reaching `reach` from its origin moved between the poses.
double moved(const btTransform& now, const btTransform& then, double reach) {
  double rotation2 = 0.0;
  for (int r = 0; r < 3; ++r) rotation2 += (now.getBasis()[r] - then.getBasis()[r]).length2();
  return (now.getOrigin() - then.getOrigin()).length() + reach * std::sqrt(rotation2);
}

double reach_of(const btCollisionShape& shape) {
  btVector3 center;
  btScalar radius = 0;
  shape.getBoundingSphere(center, radius);
  return center.length() + radius + shape.getMargin();
}

// Pairs that Bullet's convex algorithm solves in closed form: capsule-capsule and capsule-sphere. (Two polyhedra
// with precomputed features, which it clips, are polytope pairs, which keep Bullet's algorithm anyway.)
bool bullet_solves_in_closed_form(const btConvexShape& a, const btConvexShape& b) {
  const int ta = a.getShapeType(), tb = b.getShapeType();
  if (ta == CAPSULE_SHAPE_PROXYTYPE && (tb == CAPSULE_SHAPE_PROXYTYPE || tb == SPHERE_SHAPE_PROXYTYPE)) return true;
  return ta == SPHERE_SHAPE_PROXYTYPE && tb == CAPSULE_SHAPE_PROXYTYPE;
}

}  // namespace

class SkippingConvexAlgorithm : public btCollisionAlgorithm {
 public:
  SkippingConvexAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, btCollisionAlgorithm* bullet,
                          SeparatedPairSkipping& counts)
      : btCollisionAlgorithm(ci), bullet_(bullet), counts_(counts) {}
  ~SkippingConvexAlgorithm() override {
    bullet_->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(bullet_);
  }

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* out) override {
    ++counts_.calls_;
    if (!started_) {
      started_ = true;
      run_bullet(body0, body1, info, out);
      btManifoldArray manifolds;
      bullet_->getAllContactManifolds(manifolds);
      if (manifolds.size() == 1) manifold_ = manifolds[0];  // none: a shared manifold, never left out
      reach0_ = reach_of(*body0->getCollisionShape());
      reach1_ = reach_of(*body1->getCollisionShape());
      const auto& shape0 = *static_cast<const btConvexShape*>(body0->getCollisionShape());
      const auto& shape1 = *static_cast<const btConvexShape*>(body1->getCollisionShape());
      // Two polytopes: a face against a face has a whole polygon of closest points, and which one GJK returns
      // depends on where it starts; Bullet's fixed start returns the same one for the same poses, a warm start
      // the one nearest the last (measured: a box pinch then slid 10.0 mm in its gravity test instead of 8.6).
      // GJK converges on polytopes in a few iterations either way.
      warm_started_ = counts_.warm_started_gjk_ && manifold_ && !bullet_solves_in_closed_form(shape0, shape1) &&
                      !(shape0.isPolyhedral() && shape1.isPolyhedral());
      const int type0 = shape0.getShapeType(), type1 = shape1.getShapeType();
      flat_patch_ = counts_.flat_patches_ &&
                    ((type0 == BOX_SHAPE_PROXYTYPE && has_flat_features(shape1)) ||
                     (type1 == BOX_SHAPE_PROXYTYPE && has_flat_features(shape0)));
      return;
    }
    if (!manifold_ || manifold_->getNumContacts() > 0 || near_steps_ > 0) {
      if (near_steps_ > 0) --near_steps_;
      test_pair(body0, body1, info, out);
      return;
    }
    const btTransform& X0 = body0->getWorldTransform();
    const btTransform& X1 = body1->getWorldTransform();
    const auto* shape0 = static_cast<const btConvexShape*>(body0->getCollisionShape());
    const auto* shape1 = static_cast<const btConvexShape*>(body1->getCollisionShape());
    const double reported =
        manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold + kSeparationSafety_m;
    if (apart_ && gap_ - moved(X0, X0_, reach0_) - moved(X1, X1_, reach1_) > reported) {
      ++counts_.skipped_;
      return;
    }
    btVoronoiSimplexSolver simplex;
    btGjkPairDetector gjk(shape0, shape1, &simplex, nullptr);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = X0;
    input.m_transformB = X1;
    btPointCollector distance;
    gjk.getClosestPoints(input, distance, nullptr);
    apart_ = distance.m_hasResult && distance.m_distance > reported;
    if (apart_) {
      gap_ = distance.m_distance;
      X0_ = X0;
      X1_ = X1;
      ++counts_.skipped_;
      return;
    }
    // Near: Bullet's own test for a few steps before measuring again (a pair that stays near is tested once).
    near_steps_ = kNearSteps;
    test_pair(body0, body1, info, out);
  }

  btScalar calculateTimeOfImpact(btCollisionObject* body0, btCollisionObject* body1, const btDispatcherInfo& info,
                                 btManifoldResult* out) override {
    return bullet_->calculateTimeOfImpact(body0, body1, info, out);
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override { bullet_->getAllContactManifolds(manifolds); }

 private:
  static constexpr int kNearSteps = 4;
  // A feature counts as flat on the box face when its points lie within this of each other's height above it.
  static constexpr double kFlatPatchTolerance_m = 2e-4;

  void run_bullet(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                  const btDispatcherInfo& info, btManifoldResult* out) {
    apart_ = false;
    bullet_->processCollision(body0, body1, info, out);
    if (flat_patch_ && out->getPersistentManifold()) {
      // Bullet's algorithm does not say which point it added: the pair's normal comes from a GJK of its own.
      btVoronoiSimplexSolver simplex;
      const auto* shape0 = static_cast<const btConvexShape*>(body0->getCollisionShape());
      const auto* shape1 = static_cast<const btConvexShape*>(body1->getCollisionShape());
      btGjkPairDetector gjk(shape0, shape1, &simplex, nullptr);
      btGjkPairDetector::ClosestPointInput input;
      input.m_transformA = body0->getWorldTransform();
      input.m_transformB = body1->getWorldTransform();
      btPointCollector closest;
      gjk.getClosestPoints(input, closest, nullptr);
      const double threshold = out->getPersistentManifold()->getContactBreakingThreshold();
      if (closest.m_hasResult && closest.m_distance < threshold + out->m_closestPointDistanceThreshold)
        add_flat_patch(body0, body1, closest.m_normalOnBInWorld, threshold, out);
    }
  }

  // What Bullet's convex algorithm does for a pair it answers by GJK (one closest-point pair into its own
  // manifold, then the manifold refreshed), with the GJK started from the last answer's simplex.
  void test_pair(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                 const btDispatcherInfo& info, btManifoldResult* out) {
    if (!warm_started_) {
      run_bullet(body0, body1, info, out);
      return;
    }
    apart_ = false;
    out->setPersistentManifold(manifold_);
    const GjkAnswer answer = warm_started_gjk(
        *static_cast<const btConvexShape*>(body0->getCollisionShape()), body0->getWorldTransform(),
        *static_cast<const btConvexShape*>(body1->getCollisionShape()), body1->getWorldTransform(),
        manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold, warm_);
    counts_.gjk_iterations_ += answer.iterations;
    if (answer.kind == GjkAnswer::Kind::failed) {
      ++counts_.handed_to_bullet_;
      run_bullet(body0, body1, info, out);
      return;
    }
    ++counts_.warm_answered_;
    if (answer.kind == GjkAnswer::Kind::contact) {
      out->addContactPoint(answer.normal_W, answer.point_on_B_W, answer.distance_m);
      if (flat_patch_) add_flat_patch(body0, body1, answer.normal_W, manifold_->getContactBreakingThreshold(), out);
    }
    out->refreshContactPoints();
  }

  // The corners of a box face's flat patch on a cylinder or cone (sim/flat_patch.hpp), beside GJK's point.
  void add_flat_patch(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                      const btVector3& normal_on_B_W, double breaking_threshold, btManifoldResult* out) {
    const bool box_is_A = body0->getCollisionShape()->getShapeType() == BOX_SHAPE_PROXYTYPE;
    const btCollisionObjectWrapper* box = box_is_A ? body0 : body1;
    const btCollisionObjectWrapper* round = box_is_A ? body1 : body0;
    const btVector3 n_W = box_is_A ? normal_on_B_W : -normal_on_B_W;  // from the round shape toward the box
    const double max_distance = breaking_threshold + out->m_closestPointDistanceThreshold;
    const std::vector<PatchPoint> patch =
        flat_patch(*static_cast<const btBoxShape*>(box->getCollisionShape()), box->getWorldTransform(),
                   *static_cast<const btConvexShape*>(round->getCollisionShape()), round->getWorldTransform(), n_W,
                   kFlatPatchTolerance_m, max_distance);
    for (const PatchPoint& p : patch) {
      if (box_is_A)
        out->addContactPoint(normal_on_B_W, p.on_round_W, p.distance_m);
      else
        out->addContactPoint(normal_on_B_W, p.on_round_W - normal_on_B_W * p.distance_m, p.distance_m);
    }
  }

  btCollisionAlgorithm* bullet_;
  SeparatedPairSkipping& counts_;
  bool started_ = false;
  btPersistentManifold* manifold_ = nullptr;  // Bullet's algorithm's own, from its first call on
  bool warm_started_ = false;                  // its GJK pairs are answered by warm_started_gjk
  bool flat_patch_ = false;                    // a box against a cylinder or cone: add_flat_patch
  GjkWarmStart warm_;
  double reach0_ = 0.0, reach1_ = 0.0;               // farthest point of each shape from its origin [m]
  bool apart_ = false;                               // gap_ was measured at X0_, X1_
  double gap_ = 0.0;
  btTransform X0_, X1_;
  int near_steps_ = 0;
};

btCollisionAlgorithm* SeparatedPairSkipping::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                      const btCollisionObjectWrapper* body0,
                                                                      const btCollisionObjectWrapper* body1) {
  btCollisionAlgorithm* bullet = convex_convex_->CreateCollisionAlgorithm(ci, body0, body1);
  // Larger than the pool's elements; Bullet frees memory outside its pool with btAlignedFree.
  void* memory = btAlignedAlloc(sizeof(SkippingConvexAlgorithm), 16);
  return new (memory) SkippingConvexAlgorithm(ci, bullet, *this);
}

void skip_separated_convex_pairs(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                 SeparatedPairSkipping& skipping) {
  btCollisionAlgorithmCreateFunc* convex_convex =
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE);
  for (int a = 0; a < MAX_BROADPHASE_COLLISION_TYPES; ++a)
    for (int b = 0; b < MAX_BROADPHASE_COLLISION_TYPES; ++b)
      if (config.getCollisionAlgorithmCreateFunc(a, b) == convex_convex)
        dispatcher.registerCollisionCreateFunc(a, b, &skipping);
}

}  // namespace graspsim::world_detail
