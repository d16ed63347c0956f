#pragma once
// Friction cones and primitive wrenches of contacts (the Contact itself is objects/grasp.hpp).
//
// Conventions (a contract: tests outside the project rely on them):
// - normal n points INTO the object (the direction the finger pushes) and is unit length;
// - tangent t1 = normalize(e x n), e the coordinate axis least aligned with n (ties: lowest index); t2 = n x t1;
// - cone edge j = 0..m-1: f_j = n + mu (cos(2 pi j / m) t1 + sin(2 pi j / m) t2);
// - the wrench of force f at p is [f, (p - center) x f / torque_scale].
// Positions are in the object frame [m]; forces are dimensionless (unit normal force per edge).
#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <optional>
#include <vector>

#include "objects/grasp.hpp"

namespace graspsim {

// Wrench settings shared by every contact of a grasp.
struct WrenchSettings {
  int cone_edges = 8;                                 // m, edges of the polyhedral friction cone (>= 3)
  Eigen::Vector3d center = Eigen::Vector3d::Zero();   // torque reference point, object frame [m]
  double torque_scale = 1.0;                          // divides torques, makes wrench coordinates commensurate [m]
};

using Wrench = Eigen::Matrix<double, 6, 1>;

// Tangent basis (t1, t2) of a unit normal, per the conventions above.
void tangent_basis(const Eigen::Vector3d& normal, Eigen::Vector3d& t1, Eigen::Vector3d& t2);

// Primitive wrenches of all contacts, as columns of a 6 x N matrix, contact by contact in order: frictionless
// gives 1 column (the normal), point gives the m cone edges j = 0..m-1, soft gives 2m columns, each cone edge
// j with the torsion +torsional_friction n / torque_scale added to its torque and then with it subtracted
// (columns 2j, 2j+1: the extreme rays of the soft-finger cone |f_t| <= mu f_n, |tau_n| <= torsional_friction f_n;
// a pure torsion without normal force would not be physical).
Eigen::Matrix<double, 6, Eigen::Dynamic> primitive_wrenches(std::span<const Contact> contacts,
                                                            const WrenchSettings& settings);

// Grasp map G (6 x 3k for point contacts with friction; frictionless contributes 1 column, soft 4):
// contact force coordinates in each contact's frame (n, t1, t2) to object wrench.
Eigen::Matrix<double, 6, Eigen::Dynamic> grasp_map(std::span<const Contact> contacts, const WrenchSettings& settings);

}  // namespace graspsim
