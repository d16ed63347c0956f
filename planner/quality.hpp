#pragma once
// Force closure and grasp quality by ray shooting in wrench space (paper section 2.2), and the Ferrari-Canny
// L1 epsilon.
//
// Definitions (W = the primitive wrenches, columns; O = the origin of wrench space):
// - rank: rank of W by rank-revealing (column-pivoted) QR: pivots |R_ii| > rank_tolerance * |R_00|.
// - P is the mean of the primitive wrenches, PO = |P|.
// - The hull exists when conv(W) is full-dimensional (rank 6 and the ray LP's polar bounded, i.e. the centred
//   wrenches W - P span R^6); P, their mean, is then interior. Q is where the ray from P through O leaves the hull; PQ = |PQ| (a small LP, see
//   planner/ray_shooting.hpp).
// - Force closure iff rank == 6 and O lies strictly inside the hull: PQ > PO + closure_tolerance * s, with s the
//   largest |w_i|.
// - J = |OQ| / |PO| = (PQ - PO) / PO (paper eq. 7), force-closure grasps only.
// - When P coincides with O (PO <= closure_tolerance * s, a perfectly balanced grasp such as three fingertips at
//   120 degrees on a sphere), the ray has no direction: J is unbounded (J = nullopt, J_unbounded = true) and PQ
//   is the distance from P to the nearest hull facet (the shortest PQ over all ray directions); such a grasp is
//   force closure iff that distance exceeds closure_tolerance * s.
// - epsilon (Ferrari-Canny, L1): distance from O to the nearest facet of conv(W), force-closure grasps only
//   (planner/fast_hull.hpp, a beneath-beyond hull for up to 64 wrenches; Qhull, planner/hull.hpp, beyond that,
//   with joggled input when its precision checks fail: every force-closure result has an epsilon).
#include <optional>
#include <span>

#include "planner/contact.hpp"

namespace graspsim {

struct QualityOptions {
  bool compute_epsilon = true;       // Ferrari-Canny epsilon (a Qhull hull: much slower than J alone)
  double rank_tolerance = 1e-9;      // relative to the largest singular value of W
  double closure_tolerance = 1e-9;   // relative to the largest primitive wrench norm
};

struct Quality {
  bool force_closure = false;
  int rank = 0;                 // rank of the primitive wrench matrix
  int wrench_count = 0;         // number of primitive wrenches
  double PO = 0.0;              // |PO|
  std::optional<double> PQ;     // |PQ|, whenever the hull exists (full-dimensional)
  std::optional<double> J;      // force-closure grasps only; nullopt with J_unbounded when P == O
  bool J_unbounded = false;
  std::optional<double> epsilon;  // force-closure grasps only (and compute_epsilon): distance from O to the
                                  // nearest hull facet
};

// Rank of a 6 x N matrix: column-pivoted QR pivots above rel_tolerance * the largest.
int wrench_rank(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& wrenches, double rel_tolerance);

// Quality of a set of primitive wrenches (columns). Thread-safe, deterministic.
Quality evaluate_wrenches(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& wrenches,
                          const QualityOptions& options = {});

// Quality of a set of contacts: evaluate_wrenches(primitive_wrenches(contacts, settings)). Thread-safe.
Quality evaluate_quality(std::span<const Contact> contacts, const WrenchSettings& settings,
                         const QualityOptions& options = {});

// Strict weak ordering, best first: force closure before not; among force-closure grasps unbounded J first
// (larger epsilon first among those), then J descending, then epsilon descending; among the others, larger
// PQ / PO first (closer to force closure), grasps without a hull last.
bool better_quality(const Quality& a, const Quality& b);

}  // namespace graspsim
