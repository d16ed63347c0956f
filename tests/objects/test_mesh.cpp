#include "objects/mesh.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <numbers>

#include "objects/error.hpp"
#include "objects/fit.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

fs::path scratch_dir() {
  const fs::path dir = fs::path(testing::TempDir()) / "graspsim_test_mesh";
  fs::create_directories(dir);
  return dir;
}

std::string write_file(const std::string& name, const std::string& content) {
  const fs::path path = scratch_dir() / name;
  std::ofstream(path) << content;
  return path.string();
}

double signed_volume(const TriangleMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles)
    v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6;
  return v;
}

Vector3d bbox_size(const TriangleMesh& mesh) {
  Vector3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Vector3d& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return hi - lo;
}

// A unit cube as quads (OBJ triangulates them), corners at 0 and 1.
const char* kCubeObj = R"(v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)";

TEST(Mesh, PrimitiveMeshesAreClosedOutwardAndInscribed) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Vector3d(0.1, -0.2, 0.3));
  pose.rotate(Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()));
  for (const Primitive& p : {Primitive::box(Vector3d(0.02, 0.03, 0.05), pose), Primitive::sphere(0.04, pose),
                             Primitive::cylinder(0.03, 0.1, pose), Primitive::cone(0.05, 0.12, pose)}) {
    const TriangleMesh mesh = primitive_mesh(p, 128);
    SCOPED_TRACE(mesh.source);
    // Outward winding gives a positive enclosed volume that converges to the primitive's from below.
    const double v = signed_volume(mesh);
    EXPECT_GT(v, 0.99 * volume(p));
    EXPECT_LE(v, volume(p) * (1 + 1e-12));
    // Every edge is shared by exactly two triangles in opposite directions: the surface is closed and oriented.
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : edges) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
    }
    for (const Vector3d& vertex : mesh.vertices) EXPECT_TRUE(contains(p, vertex, 1e-12));
  }
}

TEST(Mesh, LoadsObjWithScaleAndWeldsVertices) {
  const std::string path = write_file("cube.obj", kCubeObj);
  const TriangleMesh mesh = load_mesh(path, Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(mesh.source, path);
  EXPECT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_TRUE(bbox_size(mesh).isApprox(Vector3d(0.1, 0.2, 0.3), 1e-12));
  EXPECT_NEAR(signed_volume(mesh), 0.1 * 0.2 * 0.3, 1e-12);
}

TEST(Mesh, InsideOutFileAndMirroringScaleAreFlippedOutward) {
  std::string flipped = kCubeObj;
  // Reverse every face: f a b c d -> f d c b a.
  std::string out;
  std::istringstream in(flipped);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      std::vector<std::string> idx{std::istream_iterator<std::string>(f), {}};
      line = "f";
      for (auto it = idx.rbegin(); it != idx.rend(); ++it) line.append(" ").append(*it);
    }
    out.append(line).append("\n");
  }
  const TriangleMesh inside_out = load_mesh(write_file("cube_flipped.obj", out));
  EXPECT_NEAR(signed_volume(inside_out), 1.0, 1e-12);
  const TriangleMesh mirrored = load_mesh(write_file("cube_mirror.obj", kCubeObj), Vector3d(-1, 1, 1));
  EXPECT_NEAR(signed_volume(mirrored), 1.0, 1e-12);
}

TEST(Mesh, LoadsAsciiStlAndWeldsRepeatedCorners) {
  // A tetrahedron: STL repeats every corner, 12 corners weld into 4 vertices.
  const std::string stl = R"(solid tet
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 0 1 0
  vertex 1 0 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 0 0 1
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 0 1
  vertex 0 1 0
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 1 0 0
  vertex 0 1 0
  vertex 0 0 1
 endloop
endfacet
endsolid tet
)";
  const TriangleMesh mesh = load_mesh(write_file("tet.stl", stl), Vector3d::Constant(0.01));
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(signed_volume(mesh), 1e-6 / 6, 1e-15);
}

TEST(Mesh, LoadsAsciiPly) {
  const std::string ply = R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 4
property list uchar int vertex_indices
end_header
0 0 0
2 0 0
0 2 0
0 0 2
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
)";
  const TriangleMesh mesh = load_mesh(write_file("tet.ply", ply));
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(signed_volume(mesh), 8.0 / 6, 1e-12);
}

// A binary little-endian PLY tetrahedron (legs of 2 m) with the given vertex count in its header.
std::string binary_ply_tetrahedron(const std::string& vertex_count) {
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex " + vertex_count +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face 4\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float corners[4][3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
  ply.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const std::int32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& face : faces) {
    ply.push_back('\3');
    ply.append(reinterpret_cast<const char*>(face), sizeof face);
  }
  return ply;
}

// Loads `path`, which must fail with an InputError naming it, at `line` (0: any line), whose detail holds
// `fragment`.
void expect_mesh_error(const std::string& path, int line, const std::string& fragment) {
  try {
    load_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    if (line > 0) {
      EXPECT_EQ(e.line(), line);
    }
    EXPECT_NE(e.detail().find(fragment), std::string::npos) << e.what();
  }
}

// assimp allocates a list at its declared length before reading it: a list longer than its line (ASCII) or the
// rest of the file (binary) is bad input, and named.
TEST(Mesh, RejectsAPlyListLongerThanTheDataHolds) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const std::string ascii = write_file("list_too_long.ply", header + "50999999999 0 1 2\n");
  expect_mesh_error(ascii, 13,
                    "list 'vertex_indices' of entry 1 of element 'face' declares 50999999999 values, but its line "
                    "holds only 3 more");
  EXPECT_EQ(load_mesh(write_file("list_fits.ply", header + "3 0 1 2\r\n")).triangles.size(), 1u);
  std::string binary = binary_ply_tetrahedron("4");
  binary[binary.size() - 13] = '\xff';  // the last face declares 255 indices of 4 bytes in 12 bytes
  const std::string truncated = write_file("binary_list_too_long.ply", binary);
  expect_mesh_error(truncated, 0, "of entry 4 of element 'face' declares 255 values, more than the 12 bytes left");
}

// assimp sizes its vertex and face arrays by the last element of each name and fills them from every one: a name
// declared twice would write past their end.
TEST(Mesh, RejectsAPlyDeclaringAnElementTwice) {
  const std::string ply = write_file("vertex_twice.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "property float z\nelement vertex 3\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0 0 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_mesh_error(ply, 7, "element 'vertex' is declared twice (first on line 3)");
}

// assimp reads no entries of an element it does not know (it takes the count from the name): after the mesh
// elements such an element is harmless, before them it would shift what assimp reads.
TEST(Mesh, PlyElementsAssimpDoesNotKnowComeAfterTheMesh) {
  const std::string mesh_elements =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\n";
  const std::string camera = "element camera 1\nproperty float view_px\n";
  const std::string after = write_file("camera_after.ply", "ply\nformat ascii 1.0\n" + mesh_elements + camera +
                                                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n7\n");
  EXPECT_EQ(load_mesh(after).triangles.size(), 1u);
  const std::string before = write_file("camera_before.ply", "ply\nformat ascii 1.0\n" + camera + mesh_elements +
                                                                 "end_header\n7\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_mesh_error(before, 3, "element 'camera' comes before element 'vertex'");
  const std::string digits = write_file("digit_name.ply", "ply\nformat ascii 1.0\nelement 88vertex 3\n"
                                                          "property float x\nend_header\n0\n0\n0\n");
  EXPECT_THROW(load_mesh(digits), InputError);
}

// assimp's PLY reader never returns on a header that ends the file without a line end after a second format
// line; both are rejected before it runs.
TEST(Mesh, RejectsAPlyHeaderAssimpWouldWaitForeverOn) {
  const std::string hang = write_file("header_at_end.ply", "ply\nformat binary_little_endian 1.0\n"
                                                           "format binary_little_endian 1.0\nend_header");
  expect_mesh_error(hang, 3, "a second 'format' line");
  const std::string at_end = write_file("end_header_at_end.ply", "ply\nformat ascii 1.0\nend_header");
  expect_mesh_error(at_end, 3, "no line end");
}

TEST(Mesh, LoadsBinaryPly) {
  const TriangleMesh mesh = load_mesh(write_file("tet_binary.ply", binary_ply_tetrahedron("4")));
  EXPECT_EQ(mesh.triangles.size(), 4u);
  EXPECT_NEAR(signed_volume(mesh), 8.0 / 6, 1e-12);
}

// assimp allocates every declared element before reading one: a count the file cannot hold is bad input, found
// before assimp runs, and named with its element and line.
TEST(Mesh, RejectsAPlyDeclaringMoreElementsThanTheFileHolds) {
  // 4 vertices of 12 bytes and 4 faces of 13 follow the header: 100 bytes cannot hold 9 vertices.
  const std::string nine = write_file("tet_nine_vertices.ply", binary_ply_tetrahedron("9"));
  expect_mesh_error(nine, 3,
                    "element 'vertex' declares 9 entries of at least 12 bytes each, but the file has only 100 bytes "
                    "after its header");
  const std::string huge = write_file("tet_huge.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 22222222222222222222222222222222\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face 1\nproperty list uchar int vertex_indices\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_mesh_error(huge, 3, "element 'vertex' declares 22222222222222222222222222222222 entries");
  expect_mesh_error(huge, 3, "only 26 bytes");
  const std::string not_a_number = write_file("tet_count_text.ply", binary_ply_tetrahedron("4x"));
  expect_mesh_error(not_a_number, 3, "'4x', not a whole number");
}

std::string collada_triangle(const std::string& unit_metres, const std::string& up_axis,
                             const std::string& node_transform = "") {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="unit" meter=")" + unit_metres + R"("/><up_axis>)" + up_axis + R"(</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri">
      <mesh>
        <source id="tri-pos">
          <float_array id="tri-pos-array" count="9">0 0 0  100 0 0  0 100 0</float_array>
          <technique_common>
            <accessor source="#tri-pos-array" count="3" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="tri-vtx"><input semantic="POSITION" source="#tri-pos"/></vertices>
        <triangles count="1"><input semantic="VERTEX" source="#tri-vtx" offset="0"/><p>0 1 2</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="node">)" + node_transform + R"(<instance_geometry url="#tri"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

TEST(Mesh, ColladaUnitIsAppliedAndUpAxisIgnoredAsInRos) {
  // (0, 100, 0) in centimetres is (0, 1, 0) m whatever the file's up_axis says.
  for (const char* up : {"Y_UP", "Z_UP", "X_UP"}) {
    SCOPED_TRACE(up);
    const TriangleMesh mesh = load_mesh(write_file(std::string("tri_") + up + ".dae", collada_triangle("0.01", up)));
    ASSERT_EQ(mesh.vertices.size(), 3u);
    int found = 0;
    for (const Vector3d& v : mesh.vertices)
      for (const Vector3d& expected : {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0)})
        if (v.isApprox(expected, 1e-9) || (v.norm() < 1e-12 && expected.norm() == 0)) ++found;
    EXPECT_EQ(found, 3);
  }
}

TEST(Mesh, ColladaNodeTransformsApply) {
  // A node translated by (1, 2, 3) cm and turned 90 degrees about z: (100, 0, 0) cm lands at (0.01, 1.02, 0.03) m.
  const TriangleMesh mesh = load_mesh(write_file(
      "tri_node.dae", collada_triangle("0.01", "Z_UP", "<translate>1 2 3</translate><rotate>0 0 1 90</rotate>")));
  ASSERT_EQ(mesh.vertices.size(), 3u);
  bool found = false;
  for (const Vector3d& v : mesh.vertices) found = found || v.isApprox(Vector3d(0.01, 1.02, 0.03), 1e-6);
  EXPECT_TRUE(found);
}

TEST(Mesh, WamColladaVisualMatchesItsCollisionStl) {
  // The real case the up-axis rule is for: Y_UP is declared, the coordinates are Z-up like the collision mesh.
  const fs::path dir = fs::path(GRASPSIM_TESTDATA_DIR) / "robots/barrett_wam_bh282/meshes/wam";
  if (!fs::exists(dir / "wam1.dae")) GTEST_SKIP() << "third-party test data not found at " << dir;
  const Vector3d visual = bbox_size(load_mesh((dir / "wam1.dae").string()));
  const Vector3d collision = bbox_size(load_mesh((dir / "wam1_collision.STL").string()));
  EXPECT_LT((visual - collision).cwiseAbs().maxCoeff(), 0.02) << visual.transpose() << " vs "
                                                               << collision.transpose();
}

TEST(Mesh, BadInputNamesTheFile) {
  const std::string missing = (scratch_dir() / "nope.stl").string();
  try {
    load_mesh(missing);
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), missing);
    EXPECT_NE(e.detail().find("not found"), std::string::npos);
  }
  const std::string garbage = write_file("garbage.stl", "this is not a mesh\n\x01\x02");
  EXPECT_THROW(load_mesh(garbage), InputError);
  const std::string no_faces = write_file("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  try {
    load_mesh(no_faces);
    FAIL() << "no error for a mesh without triangles";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), no_faces);
  }
  EXPECT_THROW(load_mesh(write_file("cube2.obj", kCubeObj), Vector3d(1, 0, 1)), InputError);
}

TEST(Mesh, LoadsYcbObjInMetres) {
  const fs::path obj = fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb/005_tomato_soup_can/google_16k/textured.obj";
  if (!fs::exists(obj)) GTEST_SKIP() << "third-party test data not found at " << obj;
  const TriangleMesh mesh = load_mesh(obj.string());
  // INDEX.csv: 16,384 triangles; welding drops the few that collapse to a point or a line.
  EXPECT_LE(mesh.triangles.size(), 16384u);
  EXPECT_GE(mesh.triangles.size(), 16300u);
  const Vector3d size = bbox_size(mesh);
  EXPECT_NEAR(size.z(), 0.102, 0.003);  // INDEX.csv: 0.068 x 0.068 x 0.102 m
  EXPECT_NEAR(size.x(), 0.068, 0.003);
  EXPECT_GT(signed_volume(mesh), 0.0);
}

}  // namespace
}  // namespace graspsim
