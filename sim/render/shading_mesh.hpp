#pragma once
// Vertex normals for drawing (the renderer and the glTF export share them): smooth across gentle bends, sharp
// across creases. A corner's normal is the area-weighted mean of the normals of the triangles round its vertex
// that lie within kCreaseAngleDeg of its own triangle, so a box keeps flat faces and a tessellated cylinder's side
// looks round. Corners with equal vertex and normal share one output vertex.
#include <cstdint>
#include <vector>

#include "objects/mesh.hpp"

namespace graspsim {

inline constexpr double kCreaseAngleDeg = 35.0;

struct ShadingMesh {
  std::vector<float> positions;  // x, y, z per vertex, the mesh's frame [m]
  std::vector<float> normals;    // unit x, y, z per vertex
  std::vector<std::uint32_t> indices;  // three per triangle
};

ShadingMesh shading_mesh(const TriangleMesh& mesh);

}  // namespace graspsim
