#include "sim/hull_shape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graspsim::world_detail {

namespace {

// A point is kept for a bin when it comes within this much (relative to the hull's size) of the farthest point
// along the bin's central direction, beyond what the bin's spread allows: rounding in a dot product is ~1e-16 of
// it, so no point left out can compute as large as the one kept.
constexpr double kKeepMargin = 1e-9;

// Direction through (u, v) on cube face `face` (axis face / 2, sign + for even faces); u, v in [-1, 1].
btVector3 face_direction(int face, double u, double v) {
  const int axis = face / 2;
  double d[3];
  d[axis] = face % 2 == 0 ? 1.0 : -1.0;
  d[(axis + 1) % 3] = u;
  d[(axis + 2) % 3] = v;
  return btVector3(d[0], d[1], d[2]).normalized();
}

}  // namespace

HullShape::HullShape(const std::vector<Eigen::Vector3d>& points, int bins_per_face_side) : n_(bins_per_face_side) {
  if (points.empty()) throw std::invalid_argument("HullShape: no points");
  if (n_ < 1) throw std::invalid_argument("HullShape: bins_per_face_side < 1");
  m_shapeType = CUSTOM_POLYHEDRAL_SHAPE_TYPE;
  for (const Eigen::Vector3d& p : points) points_.push_back(btVector3(p.x(), p.y(), p.z()));

  // Filtering is about the centroid (a translation changes no argmax) so the spread term stays small.
  btVector3 centre(0, 0, 0);
  for (int i = 0; i < points_.size(); ++i) centre += points_[i];
  centre /= static_cast<double>(points_.size());
  std::vector<btVector3> q(static_cast<std::size_t>(points_.size()));
  std::vector<double> r(q.size());
  double size = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    q[i] = points_[static_cast<int>(i)] - centre;
    r[i] = q[i].length();
    size = std::max(size, r[i]);
  }
  const double keep = kKeepMargin * std::max(size, 1e-6);

  // A direction d within chord e of the bin's centre a (|d - a| <= e, both unit) gives any point p
  // p.d in [p.a - |p| e, p.a + |p| e]: p can be farthest only if p.a + |p| e >= max_k (q_k.a - |q_k| e).
  first_.reserve(static_cast<std::size_t>(6 * n_ * n_ + 1));
  const double step = 2.0 / n_;
  const double grow = 1e-9;  // the bins overlap a little, as a query near an edge may round into either
  for (int face = 0; face < 6; ++face) {
    for (int i = 0; i < n_; ++i) {
      for (int j = 0; j < n_; ++j) {
        const double u0 = -1.0 + i * step - grow, u1 = -1.0 + (i + 1) * step + grow;
        const double v0 = -1.0 + j * step - grow, v1 = -1.0 + (j + 1) * step + grow;
        const btVector3 a = face_direction(face, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
        // The directions of a bin, seen from its centre, reach farthest at a corner (the gnomonic image of a
        // spherical cap is convex).
        double e = 0.0;
        for (double u : {u0, u1})
          for (double v : {v0, v1}) e = std::max(e, (face_direction(face, u, v) - a).length());
        double floor_of_best = -SIMD_INFINITY;
        for (std::size_t k = 0; k < q.size(); ++k) floor_of_best = std::max(floor_of_best, q[k].dot(a) - r[k] * e);
        first_.push_back(candidates_.size());
        for (std::size_t k = 0; k < q.size(); ++k) {
          if (q[k].dot(a) + r[k] * e + keep >= floor_of_best) {
            candidates_.push_back(points_[static_cast<int>(k)]);
            index_.push_back(static_cast<int>(k));
          }
        }
      }
    }
  }
  first_.push_back(candidates_.size());
  recalcLocalAabb();
}

void HullShape::setLocalScaling(const btVector3& scaling) {
  if (scaling != btVector3(1, 1, 1)) throw std::invalid_argument("HullShape: scaling is not supported");
  btPolyhedralConvexAabbCachingShape::setLocalScaling(scaling);
}

int HullShape::bin_of(const btVector3& d) const {
  const double ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
  if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(az))) return -1;
  int axis = 0;
  double major = ax;
  if (ay > major) axis = 1, major = ay;
  if (az > major) axis = 2, major = az;
  if (!(major > 0.0)) return -1;
  const int face = 2 * axis + (d[axis] < 0.0 ? 1 : 0);
  const double u = d[(axis + 1) % 3] / major, v = d[(axis + 2) % 3] / major;
  const int i = std::clamp(static_cast<int>(std::floor((u + 1.0) * 0.5 * n_)), 0, n_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((v + 1.0) * 0.5 * n_)), 0, n_ - 1);
  return (face * n_ + i) * n_ + j;
}

long HullShape::farthest(const btVector3& d) const {
  btScalar best;
  const int bin = bin_of(d);
  if (bin < 0) {
    const long k = d.maxDot(&points_[0], points_.size(), best);
    return k < 0 ? 0 : k;  // as Bullet: no point beat -infinity (a NaN direction), the first
  }
  const int begin = first_[static_cast<std::size_t>(bin)], end = first_[static_cast<std::size_t>(bin) + 1];
  const long k = d.maxDot(&candidates_[begin], end - begin, best);
  return index_[static_cast<std::size_t>(begin + k)];
}

btVector3 HullShape::localGetSupportingVertexWithoutMargin(const btVector3& direction) const {
  return points_[static_cast<int>(farthest(direction))];
}

void HullShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions, btVector3* out,
                                                                 int count) const {
  for (int j = 0; j < count; ++j) {
    btScalar best;
    const long k = directions[j].maxDot(&points_[0], points_.size(), best);
    out[j] = points_[static_cast<int>(k)];
    out[j][3] = best;
  }
}

double HullShape::mean_candidates() const {
  return static_cast<double>(candidates_.size()) / static_cast<double>(first_.size() - 1);
}

}  // namespace graspsim::world_detail
