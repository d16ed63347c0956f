#include "planner/fast_hull.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace graspsim {

namespace {

constexpr int kDim = 6;
constexpr int kMaxPoints = 64;

struct Facet {
  std::array<int, kDim> vertex;     // point indices
  std::array<int, kDim> neighbour;  // neighbour[k]: the facet across the ridge opposite vertex[k]
  std::array<double, kDim> normal;  // unit outward normal
  double offset = 0.0;              // facet plane: normal . y = offset, hull: normal . y <= offset
  std::uint64_t mask = 0;           // bit set of the vertices
  int visible_mark = -1;            // the insertion step that found it visible
  bool alive = false;
};

struct RidgeEnd {
  std::uint64_t ridge;  // vertex mask of the ridge (includes the new point)
  int facet;
  int slot;
};

struct Scratch {
  std::vector<Facet> facets;
  std::vector<int> free_slots, visible, stack, fresh;
  std::vector<RidgeEnd> ends;
  std::vector<std::pair<int, int>> table;
  int stamp = 0;
};

double dot6(const std::array<double, kDim>& a, const double* b) {
  double s = 0.0;
  for (int i = 0; i < kDim; ++i) s += a[static_cast<std::size_t>(i)] * b[i];
  return s;
}

}  // namespace

std::optional<double> fast_hull_min_facet_distance(
    const Eigen::Ref<const Eigen::Matrix<double, 6, Eigen::Dynamic>>& points_in, const Eigen::Matrix<double, 6, 1>& x,
    double relative_tolerance, FastHullStats* stats) {
  const int n = static_cast<int>(points_in.cols());
  if (n < kDim + 1 || n > kMaxPoints) return std::nullopt;
  // Work relative to the centroid: better conditioned, and the centroid is interior once the hull is 6-D.
  const Eigen::Matrix<double, 6, 1> centroid = points_in.rowwise().mean();
  Eigen::Matrix<double, 6, Eigen::Dynamic> pts = points_in.colwise() - centroid;
  const double scale = pts.colwise().norm().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) return std::nullopt;
  const double tol = relative_tolerance * scale;
  auto point = [&](int i) { return pts.col(i).data(); };

  // Initial simplex: greedily the points farthest from the affine hull of those chosen.
  std::array<int, kDim + 1> simplex{};
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  {
    int first = 0;
    pts.colwise().squaredNorm().maxCoeff(&first);
    simplex[0] = first;
    used[static_cast<std::size_t>(first)] = 1;
    Eigen::Matrix<double, 6, 6> basis;
    for (int k = 1; k <= kDim; ++k) {
      int best = -1;
      double best_distance = -1.0;
      Eigen::Matrix<double, 6, 1> best_residual;
      for (int j = 0; j < n; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        Eigen::Matrix<double, 6, 1> r = pts.col(j) - pts.col(first);
        r -= basis.leftCols(k - 1) * (basis.leftCols(k - 1).transpose() * r);
        const double distance = r.norm();
        if (distance > best_distance) best_distance = distance, best = j, best_residual = r;
      }
      if (best < 0 || best_distance <= 1e3 * tol) return std::nullopt;  // flat: not full-dimensional
      basis.col(k - 1) = best_residual / best_distance;
      simplex[static_cast<std::size_t>(k)] = best;
      used[static_cast<std::size_t>(best)] = 1;
    }
  }
  Eigen::Matrix<double, 6, 1> inside = Eigen::Matrix<double, 6, 1>::Zero();
  for (int v : simplex) inside += pts.col(v);
  inside /= kDim + 1;

  // Scratch space, one set per thread, kept between calls (no allocation in the steady state).
  thread_local Scratch scratch;
  std::vector<Facet>& facets = scratch.facets;
  std::vector<int>& free_slots = scratch.free_slots;
  facets.clear();
  free_slots.clear();
  auto new_facet = [&]() -> int {
    if (!free_slots.empty()) {
      const int id = free_slots.back();
      free_slots.pop_back();
      return id;
    }
    facets.emplace_back();
    return static_cast<int>(facets.size()) - 1;
  };
  int created = 0;

  Eigen::Matrix<double, 6, 6> edges;
  for (int k = 0; k < kDim; ++k) edges.col(k) = pts.col(simplex[static_cast<std::size_t>(k + 1)]) - pts.col(simplex[0]);
  const Eigen::Matrix<double, 6, 6> simplex_inverse = edges.partialPivLu().inverse();

  // The simplex's facets: facet i omits simplex vertex i; its neighbour opposite vertex j is facet j.
  for (int i = 0; i <= kDim; ++i) {
    Facet f;
    int slot = 0;
    for (int j = 0; j <= kDim; ++j) {
      if (j == i) continue;
      f.vertex[static_cast<std::size_t>(slot)] = simplex[static_cast<std::size_t>(j)];
      f.neighbour[static_cast<std::size_t>(slot)] = j;
      f.mask |= std::uint64_t{1} << simplex[static_cast<std::size_t>(j)];
      ++slot;
    }
    // Plane of the facet from the inverse of D = [s_1 - s_0, ..., s_6 - s_0]: row r of D^-1 is orthogonal to
    // every edge s_j - s_0 but the r-th, so it is the normal of the facet omitting s_(r+1); the facet omitting
    // s_0 has the sum of the rows (orthogonal to s_j - s_1 for all j >= 2).
    Eigen::Matrix<double, 6, 1> normal =
        i == 0 ? Eigen::Matrix<double, 6, 1>(simplex_inverse.colwise().sum().transpose())
               : Eigen::Matrix<double, 6, 1>(simplex_inverse.row(i - 1).transpose());
    normal.normalize();
    double offset = normal.dot(pts.col(f.vertex[0]));
    if (normal.dot(inside) > offset) normal = -normal, offset = -offset;
    for (int k = 0; k < kDim; ++k) f.normal[static_cast<std::size_t>(k)] = normal[k];
    f.offset = offset;
    f.alive = true;
    facets.push_back(f);
    ++created;
  }

  // Insertion order: farthest from the centroid first (the outer points make most others interior early).
  std::vector<int> order;
  for (int j = 0; j < n; ++j)
    if (!used[static_cast<std::size_t>(j)]) order.push_back(j);
  const Eigen::RowVectorXd norms = pts.colwise().squaredNorm();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return norms[a] > norms[b]; });

  // Outside sets (as in Quickhull): each pending point is assigned to one live facet it is beyond; when that
  // facet dies the point is re-tested against the new facets only, and dropped (interior) if beyond none.
  std::vector<int> assigned(static_cast<std::size_t>(n), -1);
  for (int j : order) {
    for (int id = 0; id <= kDim; ++id) {
      if (dot6(facets[static_cast<std::size_t>(id)].normal, point(j)) - facets[static_cast<std::size_t>(id)].offset > tol) {
        assigned[static_cast<std::size_t>(j)] = id;
        break;
      }
    }
  }

  std::vector<int>& visible = scratch.visible;
  std::vector<int>& stack = scratch.stack;
  std::vector<int>& fresh = scratch.fresh;
  std::vector<RidgeEnd>& ends = scratch.ends;
  std::vector<std::pair<int, int>>& table = scratch.table;  // (stamp, end index)
  int& stamp = scratch.stamp;
  for (int step = 0; step < static_cast<int>(order.size()); ++step) {
    const int p = order[static_cast<std::size_t>(step)];
    const double* y = point(p);
    const int start = assigned[static_cast<std::size_t>(p)];  // a live facet that p is beyond, if any
    if (start < 0) continue;  // inside (or within tolerance of) the current hull
    // All facets p is beyond, connected to the first (depth-first over neighbours).
    visible.clear();
    stack.assign(1, start);
    facets[static_cast<std::size_t>(start)].visible_mark = step;
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      visible.push_back(id);
      for (int g : facets[static_cast<std::size_t>(id)].neighbour) {
        Facet& other = facets[static_cast<std::size_t>(g)];
        if (other.visible_mark == step) continue;
        if (dot6(other.normal, y) - other.offset > tol) {
          other.visible_mark = step;
          stack.push_back(g);
        }
      }
    }
    // New facets on the horizon: ridge (visible f, hidden g) + p, in the pencil of f and g.
    fresh.clear();
    ends.clear();
    for (int id : visible) {
      for (int k = 0; k < kDim; ++k) {
        const int g = facets[static_cast<std::size_t>(id)].neighbour[static_cast<std::size_t>(k)];
        if (facets[static_cast<std::size_t>(g)].visible_mark == step) continue;
        const int nf = new_facet();
        Facet& f = facets[static_cast<std::size_t>(id)];  // (re)fetched: new_facet may reallocate
        Facet& h = facets[static_cast<std::size_t>(g)];
        Facet& made = facets[static_cast<std::size_t>(nf)];
        const double df = dot6(f.normal, y) - f.offset;  // > tol
        const double dg = dot6(h.normal, y) - h.offset;  // <= tol
        const double a = df, b = -dg;                     // h_new = a h_g + b h_f, both weights >= 0 (dg may be
                                                          // slightly positive within tolerance)
        std::array<double, kDim> normal;
        double length2 = 0.0;
        for (int i = 0; i < kDim; ++i) {
          normal[static_cast<std::size_t>(i)] =
              a * h.normal[static_cast<std::size_t>(i)] + b * f.normal[static_cast<std::size_t>(i)];
          length2 += normal[static_cast<std::size_t>(i)] * normal[static_cast<std::size_t>(i)];
        }
        const double inv = 1.0 / std::sqrt(length2);
        for (double& c : normal) c *= inv;
        made.normal = normal;
        made.offset = (a * h.offset + b * f.offset) * inv;
        made.vertex = f.vertex;
        made.vertex[static_cast<std::size_t>(k)] = p;
        made.mask = (f.mask & ~(std::uint64_t{1} << f.vertex[static_cast<std::size_t>(k)])) | (std::uint64_t{1} << p);
        made.neighbour.fill(-1);
        made.neighbour[static_cast<std::size_t>(k)] = g;
        made.visible_mark = -1;
        made.alive = true;
        for (int& back : h.neighbour)
          if (back == id) back = nf;
        for (int j = 0; j < kDim; ++j)
          if (j != k) ends.push_back({made.mask & ~(std::uint64_t{1} << made.vertex[static_cast<std::size_t>(j)]), nf, j});
        fresh.push_back(nf);
        ++created;
      }
    }
    // Glue the new facets to each other: each ridge through p is shared by exactly two of them (an open-
    // addressing table keyed by the ridge's vertex mask; a key seen twice is a matched pair).
    if (ends.size() % 2 != 0) return std::nullopt;  // broken horizon (numerical trouble)
    std::size_t capacity = 16;
    while (capacity < 2 * ends.size()) capacity *= 2;
    if (table.size() < capacity || stamp == std::numeric_limits<int>::max()) table.assign(std::max(capacity, table.size()), {0, -1}), stamp = 0;
    ++stamp;
    std::size_t matched = 0;
    for (int e = 0; e < static_cast<int>(ends.size()); ++e) {
      const std::uint64_t key = ends[static_cast<std::size_t>(e)].ridge;
      std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & (capacity - 1);
      while (true) {
        auto& [cell_stamp, cell] = table[slot];
        if (cell_stamp != stamp) {
          cell_stamp = stamp;
          cell = e;
          break;
        }
        const RidgeEnd& other = ends[static_cast<std::size_t>(cell)];
        if (other.ridge == key && other.facet >= 0) {
          const RidgeEnd& mine = ends[static_cast<std::size_t>(e)];
          facets[static_cast<std::size_t>(mine.facet)].neighbour[static_cast<std::size_t>(mine.slot)] = other.facet;
          facets[static_cast<std::size_t>(other.facet)].neighbour[static_cast<std::size_t>(other.slot)] = mine.facet;
          ends[static_cast<std::size_t>(cell)].facet = -1;  // used up: a third end with this ridge is an error
          ++matched;
          break;
        }
        slot = (slot + 1) & (capacity - 1);
      }
    }
    if (2 * matched != ends.size()) return std::nullopt;  // broken horizon (numerical trouble)
    // Points whose facet died (visible facets only) move to a new facet they are beyond, or become interior.
    assigned[static_cast<std::size_t>(p)] = -1;
    for (int s2 = step + 1; s2 < static_cast<int>(order.size()); ++s2) {
      const int q = order[static_cast<std::size_t>(s2)];
      const int at = assigned[static_cast<std::size_t>(q)];
      if (at < 0 || facets[static_cast<std::size_t>(at)].visible_mark != step) continue;
      assigned[static_cast<std::size_t>(q)] = -1;
      for (int nf : fresh) {
        const Facet& f = facets[static_cast<std::size_t>(nf)];
        if (dot6(f.normal, point(q)) - f.offset > tol) {
          assigned[static_cast<std::size_t>(q)] = nf;
          break;
        }
      }
    }
    for (int id : visible) {
      facets[static_cast<std::size_t>(id)].alive = false;
      free_slots.push_back(id);
    }
    // Freed slots must not be taken for "visible" by a later step's marks.
    for (int id : visible) facets[static_cast<std::size_t>(id)].visible_mark = -1;
  }

  const Eigen::Matrix<double, 6, 1> query = x - centroid;
  double best = std::numeric_limits<double>::infinity();
  int alive = 0;
  for (const Facet& f : facets) {
    if (!f.alive) continue;
    ++alive;
    best = std::min(best, f.offset - dot6(f.normal, query.data()));
  }
  if (stats) stats->facets = alive, stats->facets_created = created;
  return best;
}

}  // namespace graspsim
