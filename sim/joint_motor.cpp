#include "sim/joint_motor.hpp"

namespace graspsim {

void JointMotor::finalizeMultiDof() {
  allocateJacobiansMultiDof();
  jacobianA(0)[6 + m_bodyA->getLink(m_linkA).m_dofOffset] = 1;
  m_numDofsFinalized = m_jacSizeBoth;
}

void JointMotor::createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                                      const btContactSolverInfo& info) {
  if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
  if (m_maxAppliedImpulse == 0.0) return;
  const btVector3 zero(0, 0, 0);
  btMultiBodySolverConstraint& row = rows.expandNonInitializing();
  row.m_solverBodyIdA = data.m_fixedBodyId;
  row.m_solverBodyIdB = data.m_fixedBodyId;
  const double q = m_bodyA->getJointPosMultiDof(m_linkA)[0];
  const double qd = m_bodyA->getJointVelMultiDof(m_linkA)[0];
  const double position_term = 1.0 * (q_ - q) / info.m_timeStep;  // erp 1, as btMultiBodyJointMotor
  const double rhs = kp_ * position_term + qd + kd_ * (v_ - qd);
  fillMultiBodyConstraint(row, data, jacobianA(0), jacobianB(0), zero, zero, zero, zero, 0.0, info,
                          -m_maxAppliedImpulse, m_maxAppliedImpulse, false, 1, false, rhs);
  row.m_orgConstraint = this;
  row.m_orgDofIndex = 0;
}

}  // namespace graspsim
