#include "sim/render/shading_mesh.hpp"

#include <algorithm>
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

TriangleMesh simplified_for_drawing(const TriangleMesh& mesh, std::size_t max_triangles) {
  if (mesh.triangles.size() <= max_triangles || mesh.vertices.empty()) return mesh;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  const double longest = std::max(box.sizes().maxCoeff(), 1e-12);
  for (int cells = 512;; cells /= 2) {
    const double size = longest / cells;
    std::unordered_map<std::uint64_t, std::uint32_t> cluster_of_cell;
    std::vector<std::uint32_t> cluster(mesh.vertices.size());
    std::vector<Eigen::Vector3d> sum;
    std::vector<int> count;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d c = ((mesh.vertices[i] - box.min()) / size).array().floor();
      const auto key = (static_cast<std::uint64_t>(c.x()) << 42) | (static_cast<std::uint64_t>(c.y()) << 21) |
                       static_cast<std::uint64_t>(c.z());
      auto [it, inserted] = cluster_of_cell.try_emplace(key, static_cast<std::uint32_t>(sum.size()));
      if (inserted) sum.emplace_back(Eigen::Vector3d::Zero()), count.push_back(0);
      sum[it->second] += mesh.vertices[i];
      ++count[it->second];
      cluster[i] = it->second;
    }
    TriangleMesh out;
    out.source = mesh.source;
    for (const Eigen::Vector3i& t : mesh.triangles) {
      const Eigen::Vector3i c(static_cast<int>(cluster[static_cast<std::size_t>(t[0])]), static_cast<int>(cluster[static_cast<std::size_t>(t[1])]),
                              static_cast<int>(cluster[static_cast<std::size_t>(t[2])]));
      if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2]) out.triangles.push_back(c);
    }
    if (out.triangles.size() > max_triangles && cells > 2) continue;
    for (std::size_t k = 0; k < sum.size(); ++k) out.vertices.push_back(sum[k] / count[k]);
    return out;
  }
}

bool is_closed_and_oriented(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  std::unordered_map<std::uint64_t, int> directed;
  auto edge = [](int a, int b) { return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b); };
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (++directed[edge(t[k], t[(k + 1) % 3])] > 1) return false;
  for (const auto& [key, n] : directed)
    if (!directed.contains((key << 32) | (key >> 32))) return false;
  return true;
}

}  // namespace graspsim
