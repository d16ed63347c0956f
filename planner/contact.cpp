#include "planner/contact.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace graspsim {

void tangent_basis(const Eigen::Vector3d& normal, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  int least_aligned = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(normal[i]) < std::abs(normal[least_aligned])) least_aligned = i;  // strict: ties keep lowest
  t1 = Eigen::Vector3d::Unit(least_aligned).cross(normal).normalized();
  t2 = normal.cross(t1);
}

namespace {

int columns_of(const Contact& contact, int cone_edges) {
  switch (contact.model) {
    case ContactModel::frictionless: return 1;
    case ContactModel::point: return cone_edges;
    case ContactModel::soft: return 2 * cone_edges;
  }
  return 0;
}

Wrench wrench_of(const Eigen::Vector3d& force, const Eigen::Vector3d& torque_arm, double torque_scale) {
  Wrench w;
  w.head<3>() = force;
  w.tail<3>() = torque_arm.cross(force) / torque_scale;
  return w;
}

}  // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> primitive_wrenches(std::span<const Contact> contacts,
                                                            const WrenchSettings& settings) {
  const int m = settings.cone_edges;
  int total = 0;
  for (const Contact& c : contacts) total += columns_of(c, m);
  Eigen::Matrix<double, 6, Eigen::Dynamic> W(6, total);
  int col = 0;
  for (const Contact& c : contacts) {
    const Eigen::Vector3d n = c.normal.normalized();
    const Eigen::Vector3d arm = c.position - settings.center;
    if (c.model == ContactModel::frictionless) {
      W.col(col++) = wrench_of(n, arm, settings.torque_scale);
      continue;
    }
    Eigen::Vector3d t1, t2;
    tangent_basis(n, t1, t2);
    for (int j = 0; j < m; ++j) {
      const double angle = 2.0 * std::numbers::pi * j / m;
      const Eigen::Vector3d f = n + c.friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
      const Wrench w = wrench_of(f, arm, settings.torque_scale);
      if (c.model == ContactModel::point) {
        W.col(col++) = w;
        continue;
      }
      // Soft finger: the torsion about n is bounded by torsional_friction per unit normal force, so each cone
      // edge comes with the largest torsion either way (the extreme rays of the soft-finger friction cone).
      const Eigen::Vector3d torsion = c.torsional_friction * n / settings.torque_scale;
      W.col(col) = w;
      W.col(col++).tail<3>() += torsion;
      W.col(col) = w;
      W.col(col++).tail<3>() -= torsion;
    }
  }
  return W;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> grasp_map(std::span<const Contact> contacts, const WrenchSettings& settings) {
  int total = 0;
  for (const Contact& c : contacts)
    total += c.model == ContactModel::frictionless ? 1 : (c.model == ContactModel::point ? 3 : 4);
  Eigen::Matrix<double, 6, Eigen::Dynamic> G = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, total);
  int col = 0;
  for (const Contact& c : contacts) {
    const Eigen::Vector3d n = c.normal.normalized();
    const Eigen::Vector3d arm = c.position - settings.center;
    Eigen::Vector3d t1, t2;
    tangent_basis(n, t1, t2);
    G.col(col++) = wrench_of(n, arm, settings.torque_scale);
    if (c.model == ContactModel::frictionless) continue;
    G.col(col++) = wrench_of(t1, arm, settings.torque_scale);
    G.col(col++) = wrench_of(t2, arm, settings.torque_scale);
    if (c.model == ContactModel::soft) G.col(col++).tail<3>() = n / settings.torque_scale;
  }
  return G;
}

}  // namespace graspsim
