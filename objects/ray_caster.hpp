#pragma once
// Fast ray casting against a triangle mesh (Embree 3 BVH). Build once, query from any number of threads.
#include <memory>
#include <optional>

#include "objects/mesh.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

class MeshRayCaster {
 public:
  explicit MeshRayCaster(std::shared_ptr<const TriangleMesh> mesh);
  ~MeshRayCaster();
  MeshRayCaster(const MeshRayCaster&) = delete;
  MeshRayCaster& operator=(const MeshRayCaster&) = delete;

  // First hit (t >= 0) with the unit OUTWARD normal of the triangle hit (from its winding). Thread-safe.
  std::optional<RayHit> intersect(const Ray& ray) const;

  const TriangleMesh& mesh() const { return *mesh_; }

 private:
  struct Impl;
  std::shared_ptr<const TriangleMesh> mesh_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim
