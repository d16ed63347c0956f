#pragma once
// An object to grasp: its real surface (a primitive or a mesh), the virtual primitive that encloses it, and its
// physical properties. Immutable once loaded; shared read-only between planner threads and simulated trials.
#include <memory>
#include <optional>
#include <string>

#include "objects/fit.hpp"
#include "objects/mesh.hpp"
#include "objects/primitive.hpp"
#include "objects/ray_caster.hpp"

namespace graspsim {

// How the simulator builds a mesh object's collider (sim/collider.hpp), from the collision mesh when the object
// has one, else from its mesh: automatic takes a separate collision mesh's parts as convex pieces when it has
// several, decomposes a closed concave mesh and takes the convex hull otherwise; convex_hull always takes
// the hull (fingers cannot reach into concavities, e.g. a can's recessed lid); decomposition always decomposes;
// convex_pieces takes each edge-connected part of the collision mesh as one convex piece (a decomposition that
// ships with the object, e.g. YCB's textured_vhacd.stl, whose pieces are concatenated into one file).
enum class CollisionShape { automatic, convex_hull, decomposition, convex_pieces };

struct ObjectModel {
  std::string name;
  std::string source;                    // the object or mesh file it was loaded from
  // The real surface: exactly one of these is set.
  std::optional<Primitive> primitive;    // analytic object
  std::shared_ptr<const TriangleMesh> mesh;      // mesh object, in the object frame
  std::shared_ptr<const MeshRayCaster> ray_caster;  // built with the mesh
  // Virtual primitive enclosing the object (paper step 1): the primitive itself, or the best fit of the mesh.
  PrimitiveFit virtual_primitive;
  std::optional<PrimitiveKind> forced_kind;  // object file asked for this virtual-primitive kind
  std::optional<double> mass_kg;
  std::optional<double> friction;        // Coulomb mu of the object's surface
  std::optional<double> density_kg_m3;
  CollisionShape collision = CollisionShape::automatic;  // mesh objects only
  // A separate collision mesh, in the object frame (the object file's `collision`, a URDF's <collision>); null:
  // the collider is made from `mesh`. The planner and the mass properties always use `mesh`.
  std::shared_ptr<const TriangleMesh> collision_mesh;
  std::string visual_mesh_path;  // a mesh for display only (`visual`, a URDF's <visual>); empty: `mesh`
};

// Loads an object file (YAML) or a mesh file (by extension: .obj .stl .ply .dae .off ...).
// Object YAML:
//   name: mug                    # optional, default: file stem
//   primitive: {type: cylinder, radius: 0.04, height: 0.1}   # or box {half_extents: [x,y,z]}, sphere {radius},
//                                                            # cone {radius, height}; optional pose {xyz, rpy}
//   mesh: {path: mug.stl, scale: 0.001}   # instead of primitive; path relative to the YAML file; scale scalar
//                                         # or [sx, sy, sz]; optional virtual_primitive: cylinder;
//                                         # optional collision: auto | convex_hull | decomposition |
//                                         # convex_pieces (CollisionShape); optional pose: {xyz, rpy}, the
//                                         # mesh file's frame in the object frame (a scan's registration, as a
//                                         # URDF <origin>: p_O = xyz + R(rpy) p_file), applied after the scale
//                                         # to the mesh and the collision mesh (not allowed with `visual`)
//   collision: {path: pieces.stl, scale: 0.001, type: convex_pieces}   # mesh objects: a separate collision
//                                         # mesh (scale: default the mesh's; type: as mesh.collision)
//   visual: {path: textured.obj}          # mesh objects: a mesh for display only
//   mass: 0.3                    # kg, optional;  density: 500 (kg/m^3), optional
//   friction: 0.5                # optional, >= 0
// Unknown keys are errors (they are usually typos). Throws InputError naming the file (and line) on any problem:
// missing file or mesh, malformed YAML, a missing or non-positive dimension, an unknown primitive type.
ObjectModel load_object(const std::string& path);

// An object made from a primitive (tests, the command line).
ObjectModel make_primitive_object(const Primitive& primitive, std::string name = "primitive");
// An object made from a mesh: builds the ray caster and fits the virtual primitive (the best-scoring kind, or
// virtual_kind when given).
ObjectModel make_mesh_object(std::shared_ptr<const TriangleMesh> mesh, std::string name = "mesh",
                             std::optional<PrimitiveKind> virtual_kind = std::nullopt);

// First hit of a ray on the object's real surface, object frame, outward normal.
std::optional<RayHit> cast_ray(const ObjectModel& object, const Ray& ray);

// Volume of the real object [m^3].
double object_volume(const ObjectModel& object);

// The Coulomb mu of the object's surface: its file's `friction`, else kDefaultFriction (objects/grasp.hpp).
double surface_friction(const ObjectModel& object);

}  // namespace graspsim
