#pragma once
// Mass, centre of mass and inertia of uniform-density solids: analytic for primitives, exact polyhedral integrals
// (signed tetrahedra, divergence theorem) for closed meshes. For simulation (Bullet wants mass, COM and inertia).
// (Named apart from sim/shapes.hpp's MassProperties, which is a different type.)
#include <Eigen/Core>

#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

struct SolidInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in the object frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the COM, object-frame axes [kg m^2]
};

// Uniform density [kg/m^3].
SolidInertia solid_inertia(const Primitive& primitive, double density_kg_m3);
// The mesh must be closed with outward winding (load_mesh orients it); otherwise the result is meaningless.
SolidInertia solid_inertia(const TriangleMesh& mesh, double density_kg_m3);

// An object's: shape from its real surface; mass from the file's mass, else its density times its volume, else
// default_density_kg_m3 times its volume. The inertia is that of a uniform solid of that mass.
SolidInertia object_inertia(const ObjectModel& object, double default_density_kg_m3 = 500.0);

}  // namespace graspsim
