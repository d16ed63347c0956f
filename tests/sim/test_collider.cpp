// An object's collider: hulls bounded in vertices, decompositions bounded in pieces, shipped pieces split, and the
// on-disk cache giving back exactly what was built.
#include "sim/collider.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "objects/object_model.hpp"
#include "sim/shapes.hpp"
#include "test_meshes.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

// Largest distance of a point of `points` outside the hull of `hull` (0 when all are inside).
double farthest_outside(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& hull) {
  const TriangleMesh h = convex_hull_mesh(hull);
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    double d = -1e300;
    for (const Eigen::Vector3i& t : h.triangles) {
      const Eigen::Vector3d n = (h.vertices[t[1]] - h.vertices[t[0]]).cross(h.vertices[t[2]] - h.vertices[t[0]]).normalized();
      d = std::max(d, n.dot(p - h.vertices[t[0]]));
    }
    worst = std::max(worst, d);
  }
  return worst;
}

ObjectModel mesh_object(const TriangleMesh& mesh, CollisionShape collision = CollisionShape::automatic) {
  ObjectModel o;
  o.name = "test";
  o.mesh = std::make_shared<const TriangleMesh>(mesh);
  o.collision = collision;
  return o;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("graspsim_collider_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(BoundedHull, AFineSphereKeepsAtMostTheBoundAndItsExtremes) {
  const double r = 0.05;
  const TriangleMesh sphere = primitive_mesh(Primitive::sphere(r), 64);  // two thousand hull vertices
  ASSERT_GT(convex_hull_vertices(sphere.vertices).size(), 1500u);
  const auto hull = bounded_hull(sphere.vertices, 64);
  ASSERT_FALSE(hull.empty());
  EXPECT_LE(hull.size(), 64u);
  // Every vertex is one of the sphere's (so the hull is inside it), and the lowest point is kept.
  for (const Eigen::Vector3d& v : hull) EXPECT_NEAR(v.norm(), r, 1e-12);
  double lowest = 1.0;
  for (const Eigen::Vector3d& v : hull) lowest = std::min(lowest, v.z());
  EXPECT_NEAR(lowest, -r, 1e-12);
  // 64 evenly spread points on a sphere (124 faces of 4 pi / 124 sr, circumradius about 0.28 rad) leave a gap
  // of r (1 - cos 0.28) = 0.039 r; the greedy choice may leave up to twice that, and more points close it.
  const double gap64 = farthest_outside(sphere.vertices, hull);
  const double gap256 = farthest_outside(sphere.vertices, bounded_hull(sphere.vertices, 256));
  EXPECT_LT(gap64, 2 * 0.039 * r);
  EXPECT_LT(gap256, gap64 / 2);
}

TEST(BoundedHull, FlatPointsHaveNoHull) {
  const std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_TRUE(bounded_hull(flat, 64).empty());
}

TEST(ConnectedParts, TwoBoxesInOneFileAreTwoParts) {
  TriangleMesh two = primitive_mesh(Primitive::box({0.01, 0.01, 0.01}));
  const TriangleMesh other = primitive_mesh(Primitive::box({0.01, 0.02, 0.01}, Eigen::Isometry3d(Eigen::Translation3d(0.05, 0, 0))));
  const int offset = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Eigen::Vector3i& t : other.triangles) two.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  const std::vector<TriangleMesh> parts = connected_parts(two);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].triangles.size() + parts[1].triangles.size(), two.triangles.size());
  // Each part as a convex piece: automatic sees two convex parts in a collision mesh.
  ObjectModel o = mesh_object(two);
  o.collision_mesh = o.mesh;
  const ObjectCollider c = object_collider(o);
  EXPECT_EQ(c.kind, ColliderKind::convex_pieces);
  EXPECT_EQ(c.pieces.size(), 2u);
  EXPECT_NEAR(c.max_deviation_m, 0.0, 1e-12);  // the pieces are exactly the two boxes
}

TEST(ObjectCollider, AConcaveBlockIsDecomposedWithinTheBounds) {
  ColliderSettings s;
  s.max_hull_vertices = 8;
  const ObjectCollider c = object_collider(mesh_object(testing::u_block_mesh()), s);
  EXPECT_EQ(c.kind, ColliderKind::decomposition);
  EXPECT_GE(c.pieces.size(), 2u);
  EXPECT_LE(static_cast<int>(c.pieces.size()), s.max_hulls);
  for (const auto& p : c.pieces) EXPECT_LE(static_cast<int>(p.size()), s.max_hull_vertices);
  EXPECT_FALSE(c.cached);
  // One piece allowed: the pieces are merged into one hull.
  s.max_hulls = 1;
  EXPECT_EQ(object_collider(mesh_object(testing::u_block_mesh()), s).pieces.size(), 1u);
  // Asked for the hull: one piece, whatever the shape.
  EXPECT_EQ(object_collider(mesh_object(testing::u_block_mesh(), CollisionShape::convex_hull)).kind, ColliderKind::convex_hull);
}

TEST(ObjectCollider, ACachedColliderIsTheSameBitForBit) {
  TempDir dir;
  const ObjectModel o = mesh_object(primitive_mesh(Primitive::cylinder(0.03, 0.1), 200));
  const ObjectCollider built = object_collider(o, {}, dir.path);
  EXPECT_FALSE(built.cached);
  ASSERT_EQ(built.pieces.size(), 1u);
  EXPECT_LE(built.vertices, 64);
  const ObjectCollider again = object_collider(o, {}, dir.path);
  EXPECT_TRUE(again.cached);
  ASSERT_EQ(again.pieces.size(), built.pieces.size());
  EXPECT_EQ(again.pieces[0], built.pieces[0]);
  EXPECT_EQ(again.max_deviation_m, built.max_deviation_m);
  EXPECT_EQ(again.vertices, built.vertices);
  // Other settings, another entry.
  ColliderSettings fewer;
  fewer.max_hull_vertices = 16;
  EXPECT_NE(collider_cache_key(*o.mesh, ColliderKind::convex_hull, fewer),
            collider_cache_key(*o.mesh, ColliderKind::convex_hull, {}));
  const ObjectCollider small = object_collider(o, fewer, dir.path);
  EXPECT_FALSE(small.cached);
  EXPECT_LE(small.vertices, 16);
  // A corrupt entry is rebuilt, and the rebuilt one replaces it.
  const fs::path entry = dir.path / (collider_cache_key(*o.mesh, ColliderKind::convex_hull, {}) + ".txt");
  ASSERT_TRUE(fs::exists(entry));
  std::ofstream(entry) << "graspsim-collider 1\nkind convex_hull\nmax_deviation_m x\npieces 1\npiece 4\n1 2\n";
  const ObjectCollider rebuilt = object_collider(o, {}, dir.path);
  EXPECT_FALSE(rebuilt.cached);
  EXPECT_EQ(rebuilt.pieces[0], built.pieces[0]);
  EXPECT_TRUE(object_collider(o, {}, dir.path).cached);
}

TEST(ObjectCollider, AnUnwritableCacheIsIgnored) {
  const ObjectModel o = mesh_object(primitive_mesh(Primitive::box({0.02, 0.03, 0.04})));
  const ObjectCollider c = object_collider(o, {}, fs::path("/proc/graspsim-no-such-cache"));
  EXPECT_FALSE(c.cached);
  EXPECT_EQ(c.pieces.size(), 1u);
}

fs::path ycb(const std::string& id) { return fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb" / id / "google_16k"; }

TEST(ObjectCollider, AScannedCanIsDecomposedWithinTheBoundsAndCloseToItsSurface) {
  const fs::path dir = ycb("005_tomato_soup_can");
  if (!fs::exists(dir / "textured.obj")) GTEST_SKIP() << "no YCB soup can under " << dir;
  const ObjectModel can = mesh_object(load_mesh((dir / "textured.obj").string()));
  const ColliderSettings s;
  const ObjectCollider c = object_collider(can, s);
  EXPECT_EQ(c.kind, ColliderKind::decomposition);  // 89% of its hull: the recessed lid
  EXPECT_LE(static_cast<int>(c.pieces.size()), s.max_hulls);
  for (const auto& p : c.pieces) EXPECT_LE(static_cast<int>(p.size()), s.max_hull_vertices);
  EXPECT_LT(c.max_deviation_m, 0.004);  // decimated to 400 triangles: a few millimetres at most on a 7 cm can
}

TEST(ObjectCollider, ShippedConvexPiecesAreSplitIntoPieces) {
  const fs::path dir = ycb("025_mug");
  if (!fs::exists(dir / "textured_vhacd.stl")) GTEST_SKIP() << "no YCB mug under " << dir;
  ObjectModel mug = mesh_object(load_mesh((dir / "textured.obj").string()));
  mug.collision_mesh = std::make_shared<const TriangleMesh>(load_mesh((dir / "textured_vhacd.stl").string()));
  mug.collision = CollisionShape::convex_pieces;
  const ColliderSettings s;
  const ObjectCollider c = object_collider(mug, s);
  EXPECT_EQ(c.kind, ColliderKind::convex_pieces);
  EXPECT_GE(c.pieces.size(), 4u);  // a mug is no single hull
  EXPECT_EQ(c.pieces.size(), connected_parts(*mug.collision_mesh).size());  // as shipped
  for (const auto& p : c.pieces) EXPECT_LE(static_cast<int>(p.size()), s.max_hull_vertices);
  EXPECT_LT(c.max_deviation_m, 0.005);
  // Left to choose, a collision mesh in several parts is taken as shipped pieces.
  mug.collision = CollisionShape::automatic;
  EXPECT_EQ(object_collider(mug, s).kind, ColliderKind::convex_pieces);
}

}  // namespace
}  // namespace graspsim
