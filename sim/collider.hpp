#pragma once
// The collider of an object: the convex pieces Bullet collides, built from the object's mesh once and kept on
// disk across runs.
//
// Contract: object_collider is a pure function of the object's collision geometry and the settings (bit-identical
// pieces whether built or read from the cache: the cache stores every coordinate round-trip exact). Every piece is
// a convex hull of at most `max_hull_vertices` vertices, a subset of the mesh's vertices, so the collider lies
// inside the mesh's hull; `max_deviation_m` says how far the farthest mesh vertex lies outside it. A primitive
// object has no pieces (its collider is the primitive itself). Thread-safe; the cache is safe to share between
// processes (files are written to a temporary name and renamed).
//
// Frames: pieces are in the object frame O (the mesh's frame after scaling). Units: m, s. No Bullet types here.
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "sim/physics_settings.hpp"

namespace graspsim {

enum class ColliderKind { primitive, convex_hull, decomposition, convex_pieces };
const char* to_string(ColliderKind kind);

struct ObjectCollider {
  ColliderKind kind = ColliderKind::primitive;
  std::vector<std::vector<Eigen::Vector3d>> pieces;  // each piece's hull vertices, object frame O [m]
  int hulls = 0;                 // pieces.size() as built (kept when the pieces are moved elsewhere)
  int vertices = 0;              // over all pieces
  double max_deviation_m = 0.0;  // farthest collision-mesh vertex outside every piece [m]
  double build_s = 0.0;          // wall-clock time spent building or reading it [s]
  bool cached = false;           // read from the cache
};

// The cache folder used when the caller names none: $XDG_CACHE_HOME/graspsim/colliders, else
// $HOME/.cache/graspsim/colliders; nullopt when neither variable is set.
std::optional<std::filesystem::path> default_collider_cache_dir();

// The collider of `object`: its primitive; for a mesh, by ObjectModel::collision and its collision mesh
// (objects/object_model.hpp), convex pieces that ship with the object (each part of the collision mesh, as many
// as shipped), the convex hull, or a decomposition (HACD on the decimated mesh, merged down to max_hulls). With a cache folder, a mesh's collider is looked up
// under its key (collider_cache_key) and stored there after a build; an unreadable or corrupt cache entry is
// rebuilt, and a cache that cannot be written is ignored (the collider is the same either way).
ObjectCollider object_collider(const ObjectModel& object, const ColliderSettings& settings = {},
                               const std::optional<std::filesystem::path>& cache_dir = std::nullopt);

// The cache key: a hash of the collision mesh's exact content (vertices and triangles), the collider kind asked
// for and every setting that changes the result, in hexadecimal. Equal keys mean equal colliders.
std::string collider_cache_key(const TriangleMesh& mesh, ColliderKind kind, const ColliderSettings& settings);

// The convex hull of `points` with at most max_vertices vertices, chosen from its vertices: the extreme points
// along the six axes first, then repeatedly the point farthest outside the hull of those chosen. Empty for a flat
// or degenerate set.
std::vector<Eigen::Vector3d> bounded_hull(const std::vector<Eigen::Vector3d>& points, int max_vertices);

// Splits a mesh into its edge-connected parts (pieces that only touch at a vertex stay apart), each a mesh.
std::vector<TriangleMesh> connected_parts(const TriangleMesh& mesh);

}  // namespace graspsim
