#include "planner/hull.hpp"

#include <Eigen/QR>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspsim {

namespace {

// Qhull reports errors to a FILE*; a null FILE* makes it abort. Errors are handled through the exit code, so
// the text goes to /dev/null (opened once; stdio locks the stream, so concurrent hulls may share it).
FILE* qhull_error_sink() {
  static FILE* sink = std::fopen("/dev/null", "w");
  return sink;
}

// Runs Qhull on the points and calls visit(normal, offset) for each facet (unit outward normal, a.x <= offset).
bool for_each_facet(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points,
                    const std::string& options,
                    const std::function<void(const double* normal, double offset)>& visit) {
  const int n = static_cast<int>(points.cols());
  if (n < 7) return false;
  std::vector<coordT> coords(static_cast<std::size_t>(6 * n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < 6; ++i) coords[static_cast<std::size_t>(6 * j + i)] = points(i, j);
  std::string flags = "qhull " + options;

  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* err = qhull_error_sink();
  qh_zero(qh, err);
  const int exitcode = qh_new_qhull(qh, 6, n, coords.data(), False, flags.data(), nullptr, err);
  bool ok = exitcode == 0;
  if (ok) {
    facetT* facet;
    FORALLfacets {
      // Qhull: normal . x + offset = 0 on the facet, < 0 inside.
      visit(facet->normal, -facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return ok;
}

// True when the points' affine hull is all of R^6: the centred points have rank 6 (pivoted QR, the same
// relative tolerance as the wrench rank).
bool is_full_dimensional(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points) {
  if (points.cols() < 7) return false;
  const Eigen::Matrix<double, 6, Eigen::Dynamic> centred = points.colwise() - points.rowwise().mean();
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6>> qr(centred.transpose());
  qr.setThreshold(1e-9);
  return qr.rank() == 6;
}

bool for_each_facet_with_fallback(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points,
                                  const std::string& options,
                                  const std::function<void(const double* normal, double offset)>& visit,
                                  const std::function<void()>& reset) {
  if (for_each_facet(points, options, visit)) return true;
  if (options != kDefaultHullOptions) return false;
  reset();
  if (for_each_facet(points, kFallbackHullOptions, visit)) return true;
  // Last resort, for full-dimensional input only: a flat input must stay rejected, and joggling would give it
  // a sliver hull with meaningless facets.
  if (!is_full_dimensional(points)) return false;
  reset();
  return for_each_facet(points, kJoggledHullOptions, visit);
}

}  // namespace

std::optional<HullFacets> hull_facets(const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points,
                                      const std::string& options) {
  std::vector<double> normals, offsets;
  const bool ok = for_each_facet_with_fallback(
      points, options,
      [&](const double* normal, double offset) {
        normals.insert(normals.end(), normal, normal + 6);
        offsets.push_back(offset);
      },
      [&] { normals.clear(), offsets.clear(); });
  if (!ok) return std::nullopt;
  HullFacets facets;
  const auto count = static_cast<Eigen::Index>(offsets.size());
  facets.normals = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>(normals.data(), 6, count);
  facets.offsets = Eigen::Map<const Eigen::VectorXd>(offsets.data(), count);
  return facets;
}

std::optional<double> hull_min_facet_distance(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points, const Eigen::Matrix<double, 6, 1>& x,
    const std::string& options) {
  double best = std::numeric_limits<double>::infinity();
  const bool ok = for_each_facet_with_fallback(
      points, options,
      [&](const double* normal, double offset) {
        double ax = 0.0;
        for (int i = 0; i < 6; ++i) ax += normal[i] * x[i];
        best = std::min(best, offset - ax);
      },
      [&] { best = std::numeric_limits<double>::infinity(); });
  if (!ok) return std::nullopt;
  return best;
}

}  // namespace graspsim
