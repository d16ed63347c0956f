#include "sim/world.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

#include "sim/bullet_convert.hpp"
#include "sim/joint_motor.hpp"
#include "sim/shapes.hpp"

namespace graspsim {
namespace {

using bullet::bt;
using bullet::btq;
using bullet::eig;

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
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

}  // namespace

struct World::Impl {
  const WorldModel* m = nullptr;
  BodyLayout layout;  // this start's link frames in their bodies, body masses and shapes
  btDefaultCollisionConfiguration config{small_pools()};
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
      case SimShape::Kind::box: shape = std::make_unique<btBoxShape>(bt(s.half_extents)); break;
      case SimShape::Kind::sphere: shape = std::make_unique<btSphereShape>(s.radius); break;
      case SimShape::Kind::cylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(s.radius, s.radius, s.height / 2));
        break;
      case SimShape::Kind::cone: shape = std::make_unique<btConeShapeZ>(s.radius, s.height); break;
      case SimShape::Kind::capsule: shape = std::make_unique<btCapsuleShapeZ>(s.radius, s.height); break;
      case SimShape::Kind::convex: {
        auto hull = std::make_unique<btConvexHullShape>();
        for (const Eigen::Vector3d& p : s.points) hull->addPoint(bt(p), false);
        hull->recalcLocalAabb();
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
      compound->addChildShape(bt(Eigen::Isometry3d(X_CF * s.X_FS * Eigen::Isometry3d::Identity())), child);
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

World::World(std::shared_ptr<const WorldModel> model, const WorldStart& start)
    : model_(std::move(model)), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const WorldModel& m = *model_;
  const RobotModel& robot = *m.robot;
  s.m = model_.get();
  s.layout = body_layout(m, start);
  const BodyLayout& layout = s.layout;
  s.world = std::make_unique<btMultiBodyDynamicsWorld>(&s.dispatcher, &s.broadphase, &s.solver, &s.config);
  s.world->setGravity(btVector3(0, 0, -m.physics.gravity_mps2));
  s.world->getSolverInfo().m_numIterations = m.physics.solver_iterations;

  // --- robot ---
  const int n_links = static_cast<int>(m.bodies.size()) - 1;
  const SimBodyPhysics& root = layout.bodies.front();
  const bool fixed = m.base_mode == BaseMode::fixed;
  const Eigen::Isometry3d X_WB0 = fixed ? m.X_WR : start.X_WB0;
  s.mb = std::make_unique<btMultiBody>(n_links, fixed ? 0.0 : root.mass,
                                       fixed ? btVector3(0, 0, 0) : bt(root.principal_inertia), fixed, false);
  s.mb->setBaseWorldTransform(bt(Eigen::Isometry3d(X_WB0 * root.X_LC)));
  for (int b = 1; b <= n_links; ++b) {
    const SimBody& body = m.bodies[b];
    const SimBodyPhysics& physics = layout.bodies[b];
    const SimBodyPhysics& parent = layout.bodies[body.parent_body];
    const Joint& joint = robot.joints[body.joint];
    // Parent COM frame Cp, joint frame J (= child link frame at q = 0), child COM frame C.
    const Eigen::Isometry3d X_CpJ = parent.X_LC.inverse() * layout.X_BL[joint.parent_link] * joint.X_PJ;
    const Eigen::Isometry3d X_CL = physics.X_LC.inverse();
    const Eigen::Matrix3d R_CCp = X_CL.linear() * X_CpJ.linear().transpose();
    const btQuaternion rot_parent_to_this = btq(R_CCp);
    const btVector3 parent_com_to_pivot = bt(Eigen::Vector3d(X_CpJ.translation()));
    const btVector3 pivot_to_com = bt(Eigen::Vector3d(X_CL.linear() * physics.X_LC.translation()));
    const btVector3 axis = bt(Eigen::Vector3d(X_CL.linear() * joint.axis));
    switch (joint.type) {
      case JointType::revolute:
      case JointType::continuous:
        s.mb->setupRevolute(s.bt_link(b), physics.mass, bt(physics.principal_inertia), s.bt_link(body.parent_body),
                            rot_parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case JointType::prismatic:
        s.mb->setupPrismatic(s.bt_link(b), physics.mass, bt(physics.principal_inertia), s.bt_link(body.parent_body),
                             rot_parent_to_this, axis, parent_com_to_pivot, pivot_to_com, true);
        break;
      case JointType::fixed:
        s.mb->setupFixed(s.bt_link(b), physics.mass, bt(physics.principal_inertia), s.bt_link(body.parent_body),
                         rot_parent_to_this, parent_com_to_pivot, pivot_to_com);
        break;
    }
  }
  s.mb->finalizeMultiDof();
  s.mb->setCanSleep(false);
  s.mb->setLinearDamping(m.physics.link_damping);
  s.mb->setAngularDamping(m.physics.link_damping);
  s.mb->setHasSelfCollision(m.physics.self_collision);
  s.world->addMultiBody(s.mb.get());

  const int robot_mask = kObjectGroup | kTableGroup | (m.physics.self_collision ? kRobotGroup : 0);
  s.colliders.resize(m.bodies.size());
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    const SimBody& body = m.bodies[b];
    auto collider = std::make_unique<btMultiBodyLinkCollider>(s.mb.get(), s.bt_link(static_cast<int>(b)));
    int group = kRobotGroup, mask = robot_mask;
    if (b == 0 && fixed) mask = kObjectGroup;  // a fixed base standing in the table is harmless
    const SimBodyPhysics& physics = layout.bodies[b];
    if (physics.shapes.empty()) {
      // A link without a collider is left out of the solver: give it a tiny one that collides with nothing.
      SimShape tiny;
      tiny.kind = SimShape::Kind::sphere;
      tiny.radius = 1e-3;
      collider->setCollisionShape(s.make_compound({tiny}, Eigen::Isometry3d::Identity()));
      group = 0;
      mask = 0;
    } else {
      collider->setCollisionShape(s.make_compound(physics.shapes, physics.X_LC));
    }
    collider->setUserIndex(body.link);
    collider->setFriction(body.hand ? m.finger_friction : 1.0);
    if (m.spinning_friction > 0.0) collider->setSpinningFriction(1.0);
    if (m.rolling_friction > 0.0) collider->setRollingFriction(1.0);
    if (m.physics.friction_anchors)
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    collider->setActivationState(DISABLE_DEACTIVATION);
    collider->setContactProcessingThreshold(kContactProcessingThreshold);
    s.world->addCollisionObject(collider.get(), group, mask);
    if (b == 0)
      s.mb->setBaseCollider(collider.get());
    else
      s.mb->getLink(s.bt_link(static_cast<int>(b))).m_collider = collider.get();
    s.colliders[b] = std::move(collider);
  }

  // Motors, limits, gears.
  const double dt = m.physics.time_step_s;
  s.motor_of_joint.assign(robot.joints.size(), nullptr);
  s.followers.assign(robot.joints.size(), {});
  for (std::size_t b = 1; b < m.bodies.size(); ++b) {
    const int j = m.bodies[b].joint;
    const Joint& joint = robot.joints[j];
    if (joint.type == JointType::fixed) continue;
    const int link = s.bt_link(static_cast<int>(b));
    if (joint.type != JointType::continuous && joint.lower < joint.upper) {
      // Added to the world only near a limit (update_limits): two solver rows per joint saved elsewhere.
      Impl::Limit limit;
      limit.c = std::make_unique<btMultiBodyJointLimitConstraint>(s.mb.get(), link, joint.lower, joint.upper);
      limit.link = link;
      limit.lower = joint.lower;
      limit.upper = joint.upper;
      s.limits.push_back(std::move(limit));
    }
    if (joint.mimic && m.body_of_link[robot.joints[joint.mimic->joint].child_link] >= 0) {
      const int leader_body = m.body_of_link[robot.joints[joint.mimic->joint].child_link];
      auto gear = std::make_unique<btMultiBodyGearConstraint>(s.mb.get(), link, s.mb.get(), s.bt_link(leader_body),
                                                              btVector3(0, 0, 0), btVector3(0, 0, 0),
                                                              btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(-joint.mimic->multiplier);
      gear->setRelativePositionTarget(joint.mimic->offset);
      gear->setErp(0.2);
      gear->setMaxAppliedImpulse(1e3);
      s.world->addMultiBodyConstraint(gear.get());
      s.followers[joint.mimic->joint].push_back(j);
      s.constraints.push_back(std::move(gear));
      continue;
    }
    auto motor = std::make_unique<JointMotor>(s.mb.get(), link, m.joint_effort[j] * dt);
    motor->setPositionTarget(0.0, 0.05);
    motor->setVelocityTarget(0.0, 1.0);
    s.world->addMultiBodyConstraint(motor.get());
    s.motor_of_joint[j] = motor.get();
    s.constraints.push_back(std::move(motor));
  }
  if (!fixed) s.base_target = X_WB0 * root.X_LC;
  s.update_link_transforms();

  // --- object ---
  {
    btCollisionShape* shape = s.make_compound(m.object_shapes, Eigen::Isometry3d::Identity());
    btRigidBody::btRigidBodyConstructionInfo info(m.object_mass, nullptr, shape, bt(m.object_inertia));
    info.m_startWorldTransform = bt(Eigen::Isometry3d(m.X_WO0 * m.X_OC));
    info.m_friction = m.object_friction;
    info.m_spinningFriction = m.spinning_friction;
    info.m_rollingFriction = m.rolling_friction;
    s.object = std::make_unique<btRigidBody>(info);
    s.object->setUserIndex(kObjectTag);
    s.object->setActivationState(DISABLE_DEACTIVATION);
    s.object->setContactProcessingThreshold(kContactProcessingThreshold);
    if (m.physics.friction_anchors)
      s.object->setCollisionFlags(s.object->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    s.world->addRigidBody(s.object.get(), kObjectGroup, kRobotGroup | kTableGroup);
  }
  // --- table ---
  {
    SimShape box;
    box.kind = SimShape::Kind::box;
    box.half_extents = m.table.half_extents;
    btCollisionShape* shape = s.make_shape(box);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.translation() = m.table.top_center_W - Eigen::Vector3d(0, 0, m.table.half_extents.z());
    info.m_startWorldTransform = bt(X_WT);
    info.m_friction = m.table.friction;
    s.table = std::make_unique<btRigidBody>(info);
    s.table->setUserIndex(kTableTag);
    s.world->addRigidBody(s.table.get(), kTableGroup, kRobotGroup | kObjectGroup);
  }
}

World::~World() {
  Impl& s = *impl_;
  for (auto& c : s.constraints) s.world->removeMultiBodyConstraint(c.get());
  for (auto& l : s.limits)
    if (l.active) s.world->removeMultiBodyConstraint(l.c.get());
  for (auto& c : s.colliders) s.world->removeCollisionObject(c.get());
  s.world->removeMultiBody(s.mb.get());
  s.world->removeRigidBody(s.object.get());
  s.world->removeRigidBody(s.table.get());
}

double World::time() const { return static_cast<double>(impl_->steps) * model_->physics.time_step_s; }
long World::steps() const { return impl_->steps; }

void World::step() {
  const double dt = model_->physics.time_step_s;
  if (impl_->base_target) {
    // The floating base's velocity, set before the step, removes base_tracking_gain of its pose error within it;
    // contacts still act on the base during the step.
    const double gain = model_->physics.base_tracking_gain;
    const Eigen::Isometry3d X_now = eig(impl_->mb->getBaseWorldTransform());
    const Eigen::AngleAxisd turn(Eigen::Matrix3d(impl_->base_target->linear() * X_now.linear().transpose()));
    impl_->mb->setBaseVel(bt(Eigen::Vector3d(gain * (impl_->base_target->translation() - X_now.translation()) / dt)));
    impl_->mb->setBaseOmega(bt(Eigen::Vector3d(gain * turn.angle() / dt * turn.axis())));
  }
  impl_->update_limits();
  impl_->world->stepSimulation(dt, 0, dt);
  ++impl_->steps;
  impl_->record_penetration();
}

bool World::simulated(int joint) const {
  const RobotModel& r = *model_->robot;
  if (joint < 0 || joint >= static_cast<int>(r.joints.size())) return false;
  const int b = model_->body_of_link[r.joints[joint].child_link];
  return b > 0 && model_->bodies[b].joint == joint && r.joints[joint].type != JointType::fixed;
}

namespace {
int checked_body(const WorldModel& m, int joint) {
  const RobotModel& r = *m.robot;
  if (joint < 0 || joint >= static_cast<int>(r.joints.size()))
    throw std::out_of_range("World: joint index " + std::to_string(joint));
  const int b = m.body_of_link[r.joints[joint].child_link];
  if (b <= 0 || m.bodies[b].joint != joint)
    throw std::out_of_range("World: joint '" + r.joints[joint].name + "' is not simulated");
  return b;
}
}  // namespace

double World::joint_position(int joint) const {
  const int b = checked_body(*model_, joint);
  if (model_->robot->joints[joint].type == JointType::fixed) return 0.0;
  return impl_->mb->getJointPos(impl_->bt_link(b));
}

double World::joint_velocity(int joint) const {
  const int b = checked_body(*model_, joint);
  if (model_->robot->joints[joint].type == JointType::fixed) return 0.0;
  return impl_->mb->getJointVel(impl_->bt_link(b));
}

void World::reset_joint(int joint, double position) {
  const RobotModel& r = *model_->robot;
  const int b = checked_body(*model_, joint);
  impl_->mb->setJointPos(impl_->bt_link(b), position);
  impl_->mb->setJointVel(impl_->bt_link(b), 0.0);
  if (auto* motor = impl_->motor_of_joint[joint]) motor->setPositionTarget(position, 0.05);
  for (int f : impl_->followers[joint]) {
    const Mimic& mm = *r.joints[f].mimic;
    const int fb = checked_body(*model_, f);
    impl_->mb->setJointPos(impl_->bt_link(fb), mm.multiplier * position + mm.offset);
    impl_->mb->setJointVel(impl_->bt_link(fb), 0.0);
  }
  impl_->update_link_transforms();
}

void World::set_position_target(int joint, double position, double velocity, double kp, double max_effort) {
  checked_body(*model_, joint);
  JointMotor* motor = impl_->motor_of_joint[joint];
  if (!motor) throw std::invalid_argument("World: joint '" + model_->robot->joints[joint].name + "' has no motor");
  motor->setPositionTarget(position, kp);
  motor->setVelocityTarget(velocity, 1.0);
  const double effort = max_effort < 0.0 ? model_->joint_effort[joint] : max_effort;
  motor->setMaxAppliedImpulse(effort * model_->physics.time_step_s);
}

void World::set_velocity_target(int joint, double velocity, double max_effort) {
  checked_body(*model_, joint);
  JointMotor* motor = impl_->motor_of_joint[joint];
  if (!motor) throw std::invalid_argument("World: joint '" + model_->robot->joints[joint].name + "' has no motor");
  motor->setPositionTarget(0.0, 0.0);
  motor->setVelocityTarget(velocity, 1.0);
  const double effort = max_effort < 0.0 ? model_->joint_effort[joint] : max_effort;
  motor->setMaxAppliedImpulse(effort * model_->physics.time_step_s);
}

Eigen::Isometry3d World::link_pose(int link) const {
  const int b = link >= 0 && link < static_cast<int>(model_->body_of_link.size()) ? model_->body_of_link[link] : -1;
  if (b < 0) throw std::out_of_range("World: link " + std::to_string(link) + " is not simulated");
  const Eigen::Isometry3d X_WC = eig(impl_->colliders[b]->getWorldTransform());
  return X_WC * impl_->layout.bodies[b].X_LC.inverse() * impl_->layout.X_BL[link];
}

Eigen::Isometry3d World::base_pose() const {
  return eig(impl_->mb->getBaseWorldTransform()) * impl_->layout.bodies.front().X_LC.inverse();  // the root link's frame
}

Eigen::Isometry3d World::object_pose() const {
  return eig(impl_->object->getWorldTransform()) * model_->X_OC.inverse();
}

Eigen::Vector3d World::object_velocity() const { return eig(impl_->object->getLinearVelocity()); }

void World::set_base_target(const Eigen::Isometry3d& X_WB) {
  if (!impl_->base_target) throw std::logic_error("World: set_base_target needs a floating base");
  impl_->base_target = X_WB * impl_->layout.bodies.front().X_LC;
}

void World::set_robot_object_collision(bool enabled) {
  Impl& s = *impl_;
  s.world->removeRigidBody(s.object.get());
  s.world->addRigidBody(s.object.get(), kObjectGroup, kTableGroup | (enabled ? kRobotGroup : 0));
}

void World::set_gravity(const Eigen::Vector3d& g_W) {
  impl_->world->setGravity(bt(g_W));
  impl_->object->setGravity(bt(g_W));
}

ObjectContacts World::object_contacts() const {
  ObjectContacts out;
  const Impl& s = *impl_;
  std::set<int> links;
  const double dt = model_->physics.time_step_s;
  const int n = s.dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = pm->getBody0();
    const btCollisionObject* b = pm->getBody1();
    const btCollisionObject* other = nullptr;
    if (a == s.object.get()) other = b;
    else if (b == s.object.get()) other = a;
    if (!other) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > kTouchDistance) continue;
      out.max_penetration_m = std::max(out.max_penetration_m, -static_cast<double>(pt.getDistance()));
      if (other->getUserIndex() == kTableTag) {
        out.table_touching = true;
        continue;
      }
      const int link = other->getUserIndex();
      if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
      const int body = model_->body_of_link[link];
      if (body < 0 || !model_->bodies[body].hand) continue;
      ++out.hand_points;
      links.insert(link);
      const btVector3 f = (pt.m_normalWorldOnB * pt.m_appliedImpulse + pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                           pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2) / dt;
      out.hand_force_n += f.length();
    }
  }
  out.hand_links_touching = static_cast<int>(links.size());
  return out;
}

std::vector<int> World::object_contact_bodies() const {
  const Impl& s = *impl_;
  std::vector<int> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* other = pm->getBody0() == s.object.get()   ? pm->getBody1()
                                     : pm->getBody1() == s.object.get() ? pm->getBody0()
                                                                        : nullptr;
    if (!other) continue;
    const int link = other->getUserIndex();
    if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
    bool touching = false;
    for (int k = 0; k < pm->getNumContacts(); ++k) touching = touching || pm->getContactPoint(k).getDistance() <= kTouchDistance;
    if (touching) out.push_back(model_->body_of_link[link]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<World::ContactPoint> World::object_contact_points() const {
  const Impl& s = *impl_;
  std::vector<ContactPoint> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    const bool object_is_a = pm->getBody0() == s.object.get();
    if (!object_is_a && pm->getBody1() != s.object.get()) continue;
    const btCollisionObject* other = object_is_a ? pm->getBody1() : pm->getBody0();
    const int link = other->getUserIndex();
    if (link < 0 || link >= static_cast<int>(model_->body_of_link.size())) continue;
    const int body = model_->body_of_link[link];
    if (body < 0 || !model_->bodies[body].hand) continue;
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > kTouchDistance) continue;
      ContactPoint c;
      c.body = body;
      // Bullet's normal is on body B and points toward A.
      c.point_W = eig(object_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
      c.normal_W = object_is_a ? eig(pt.m_normalWorldOnB) : Eigen::Vector3d(-eig(pt.m_normalWorldOnB));
      c.distance_m = pt.getDistance();
      c.normal_force_n = pt.m_appliedImpulse / model_->physics.time_step_s;
      out.push_back(c);
    }
  }
  return out;
}

std::vector<World::ContactPair> World::contact_pairs() const {
  const Impl& s = *impl_;
  auto name = [&](const btCollisionObject* o) -> std::string {
    const int tag = o->getUserIndex();
    if (tag == kObjectTag) return "object";
    if (tag == kTableTag) return "table";
    if (tag >= 0 && tag < static_cast<int>(model_->robot->links.size())) return model_->robot->links[tag].name;
    return "?";
  };
  std::vector<ContactPair> out;
  for (int i = 0; i < s.dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* pm = s.dispatcher.getManifoldByIndexInternal(i);
    ContactPair p{name(pm->getBody0()), name(pm->getBody1()), -1e9, 0};
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const double d = pm->getContactPoint(k).getDistance();
      if (d > kTouchDistance) continue;
      ++p.points;
      p.penetration_m = std::max(p.penetration_m, -d);
    }
    if (p.points > 0) out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const ContactPair& x, const ContactPair& y) {
    return x.penetration_m != y.penetration_m ? x.penetration_m > y.penetration_m : x.a + x.b < y.a + y.b;
  });
  return out;
}

const PhysicsHealth& World::health() const { return impl_->health; }
const BodyLayout& World::layout() const { return impl_->layout; }

}  // namespace graspsim
