#pragma once
// Geometry helpers of the simulator that need no Bullet types: mesh mass properties, principal axes, support
// points of prepared shapes. Convex hulls and decompositions (which use Bullet/HACD) are in shapes.cpp too.
#include <Eigen/Geometry>
#include <vector>

#include "objects/mesh.hpp"
#include "robots/robot_model.hpp"
#include "sim/world_model.hpp"

namespace graspsim {

// Volume, centroid and inertia about the centroid (mesh frame axes) of a closed, outward-wound mesh of uniform
// density `density`. volume <= 0 means the mesh is open or inside out.
struct MassProperties {
  double volume = 0.0;                                    // [m^3]
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();     // [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // [kg m^2] for the given density
};
MassProperties mesh_mass_properties(const std::vector<Eigen::Vector3d>& vertices,
                                    const std::vector<Eigen::Vector3i>& triangles, double density);

// A symmetric inertia tensor I (in frame F) as R diag(d) R^T, R a proper rotation (columns = principal axes in F).
void principal_axes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& diagonal);

// Vertices of the convex hull of a point set (Bullet's btConvexHullComputer). Empty for < 4 points.
std::vector<Eigen::Vector3d> convex_hull_vertices(const std::vector<Eigen::Vector3d>& points);
// Convex hull as a closed mesh (vertices, outward triangles), for its volume.
TriangleMesh convex_hull_mesh(const std::vector<Eigen::Vector3d>& points);

// Approximate convex decomposition of a concave mesh (HACD): the vertices of each convex piece.
// concavity: largest concavity a piece may keep, in HACD's units (the mesh normalised to a size of 1000).
std::vector<std::vector<Eigen::Vector3d>> convex_decomposition(const TriangleMesh& mesh, double concavity = 20.0);

// Lowest value of d . p over the shape's points p expressed in the frame F with pose X_WF: the support in -d.
double min_along(const SimShape& shape, const Eigen::Isometry3d& X_WF, const Eigen::Vector3d& d_W);

// The same solid with fewer, cheaper shapes for collision: a cylinder capped at both ends by spheres of its
// radius becomes one capsule (URDF has no capsule), and a sphere lying inside another shape is dropped (a fixed
// frame link's token collider merged into its parent). Exact: the union of the shapes does not change.
std::vector<SimShape> simplify_shapes(std::vector<SimShape> shapes);

// The RobotModel links of the subtree rooted at `root` (root included), parents first.
std::vector<int> subtree_links(const RobotModel& model, int root);

}  // namespace graspsim
