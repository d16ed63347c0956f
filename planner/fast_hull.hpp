#pragma once
// A small, fast convex hull in R^6 for the Ferrari-Canny epsilon: incremental beneath-beyond with simplicial
// facets, for up to 64 points (one bit per point identifies ridges).
//
// A new facet, spanned by a horizon ridge (shared by a visible facet f and a hidden facet g) and the new point
// p, lies in the pencil of hyperplanes through that ridge: h_new = d_f h_g - d_g h_f, with d the signed
// distances of p to f and g. So no linear system is solved per facet, and no facet is ever ill-conditioned.
// Points within `tolerance` of a facet's plane count as not beyond it (degenerate inputs such as the coplanar
// edges of a friction cone are common here); the hull then misses them by at most that much, which moves the
// facet distances by at most the tolerance. Reentrant: no shared state.
#include <Eigen/Core>
#include <optional>

namespace graspsim {

struct FastHullStats {
  int facets = 0;          // facets of the final (triangulated) hull
  int facets_created = 0;  // facets made along the way
};

// Smallest signed distance from x to the hull's facet hyperplanes, min_f (b_f - a_f . x), or nullopt when the
// hull is not full-dimensional or there are more than 64 points (use Qhull then).
std::optional<double> fast_hull_min_facet_distance(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points, const Eigen::Matrix<double, 6, 1>& x,
    double relative_tolerance = 1e-11, FastHullStats* stats = nullptr);

}  // namespace graspsim
