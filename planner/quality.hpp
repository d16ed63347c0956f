#pragma once
// Force closure and grasp quality by ray shooting in wrench space (paper section 2.2), and the Ferrari-Canny
// L1 epsilon.
//
// P is the mean of the primitive wrenches; Q is where the ray from P through the origin O leaves their convex
// hull. Force closure iff the wrenches span R^6 and O lies strictly inside the hull (|PQ| > |PO|);
// J = |OQ| / |PO| (paper eq. 7). When P coincides with O the grasp is perfectly balanced and J is unbounded.
#include <optional>
#include <span>

#include "planner/contact.hpp"

namespace graspsim {

struct QualityOptions {
  bool compute_epsilon = true;  // Ferrari-Canny epsilon (slower than J alone)
};

struct Quality {
  bool force_closure = false;
  int rank = 0;                 // rank of the primitive wrench matrix
  int wrench_count = 0;         // number of primitive wrenches
  double PO = 0.0;              // |PO|
  std::optional<double> PQ;     // |PQ|, whenever the hull exists (full-dimensional)
  std::optional<double> J;      // force-closure grasps only; nullopt with J_unbounded when P == O
  bool J_unbounded = false;
  std::optional<double> epsilon;  // force-closure grasps only: distance from O to the nearest hull facet
};

// Quality of a set of primitive wrenches (columns). Thread-safe.
Quality evaluate_wrenches(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& wrenches,
                          const QualityOptions& options = {});

// Quality of a set of contacts. Thread-safe.
Quality evaluate_quality(std::span<const Contact> contacts, const WrenchSettings& settings,
                         const QualityOptions& options = {});

// Orders qualities best first: force closure before not, unbounded J first, then J descending.
bool better_quality(const Quality& a, const Quality& b);

}  // namespace graspsim
