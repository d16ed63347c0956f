#pragma once
// Force-limited grasp quality: how large a multiple of a given load the contacts balance when each finger may
// push only so hard, the finger forces that do it, and the weak direction of a grasp that is not force closure.
//
// Plain force closure (planner/quality.hpp) asks whether *some* finger forces resist *any* wrench; physics asks
// whether *these* finger forces resist *this* load, and that is what predicts a held grasp (the prediction the
// project's own Bullet trials follow: see the top-level README).
//
// Contract (frames, units, conventions):
// - Contacts, cones and edges are planner/contact.hpp's: positions in the object frame O [m], normals into the
//   object; cone edge j of a contact is f_j = n + mu (cos(2 pi j/m) t1 + sin(2 pi j/m) t2), so its normal
//   component is exactly 1 and a contact's normal force is the sum of its edge weights. Frictionless contacts
//   have the normal only; soft contacts have each edge twice, with +- torsional_friction n added to its torque
//   (torsional_friction a length [m], as in primitive_wrenches). The cone is the polyhedral one: an m-edge
//   pyramid inscribed in the Coulomb cone, so along a tangent between two edges friction reaches only
//   mu cos(pi/m) per unit normal force (mu exactly along an edge).
// - Wrenches here are physical: [fx, fy, fz, tx, ty, tz] in N and N m, torques about `center` (object frame
//   [m]); no torque_scale. An edge's wrench is [f_j, (p - center) x f_j] per newton of normal force.
// - Limits: max_normal_force[i] >= 0 [N], finite, one per contact.
// - The LP for a test wrench w: variables alpha_ij >= 0 (weight of edge j of contact i) and s >= 0;
//     maximise s  subject to  sum_ij alpha_ij [e_ij, (p_i - c) x e_ij] + s w = 0,  sum_j alpha_ij <= f_max_i.
//   s is the largest multiple of the applied load w the contacts balance. It is bounded for every w != 0 (the
//   forces are), +infinity only for w = 0 exactly. s = 0 means w cannot be resisted at all.
// Solver: GLPK's primal simplex (C API) on a fresh glp_prob per call, output off; GLPK 5 keeps its environment
// thread-local, so every function here is thread-safe; results are deterministic. Each solution is checked
// (balance and limits) and solved again in GLPK's exact rational arithmetic if the check fails.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

#include "objects/grasp.hpp"
#include "planner/contact.hpp"

namespace graspsim {

// Physical primitive wrenches (torque_scale 1) with the contact each column belongs to.
struct ContactWrenches {
  Eigen::Matrix<double, 6, Eigen::Dynamic> wrenches;  // columns as primitive_wrenches, physical units
  std::vector<int> contact;                           // contact index of each column
};
ContactWrenches physical_wrenches(std::span<const Contact> contacts, int cone_edges,
                                  const Eigen::Vector3d& center);

// Largest s >= 0 as in the contract; +infinity for w = 0. Throws std::invalid_argument on bad input (limit count
// or values, cone_edges < 3, non-finite w), std::runtime_error if GLPK fails outright.
double resisted_scale(std::span<const Contact> contacts, std::span<const double> max_normal_force, const Wrench& w,
                      int cone_edges = 8, const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// resisted_scale of each test wrench, in order (the cone wrenches are built once).
std::vector<double> resisted_scales(std::span<const Contact> contacts, std::span<const double> max_normal_force,
                                    std::span<const Wrench> test_wrenches, int cone_edges = 8,
                                    const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// The minimum over a set of scales (+infinity for an empty set or all-zero wrenches).
double min_resisted_scale(std::span<const double> scales);

// Contact forces that balance s_required * w within the limits, chosen to minimise the largest normal force
// max_i f_n,i (one LP: variables alpha_ij >= 0 and t; minimise t subject to the balance, sum_j alpha_ij <= t and
// sum_j alpha_ij <= f_max_i). Ties between optimal solutions are broken by the solver, deterministically.
struct BalancingForces {
  Eigen::VectorXd edge_weights;              // alpha, one per column of physical_wrenches [N of normal force]
  std::vector<Eigen::Vector3d> forces;       // per contact: sum_j alpha_ij e_ij, object frame [N]
  std::vector<double> normal_forces;         // per contact: sum_j alpha_ij [N]
  std::vector<double> torsion;               // per contact: torque about n from soft-finger torsion [N m] (else 0)
  double max_normal_force = 0.0;             // the minimised largest normal force [N]
};
// nullopt when s_required exceeds resisted_scale (no such forces exist). s_required >= 0, finite.
std::optional<BalancingForces> balancing_forces(std::span<const Contact> contacts,
                                                std::span<const double> max_normal_force, const Wrench& w,
                                                double s_required, int cone_edges = 8,
                                                const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// A squeeze: contact forces that cancel on the object (zero net force and torque), each contact pressing with at
// least min_normal_force[i] (0: a passive support such as the palm, which presses only as balance needs), the
// total normal force as small as possible (one LP: minimise sum_ij alpha_ij subject to sum alpha_ij w_ij = 0 and
// sum_j alpha_ij >= min_i). Scaling every minimum scales the answer. nullopt when no such forces exist (e.g. all
// contacts push the same way). At least one minimum must be > 0.
std::optional<BalancingForces> internal_squeeze(std::span<const Contact> contacts,
                                                std::span<const double> min_normal_force, int cone_edges = 8,
                                                const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// When no squeeze cancels: the contact forces that come nearest, each contact pressing with at least
// min_normal_force[i]: the net wrench's L1 norm as small as possible (torques divided by the contacts' largest
// lever arm about center), then the total normal force. Where a squeeze exists the net is 0 and the forces are
// internal_squeeze's (up to ties). Scaling every minimum scales the answer. At least one minimum must be > 0.
BalancingForces least_push_squeeze(std::span<const Contact> contacts, std::span<const double> min_normal_force,
                                   int cone_edges = 8, const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

// Weak direction of a set of primitive wrenches (columns of W, in W's own coordinates): a unit wrench u that no
// non-negative combination of the columns balances, i.e. the applied load u has resisted scale 0 at any limits.
// It comes from a hyperplane h with h . w_i <= 0 for every column and u = -h:
// - rank(W) < 6 (rank_tolerance as in wrench_rank): h spans the left null space (the smallest left singular
//   vector), so either sign of u is unresisted; the sign is fixed by making u's largest component positive;
// - rank 6: the LP  minimise P . h  subject to  W^T h <= 0, -1 <= h_k <= 1  (P the mean column), which has a
//   non-zero solution exactly when the columns do not positively span R^6; if it returns 0 (the origin within
//   a tolerance of the hull's boundary), the facet where the ray from P through O leaves the hull (its outward
//   normal a, u = -a; planner/ray_shooting.hpp).
// nullopt when the columns positively span R^6 (force closure). For contacts, pass primitive_wrenches(contacts,
// settings): u is then in torque_scale'd coordinates [N, N m / torque_scale], like PO and PQ; the physical load
// is [u_f, torque_scale * u_t] (which is also unresisted).
std::optional<Wrench> weak_direction(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& W,
                                     double rank_tolerance = 1e-9);

}  // namespace graspsim
