#pragma once
// Vertex normals for drawing (the renderer and the glTF export share them): smooth across gentle bends, sharp
// across creases. A corner's normal is the area-weighted mean of the normals of the triangles round its vertex
// that lie within kCreaseAngleDeg of its own triangle, so a box keeps flat faces and a tessellated cylinder's side
// looks round. Corners with equal vertex and normal share one output vertex.
#include <cstddef>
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

// A mesh of at most max_triangles for drawing a larger one (a scan of hundreds of thousands of triangles covers a
// few thousand pixels): vertices clustered on a uniform grid (the mean of each cell's vertices), the grid made
// coarser (from 512 cells along the bounding box's longest side, halving) until the triangles that keep three
// distinct corners fit. Meshes already within the budget come back as they are.
TriangleMesh simplified_for_drawing(const TriangleMesh& mesh, std::size_t max_triangles);

// Whether every edge is shared by exactly two triangles running it in opposite directions: a closed surface wound
// consistently, whose back faces can never be seen from outside (the renderer culls them).
bool is_closed_and_oriented(const TriangleMesh& mesh);

}  // namespace graspsim
