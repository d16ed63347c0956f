#pragma once
// Private to sim/*.cpp: Eigen <-> Bullet conversions (double precision Bullet: no rounding either way). Never
// include from a public sim header.
#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <Eigen/Geometry>

namespace graspsim::bullet {

inline btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline btMatrix3x3 bt(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
inline Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
inline btQuaternion btq(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
inline btTransform bt(const Eigen::Isometry3d& X) { return btTransform(bt(Eigen::Matrix3d(X.linear())), bt(Eigen::Vector3d(X.translation()))); }
inline Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = eig(t.getBasis());
  X.translation() = eig(t.getOrigin());
  return X;
}

}  // namespace graspsim::bullet
