#pragma once
// Triangle meshes loaded through assimp (OBJ, STL, PLY, DAE, ...), in metres after scaling.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace graspsim {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;   // [m], in the mesh file's frame after scaling
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside (outward normals)
  std::string source;                      // file it came from, for messages
};

// Loads every mesh of the file, with node transforms applied, merged into one triangle mesh and multiplied by
// scale (per axis). Throws InputError naming the file when it is missing, unreadable or holds no triangles.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace graspsim
