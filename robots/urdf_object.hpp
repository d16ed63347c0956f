#pragma once
// An object described by a URDF (as YCB and many robot-learning data sets ship them): one link with a visual, a
// collision and an inertial, loaded as an ObjectModel (objects/object_model.hpp). It lives here, not in objects/,
// because it reads URDF through the robot loader (robots/urdf_loader.hpp).
//
// The object frame O is the link frame; every geometry's <origin> is applied. The surface the planner sees is the
// visual geometry (a mesh, or one primitive), else the collision geometry; the collision geometry becomes the
// collision mesh (ObjectModel::collision_mesh, collider chosen automatically: e.g. YCB's concatenated V-HACD
// pieces are taken as convex pieces). <mass> is used; the URDF's <inertia> is not (mass properties come from the
// surface at uniform density, as for every mesh object: data sets often ship placeholder tensors, YCB's
// diag(1e-3) for every object).
#include <string>

#include "objects/object_model.hpp"

namespace graspsim {

// Whether the path names a URDF file (by extension, .urdf).
bool is_urdf_path(const std::string& path);

// Throws InputError(path, what) when the file is not a URDF the robot loader accepts, when no link or more than
// one link carries geometry, or when the link's geometry gives no surface.
ObjectModel load_urdf_object(const std::string& path);

}  // namespace graspsim
