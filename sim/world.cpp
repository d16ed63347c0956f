#include "sim/world.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "sim/world_impl.hpp"

namespace graspsim {

using bullet::bt;
using bullet::btq;
using bullet::eig;
using namespace world_detail;

World::World(std::shared_ptr<const WorldModel> model, const WorldStart& start)
    : model_(std::move(model)), impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  const WorldModel& m = *model_;
  const RobotModel& robot = *m.robot;
  s.m = model_.get();
  s.layout = body_layout(m, start);
  const BodyLayout& layout = s.layout;
  s.skipping.set_warm_started_gjk(m.physics.warm_started_gjk);
  s.skipping.set_flat_patches(m.physics.flat_contact_patches);
  skip_separated_convex_pairs(s.dispatcher, s.config, s.skipping);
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
    box.half_extents = m.table.table_half_extents;
    btCollisionShape* shape = s.make_shape(box);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.translation() = Eigen::Vector3d(m.table.table_center_xy_W.x(), m.table.table_center_xy_W.y(),
                                         m.table.table_top_z - m.table.table_half_extents.z());
    info.m_startWorldTransform = bt(X_WT);
    info.m_friction = m.table_friction;
    info.m_rollingFriction = m.table_rolling_friction_m;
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
  if (!impl_->object_force_W.isZero() || !impl_->object_torque_W.isZero()) {
    btRigidBody& o = *impl_->object;
    o.activate(true);
    // Forces are cleared after every step (stepSimulation's clearForces): applied again each step.
    o.applyCentralForce(bt(impl_->object_force_W));
    o.setAngularVelocity(o.getAngularVelocity() + o.getInvInertiaTensorWorld() * bt(impl_->object_torque_W) * dt);
  }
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
Eigen::Vector3d World::object_angular_velocity() const { return eig(impl_->object->getAngularVelocity()); }
Eigen::Vector3d World::object_com() const { return eig(impl_->object->getWorldTransform().getOrigin()); }

void World::set_object_load(const Eigen::Vector3d& force_W, const Eigen::Vector3d& torque_W) {
  if (!force_W.allFinite() || !torque_W.allFinite()) throw std::invalid_argument("World: object load is not finite");
  impl_->object_force_W = force_W;
  impl_->object_torque_W = torque_W;
}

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

const PhysicsHealth& World::health() const { return impl_->health; }
const BodyLayout& World::layout() const { return impl_->layout; }

}  // namespace graspsim
