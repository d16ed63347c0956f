#pragma once
// Ray shooting in wrench space as a small linear program, solved by a dense dual simplex.
//
// Given points w_i (columns of W) whose convex hull is full-dimensional, an interior point P of that hull and a
// unit direction d, ray_exit_distance returns t* = max { t : P + t d in conv(W) }, the distance from P to the point
// Q where the ray leaves the hull (paper eq. 6). It solves the polar form of the problem: with v_i = w_i - P,
//   1 / t* = max { d^T y : v_i^T y <= 1 for all i }
// (the hull's facets are the vertices of the polar polytope, paper eq. 4-5), by walking from y = 0 to a vertex
// and then pivoting (dual simplex on min 1^T lambda s.t. V lambda = d, lambda >= 0: Dantzig's rule with a
// Harris ratio test first, Bland's rule after 2N pivots, so degenerate inputs such as symmetric friction cones
// cannot cycle). The answer is checked (the polar point must satisfy every constraint); on failure the LP is
// solved again with Bland's rule and a fresh basis inverse per pivot, and as a last resort from Qhull's facets.
#include <Eigen/Core>
#include <optional>

namespace graspsim {

using Wrench6 = Eigen::Matrix<double, 6, 1>;

struct RayShot {
  double distance = 0.0;   // t* = |PQ|, in the units of W
  Wrench6 facet_normal;    // unit outward normal of a hull facet containing Q
  double facet_offset = 0; // that facet is { x : facet_normal . x = facet_offset }
  int pivots = 0;          // simplex iterations used (diagnostics)
};

// nullopt when the hull is not full-dimensional around P (P not interior), detected by the polar being
// unbounded, or when d is zero. Deterministic and thread-safe (no shared state).
std::optional<RayShot> ray_exit_distance(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& W,
                                         const Wrench6& P, const Wrench6& d);

}  // namespace graspsim
