#pragma once
// Geometry helpers of the simulator that need no Bullet types in their interface: convex hulls and HACD
// decompositions (Bullet inside), support points of prepared shapes, shape simplification. (Mass properties are
// objects/solid_inertia.hpp; an object's whole collider, bounded and cached, is sim/collider.hpp.)
#include <Eigen/Geometry>
#include <vector>

#include "objects/mesh.hpp"
#include "objects/solid_inertia.hpp"
#include "robots/robot_model.hpp"
#include "sim/world_model.hpp"

namespace graspsim {

// Vertices of the convex hull of a point set (Bullet's btConvexHullComputer). Empty for < 4 points.
std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points);
// Convex hull as a closed mesh (vertices, outward triangles), for its volume.
TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points);

// Approximate convex decomposition of a concave mesh (HACD): the vertices of each convex piece, at most
// max_vertices each. concavity: largest concavity a piece may keep, in HACD's units (the mesh normalised to a
// size of 1000). HACD's cost grows faster than the triangle count: decimate a scanned mesh first
// (sim/collider.hpp does).
std::vector<std::vector<Eigen::Vector3d>> convex_decomposition(const TriangleMesh& mesh, double concavity = 20.0,
                                                               int max_vertices = 64);

// Lowest value of d . p over the shape's points p expressed in the frame F with pose X_WF: the support in -d.
double min_along(const SimShape& shape, const Eigen::Isometry3d& X_WF, const Eigen::Vector3d& d_W);

// The same solid with fewer, cheaper shapes for collision: a cylinder capped at both ends by spheres of its
// radius becomes one capsule (URDF has no capsule), and a sphere lying inside another shape is dropped (a fixed
// frame link's token collider merged into its parent). Exact: the union of the shapes does not change.
std::vector<SimShape> simplify_shapes(std::vector<SimShape> shapes);

// The RobotModel links of the subtree rooted at `root` (root included), parents first.
std::vector<int> subtree_links(const RobotModel& model, int root);

}  // namespace graspsim
