#pragma once
// Private to sim/world*.cpp (includes Bullet): the Bullet state behind World. Never include from a public sim
// header.
#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "sim/bullet_convert.hpp"
#include "sim/hull_shape.hpp"
#include "sim/joint_motor.hpp"
#include "sim/separated_pairs.hpp"
#include "sim/world.hpp"

namespace graspsim::world_detail {

// Collision groups and the user index tags of the object and the table (robot colliders carry their link).
constexpr int kRobotGroup = 1 << 6;
constexpr int kObjectGroup = 1 << 7;
constexpr int kTableGroup = 1 << 8;
constexpr int kObjectTag = -2;
constexpr int kTableTag = -3;
constexpr double kTouchDistance = 5e-4;   // m: a manifold point this close counts as touching
// Manifold points farther apart than this get no solver rows (Bullet's default: every point up to the contact
// breaking threshold, about 2 mm, each costing a normal and two friction rows). A separated point's row only
// acts when the bodies close the gap within one step (>= 0.3 m/s here), faster than anything a trial commands.
constexpr double kContactProcessingThreshold = 3e-4;

// Bullet pre-allocates pools of 4,096 manifolds and collision algorithms per world (several MB, ~17 ms of page
// faults for a fresh world); a grasp world has a few dozen pairs, and Bullet falls back to the heap past a pool.
inline btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}


}  // namespace graspsim::world_detail

namespace graspsim {

struct World::Impl {
  const WorldModel* m = nullptr;
  BodyLayout layout;  // this start's link frames in their bodies, body masses and shapes
  btDefaultCollisionConfiguration config{world_detail::small_pools()};
  world_detail::SeparatedPairSkipping skipping{
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE)};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btMultiBody> mb;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // per body
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<JointMotor*> motor_of_joint;  // per RobotModel joint, null if none
  std::vector<std::vector<int>> followers;             // per RobotModel joint: mimic followers
  std::optional<Eigen::Isometry3d> base_target;  // floating base: COM frame pose it is driven to
  Eigen::Vector3d object_force_W = Eigen::Vector3d::Zero(), object_torque_W = Eigen::Vector3d::Zero();
  struct Limit {
    std::unique_ptr<btMultiBodyJointLimitConstraint> c;
    int link = 0;
    double lower = 0.0, upper = 0.0;
    bool active = false;
  };
  std::vector<Limit> limits;
  std::unique_ptr<btRigidBody> object;
  std::unique_ptr<btRigidBody> table;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  long steps = 0;
  PhysicsHealth health;

  int bt_link(int body) const { return body - 1; }  // body 0 is the base (-1)

  btCollisionShape* make_shape(const SimShape& s) {
    std::unique_ptr<btCollisionShape> shape;
    switch (s.kind) {
      case SimShape::Kind::box: shape = std::make_unique<btBoxShape>(bullet::bt(s.half_extents)); break;
      case SimShape::Kind::sphere: shape = std::make_unique<btSphereShape>(s.radius); break;
      case SimShape::Kind::cylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.height / 2));
        break;
      case SimShape::Kind::cone: shape = std::make_unique<btConeShapeZ>(s.radius, s.height); break;
      case SimShape::Kind::capsule: shape = std::make_unique<btCapsuleShapeZ>(s.radius, s.height); break;
      case SimShape::Kind::convex: {
        auto hull = std::make_unique<world_detail::HullShape>(s.points);
        hull->setMargin(0.001);
        shape = std::move(hull);
        break;
      }
    }
    if (s.kind == SimShape::Kind::box || s.kind == SimShape::Kind::cylinder || s.kind == SimShape::Kind::cone)
      shape->setMargin(std::min<double>(0.001, shape->getMargin()));
    btCollisionShape* raw = shape.get();
    shapes.push_back(std::move(shape));
    return raw;
  }

  // A compound of the shapes (frames in F), expressed in frame C (X_FC given); a lone shape already posed at C
  // stays itself (Bullet's compound algorithms cost a good share of a step's collision detection).
  btCollisionShape* make_compound(const std::vector<SimShape>& list, const Eigen::Isometry3d& X_FC) {
    if (list.size() == 1 && (X_FC.inverse() * list[0].X_FS).isApprox(Eigen::Isometry3d::Identity(), 1e-12))
      return make_shape(list[0]);
    auto compound = std::make_unique<btCompoundShape>(true, static_cast<int>(list.size()));
    const Eigen::Isometry3d X_CF = X_FC.inverse();
    for (const SimShape& s : list) {
      btCollisionShape* child = make_shape(s);
      compound->addChildShape(bullet::bt(Eigen::Isometry3d(X_CF * s.X_FS * Eigen::Isometry3d::Identity())), child);
    }
    btCollisionShape* raw = compound.get();
    shapes.push_back(std::move(compound));
    return raw;
  }

  // A joint limit constraint is in the solver while its joint is within kLimitMargin of a limit (or past it).
  void update_limits() {
    constexpr double kLimitMargin = 0.03;  // rad or m: > 10 steps at the fastest joint speeds used
    for (Limit& l : limits) {
      const double q = mb->getJointPos(l.link);
      const bool near = q < l.lower + kLimitMargin || q > l.upper - kLimitMargin;
      if (near == l.active) continue;
      if (near) world->addMultiBodyConstraint(l.c.get());
      else world->removeMultiBodyConstraint(l.c.get());
      l.active = near;
    }
  }

  void update_link_transforms() {
    mb->forwardKinematics(scratch_q, scratch_v);
    mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  }

  void record_penetration() {
    const int n = dispatcher.getNumManifolds();
    double deepest = 0.0;
    for (int i = 0; i < n; ++i) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(i);
      for (int k = 0; k < pm->getNumContacts(); ++k) deepest = std::max(deepest, -pm->getContactPoint(k).getDistance());
    }
    health.penetration_m = deepest;
    health.max_penetration_m = std::max(health.max_penetration_m, deepest);
    if (deepest > m->physics.deep_penetration_m) ++health.deep_penetration_steps;
    const btVector3 p = object->getWorldTransform().getOrigin();
    bool finite = std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
    const btVector3 b = mb->getBaseWorldTransform().getOrigin();
    finite = finite && std::isfinite(b.x()) && std::isfinite(b.y()) && std::isfinite(b.z());
    for (int l = 0; l < mb->getNumLinks() && finite; ++l) finite = std::isfinite(mb->getJointPos(l));
    if (!finite) ++health.nan_steps;
  }
};

}  // namespace graspsim
