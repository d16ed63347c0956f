#pragma once
// Meshes the sim tests share, built in code.
#include <Eigen/Core>

#include "objects/mesh.hpp"

namespace graspsim::testing {

// A U-shaped block, three boxes joined (a crude mug cross-section), concave: outer half width a, wall thickness b,
// height h; its volume is h (4 a^2 - (2a - 2b)(2a - b)). Outward windings.
inline TriangleMesh u_block_mesh(double a = 0.03, double b = 0.01, double h = 0.05) {
  TriangleMesh u;
  const Eigen::Vector2d outline[] = {{-a, -a}, {a, -a}, {a, a}, {a - b, a}, {a - b, -a + b}, {-a + b, -a + b}, {-a + b, a}, {-a, a}};
  const int n = 8;
  for (int i = 0; i < n; ++i) u.vertices.emplace_back(outline[i].x(), outline[i].y(), 0.0);
  for (int i = 0; i < n; ++i) u.vertices.emplace_back(outline[i].x(), outline[i].y(), h);
  for (int i = 0; i < n; ++i) {  // side walls (outline is counter-clockwise seen from +z)
    const int j = (i + 1) % n;
    u.triangles.emplace_back(i, j, n + j);
    u.triangles.emplace_back(i, n + j, n + i);
  }
  // Bottom (facing -z) and top (+z) of the U, as three quads each: left post, base, right post.
  const int quads[3][4] = {{0, 5, 6, 7}, {0, 1, 4, 5}, {4, 1, 2, 3}};
  for (const auto& q : quads) {
    u.triangles.emplace_back(q[0], q[2], q[1]);
    u.triangles.emplace_back(q[0], q[3], q[2]);
    u.triangles.emplace_back(n + q[0], n + q[1], n + q[2]);
    u.triangles.emplace_back(n + q[0], n + q[2], n + q[3]);
  }
  return u;
}

}  // namespace graspsim::testing
