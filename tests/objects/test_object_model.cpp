#include "objects/object_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "objects/error.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

fs::path scratch_dir() {
  const fs::path dir = fs::path(testing::TempDir()) / "graspsim_test_object_model";
  fs::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& content) {
  const fs::path path = scratch_dir() / name;
  fs::create_directories(path.parent_path());
  std::ofstream(path) << content;
  return path.string();
}

// The error a load gives, with file and line.
InputError load_error(const std::string& path) {
  try {
    load_object(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return InputError("", "");
}

void write_cube_obj(const std::string& name, double size) {
  const TriangleMesh cube = primitive_mesh(Primitive::box(Vector3d::Constant(size / 2)));
  std::string obj;
  for (const Vector3d& v : cube.vertices)
    obj += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  for (const auto& t : cube.triangles)
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  write_file(name, obj);
}

TEST(ObjectModel, LoadsAPrimitiveWithPoseAndProperties) {
  const std::string path = write_file("can.yaml", R"(name: soup
primitive:
  type: cylinder
  radius: 0.034
  height: 0.1
  pose: {xyz: [0.1, 0, 0.05], rpy: [1.5707963267948966, 0, 0]}
mass: 0.35
friction: 0.4
density: 1000
)");
  const ObjectModel object = load_object(path);
  EXPECT_EQ(object.name, "soup");
  EXPECT_EQ(object.source, path);
  ASSERT_TRUE(object.primitive);
  EXPECT_EQ(object.primitive->kind, PrimitiveKind::cylinder);
  EXPECT_DOUBLE_EQ(object.primitive->radius, 0.034);
  EXPECT_TRUE(object.primitive->origin().isApprox(Vector3d(0.1, 0, 0.05)));
  EXPECT_TRUE(object.primitive->axis().isApprox(-Vector3d::UnitY(), 1e-12));  // roll +90 deg: z -> -y
  EXPECT_EQ(object.virtual_primitive.primitive.kind, PrimitiveKind::cylinder);
  EXPECT_EQ(object.virtual_primitive.score, 1.0);
  EXPECT_EQ(object.mass_kg, 0.35);
  EXPECT_EQ(object.friction, 0.4);
  EXPECT_EQ(object.density_kg_m3, 1000.0);
  EXPECT_FALSE(object.mesh);
  // Rays hit the analytic surface.
  const auto hit = cast_ray(object, Ray{Vector3d(0.1, 0, 1), -Vector3d::UnitZ()});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.z(), 0.05 + 0.034, 1e-12);
  EXPECT_NEAR(object_volume(object), M_PI * 0.034 * 0.034 * 0.1, 1e-15);
}

TEST(ObjectModel, LoadsAMeshRelativeToTheFileWithScaleAndForcedKind) {
  write_cube_obj("meshes/cube_mm.obj", 40.0);  // a 40 mm cube
  const std::string path = write_file("cube.yaml", R"(mesh: {path: meshes/cube_mm.obj, scale: 0.001, virtual_primitive: sphere}
)");
  const ObjectModel object = load_object(path);
  EXPECT_EQ(object.name, "cube");  // the file stem
  ASSERT_TRUE(object.mesh);
  ASSERT_TRUE(object.ray_caster);
  EXPECT_FALSE(object.primitive);
  EXPECT_NEAR(object_volume(object), 0.04 * 0.04 * 0.04, 1e-12);
  EXPECT_EQ(object.forced_kind, PrimitiveKind::sphere);
  EXPECT_EQ(object.virtual_primitive.primitive.kind, PrimitiveKind::sphere);
  EXPECT_NEAR(object.virtual_primitive.primitive.radius, 0.02 * std::sqrt(3.0), 1e-9);
  const auto hit = cast_ray(object, Ray{Vector3d(1, 0.01, 0.005), -Vector3d::UnitX()});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), 0.02, 1e-9);
  EXPECT_TRUE(hit->normal.isApprox(Vector3d::UnitX(), 1e-9));
  // Without a forced kind the best fit of a cube is a box; per-axis scale works too.
  const ObjectModel stretched = load_object(write_file("long.yaml", "mesh: {path: meshes/cube_mm.obj, scale: [0.001, 0.001, 0.003]}\n"));
  EXPECT_EQ(stretched.virtual_primitive.primitive.kind, PrimitiveKind::box);
  EXPECT_NEAR(stretched.virtual_primitive.score, 1.0, 1e-9);
  EXPECT_NEAR(stretched.virtual_primitive.primitive.half_extents.z(), 0.06, 1e-9);
}

TEST(ObjectModel, LoadsAMeshFileDirectly) {
  write_cube_obj("direct.obj", 0.05);
  const ObjectModel object = load_object((scratch_dir() / "direct.obj").string());
  EXPECT_EQ(object.name, "direct");
  EXPECT_EQ(object.virtual_primitive.primitive.kind, PrimitiveKind::box);
}

TEST(ObjectModel, ShippedExamplesLoad) {
  const fs::path dir = fs::path(GRASPSIM_SOURCE_DIR) / "objects/examples";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const ObjectModel object = load_object(entry.path().string());
    EXPECT_FALSE(object.name.empty());
    EXPECT_GT(object_volume(object), 0.0);
    EXPECT_GT(object.virtual_primitive.score, 0.5);
    ++count;
  }
  EXPECT_GE(count, 5);
  // The bottle is a mesh in millimetres, scaled to metres, best enclosed by a cylinder about its axis.
  const ObjectModel bottle = load_object((dir / "bottle.yaml").string());
  ASSERT_TRUE(bottle.mesh);
  EXPECT_EQ(bottle.virtual_primitive.primitive.kind, PrimitiveKind::cylinder);
  EXPECT_NEAR(bottle.virtual_primitive.primitive.height, 0.2, 1e-6);
  EXPECT_NEAR(bottle.virtual_primitive.primitive.radius, 0.035, 1e-6);
}

TEST(ObjectModel, LoadsASeparateCollisionMeshAndAVisualMesh) {
  write_cube_obj("pieces/surface.obj", 0.04);
  write_cube_obj("pieces/collision.obj", 0.05);
  const std::string path = write_file("pieces/object.yaml",
                                      "mesh: {path: surface.obj, scale: 2}\n"
                                      "collision: {path: collision.obj, type: convex_pieces}\n"
                                      "visual: {path: surface.obj}\n");
  const ObjectModel o = load_object(path);
  ASSERT_TRUE(o.mesh);
  ASSERT_TRUE(o.collision_mesh);
  EXPECT_EQ(o.collision, CollisionShape::convex_pieces);
  // The collision mesh takes the mesh's scale unless it names its own.
  double reach = 0.0;
  for (const Vector3d& v : o.collision_mesh->vertices) reach = std::max(reach, v.cwiseAbs().maxCoeff());
  EXPECT_NEAR(reach, 0.05, 1e-6);
  EXPECT_EQ(fs::path(o.visual_mesh_path).filename(), "surface.obj");
  // A missing collision file names its key's line.
  const std::string bad = write_file("pieces/bad.yaml", "mesh: {path: surface.obj}\ncollision: {path: none.obj}\n");
  const InputError e = load_error(bad);
  EXPECT_NE(e.detail().find("not found"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 2);
}

TEST(ObjectModel, APosedMeshIsRegisteredIntoTheObjectFrame) {
  // A 4 x 6 x 8 cm box written turned and moved, as a scanner gives it; mesh.pose (the file's frame in the object
  // frame) turns it back: its faces are level again, its extents along the object axes are the box's.
  const Eigen::Matrix3d R_file = (Eigen::AngleAxisd(0.4, Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.3, Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(0.5, Vector3d::UnitX()))
                                     .toRotationMatrix();
  const Vector3d offset(0.07, -0.05, 0.03);
  const TriangleMesh box = primitive_mesh(Primitive::box(Vector3d(0.02, 0.03, 0.04)));
  std::string obj;
  char line[128];
  for (const Vector3d& v : box.vertices) {
    const Vector3d q = R_file * v + offset;
    std::snprintf(line, sizeof line, "v %.12f %.12f %.12f\n", q.x(), q.y(), q.z());
    obj += line;
  }
  for (const auto& t : box.triangles)
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  write_file("posed/scan.obj", obj);
  write_file("posed/scan_collision.obj", obj);
  const Vector3d rpy = R_file.transpose().eulerAngles(2, 1, 0).reverse();  // URDF rpy: R = Rz(y) Ry(p) Rx(r)
  char yaml[256];
  std::snprintf(yaml, sizeof yaml, "mesh: {path: scan.obj, pose: {rpy: [%.15f, %.15f, %.15f]}}\n"
                "collision: {path: scan_collision.obj}\n", rpy.x(), rpy.y(), rpy.z());
  const ObjectModel o = load_object(write_file("posed/scan.yaml", yaml));
  for (const auto& mesh : {o.mesh, o.collision_mesh}) {
    ASSERT_TRUE(mesh);
    Eigen::AlignedBox3d bounds;
    for (const Vector3d& v : mesh->vertices) bounds.extend(v);
    // (assimp reads single precision: micrometre-level agreement)
    EXPECT_LT((bounds.sizes() - Vector3d(0.04, 0.06, 0.08)).norm(), 1e-6) << bounds.sizes().transpose();
    // Only the rotation is undone: the origin stays off the object's centre, by the offset turned back.
    EXPECT_LT((bounds.center() - R_file.transpose() * offset).norm(), 1e-6) << bounds.center().transpose();
  }
  EXPECT_EQ(o.virtual_primitive.primitive.kind, PrimitiveKind::box);
  // A display mesh is drawn in its own file's frame, so it cannot go with a pose.
  const InputError e = load_error(write_file("posed/visual.yaml", "mesh: {path: scan.obj, pose: {xyz: [0, 0, 1]}}\n"
                                                                  "visual: {path: scan.obj}\n"));
  EXPECT_NE(e.detail().find("'visual' cannot go with 'mesh.pose'"), std::string::npos) << e.what();
  EXPECT_EQ(e.line(), 2);
}

TEST(ObjectModel, TheShippedObjectSetStandsUprightAndFitsTheHand) {
  // objects/examples/set (tools/objectgen/make_objects.py): tilted, off-centre meshes registered upright by their
  // pose; each fits the kind its shape suggests, with its axis vertical and no grasped width over 9 cm (the palm).
  const struct {
    const char* name;
    PrimitiveKind kind;
  } kCases[] = {{"cup", PrimitiveKind::cylinder}, {"mug", PrimitiveKind::box},       {"flask", PrimitiveKind::cone},
                {"bottle", PrimitiveKind::cylinder}, {"ball", PrimitiveKind::sphere}, {"box", PrimitiveKind::box},
                {"cone", PrimitiveKind::cone},   {"vase", PrimitiveKind::cylinder},  {"blob", PrimitiveKind::sphere},
                {"pear", PrimitiveKind::cone}};
  const fs::path dir = fs::path(GRASPSIM_SOURCE_DIR) / "objects/examples/set";
  for (const auto& c : kCases) {
    SCOPED_TRACE(c.name);
    const ObjectModel o = load_object((dir / (std::string(c.name) + ".yaml")).string());
    ASSERT_TRUE(o.mesh);
    EXPECT_EQ(o.virtual_primitive.primitive.kind, c.kind);
    EXPECT_GT(o.virtual_primitive.primitive.pose.linear().col(2).z(), 1.0 - 1e-6);  // the fitted axis is vertical
    Eigen::AlignedBox3d bounds;
    for (const Vector3d& v : o.mesh->vertices) bounds.extend(v);
    EXPECT_LE(std::min(bounds.sizes().x(), bounds.sizes().y()), 0.09 + 1e-5);
    EXPECT_GT(bounds.center().head<2>().norm(), 0.005);  // the frame's origin is off the object's centre
    EXPECT_LT(o.mesh->triangles.size(), 5000u);
  }
}

TEST(ObjectModel, BadInputGivesFileLineAndReason) {
  struct Case {
    const char* file;
    const char* content;
    const char* message;  // part of the detail
    int line;             // 0: not checked
  };
  const Case cases[] = {
      {"malformed.yaml", "primitive: {type: sphere, radius: 0.1\n", "malformed YAML", 0},
      {"typo.yaml", "name: x\nprimitive: {type: sphere, radius: 0.1}\nfriciton: 0.5\n", "unknown key 'friciton'", 3},
      {"negative.yaml", "primitive:\n  type: sphere\n  radius: -0.1\n", "radius must be positive", 3},
      {"type.yaml", "primitive: {type: torus, radius: 0.1}\n", "unknown primitive type 'torus'", 1},
      {"missing_dim.yaml", "primitive: {type: cylinder, radius: 0.1}\n", "needs 'height'", 1},
      {"nan.yaml", "primitive: {type: sphere, radius: .nan}\n", "finite", 1},
      {"both.yaml", "primitive: {type: sphere, radius: 0.1}\nmesh: {path: a.stl}\n", "exactly one", 0},
      {"neither.yaml", "name: nothing\n", "exactly one", 0},
      {"no_mesh.yaml", "name: m\nmesh:\n  path: nowhere.stl\n", "not found", 3},
      {"friction.yaml", "primitive: {type: sphere, radius: 0.1}\nfriction: -0.2\n", "friction must not be negative", 2},
      {"box.yaml", "primitive: {type: box, half_extents: [0.1, 0.2]}\n", "list of 3 numbers", 1},
      {"scalar.yaml", "just text\n", "mapping", 0},
      {"vp.yaml", "mesh: {path: a.stl, virtual_primitive: blob}\n", "unknown virtual_primitive", 1},
      {"kind.yaml", "mesh: {path: a.stl, collision: vhacd}\n", "unknown mesh.collision 'vhacd'", 1},
      {"prim_collision.yaml", "primitive: {type: sphere, radius: 0.1}\ncollision: {path: a.stl}\n", "go with a 'mesh'", 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = write_file(c.file, c.content);
    const InputError e = load_error(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.detail().find(c.message), std::string::npos) << e.what();
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
  const std::string missing = (scratch_dir() / "absent.yaml").string();
  const InputError e = load_error(missing);
  EXPECT_EQ(e.file(), missing);
  EXPECT_NE(e.detail().find("not found"), std::string::npos);
  EXPECT_THROW(load_object((scratch_dir() / "absent.stl").string()), InputError);
}

}  // namespace
}  // namespace graspsim
