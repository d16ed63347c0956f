#include "sim/render/shading_mesh.hpp"

#include <cmath>
#include <numbers>
#include <unordered_map>

namespace graspsim {

ShadingMesh shading_mesh(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> area_normal(nt);  // length = twice the area
  std::vector<std::vector<std::uint32_t>> around(nv);
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    area_normal[t] = (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
    for (int k = 0; k < 3; ++k) around[static_cast<std::size_t>(f[k])].push_back(static_cast<std::uint32_t>(t));
  }
  const double cos_crease = std::cos(kCreaseAngleDeg * std::numbers::pi / 180.0);
  ShadingMesh out;
  out.indices.reserve(3 * nt);
  // A vertex keeps one output vertex per distinct normal (quantised) it is drawn with.
  std::unordered_map<std::uint64_t, std::uint32_t> made;
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3d own = area_normal[t].normalized();
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(mesh.triangles[t][k]);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t other : around[v]) {
        const double length = area_normal[other].norm();
        if (length > 0 && area_normal[other].dot(own) >= cos_crease * length) sum += area_normal[other];
      }
      const Eigen::Vector3d n = sum.norm() > 0 ? sum.normalized() : (own.allFinite() ? own : Eigen::Vector3d::UnitZ());
      // Key: the vertex and its normal to ~1e-3, so corners of one smooth patch share a vertex.
      auto q = [](double x) { return static_cast<std::uint64_t>(std::lround((x + 1.0) * 1000.0)) & 0x7ffu; };
      const std::uint64_t key = (static_cast<std::uint64_t>(v) << 33) | (q(n.x()) << 22) | (q(n.y()) << 11) | q(n.z());
      auto [it, inserted] = made.try_emplace(key, static_cast<std::uint32_t>(out.positions.size() / 3));
      if (inserted) {
        for (int c = 0; c < 3; ++c) out.positions.push_back(static_cast<float>(mesh.vertices[v][c]));
        for (int c = 0; c < 3; ++c) out.normals.push_back(static_cast<float>(n[c]));
      }
      out.indices.push_back(it->second);
    }
  }
  return out;
}

}  // namespace graspsim
