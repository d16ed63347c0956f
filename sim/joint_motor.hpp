#pragma once
// Private to sim/*.cpp (includes Bullet): a velocity/position joint motor row on one multibody joint. Never
// include from a public sim header.
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace graspsim {

// btMultiBodyJointMotor's row with the same multibody also as body B: every row then pays a second
// calcAccelerationDeltas (O(links)) and, each iteration, a second dot product and update over all DOFs, for a B
// Jacobian that is zero. This motor has no body B (the solver's fixed body instead): the same row, the same
// arithmetic on body A, and only exact zeros left out.
class JointMotor : public btMultiBodyConstraint {
 public:
  JointMotor(btMultiBody* body, int link, double max_impulse)
      : btMultiBodyConstraint(body, nullptr, link, -1, 1, true, MULTIBODY_CONSTRAINT_1DOF_JOINT_MOTOR) {
    m_maxAppliedImpulse = max_impulse;
    finalizeMultiDof();
  }
  void finalizeMultiDof() override;
  int getIslandIdA() const override {
    const btCollisionObject* col = m_bodyA->getLink(m_linkA).m_collider;
    return col ? col->getIslandTag() : -1;
  }
  int getIslandIdB() const override { return getIslandIdA(); }
  void setPositionTarget(double q, double kp) { q_ = q; kp_ = kp; }
  void setVelocityTarget(double v, double kd) { v_ = v; kd_ = kd; }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

 private:
  double q_ = 0.0, v_ = 0.0, kp_ = 0.0, kd_ = 1.0;
};

}  // namespace graspsim
