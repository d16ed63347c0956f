#include "planner/ray_shooting.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "planner/hull.hpp"

namespace graspsim {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Tolerances on the normalized problem (every |v_i| <= 1 after scaling).
constexpr double kPivotTolerance = 1e-9;     // |alpha| below this is not a usable pivot
constexpr double kFeasibleTolerance = 1e-12; // lambda_k >= -this counts as non-negative
constexpr int kRefactorEvery = 16;           // recompute the basis inverse from scratch this often
constexpr double kCheckTolerance = 1e-9;     // accepted violation of a polar constraint at the end

// Maximizes d^T y over { y : V^T y <= 1 } (|v_i| <= 1); returns the optimal vertex, or nullopt with `flat` set
// when the polytope is unbounded (the hull is flat), or nullopt alone when pivoting failed.
thread_local int last_pivots = 0;

std::optional<Wrench6> solve_polar(const Matrix6X& V, const Wrench6& d, bool careful, bool& flat) {
  const int n = static_cast<int>(V.cols());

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
    if (entering < 0) {  // polar unbounded: P is not interior to a full-dimensional hull
      flat = true;
      return std::nullopt;
    }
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
  const int bland_after = careful ? 0 : 2 * n;  // Dantzig's most-negative rule first (fast), then Bland's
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
    // Ratio test, Harris-style for stability: the largest bound theta_max allowing each slack to go
    // kFeasibleTolerance negative, then among the candidates within it the largest |alpha| (the best-conditioned
    // pivot). Under Bland's rule: the smallest ratio, ties to the lowest index.
    int entering = -1;
    double theta = std::numeric_limits<double>::infinity();
    if (pivots < bland_after) {
      double theta_max = std::numeric_limits<double>::infinity();
      for (int j = 0; j < n; ++j) {
        if (in_basis[static_cast<std::size_t>(j)] || alpha[j] >= -kPivotTolerance) continue;
        theta_max = std::min(theta_max, (std::max(slack[j], 0.0) + kFeasibleTolerance) / -alpha[j]);
      }
      double best_alpha = 0.0;
      for (int j = 0; j < n; ++j) {
        if (in_basis[static_cast<std::size_t>(j)] || alpha[j] >= -kPivotTolerance) continue;
        const double ratio = std::max(slack[j], 0.0) / -alpha[j];
        if (ratio <= theta_max && -alpha[j] > best_alpha) best_alpha = -alpha[j], theta = ratio, entering = j;
      }
    } else {
      for (int j = 0; j < n; ++j) {
        if (in_basis[static_cast<std::size_t>(j)] || alpha[j] >= -kPivotTolerance) continue;
        const double ratio = std::max(slack[j], 0.0) / -alpha[j];
        if (ratio < theta) theta = ratio, entering = j;  // strict: ties keep the lowest index (Bland)
      }
    }
    if (entering < 0) return std::nullopt;  // dual unbounded: primal infeasible, d not in the cone of V
    // Move y off the leaving constraint: V_B^T q = -e_leave.
    y -= theta * Binv.row(leave).transpose();
    in_basis[static_cast<std::size_t>(basis[static_cast<std::size_t>(leave)])] = 0;
    in_basis[static_cast<std::size_t>(entering)] = 1;
    basis[static_cast<std::size_t>(leave)] = entering;
    if (careful || (pivots + 1) % kRefactorEvery == 0) {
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

  last_pivots = pivots;
  return y;
}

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

  // The fast pivoting rules first; if the result fails its check (a polar point violating a constraint, from an
  // ill-conditioned basis), again with Bland's rule throughout and a fresh basis inverse at every pivot; if that
  // fails too, the exit distance from Qhull's facets.
  bool flat = false;
  for (bool careful : {false, true}) {
    std::optional<Wrench6> y = solve_polar(V, d, careful, flat);
    if (flat) return std::nullopt;
    if (!y) continue;
    const double objective = d.dot(*y);  // = 1 / t* in normalized units
    if (!(objective > 0.0) || (V.transpose() * *y).maxCoeff() > 1.0 + kCheckTolerance) continue;
    RayShot shot;
    shot.distance = scale / objective;
    const Wrench6 y_unscaled = *y / scale;  // polar of the unscaled points: (w - P) . y_unscaled <= 1
    const double y_norm = y_unscaled.norm();
    shot.facet_normal = y_unscaled / y_norm;
    shot.facet_offset = (1.0 + P.dot(y_unscaled)) / y_norm;
    shot.pivots = last_pivots;
    return shot;
  }
  const std::optional<HullFacets> facets = hull_facets(W);
  if (!facets) return std::nullopt;
  RayShot shot;
  shot.distance = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < facets->offsets.size(); ++f) {
    const double rate = facets->normals.col(f).dot(d);
    if (rate <= 0.0) continue;
    const double t = (facets->offsets[f] - facets->normals.col(f).dot(P)) / rate;
    if (t < shot.distance) {
      shot.distance = t;
      shot.facet_normal = facets->normals.col(f);
      shot.facet_offset = facets->offsets[f];
    }
  }
  shot.pivots = -1;
  if (!std::isfinite(shot.distance)) return std::nullopt;
  return shot;
}

}  // namespace graspsim
