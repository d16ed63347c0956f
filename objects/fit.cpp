// Enclosing-primitive fits. Every fit works on the vertices of the mesh's convex hull (an enclosing convex shape
// encloses the mesh iff it encloses its hull), tries a set of candidate orientations and refines the best few by a
// pattern search over rotations:
//   - candidate axes: the area-weighted principal axes of the surface, the mesh frame's axes, and the normals of
//     the largest hull faces (a fitted box, cylinder or cone almost always has a face flush with a hull face:
//     O'Rourke's result for boxes, the cap of a cylinder or the base of a cone);
//   - box: for each candidate axis the minimum-area rectangle of the projection (one hull-edge direction flush);
//   - sphere: the exact minimum enclosing ball (Welzl);
//   - cylinder: per axis, the minimum enclosing circle of the projection times the extent along the axis;
//   - cone: per signed axis (towards the apex), the axis line through the projection's minimum enclosing circle
//     centre, then the exact minimum-volume cone about that line (a 2-D problem over the upper hull of the
//     points' (height, radial distance), solved in closed form per hull vertex).
// Over 500 lines for a reason: the four fits share the hull, the candidate axes, the 2-D enclosing-circle and
// rectangle routines and the rotation refinement; apart, each file would need most of the others.
#include "objects/fit.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

namespace graspsim {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMinDimension = 1e-9;  // [m]: keeps a fitted primitive of a flat mesh valid

struct HullFace {
  Vector3d normal;
  double area;
};

struct ConvexHull {
  std::vector<Vector3d> vertices;
  std::vector<HullFace> faces;  // hull facets (triangles: Qhull runs with joggled input)
  double volume = 0.0;          // [m^3], 0 when the hull is degenerate
  // At most kSearchPoints of the vertices, evenly strided: orientation searches run on these (a finely tessellated
  // round object has tens of thousands of hull vertices), final fits on all vertices, so fits always enclose.
  std::vector<Vector3d> search;
};
constexpr size_t kSearchPoints = 2000;

// Convex hull through reentrant Qhull. Falls back to all vertices (and no faces) for flat or degenerate input.
ConvexHull convex_hull(const std::vector<Vector3d>& points) {
  ConvexHull hull;
  if (points.size() >= 4) {
    std::vector<coordT> coords(3 * points.size());
    for (size_t i = 0; i < points.size(); ++i)
      for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];
    qhT qh_storage;
    qhT* qh = &qh_storage;
    static FILE* sink = std::fopen("/dev/null", "w");  // Qhull prints precision warnings; we fall back instead
    QHULL_LIB_CHECK
    qh_zero(qh, sink);
    // QJ (joggled input, simplicial output) instead of merging coplanar facets: merging is quadratic on the
    // thousands of coplanar points of a finely tessellated cap; we cluster facet normals ourselves anyway.
    // The joggle draws from Qhull's own per-instance generator, seeded with 1 unless QRn is given: deterministic.
    char flags[] = "qhull QJ";
    const int exitcode = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, flags,
                                      nullptr, sink);
    if (exitcode == 0) {
      qh_getarea(qh, qh->facet_list);
      hull.volume = qh->totvol;
      facetT* facet;
      vertexT* vertex;
      FORALLfacets {
        hull.faces.push_back({Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]), facet->f.area});
      }
      FORALLvertices {
        const int id = qh_pointid(qh, vertex->point);
        if (id >= 0 && id < static_cast<int>(points.size())) hull.vertices.push_back(points[id]);
      }
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong, totlong;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (exitcode != 0) hull = ConvexHull{};
  }
  if (hull.vertices.size() < 4) hull = ConvexHull{points, {}, 0.0, {}};
  // A flat mesh comes back as a sliver of joggle-sized volume: call it flat.
  Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
  for (const Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!points.empty() && !(hull.volume > 1e-9 * std::pow((hi - lo).norm(), 3))) hull.volume = 0.0;
  // Qhull's vertex list order depends only on the input, but sort anyway so that fits never depend on it.
  std::sort(hull.vertices.begin(), hull.vertices.end(), [](const Vector3d& a, const Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  const size_t stride = (hull.vertices.size() + kSearchPoints - 1) / kSearchPoints;
  for (size_t i = 0; i < hull.vertices.size(); i += stride) hull.search.push_back(hull.vertices[i]);
  return hull;
}

// Orthonormal basis (u, v) of the plane perpendicular to unit a, deterministic in a.
void plane_basis(const Vector3d& a, Vector3d& u, Vector3d& v) {
  int least = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(a[k]) < std::abs(a[least])) least = k;
  u = Vector3d::Unit(least).cross(a).normalized();
  v = a.cross(u);
}

// ---- minimum enclosing circle and ball (Welzl, iterative, on a fixed-seed shuffle: deterministic) ----

struct Circle {
  Vector2d centre;
  double radius;
};

bool outside(const Circle& c, const Vector2d& p) { return (p - c.centre).norm() > c.radius * (1 + 1e-12) + 1e-15; }

Circle circle_of(const Vector2d& a, const Vector2d& b) { return {(a + b) / 2, (a - b).norm() / 2}; }

Circle circle_of(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const Vector2d ab = b - a, ac = c - a;
  const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
  if (std::abs(d) < 1e-300) {  // collinear: the widest pair
    Circle best = circle_of(a, b);
    for (const Circle& other : {circle_of(a, c), circle_of(b, c)})
      if (other.radius > best.radius) best = other;
    return best;
  }
  const Vector2d centre = a + Vector2d(ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm(),
                                       ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d;
  return {centre, std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()})};
}

Circle min_enclosing_circle(std::vector<Vector2d> p) {
  std::mt19937_64 rng(0x5eed);
  std::shuffle(p.begin(), p.end(), rng);
  Circle c{p[0], 0.0};
  for (size_t i = 1; i < p.size(); ++i) {
    if (!outside(c, p[i])) continue;
    c = {p[i], 0.0};
    for (size_t j = 0; j < i; ++j) {
      if (!outside(c, p[j])) continue;
      c = circle_of(p[i], p[j]);
      for (size_t k = 0; k < j; ++k)
        if (outside(c, p[k])) c = circle_of(p[i], p[j], p[k]);
    }
  }
  double r = 0.0;  // exact enclosure whatever rounding did
  for (const Vector2d& q : p) r = std::max(r, (q - c.centre).norm());
  c.radius = r;
  return c;
}

struct Ball {
  Vector3d centre;
  double radius;
};

bool outside(const Ball& b, const Vector3d& p) { return (p - b.centre).norm() > b.radius * (1 + 1e-12) + 1e-15; }

Ball ball_of(const Vector3d& a, const Vector3d& b) { return {(a + b) / 2, (a - b).norm() / 2}; }

Ball ball_of(const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (n2 < 1e-300) {
    Ball best = ball_of(a, b);
    for (const Ball& other : {ball_of(a, c), ball_of(b, c)})
      if (other.radius > best.radius) best = other;
    return best;
  }
  const Vector3d centre = a + (ab.squaredNorm() * ac - ac.squaredNorm() * ab).cross(n) / (2 * n2);
  return {centre, std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()})};
}

Ball ball_of(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& d) {
  Matrix3d m;
  m.row(0) = (b - a).transpose();
  m.row(1) = (c - a).transpose();
  m.row(2) = (d - a).transpose();
  const Vector3d rhs(0.5 * (b - a).squaredNorm(), 0.5 * (c - a).squaredNorm(), 0.5 * (d - a).squaredNorm());
  const double det = m.determinant();
  const double scale = (b - a).norm() * (c - a).norm() * (d - a).norm();
  if (!(std::abs(det) > 1e-12 * scale)) {  // coplanar: the largest of the circumscribed 3-point balls
    Ball best = ball_of(a, b, c);
    for (const Ball& other : {ball_of(a, b, d), ball_of(a, c, d), ball_of(b, c, d)})
      if (other.radius > best.radius) best = other;
    return best;
  }
  const Vector3d centre = a + m.partialPivLu().solve(rhs);
  return {centre, std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm(), (d - centre).norm()})};
}

Ball min_enclosing_ball(std::vector<Vector3d> p) {
  std::mt19937_64 rng(0x5eed);
  std::shuffle(p.begin(), p.end(), rng);
  Ball s{p[0], 0.0};
  for (size_t i = 1; i < p.size(); ++i) {
    if (!outside(s, p[i])) continue;
    s = {p[i], 0.0};
    for (size_t j = 0; j < i; ++j) {
      if (!outside(s, p[j])) continue;
      s = ball_of(p[i], p[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!outside(s, p[k])) continue;
        s = ball_of(p[i], p[j], p[k]);
        for (size_t l = 0; l < k; ++l)
          if (outside(s, p[l])) s = ball_of(p[i], p[j], p[k], p[l]);
      }
    }
  }
  double r = 0.0;
  for (const Vector3d& q : p) r = std::max(r, (q - s.centre).norm());
  s.radius = r;
  return s;
}

// ---- 2-D convex hull (Andrew's monotone chain), counter-clockwise ----

double cross2(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

std::vector<Vector2d> convex_hull_2d(std::vector<Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// ---- fits for a given orientation ----

struct BoxFit {
  Matrix3d R;  // columns: box axes in the mesh frame
  Vector3d lo, hi;
  double volume;
};

BoxFit box_for_frame(const std::vector<Vector3d>& points, const Matrix3d& R) {
  Vector3d lo = Vector3d::Constant(kInf), hi = Vector3d::Constant(-kInf);
  for (const Vector3d& p : points) {
    const Vector3d q = R.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return {R, lo, hi, (hi - lo).prod()};
}

// Box with one axis along a: the minimum-area rectangle of the projection has a side flush with a hull edge.
BoxFit box_for_axis(const std::vector<Vector3d>& points, const Vector3d& a) {
  Vector3d u, v;
  plane_basis(a, u, v);
  std::vector<Vector2d> flat;
  flat.reserve(points.size());
  for (const Vector3d& p : points) flat.emplace_back(p.dot(u), p.dot(v));
  const std::vector<Vector2d> hull = convex_hull_2d(std::move(flat));
  double best_area = kInf;
  Vector2d best_dir(1, 0);
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vector2d edge = hull[(i + 1) % hull.size()] - hull[i];
    if (edge.squaredNorm() == 0.0) continue;
    const Vector2d e = edge.normalized(), f(-e.y(), e.x());
    double lo_e = kInf, hi_e = -kInf, lo_f = kInf, hi_f = -kInf;
    for (const Vector2d& q : hull) {
      lo_e = std::min(lo_e, q.dot(e));
      hi_e = std::max(hi_e, q.dot(e));
      lo_f = std::min(lo_f, q.dot(f));
      hi_f = std::max(hi_f, q.dot(f));
    }
    const double area = (hi_e - lo_e) * (hi_f - lo_f);
    if (area < best_area) {
      best_area = area;
      best_dir = e;
    }
  }
  Matrix3d R;
  R.col(0) = best_dir.x() * u + best_dir.y() * v;
  R.col(2) = a;
  R.col(1) = a.cross(R.col(0));
  return box_for_frame(points, R);
}

struct AxisFit {
  Vector3d axis;       // unit; for a cone, towards the apex
  Vector2d centre_uv;  // axis line in the (u, v) basis of plane_basis(axis)
  double z_lo, z_hi;   // extent along the axis (cone: base plane and apex)
  double radius;       // cylinder radius or cone base radius
  double volume;
};

AxisFit cylinder_for_axis(const std::vector<Vector3d>& points, const Vector3d& a) {
  Vector3d u, v;
  plane_basis(a, u, v);
  std::vector<Vector2d> flat;
  flat.reserve(points.size());
  double lo = kInf, hi = -kInf;
  for (const Vector3d& p : points) {
    flat.emplace_back(p.dot(u), p.dot(v));
    lo = std::min(lo, p.dot(a));
    hi = std::max(hi, p.dot(a));
  }
  const Circle c = min_enclosing_circle(std::move(flat));
  return {a, c.centre, lo, hi, c.radius, std::numbers::pi * c.radius * c.radius * (hi - lo)};
}

// Minimum-volume cone about a fixed axis line, apex towards +a, base plane through the lowest point. With slope
// k = R / H and the cone's side line rho = k (z_apex - z) supporting the upper hull of the points (z, rho) at
// vertex (z_j, rho_j): V(k) = pi/3 (k a + b)^3 / k with a = z_j - z_min, b = rho_j, minimal at k = b / (2 a)
// (apex at three times the vertex height: the classic cone about a cylinder), clamped to the slopes for which
// the line supports the hull at that vertex.
AxisFit cone_for_axis(const std::vector<Vector3d>& points, const Vector3d& a) {
  Vector3d u, v;
  plane_basis(a, u, v);
  std::vector<Vector2d> flat;
  flat.reserve(points.size());
  for (const Vector3d& p : points) flat.emplace_back(p.dot(u), p.dot(v));
  const Vector2d centre = min_enclosing_circle(flat).centre;
  std::vector<Vector2d> zr;  // (z, rho)
  zr.reserve(points.size());
  double z_min = kInf;
  for (size_t i = 0; i < points.size(); ++i) {
    zr.emplace_back(points[i].dot(a), (flat[i] - centre).norm());
    z_min = std::min(z_min, zr.back().x());
  }
  std::sort(zr.begin(), zr.end(),
            [](const Vector2d& p, const Vector2d& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); });
  std::vector<Vector2d> upper;
  for (const Vector2d& p : zr) {
    while (upper.size() >= 2 && cross2(upper[upper.size() - 2], upper.back(), p) >= 0) upper.pop_back();
    upper.push_back(p);
  }
  auto slope = [](const Vector2d& p, const Vector2d& q) {
    const double dz = q.x() - p.x();
    return dz > 0 ? (q.y() - p.y()) / dz : (q.y() >= p.y() ? kInf : -kInf);
  };
  AxisFit best{a, centre, z_min, z_min, 0.0, kInf};
  for (size_t j = 0; j < upper.size(); ++j) {
    const double s_left = j == 0 ? kInf : slope(upper[j - 1], upper[j]);
    const double s_right = j + 1 == upper.size() ? -kInf : slope(upper[j], upper[j + 1]);
    const double k_lo = std::max(-s_left, 1e-12), k_hi = -s_right;
    if (!(k_lo <= k_hi)) continue;
    const double height = upper[j].x() - z_min, rho = upper[j].y();
    double k = height > 0 ? rho / (2 * height) : kInf;
    k = std::clamp(k, k_lo, k_hi);
    if (!std::isfinite(k)) continue;
    const double H = height + rho / k;
    const double volume = std::numbers::pi / 3 * k * k * H * H * H;
    if (volume < best.volume) best = {a, centre, z_min, z_min + H, k * H, volume};
  }
  if (!std::isfinite(best.volume)) {  // every point on the axis: a needle
    double z_max = z_min;
    for (const Vector2d& p : zr) z_max = std::max(z_max, p.x());
    best = {a, centre, z_min, z_max, 0.0, 0.0};
  }
  return best;
}

// ---- candidate orientations and refinement ----

Matrix3d surface_principal_axes(const TriangleMesh& mesh) {
  // Area-weighted covariance of the surface: insensitive to how finely each part is tessellated.
  double area = 0.0;
  Vector3d first = Vector3d::Zero();
  Matrix3d second = Matrix3d::Zero();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double A = 0.5 * (b - a).cross(c - a).norm();
    const Vector3d s = a + b + c;
    area += A;
    first += A / 3 * s;
    second += A / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(area > 0)) return Matrix3d::Identity();
  const Vector3d mean = first / area;
  const Matrix3d covariance = second / area - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Matrix3d> solver(covariance);
  Matrix3d R = solver.eigenvectors();
  if (R.determinant() < 0) R.col(0) = -R.col(0);
  return R;
}

std::vector<Vector3d> candidate_axes(const TriangleMesh& mesh, const ConvexHull& hull) {
  std::vector<Vector3d> axes;
  auto add = [&](const Vector3d& axis) {
    const Vector3d a = axis.normalized();
    if (!a.allFinite()) return;
    for (const Vector3d& b : axes)
      if (std::abs(a.dot(b)) > std::cos(0.5 * std::numbers::pi / 180)) return;
    axes.push_back(a);
  };
  const Matrix3d pca = surface_principal_axes(mesh);
  for (int k = 0; k < 3; ++k) add(Vector3d::Unit(k));
  for (int k = 2; k >= 0; --k) add(pca.col(k));
  // Hull faces clustered by (unsigned) normal direction, largest total area first.
  std::vector<HullFace> faces = hull.faces;
  std::stable_sort(faces.begin(), faces.end(), [](const HullFace& x, const HullFace& y) { return x.area > y.area; });
  std::vector<HullFace> clusters;
  const double same = std::cos(2.0 * std::numbers::pi / 180);
  for (const HullFace& f : faces) {
    bool merged = false;
    for (HullFace& c : clusters)
      if (std::abs(c.normal.dot(f.normal)) > same) {
        c.area += f.area;
        merged = true;
        break;
      }
    if (!merged && clusters.size() < 64) clusters.push_back(f);
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const HullFace& x, const HullFace& y) { return x.area > y.area; });
  for (size_t i = 0; i < clusters.size() && i < 16; ++i) add(clusters[i].normal);
  return axes;
}

// Pattern search over small rotations R <- Rot(+-step about R's column k) R, halving the step when nothing
// improves. axes: which columns to rotate about (an axis-only objective needs columns 0 and 1).
template <class Objective>
Matrix3d refine_rotation(Matrix3d R, const Objective& objective, std::initializer_list<int> axes) {
  double best = objective(R);
  double step = 2.0 * std::numbers::pi / 180;
  for (int iteration = 0; iteration < 100 && step > 0.01 * std::numbers::pi / 180; ++iteration) {
    bool improved = false;
    for (int k : axes)
      for (double sign : {1.0, -1.0}) {
        const Matrix3d trial = Eigen::AngleAxisd(sign * step, R.col(k)).toRotationMatrix() * R;
        const double value = objective(trial);
        if (value < best * (1 - 1e-12)) {
          best = value;
          R = trial;
          improved = true;
        }
      }
    if (!improved) step /= 2;
  }
  return R;
}

Matrix3d frame_with_z(const Vector3d& z) {
  Vector3d u, v;
  plane_basis(z, u, v);
  Matrix3d R;
  R << u, v, z;
  return R;
}

// Primitive frame conventions, so that fits are predictable: z is the primitive's axis (box: the box axis most
// aligned with the mesh's z, pointing up); x is the mesh's x projected on the plane normal to z (or the mesh's y
// when x is parallel to z).
Matrix3d conventional_frame(const Vector3d& z_axis) {
  Vector3d x = Vector3d::UnitX() - Vector3d::UnitX().dot(z_axis) * z_axis;
  if (x.norm() < 1e-6) x = Vector3d::UnitY() - Vector3d::UnitY().dot(z_axis) * z_axis;
  x.normalize();
  Matrix3d R;
  R << x, z_axis.cross(x), z_axis;
  return R;
}

// Sign convention for an unsigned axis: positive z component (then x, then y) so the fit reads "upright".
Vector3d upright(Vector3d a) {
  for (int k : {2, 0, 1}) {
    if (a[k] > 1e-9) return a;
    if (a[k] < -1e-9) return -a;
  }
  return a;
}

Primitive make_box(const BoxFit& fit) {
  // Pick the box axis most aligned with mesh z as the primitive's z, then mesh x as x.
  int z = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(fit.R(2, k)) > std::abs(fit.R(2, z))) z = k;
  int x = (z + 1) % 3, y = (z + 2) % 3;
  if (std::abs(fit.R(0, y)) > std::abs(fit.R(0, x))) std::swap(x, y);
  const Vector3d half = (fit.hi - fit.lo) / 2, mid = (fit.hi + fit.lo) / 2;
  Matrix3d R;
  R.col(2) = upright(fit.R.col(z));
  R.col(0) = fit.R(0, x) < 0 ? Vector3d(-fit.R.col(x)) : Vector3d(fit.R.col(x));
  R.col(1) = R.col(2).cross(R.col(0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R;
  pose.translation() = fit.R * mid;
  return Primitive::box(Vector3d(std::max(half[x], kMinDimension), std::max(half[y], kMinDimension),
                                 std::max(half[z], kMinDimension)),
                        pose);
}

Primitive make_axial(PrimitiveKind kind, const AxisFit& fit) {
  Vector3d u, v;
  plane_basis(fit.axis, u, v);
  const Vector3d line_point = fit.centre_uv.x() * u + fit.centre_uv.y() * v;
  const double height = std::max(fit.z_hi - fit.z_lo, kMinDimension);
  const double radius = std::max(fit.radius, kMinDimension);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Vector3d z = kind == PrimitiveKind::cone ? fit.axis : upright(fit.axis);
  pose.linear() = conventional_frame(z);
  pose.translation() = line_point + (fit.z_lo + fit.z_hi) / 2 * fit.axis;
  return kind == PrimitiveKind::cone ? Primitive::cone(radius, height, pose)
                                     : Primitive::cylinder(radius, height, pose);
}

Primitive fit_box(const TriangleMesh& mesh, const ConvexHull& hull, const std::vector<Vector3d>& axes) {
  const auto& pts = hull.search;
  std::vector<BoxFit> candidates;
  candidates.push_back(box_for_frame(pts, Matrix3d::Identity()));
  candidates.push_back(box_for_frame(pts, surface_principal_axes(mesh)));
  for (const Vector3d& a : axes) candidates.push_back(box_for_axis(pts, a));
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const BoxFit& x, const BoxFit& y) { return x.volume < y.volume; });
  BoxFit best = box_for_frame(hull.vertices, candidates.front().R);
  for (size_t i = 0; i < candidates.size() && i < 2; ++i) {
    const Matrix3d R = refine_rotation(
        candidates[i].R, [&](const Matrix3d& trial) { return box_for_frame(pts, trial).volume; }, {0, 1, 2});
    const BoxFit refined = box_for_frame(hull.vertices, R);
    if (refined.volume < best.volume) best = refined;
  }
  return make_box(best);
}

template <class AxisFitter>
AxisFit fit_axial(const ConvexHull& hull, const std::vector<Vector3d>& axes, bool signed_axis,
                  const AxisFitter& fitter) {
  const auto& pts = hull.search;
  std::vector<AxisFit> candidates;
  for (const Vector3d& a : axes) {
    candidates.push_back(fitter(pts, a));
    if (signed_axis) candidates.push_back(fitter(pts, -a));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const AxisFit& x, const AxisFit& y) { return x.volume < y.volume; });
  AxisFit best = fitter(hull.vertices, candidates.front().axis);
  for (size_t i = 0; i < candidates.size() && i < 2; ++i) {
    const Matrix3d R = refine_rotation(
        frame_with_z(candidates[i].axis),
        [&](const Matrix3d& trial) { return fitter(pts, Vector3d(trial.col(2))).volume; }, {0, 1});
    const AxisFit refined = fitter(hull.vertices, R.col(2));
    if (refined.volume < best.volume) best = refined;
  }
  return best;
}

PrimitiveFit score(const TriangleMesh& mesh, const ConvexHull& hull, const Primitive& primitive) {
  const double primitive_volume = volume(primitive);
  auto ratio = [&](double v) { return primitive_volume > 0 ? std::clamp(v / primitive_volume, 0.0, 1.0) : 0.0; };
  PrimitiveFit fit;
  fit.primitive = primitive;
  fit.score = ratio(hull.volume);
  fit.volume_ratio = ratio(mesh_volume(mesh));
  return fit;
}

PrimitiveFit fit_with_hull(const TriangleMesh& mesh, const ConvexHull& hull, const std::vector<Vector3d>& axes,
                           PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::box: return score(mesh, hull, fit_box(mesh, hull, axes));
    case PrimitiveKind::sphere: {
      const Ball ball = min_enclosing_ball(hull.vertices);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // mesh axes: a sphere has no axis of its own
      pose.translation() = ball.centre;
      return score(mesh, hull, Primitive::sphere(std::max(ball.radius, kMinDimension), pose));
    }
    case PrimitiveKind::cylinder:
      return score(mesh, hull, make_axial(kind, fit_axial(hull, axes, false, cylinder_for_axis)));
    case PrimitiveKind::cone:
      return score(mesh, hull, make_axial(kind, fit_axial(hull, axes, true, cone_for_axis)));
  }
  return {};
}

void require_vertices(const TriangleMesh& mesh) {
  if (mesh.vertices.empty() || mesh.triangles.empty())
    throw std::invalid_argument("fit_primitive: empty mesh " + mesh.source);
}

}  // namespace

double mesh_volume(const TriangleMesh& mesh) {
  // Relative to the centroid of the vertices: the same sum, far less cancellation for meshes away from the origin.
  Vector3d c = Vector3d::Zero();
  for (const Vector3d& v : mesh.vertices) c += v;
  if (!mesh.vertices.empty()) c /= static_cast<double>(mesh.vertices.size());
  double six_v = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles)
    six_v += (mesh.vertices[t[0]] - c).dot((mesh.vertices[t[1]] - c).cross(mesh.vertices[t[2]] - c));
  return std::abs(six_v) / 6.0;
}

PrimitiveFit fit_primitive(const TriangleMesh& mesh, PrimitiveKind kind) {
  require_vertices(mesh);
  const ConvexHull hull = convex_hull(mesh.vertices);
  return fit_with_hull(mesh, hull, candidate_axes(mesh, hull), kind);
}

BestFit fit_best_primitive(const TriangleMesh& mesh) {
  require_vertices(mesh);
  const ConvexHull hull = convex_hull(mesh.vertices);
  const std::vector<Vector3d> axes = candidate_axes(mesh, hull);
  BestFit result;
  for (PrimitiveKind kind : kAllPrimitiveKinds) {
    result.all.push_back(fit_with_hull(mesh, hull, axes, kind));
    if (result.all.size() == 1 || result.all.back().score > result.best.score) result.best = result.all.back();
  }
  return result;
}

}  // namespace graspsim
