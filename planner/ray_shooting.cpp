#include "planner/ray_shooting.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>

namespace graspsim {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Tolerances on the normalized problem (every |v_i| <= 1 after scaling).
constexpr double kPivotTolerance = 1e-11;    // |alpha| below this is not a usable pivot
constexpr double kFeasibleTolerance = 1e-12; // lambda_k >= -this counts as non-negative
constexpr int kRefactorEvery = 16;           // recompute the basis inverse from scratch this often

}  // namespace

std::optional<RayShot> ray_exit_distance(const Eigen::Ref<const Matrix6X>& W, const Wrench6& P, const Wrench6& d_in) {
  const int n = static_cast<int>(W.cols());
  const double d_norm = d_in.norm();
  if (n < 7 || !(d_norm > 0.0)) return std::nullopt;
  const Wrench6 d = d_in / d_norm;

  Matrix6X V = W.colwise() - P;
  const double scale = V.colwise().norm().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return std::nullopt;
  V /= scale;

  // Phase 1: from y = 0 (feasible: every slack is 1) move inside the polar polytope, keeping the constraints made
  // tight so far tight, until six independent constraints are tight (a vertex). Each move follows the part of d
  // orthogonal to the tight constraints' normals, so the objective d^T y never decreases.
  Wrench6 y = Wrench6::Zero();
  Eigen::VectorXd slack = Eigen::VectorXd::Ones(n);
  std::array<int, 6> basis{};
  Matrix6 orthonormal;  // Gram-Schmidt basis of the tight normals, first k columns
  std::vector<char> in_basis(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < 6; ++k) {
    Wrench6 p = d - orthonormal.leftCols(k) * (orthonormal.leftCols(k).transpose() * d);
    if (p.norm() < 1e-9) {  // d lies in the span of the tight normals: any orthogonal direction will do
      double best = -1.0;
      for (int axis = 0; axis < 6; ++axis) {
        const Wrench6 e = Wrench6::Unit(axis);
        const Wrench6 q = e - orthonormal.leftCols(k) * (orthonormal.leftCols(k).transpose() * e);
        if (q.norm() > best) best = q.norm(), p = q;
      }
    }
    p.normalize();
    int entering = -1;
    double theta = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (in_basis[static_cast<std::size_t>(j)]) continue;
      const double rate = V.col(j).dot(p);
      if (rate <= kPivotTolerance) continue;
      const double ratio = std::max(slack[j], 0.0) / rate;
      if (ratio < theta) theta = ratio, entering = j;
    }
    if (entering < 0) return std::nullopt;  // polar unbounded: P is not interior to a full-dimensional hull
    y += theta * p;
    slack.noalias() = Eigen::VectorXd::Ones(n) - V.transpose() * y;
    basis[static_cast<std::size_t>(k)] = entering;
    in_basis[static_cast<std::size_t>(entering)] = 1;
    Wrench6 q = V.col(entering);
    q -= orthonormal.leftCols(k) * (orthonormal.leftCols(k).transpose() * q);
    orthonormal.col(k) = q.normalized();
  }

  // Phase 2: dual simplex. Basis B (6 tight constraints), lambda = V_B^-1 d; optimal when lambda >= 0.
  Matrix6 VB;
  auto refactor = [&] {
    for (int k = 0; k < 6; ++k) VB.col(k) = V.col(basis[static_cast<std::size_t>(k)]);
  };
  refactor();
  Matrix6 Binv = VB.inverse();
  const int max_pivots = 50 + 20 * n;
  const int bland_after = 2 * n;  // Dantzig's most-negative rule first (fast), then Bland's (no cycling)
  int pivots = 0;
  Eigen::VectorXd alpha(n);
  for (;; ++pivots) {
    if (pivots >= max_pivots) return std::nullopt;  // cannot happen with Bland's rule; a loud guard all the same
    const Wrench6 lambda = Binv * d;
    int leave = -1;
    if (pivots < bland_after) {
      double most_negative = -kFeasibleTolerance;
      for (int k = 0; k < 6; ++k)
        if (lambda[k] < most_negative) most_negative = lambda[k], leave = k;
    } else {
      int lowest = n;
      for (int k = 0; k < 6; ++k)
        if (lambda[k] < -kFeasibleTolerance && basis[static_cast<std::size_t>(k)] < lowest)
          lowest = basis[static_cast<std::size_t>(k)], leave = k;
    }
    if (leave < 0) break;  // optimal
    alpha.noalias() = V.transpose() * Binv.row(leave).transpose();
    int entering = -1;
    double theta = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j) {
      if (in_basis[static_cast<std::size_t>(j)] || alpha[j] >= -kPivotTolerance) continue;
      const double ratio = std::max(slack[j], 0.0) / -alpha[j];
      if (ratio < theta) theta = ratio, entering = j;  // strict: ties keep the lowest index (Bland)
    }
    if (entering < 0) return std::nullopt;  // dual unbounded: primal infeasible, d not in the cone of V
    // Move y off the leaving constraint: V_B^T q = -e_leave.
    y -= theta * Binv.row(leave).transpose();
    in_basis[static_cast<std::size_t>(basis[static_cast<std::size_t>(leave)])] = 0;
    in_basis[static_cast<std::size_t>(entering)] = 1;
    basis[static_cast<std::size_t>(leave)] = entering;
    if ((pivots + 1) % kRefactorEvery == 0) {
      refactor();
      Binv = VB.inverse();
      y = Binv.transpose() * Wrench6::Ones();
    } else {
      const Wrench6 a = Binv * V.col(entering);
      const Eigen::Matrix<double, 1, 6> pivot_row = Binv.row(leave) / a[leave];
      for (int i = 0; i < 6; ++i)
        if (i != leave) Binv.row(i) -= a[i] * pivot_row;
      Binv.row(leave) = pivot_row;
    }
    slack.noalias() = Eigen::VectorXd::Ones(n) - V.transpose() * y;
  }

  const double objective = d.dot(y);  // = 1 / t* in normalized units
  if (!(objective > 0.0)) return std::nullopt;
  RayShot shot;
  shot.distance = scale / objective;
  const Wrench6 y_unscaled = y / scale;  // polar of the unscaled points: (w - P) . y_unscaled <= 1
  const double y_norm = y_unscaled.norm();
  shot.facet_normal = y_unscaled / y_norm;
  shot.facet_offset = (1.0 + P.dot(y_unscaled)) / y_norm;
  shot.pivots = pivots;
  return shot;
}

}  // namespace graspsim
