#pragma once
// Signed distance to an object's surface: negative inside, positive outside [m].
//
// Primitives are exact. A mesh has no cheap exact distance, so its sign comes from ray casting (a ray leaving an
// inside point first meets the surface from behind) and its depth inside is the shortest of seven ray casts, an
// upper bound; outside a mesh the distance is reported as +inf (only the sign is known).
#include <Eigen/Geometry>
#include <algorithm>

#include "objects/object_model.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

// Signed distance of p_F, given in the primitive's own frame F (its pose ignored), to the primitive's surface.
// Exact for box, sphere, cylinder and cone.
double primitive_signed_distance(const Primitive& prim, const Eigen::Vector3d& p_F);

// An object at pose X_WO with a bounding sphere, for many distance queries in the world frame W. Holds a pointer
// to the object, which must outlive it.
class PosedObjectDistance {
 public:
  PosedObjectDistance(const ObjectModel& object, const Eigen::Isometry3d& X_WO);

  // Signed distance of p_W to the surface (see the file comment for meshes).
  double signed_distance(const Eigen::Vector3d& p_W) const;
  // Depth of p_W inside the object: max(0, -signed_distance), and 0 outside the bounding sphere without a query.
  double depth(const Eigen::Vector3d& p_W) const {
    if ((p_W - center_W_).squaredNorm() > radius_ * radius_) return 0.0;
    return std::max(0.0, -signed_distance(p_W));
  }

  // Bounding sphere in W: primitives about their origin; meshes about the centre of their vertices' bounding box.
  const Eigen::Vector3d& center_W() const { return center_W_; }
  double radius() const { return radius_; }

 private:
  const ObjectModel* object_ = nullptr;
  Eigen::Isometry3d X_OW_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d center_W_ = Eigen::Vector3d::Zero();
  double radius_ = 0.0;
};

// Signed distance of a world point to the object at X_WO (one query of PosedObjectDistance).
double object_signed_distance(const ObjectModel& object, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& p_W);

}  // namespace graspsim
