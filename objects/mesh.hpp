#pragma once
// Triangle meshes loaded through assimp (OBJ, STL, PLY, DAE, ...), in metres after scaling.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "objects/primitive.hpp"

namespace graspsim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // [m], in the mesh file's frame after scaling
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside (outward normals)
  std::string source;                      // file it came from, for messages
};

// Loads every mesh of the file, with node transforms applied, merged into one triangle mesh and multiplied by
// scale (per axis). Throws InputError naming the file when it is missing, unreadable or holds no triangles.
// Node transforms apply, and a COLLADA file's <unit>; its <up_axis> is ignored (coordinates are taken as written,
// as ROS tools do: robot files declare Y_UP on Z-up data). Vertices are welded by exact position (STL repeats every corner), triangles
// that collapse are dropped, and a mesh whose enclosed volume comes out negative (inside-out file, mirroring
// scale) has every triangle flipped so that windings give outward normals.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// A closed triangle mesh of the primitive's surface, in the object frame (the primitive's pose applied), outward
// winding. segments: facets around the axis (sphere: also segments/2 rings). Vertices lie exactly on the surface,
// so the mesh is inscribed in the primitive. For tests, benchmarks and simulation shapes.
TriangleMesh primitive_mesh(const Primitive& primitive, int segments = 32);

}  // namespace graspsim
