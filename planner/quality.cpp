#include "planner/quality.hpp"

#include <Eigen/QR>
#include <cmath>
#include <tuple>

#include "planner/fast_hull.hpp"
#include "planner/hull.hpp"
#include "planner/ray_shooting.hpp"

namespace graspsim {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

int wrench_rank(const Eigen::Ref<const Matrix6X>& wrenches, double rel_tolerance) {
  if (wrenches.cols() == 0) return 0;
  // Rank-revealing QR of W^T with column pivoting (the 6 rows of W): |R_ii| > rel_tolerance * |R_00|. As
  // reliable as the singular values for these sizes and ~5x cheaper than a 6 x 6 Jacobi SVD.
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6>> qr(wrenches.transpose());
  qr.setThreshold(rel_tolerance);
  return static_cast<int>(qr.rank());
}

namespace {

// Distance from O to the nearest hull facet: the fast 6-D hull, or Qhull when it declines (more than 64 points,
// or numerical trouble it detects).
std::optional<double> nearest_facet_distance(const Eigen::Ref<const Matrix6X>& W) {
  if (std::optional<double> fast = fast_hull_min_facet_distance(W, Wrench::Zero())) return fast;
  return hull_min_facet_distance(W, Wrench::Zero());
}

}  // namespace

Quality evaluate_wrenches(const Eigen::Ref<const Matrix6X>& W, const QualityOptions& options) {
  Quality q;
  q.wrench_count = static_cast<int>(W.cols());
  if (W.cols() == 0) return q;
  const double scale = W.colwise().norm().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return q;
  q.rank = wrench_rank(W, options.rank_tolerance);
  const Wrench P = W.rowwise().mean();
  q.PO = P.norm();
  if (q.rank < 6) return q;  // the hull is flat: no PQ, not force closure
  const double tolerance = options.closure_tolerance * scale;

  if (q.PO <= tolerance) {
    // P == O: no ray direction. O is the centroid of a full-dimensional hull, hence interior; confirm with the
    // distance to the nearest facet, which is also the shortest |PQ| over all directions.
    const std::optional<double> nearest = nearest_facet_distance(W);
    if (!nearest) return q;
    q.PQ = *nearest;
    q.force_closure = q.rank == 6 && *nearest > tolerance;
    if (q.force_closure) {
      q.J_unbounded = true;
      if (options.compute_epsilon) q.epsilon = *nearest;
    }
    return q;
  }

  const std::optional<RayShot> shot = ray_exit_distance(W, P, -P);
  if (!shot) return q;  // the polar is unbounded: the hull is flat (W spans R^6 but its affine hull does not)
  q.PQ = shot->distance;
  q.force_closure = q.rank == 6 && shot->distance > q.PO + tolerance;
  if (!q.force_closure) return q;
  q.J = (shot->distance - q.PO) / q.PO;
  if (options.compute_epsilon) {
    const std::optional<double> nearest = nearest_facet_distance(W);
    if (nearest) q.epsilon = *nearest;
  }
  return q;
}

Quality evaluate_quality(std::span<const Contact> contacts, const WrenchSettings& settings,
                         const QualityOptions& options) {
  return evaluate_wrenches(primitive_wrenches(contacts, settings), options);
}

bool better_quality(const Quality& a, const Quality& b) {
  // Larger key is better: (class, primary, secondary). Classes: 3 unbounded FC, 2 FC, 1 not FC with a hull, 0 none.
  auto key = [](const Quality& q) {
    if (q.force_closure && q.J_unbounded) return std::tuple(3, q.epsilon.value_or(0.0), 0.0);
    if (q.force_closure) return std::tuple(2, q.J.value_or(0.0), q.epsilon.value_or(0.0));
    if (q.PQ && q.PO > 0.0) return std::tuple(1, *q.PQ / q.PO, 0.0);
    return std::tuple(0, 0.0, 0.0);
  };
  return key(a) > key(b);
}

}  // namespace graspsim
