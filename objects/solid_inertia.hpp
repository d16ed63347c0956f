#pragma once
// Mass, centre of mass and inertia of uniform-density solids: analytic for primitives, exact polyhedral integrals
// (signed tetrahedra, divergence theorem) for closed meshes. The one place graspsim computes mass properties: the
// simulator's bodies and every test of them use these functions.
//
// Units: m, kg, kg/m^3, kg m^2. Inertia is about the centre of mass.
#include <Eigen/Core>

#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "objects/primitive.hpp"

namespace graspsim {

struct SolidInertia {
  double volume_m3 = 0.0;                                 // <= 0 for an open or inside-out mesh
  double mass_kg = 0.0;                                   // density x volume (0 when the volume is not positive)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          // centre of mass in the object frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      // about the COM, object-frame axes [kg m^2]
};

// A primitive's volume, centre of mass and principal moments per unit mass, in the primitive's own frame P, whose
// axes are its principal axes (the cone's COM is a quarter of its height above the base).
struct PrimitiveInertia {
  double volume_m3 = 0.0;
  Eigen::Vector3d com_P = Eigen::Vector3d::Zero();        // [m]
  Eigen::Vector3d unit_moments_m2 = Eigen::Vector3d::Zero();  // principal moments / mass, along P's axes [m^2]
};
PrimitiveInertia primitive_inertia(const Primitive& primitive);

// Uniform density [kg/m^3].
SolidInertia solid_inertia(const Primitive& primitive, double density_kg_m3);
// The mesh must be closed with outward winding (load_mesh orients it); volume_m3 <= 0 says it is not.
SolidInertia solid_inertia(const TriangleMesh& mesh, double density_kg_m3);

// An object's: shape from its real surface; mass from the file's mass, else its density times its volume, else
// default_density_kg_m3 times its volume. The inertia is that of a uniform solid of that mass.
SolidInertia object_inertia(const ObjectModel& object, double default_density_kg_m3 = 500.0);

// A symmetric inertia tensor I (in frame F) as R diag(d) R^T, R a proper rotation (columns = principal axes in
// F). An already diagonal tensor keeps its frame (R = identity, no axis permutation).
void principal_axes(const Eigen::Matrix3d& inertia, Eigen::Matrix3d& R, Eigen::Vector3d& diagonal);

}  // namespace graspsim
