#pragma once
// Private to sim/ (includes Bullet): convex-convex collision that leaves out Bullet's GJK while a pair of shapes
// is provably too far apart for Bullet to report a contact.
//
// Why: a scanned object is a compound of convex pieces, and Bullet runs GJK on every piece whose bounding box
// overlaps a link's, each step. On the YCB soup can 70 such pairs ran per step, 6 of them touching, and collision
// detection took 45% of an arm trial's time (perf).
//
// Contract: the contacts are exactly Bullet's. A pair is left out only while its manifold holds no point and the
// distance measured at an earlier step, less an upper bound on how far either shape has moved since (its origin's
// displacement plus its reach times the Frobenius norm of its rotation's change), exceeds the farthest distance
// at which Bullet keeps a point (btManifoldResult drops points beyond the manifold's contact breaking threshold;
// the closest-point threshold is added too) by kSeparationSafety_m. Bullet's algorithm is stateless between
// calls but for its manifold, so its output for a left-out step would have been no point and no change: a world
// steps bit for bit as it does without this. The first call always runs Bullet's algorithm, so every manifold is
// created when it would be (the order of manifolds orders the solver's rows). With `warm_started_gjk`, the pairs
// that are tested go through sim/warm_gjk.hpp where Bullet would run GJK (unless both shapes are polytopes), and
// the contacts agree with Bullet's to its tolerance instead. With `flat_patches`, a box against a cylinder or cone
// also gets the corners of its contact patch (sim/flat_patch.hpp), so its contacts are Bullet's and more.
#include <BulletCollision/CollisionDispatch/btCollisionConfiguration.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>

namespace graspsim::world_detail {

// Besides the bound: GJK's distance on shapes of very different sizes is not exact to the last digit.
constexpr double kSeparationSafety_m = 1e-3;

// Creates Bullet's convex-convex algorithm (through `convex_convex`) wrapped in the skipping one, and counts calls.
class SeparatedPairSkipping : public btCollisionAlgorithmCreateFunc {
 public:
  explicit SeparatedPairSkipping(btCollisionAlgorithmCreateFunc* convex_convex) : convex_convex_(convex_convex) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
  // Pair tests asked for, and those answered without Bullet's algorithm.
  long calls() const { return calls_; }
  long skipped() const { return skipped_; }
  // Pairs Bullet would answer by GJK go through sim/warm_gjk.hpp instead (contacts then agree with Bullet's to its
  // tolerance, not bit for bit). Set before the first pair is created; off by default.
  void set_warm_started_gjk(bool on) { warm_started_gjk_ = on; }
  // A box face lying flat on a cylinder's or cone's side or end gets the corners of its contact patch besides
  // GJK's one point (sim/flat_patch.hpp). Set before the first pair is created; off by default.
  void set_flat_patches(bool on) { flat_patches_ = on; }
  // Pair tests answered by the warm-started GJK, those it handed to Bullet, and its support queries.
  long warm_answered() const { return warm_answered_; }
  long handed_to_bullet() const { return handed_to_bullet_; }
  long gjk_iterations() const { return gjk_iterations_; }

 private:
  friend class SkippingConvexAlgorithm;
  btCollisionAlgorithmCreateFunc* convex_convex_;
  bool warm_started_gjk_ = false, flat_patches_ = false;
  long calls_ = 0, skipped_ = 0, warm_answered_ = 0, handed_to_bullet_ = 0, gjk_iterations_ = 0;
};

// Registers `skipping` in the dispatcher for every pair of shape types to which `config` gives its convex-convex
// algorithm (config's function for two convex hulls). `skipping` must outlive the dispatcher's collision pairs.
void skip_separated_convex_pairs(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config,
                                 SeparatedPairSkipping& skipping);

}  // namespace graspsim::world_detail
