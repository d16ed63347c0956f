#pragma once
// Facets of the convex hull of points in R^6 through Qhull's reentrant C API (one qhT per call: thread-safe).
#include <Eigen/Core>
#include <optional>
#include <string>

namespace graspsim {

struct HullFacets {
  Eigen::Matrix<double, 6, Eigen::Dynamic> normals;  // unit outward normal a_f of each facet (columns)
  Eigen::VectorXd offsets;                           // facet f is { x : a_f . x = offsets[f] }; hull: a_f . x <= b_f
};

// Default Qhull options: no pre-merging, triangulated output ("Q0 Qt"): 2-3x faster than Qhull's merging
// defaults in 6-D, and facet hyperplanes are all we need (coplanar facets simply repeat a hyperplane). If Qhull
// reports a precision error with them, the call is retried with merged facets ("Qt"), and if that fails too and
// the points are full-dimensional (centred, rank 6), with joggled input ("QJ": Qhull perturbs the points by a
// few multiples of its precision and retries until the hull is clean; facet distances move by about as much).
inline constexpr const char* kDefaultHullOptions = "Q0 Qt";
inline constexpr const char* kFallbackHullOptions = "Qt";
inline constexpr const char* kJoggledHullOptions = "QJ";

// Hull facets of the columns of `points`; nullopt when Qhull fails (fewer than 7 points, a flat input; with the
// default options a full-dimensional input always gets facets, joggled if need be). `options` are Qhull options after "qhull " (e.g. "Qt", "QJ", "Qx").
std::optional<HullFacets> hull_facets(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points,
                                      const std::string& options = kDefaultHullOptions);

// Smallest signed distance from `x` to the facet hyperplanes, min_f (b_f - a_f . x): positive iff x is strictly
// inside. Computed during the hull's construction without copying the facets. nullopt when Qhull fails.
std::optional<double> hull_min_facet_distance(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points, const Eigen::Matrix<double, 6, 1>& x,
    const std::string& options = kDefaultHullOptions);

}  // namespace graspsim
