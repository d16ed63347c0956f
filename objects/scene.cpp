#include "objects/scene.hpp"

#include <algorithm>
#include <limits>

#include "objects/mesh.hpp"

namespace graspsim {

Eigen::Isometry3d place_object_on_table(const ObjectModel& object, const TablePlacement& placement,
                                        const Eigen::Matrix3d& R_WO) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lowest = 0.0;
  if (object.primitive) {
    const Primitive& p = *object.primitive;
    const TriangleMesh mesh = primitive_mesh(p, 64);
    lowest = kInf;
    for (const auto& v : mesh.vertices) lowest = std::min(lowest, (R_WO * v).z());
    if (p.kind == PrimitiveKind::sphere) lowest = (R_WO * p.origin()).z() - p.radius;
  } else if (object.mesh) {
    lowest = kInf;
    for (const auto& v : object.mesh->vertices) lowest = std::min(lowest, (R_WO * v).z());
  }
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = R_WO;
  X_WO.translation() << placement.object_xy_W.x(), placement.object_xy_W.y(), placement.table_top_z - lowest;
  return X_WO;
}

}  // namespace graspsim
