#include "sim/shapes.hpp"

#include <LinearMath/btConvexHullComputer.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "HACD/hacdHACD.h"

namespace graspsim {

std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> out;
  if (points.size() < 4) return points;
  btConvexHullComputer hull;
  hull.compute(points.data()->data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()), 0.0,
               0.0);
  out.reserve(hull.vertices.size());
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const btVector3& v = hull.vertices[i];
    out.emplace_back(v.x(), v.y(), v.z());
  }
  return out;
}

TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points) {
  TriangleMesh mesh;
  if (points.size() < 4) return mesh;
  btConvexHullComputer hull;
  hull.compute(points.data()->data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()), 0.0,
               0.0);
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const btVector3& v = hull.vertices[i];
    mesh.vertices.emplace_back(v.x(), v.y(), v.z());
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    // Walk the face's edge ring and fan-triangulate it (faces are counter-clockwise seen from outside).
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    const btConvexHullComputer::Edge* edge = start->getNextEdgeOfFace();
    const int v0 = start->getSourceVertex();
    int v1 = edge->getSourceVertex();
    edge = edge->getNextEdgeOfFace();
    while (edge != start) {
      const int v2 = edge->getSourceVertex();
      mesh.triangles.emplace_back(v0, v1, v2);
      v1 = v2;
      edge = edge->getNextEdgeOfFace();
    }
  }
  return mesh;
}

std::vector<std::vector<Eigen::Vector3d>> convex_decomposition(const TriangleMesh& mesh, double concavity,
                                                               int max_vertices) {
  std::vector<HACD::Vec3<HACD::Real>> points(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    points[i] = HACD::Vec3<HACD::Real>(mesh.vertices[i].x(), mesh.vertices[i].y(), mesh.vertices[i].z());
  std::vector<HACD::Vec3<long>> triangles(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    triangles[i] = HACD::Vec3<long>(mesh.triangles[i][0], mesh.triangles[i][1], mesh.triangles[i][2]);
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNClusters(2);
  hacd.SetNVerticesPerCH(static_cast<std::size_t>(std::max(4, max_vertices)));
  hacd.SetConcavity(concavity);  // in HACD's normalised units (the mesh is scaled to 1000)
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(true);
  hacd.SetAddFacesPoints(true);
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  if (!hacd.Compute()) return pieces;
  const std::size_t n = hacd.GetNClusters();
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<HACD::Vec3<HACD::Real>> ch_points(hacd.GetNPointsCH(c));
    std::vector<HACD::Vec3<long>> ch_triangles(hacd.GetNTrianglesCH(c));
    if (ch_points.size() < 4) continue;
    hacd.GetCH(c, ch_points.data(), ch_triangles.data());
    std::vector<Eigen::Vector3d> piece;
    piece.reserve(ch_points.size());
    for (const auto& p : ch_points) piece.emplace_back(p.X(), p.Y(), p.Z());
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

double min_along(const SimShape& shape, const Eigen::Isometry3d& X_WF, const Eigen::Vector3d& d_W) {
  const Eigen::Isometry3d X_WS = X_WF * shape.X_FS;
  const Eigen::Vector3d d = X_WS.linear().transpose() * d_W;  // direction in the shape frame
  // d_W . (t + R p) = d_W . t + d . p: the origin's term is in the world frame, the support term in the shape's.
  const double c = d_W.dot(X_WS.translation());
  switch (shape.kind) {
    case SimShape::Kind::box:
      return c - shape.half_extents.cwiseProduct(d.cwiseAbs()).sum();
    case SimShape::Kind::sphere:
      return c - shape.radius * d.norm();
    case SimShape::Kind::cylinder: {
      const double radial = std::sqrt(std::max(0.0, d.squaredNorm() - d.z() * d.z()));
      return c - std::abs(d.z()) * shape.height / 2 - shape.radius * radial;
    }
    case SimShape::Kind::cone: {
      const double radial = std::sqrt(std::max(0.0, d.squaredNorm() - d.z() * d.z()));
      const double apex = d.z() * shape.height / 2;
      const double base = -d.z() * shape.height / 2 - shape.radius * radial;
      return c + std::min(apex, base);
    }
    case SimShape::Kind::capsule:
      return c - std::abs(d.z()) * shape.height / 2 - shape.radius * d.norm();
    case SimShape::Kind::convex: {
      double m = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& p : shape.points) m = std::min(m, d.dot(p));
      return c + m;
    }
  }
  return c;
}

namespace {

// Whether a point (in the shape's frame) lies inside the shape, within `slack`.
bool contains(const SimShape& s, const Eigen::Vector3d& p, double slack) {
  const double radial = std::hypot(p.x(), p.y());
  switch (s.kind) {
    case SimShape::Kind::box:
      return (p.cwiseAbs() - s.half_extents).maxCoeff() <= slack;
    case SimShape::Kind::sphere:
      return p.norm() <= s.radius + slack;
    case SimShape::Kind::cylinder:
      return std::abs(p.z()) <= s.height / 2 + slack && radial <= s.radius + slack;
    case SimShape::Kind::capsule: {
      const double z = std::clamp(p.z(), -s.height / 2, s.height / 2);
      return (p - Eigen::Vector3d(0, 0, z)).norm() <= s.radius + slack;
    }
    case SimShape::Kind::cone:
    case SimShape::Kind::convex:
      return false;  // never asked: cones and hulls keep every sphere
  }
  return false;
}

// A sphere (centre c, radius r, in the owner frame) inside shape s: its centre is inside s shrunk by r.
bool sphere_inside(const Eigen::Vector3d& c_F, double r, const SimShape& s) {
  if (s.kind == SimShape::Kind::cone || s.kind == SimShape::Kind::convex) return false;
  return contains(s, s.X_FS.inverse() * c_F, -r + 1e-12);
}

}  // namespace

std::vector<SimShape> simplify_shapes(std::vector<SimShape> shapes) {
  constexpr double kTolerance = 1e-9;  // m: URDF numbers are printed decimals
  std::vector<bool> drop(shapes.size(), false);
  auto cap_at = [&](const Eigen::Vector3d& centre, double radius) -> int {
    for (std::size_t k = 0; k < shapes.size(); ++k)
      if (!drop[k] && shapes[k].kind == SimShape::Kind::sphere && std::abs(shapes[k].radius - radius) < kTolerance &&
          (shapes[k].X_FS.translation() - centre).norm() < kTolerance)
        return static_cast<int>(k);
    return -1;
  };
  // Capsules: a cylinder and two spheres of its radius centred on its two cap centres.
  for (SimShape& cylinder : shapes) {
    if (cylinder.kind != SimShape::Kind::cylinder) continue;
    const int low = cap_at(cylinder.X_FS * Eigen::Vector3d(0, 0, -cylinder.height / 2), cylinder.radius);
    const int high = cap_at(cylinder.X_FS * Eigen::Vector3d(0, 0, cylinder.height / 2), cylinder.radius);
    if (low < 0 || high < 0 || low == high) continue;
    cylinder.kind = SimShape::Kind::capsule;
    drop[low] = drop[high] = true;
  }
  // Spheres inside another shape.
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (drop[i] || shapes[i].kind != SimShape::Kind::sphere) continue;
    for (std::size_t k = 0; k < shapes.size() && !drop[i]; ++k)
      if (k != i && !drop[k] && sphere_inside(shapes[i].X_FS.translation(), shapes[i].radius, shapes[k])) drop[i] = true;
  }
  std::vector<SimShape> out;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (!drop[i]) out.push_back(std::move(shapes[i]));
  return out;
}

std::vector<int> subtree_links(const RobotModel& model, int root) {
  std::vector<int> out{root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (int j : model.links[out[i]].child_joints) out.push_back(model.joints[j].child_link);
  }
  return out;
}

}  // namespace graspsim
