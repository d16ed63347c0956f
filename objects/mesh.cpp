#include "objects/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "objects/error.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3i;

// Exact-position key: STL stores every triangle's corners separately and assimp only joins vertices whose normals
// also agree, so we weld by position ourselves (bit-exact, which keeps it deterministic and topology-preserving).
struct PositionKey {
  std::array<double, 3> xyz;
  bool operator==(const PositionKey& other) const { return xyz == other.xyz; }
};
struct PositionHash {
  size_t operator()(const PositionKey& key) const {
    size_t h = 1469598103934665603ull;
    for (double value : key.xyz) {
      if (value == 0.0) value = 0.0;  // -0.0 and 0.0 weld together
      uint64_t bits;
      std::memcpy(&bits, &value, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
      h ^= h >> 29;
    }
    return h;
  }
};

class MeshBuilder {
 public:
  int add_vertex(const Vector3d& p) {
    PositionKey key{{p.x() == 0.0 ? 0.0 : p.x(), p.y() == 0.0 ? 0.0 : p.y(), p.z() == 0.0 ? 0.0 : p.z()}};
    auto [it, inserted] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.push_back(p);
    return it->second;
  }
  void add_triangle(int a, int b, int c) {
    if (a == b || b == c || a == c) return;  // collapsed by welding: no area, no normal
    mesh_.triangles.emplace_back(a, b, c);
  }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  TriangleMesh mesh_;
  std::unordered_map<PositionKey, int, PositionHash> index_;
};

// Walks the node tree. Every index is checked: a malformed file can reach here with indices assimp did not
// validate (its PLY reader keeps out-of-range face indices).
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, const Vector3d& scale,
             const std::string& path, MeshBuilder& builder) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes) throw InputError(path, "malformed mesh file: a node names a missing mesh");
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      index[v] = builder.add_vertex(Vector3d(p.x, p.y, p.z).cwiseProduct(scale));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= mesh.mNumVertices)
          throw InputError(path, "malformed mesh file: face " + std::to_string(f) + " refers to vertex " +
                                     std::to_string(face.mIndices[k]) + " of " + std::to_string(mesh.mNumVertices));
      builder.add_triangle(index[face.mIndices[0]], index[face.mIndices[1]], index[face.mIndices[2]]);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, scale, path, builder);
}

double signed_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (const Vector3i& t : mesh.triangles)
    six_v += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return six_v / 6.0;
}

// The fewest bytes one value of a PLY property type takes in a binary file; 0 for a type assimp does not know
// (it rejects the header itself).
std::size_t ply_binary_value_bytes(const std::string& type) {
  static const std::unordered_map<std::string, std::size_t> bytes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},   {"uint8", 1},  {"short", 2},   {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},    {"uint", 4},   {"int32", 4},   {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = bytes.find(type);
  return it == bytes.end() ? 0 : it->second;
}

// One "element NAME COUNT" of a PLY header and the fewest bytes one entry of it takes after the header.
struct PlyElement {
  std::string name;
  std::string count_text;
  unsigned long long count = 0;  // ULLONG_MAX when the count does not fit
  int line = 0;
  std::size_t binary_bytes = 0;  // the sum of its properties' smallest binary sizes (a list: its length field)
  std::size_t ascii_bytes = 0;   // one character per property: every value is written as at least one
};

// Every entry of an element takes at least its smallest size (one byte when it has no properties, so that a
// count no file holds is rejected all the same); the entries of all elements together must fit in the bytes after
// the header.
void check_ply_element_counts(const std::string& path, const std::vector<PlyElement>& elements, bool binary,
                              std::uintmax_t data_bytes) {
  std::uintmax_t left = data_bytes;
  for (const PlyElement& element : elements) {
    const std::uintmax_t entry_bytes =
        std::max<std::uintmax_t>(1, binary ? element.binary_bytes : element.ascii_bytes);
    if (element.count > left / entry_bytes)
      throw InputError(path,
                       "malformed PLY: element '" + element.name + "' declares " + element.count_text +
                           " entries of at least " + std::to_string(entry_bytes) +
                           " bytes each, but the file has only " + std::to_string(data_bytes) +
                           " bytes after its header",
                       element.line);
    left -= element.count * entry_bytes;
  }
}

// assimp 5.2's PLY reader never returns on some malformed headers (without "end_header", or after a first line
// that only starts with "ply": it waits for more input at the end of the file), and it allocates every element a
// header declares before reading any (a count of 10^31 asks for terabytes). It reads files named .ply and files
// whose text starts with "ply"; those must open with the line "ply", show "end_header" within their first
// megabyte, and be long enough for the element counts they declare.
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::getline(in, line);
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".ply" && !line.starts_with("ply")) return;  // not PLY: assimp decides
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") throw InputError(path, "malformed PLY: the first line must be 'ply'", 1);
  std::size_t read = line.size() + 1;
  int line_number = 1;
  bool binary = false;
  std::vector<PlyElement> elements;
  while (read < (1u << 20) && std::getline(in, line)) {
    read += line.size() + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line == "end_header") {
      const std::uintmax_t size = std::filesystem::file_size(path);
      check_ply_element_counts(path, elements, binary, size - std::min<std::uintmax_t>(read, size));
      return;
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    for (char& c : keyword) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (keyword == "format") {
      std::string format;
      words >> format;
      binary = format.starts_with("binary");
    } else if (keyword == "element") {
      PlyElement element;
      element.line = line_number;
      words >> element.name >> element.count_text;
      // assimp reads a count from a line without one too (from the name, or the next line)
      if (element.count_text.empty())
        throw InputError(path, "malformed PLY: an 'element' line needs a name and a count", line_number);
      const char* end = element.count_text.data() + element.count_text.size();
      const auto [stop, error] = std::from_chars(element.count_text.data(), end, element.count);
      if (stop != end || (error != std::errc() && error != std::errc::result_out_of_range))
        throw InputError(path, "malformed PLY: element '" + element.name + "' has the count '" +
                                   element.count_text + "', not a whole number", line_number);
      if (error == std::errc::result_out_of_range) element.count = std::numeric_limits<unsigned long long>::max();
      elements.push_back(std::move(element));
    } else if (keyword == "property" && !elements.empty()) {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // the length field's type; a list may be empty
      elements.back().binary_bytes += ply_binary_value_bytes(type);
      elements.back().ascii_bytes += 1;
    }
  }
  throw InputError(path, "malformed PLY: the header has no 'end_header' line");
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw InputError(path, "mesh scale must be finite and non-zero on every axis");
  reject_folder(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "mesh file not found");

  check_ply_header(path);

  Assimp::Importer importer;
  // Only positions matter: drop everything that costs time or splits vertices.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                                          aiComponent_COLORS | aiComponent_TEXCOORDS |
                                                          aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
                                                          aiComponent_TEXTURES | aiComponent_LIGHTS |
                                                          aiComponent_CAMERAS | aiComponent_MATERIALS);
  // COLLADA: keep the <unit> scale but not the <up_axis> rotation. Assimp would turn every file into its own Y-up
  // convention; ROS tools (rviz, Gazebo) read the coordinates as written, and real robot files rely on that (the
  // Barrett WAM's visuals say Y_UP yet their coordinates match its Z-up collision STLs).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Validation first, then the other steps, which trust what the reader produced: they crash on out-of-range
  // indices (a truncated file) and abort on faces without vertices, which validation lets through.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f)
      if (scene->mMeshes[m]->mFaces[f].mNumIndices == 0)
        throw InputError(path, "malformed mesh file: face " + std::to_string(f) + " has no vertices");
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_RemoveComponent |
                                       aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(path, std::string("cannot read mesh: ") + importer.GetErrorString());

  MeshBuilder builder;
  // Node transforms apply (a COLLADA file's <unit> is one: assimp folds it into the root node).
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, path, builder);
  TriangleMesh mesh = builder.take();
  mesh.source = path;
  if (mesh.triangles.empty()) throw InputError(path, "mesh holds no triangles");
  for (const Vector3d& v : mesh.vertices)
    if (!v.allFinite()) throw InputError(path, "mesh has a vertex that is not a finite number");
  // A mirrored scale or an inside-out file gives a negative enclosed volume: flip so normals point outward.
  if (signed_volume(mesh) < 0.0)
    for (Vector3i& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

TriangleMesh primitive_mesh(const Primitive& primitive, int segments) {
  if (segments < 3) segments = 3;
  TriangleMesh mesh;
  mesh.source = std::string(to_string(primitive.kind)) + " (tessellated)";
  auto& V = mesh.vertices;
  auto& T = mesh.triangles;
  auto add = [&](const Vector3d& p) {
    V.push_back(p);
    return static_cast<int>(V.size()) - 1;
  };
  constexpr double two_pi = 2.0 * std::numbers::pi;
  switch (primitive.kind) {
    case PrimitiveKind::box: {
      const Vector3d& h = primitive.half_extents;
      for (int i = 0; i < 8; ++i)
        add(Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
      // Two triangles per face, counter-clockwise from outside.
      const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& f : faces) {
        T.emplace_back(f[0], f[1], f[2]);
        T.emplace_back(f[0], f[2], f[3]);
      }
      break;
    }
    case PrimitiveKind::sphere: {
      const double r = primitive.radius;
      const int rings = std::max(2, segments / 2);
      const int south = add(Vector3d(0, 0, -r));
      for (int i = 1; i < rings; ++i) {
        const double theta = std::numbers::pi * i / rings;  // from the south pole
        for (int j = 0; j < segments; ++j) {
          const double phi = two_pi * j / segments;
          add(r * Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta)));
        }
      }
      const int north = add(Vector3d(0, 0, r));
      auto ring = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
      for (int j = 0; j < segments; ++j) T.emplace_back(south, ring(1, j + 1), ring(1, j));
      for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
          T.emplace_back(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
          T.emplace_back(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
        }
      for (int j = 0; j < segments; ++j) T.emplace_back(north, ring(rings - 1, j), ring(rings - 1, j + 1));
      break;
    }
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone: {
      const bool cone = primitive.kind == PrimitiveKind::cone;
      const double r = primitive.radius, half = primitive.height / 2;
      const int bottom_centre = add(Vector3d(0, 0, -half));
      const int top_centre = add(Vector3d(0, 0, half));  // the cone's apex
      auto bottom = [&](int j) { return 2 + (j % segments); };
      auto top = [&](int j) { return 2 + segments + (j % segments); };
      for (int j = 0; j < segments; ++j) {
        const double phi = two_pi * j / segments;
        add(Vector3d(r * std::cos(phi), r * std::sin(phi), -half));
      }
      if (!cone)
        for (int j = 0; j < segments; ++j) {
          const double phi = two_pi * j / segments;
          add(Vector3d(r * std::cos(phi), r * std::sin(phi), half));
        }
      for (int j = 0; j < segments; ++j) {
        T.emplace_back(bottom_centre, bottom(j + 1), bottom(j));
        if (cone) {
          T.emplace_back(bottom(j), bottom(j + 1), top_centre);
        } else {
          T.emplace_back(top_centre, top(j), top(j + 1));
          T.emplace_back(bottom(j), bottom(j + 1), top(j + 1));
          T.emplace_back(bottom(j), top(j + 1), top(j));
        }
      }
      break;
    }
  }
  for (Vector3d& v : V) v = primitive.pose * v;
  return mesh;
}

}  // namespace graspsim
