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
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>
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

// A PLY value type: its size in a binary file, and whether it is a whole number (a list's length must be).
struct PlyType {
  std::size_t bytes = 0;
  bool integer = false;
  bool is_signed = false;
};

// The types assimp's PLY reader knows; nullopt for any other name.
std::optional<PlyType> ply_type(const std::string& name) {
  static const std::unordered_map<std::string, PlyType> types = {
      {"char", {1, true, true}},     {"int8", {1, true, true}},     {"uchar", {1, true, false}},
      {"uint8", {1, true, false}},   {"short", {2, true, true}},    {"int16", {2, true, true}},
      {"ushort", {2, true, false}},  {"uint16", {2, true, false}},  {"int", {4, true, true}},
      {"int32", {4, true, true}},    {"uint", {4, true, false}},    {"uint32", {4, true, false}},
      {"float", {4, false, true}},   {"float32", {4, false, true}}, {"double", {8, false, true}},
      {"float64", {8, false, true}}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

// One property of a PLY element: a value, or a list (a length, then that many values).
struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType length;  // a list's length field
  PlyType value;
};

// One "element NAME COUNT" of a PLY header.
struct PlyElement {
  std::string name;
  std::string count_text;
  unsigned long long count = 0;  // ULLONG_MAX when the count does not fit
  int line = 0;
  std::vector<PlyProperty> properties;
  unsigned long long entries_read = 0;  // by assimp: the count, or 0 for an element it does not know

  // The fewest bytes one entry takes after the header: in a binary file its values (a list: its length field),
  // in an ASCII file one character per value. At least one, so that a count no file holds is rejected however
  // the element looks.
  std::uintmax_t fewest_bytes(bool binary) const {
    std::uintmax_t bytes = 0;
    for (const PlyProperty& p : properties) bytes += binary ? (p.list ? p.length.bytes : p.value.bytes) : 1;
    return std::max<std::uintmax_t>(1, bytes);
  }
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // the first byte after the "end_header" line
  int data_line = 0;            // the line number of that byte
};

// The words of a header or ASCII data line: assimp splits them at spaces and tabs only.
std::vector<std::string_view> ply_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t start = 0;
  while (start < line.size()) {
    if (line[start] == ' ' || line[start] == '\t') {
      ++start;
      continue;
    }
    std::size_t end = start;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    words.push_back(line.substr(start, end - start));
    start = end;
  }
  return words;
}

// The line of text starting at pos (without its "\n" or "\r\n"); pos moves past it. Control characters other
// than tabs are bad input: assimp ends lines at some of them (NUL, form feed) where a reader of the file would
// not, and no PLY writer puts them in text.
std::string_view ply_text_line(const std::string& path, const std::string& text, std::size_t& pos, int line_number) {
  const std::size_t end = std::min(text.find('\n', pos), text.size());
  std::string_view line(text.data() + pos, end - pos);
  pos = end + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  for (char c : line)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
      throw InputError(path, "malformed PLY: a control character (byte " +
                                 std::to_string(static_cast<unsigned char>(c)) + ") in a text line", line_number);
  return line;
}

// assimp knows a few element names; of any other it reads the count from the name itself (0, or the digits it
// starts with) and skips no data, so the elements after it would be read from its entries.
void check_ply_element_names(const std::string& path, std::vector<PlyElement>& elements) {
  static const std::array<std::string_view, 6> known = {"vertex", "face", "tristrips", "edge", "material",
                                                        "TextureFile"};
  for (std::size_t e = 0; e < elements.size(); ++e) {
    PlyElement& element = elements[e];
    if (std::find(known.begin(), known.end(), element.name) != known.end()) {
      element.entries_read = element.count;
      continue;
    }
    if (std::isdigit(static_cast<unsigned char>(element.name[0])))
      throw InputError(path, "malformed PLY: element name '" + element.name + "' starts with a digit", element.line);
    for (std::size_t later = e + 1; later < elements.size() && element.count > 0; ++later)
      if (elements[later].count > 0 &&
          std::find(known.begin(), known.end(), elements[later].name) != known.end())
        throw InputError(path,
                         "PLY: element '" + element.name + "' comes before element '" + elements[later].name +
                             "': the mesh reader (assimp) skips no entries of elements other than vertex, face, "
                             "tristrips, edge and material, and would read '" + elements[later].name +
                             "' from them; write it after the mesh elements",
                         element.line);
  }
}

// Reads the header strictly, every line one of the forms the PLY format defines, so that the structure checked
// here is the one assimp reads.
PlyHeader parse_ply_header(const std::string& path, const std::string& text) {
  PlyHeader header;
  bool has_format = false;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size() && pos < (1u << 20)) {
    const std::string_view line = ply_text_line(path, text, pos, ++line_number);
    const std::vector<std::string_view> words = ply_words(line);
    if (line_number == 1) {
      if (line != "ply") throw InputError(path, "malformed PLY: the first line must be 'ply'", 1);
      continue;
    }
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    const std::string keyword(words[0]);
    auto bad = [&](const std::string& what) { return InputError(path, "malformed PLY: " + what, line_number); };
    if (keyword == "end_header") {
      if (!has_format) throw bad("the header has no 'format' line");
      // assimp's reader can wait forever for the line end
      if (pos > text.size()) throw bad("the file ends within the 'end_header' line (no line end after it)");
      check_ply_element_names(path, header.elements);
      header.data_offset = std::min(pos, text.size());
      header.data_line = line_number + 1;
      return header;
    } else if (keyword == "format") {
      if (has_format) throw bad("a second 'format' line");
      if (words.size() != 3) throw bad("a 'format' line is 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (words[1] == "ascii") header.format = PlyFormat::ascii;
      else if (words[1] == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
      else if (words[1] == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
      else throw bad("unknown format '" + std::string(words[1]) + "' (ascii, binary_little_endian, binary_big_endian)");
      has_format = true;
    } else if (keyword == "element") {
      // assimp reads a count from a line without one too (from the name, or the next line)
      if (words.size() != 3) throw bad("an 'element' line is 'element NAME COUNT'");
      PlyElement element;
      element.name = words[1];
      element.count_text = words[2];
      element.line = line_number;
      const char* end = words[2].data() + words[2].size();
      const auto [stop, error] = std::from_chars(words[2].data(), end, element.count);
      if (stop != end || (error != std::errc() && error != std::errc::result_out_of_range))
        throw bad("element '" + element.name + "' has the count '" + element.count_text + "', not a whole number");
      if (error == std::errc::result_out_of_range) element.count = std::numeric_limits<unsigned long long>::max();
      // assimp sizes its arrays by the last element of a name and fills them from all: it writes past their end
      for (const PlyElement& other : header.elements)
        if (other.name == element.name)
          throw bad("element '" + element.name + "' is declared twice (first on line " + std::to_string(other.line) +
                    ")");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw bad("a 'property' line before any 'element' line");
      PlyProperty property;
      const bool list = words.size() > 1 && words[1] == "list";
      if (words.size() != (list ? 5u : 3u))
        throw bad("a 'property' line is 'property TYPE NAME' or 'property list LENGTH_TYPE TYPE NAME'");
      property.list = list;
      property.name = words.back();
      const std::optional<PlyType> value = ply_type(std::string(words[list ? 3 : 1]));
      if (!value) throw bad("property '" + property.name + "' has an unknown type");
      property.value = *value;
      if (list) {
        const std::optional<PlyType> length = ply_type(std::string(words[2]));
        if (!length || !length->integer)
          throw bad("list '" + property.name + "' needs a whole-number length type (uchar, int, ...)");
        property.length = *length;
      }
      for (const PlyProperty& other : header.elements.back().properties)
        if (other.name == property.name)
          throw bad("element '" + header.elements.back().name + "' has property '" + property.name + "' twice");
      header.elements.back().properties.push_back(std::move(property));
    } else {
      throw bad("unknown header line '" + keyword + "' (format, element, property, comment, end_header)");
    }
  }
  throw InputError(path, "malformed PLY: the header has no 'end_header' line");
}

// Each element's entries must fit in the bytes after the header (assimp allocates them all before reading one).
void check_ply_element_counts(const std::string& path, const PlyHeader& header, std::uintmax_t data_bytes) {
  std::uintmax_t left = data_bytes;
  for (const PlyElement& element : header.elements) {
    const std::uintmax_t entry_bytes = element.fewest_bytes(header.format != PlyFormat::ascii);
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

std::string ply_entry(const PlyElement& element, unsigned long long entry) {
  return "entry " + std::to_string(entry + 1) + " of element '" + element.name + "'";
}

// ASCII data: one line per entry (as assimp reads it), holding exactly the values its properties take, so that
// no list length (which assimp allocates before reading the list) exceeds the values on its line.
void check_ply_ascii_data(const std::string& path, const PlyHeader& header, const std::string& text) {
  std::size_t pos = header.data_offset;
  int line_number = header.data_line - 1;
  for (const PlyElement& element : header.elements)
    for (unsigned long long entry = 0; entry < element.entries_read; ++entry) {
      ++line_number;
      if (pos >= text.size())
        throw InputError(path, "malformed PLY: the file ends before " + ply_entry(element, entry) + " (it declares " +
                                   element.count_text + ")", line_number);
      const std::vector<std::string_view> words = ply_words(ply_text_line(path, text, pos, line_number));
      std::size_t used = 0;
      for (const PlyProperty& property : element.properties) {
        if (used >= words.size())
          throw InputError(path, "malformed PLY: " + ply_entry(element, entry) + " has no value for property '" +
                                     property.name + "'", line_number);
        if (property.list) {
          const std::string_view word = words[used];
          unsigned long long length = 0;
          const auto [stop, error] = std::from_chars(word.data(), word.data() + word.size(), length);
          if (stop != word.data() + word.size() || error != std::errc())
            throw InputError(path, "malformed PLY: list '" + property.name + "' of " + ply_entry(element, entry) +
                                       " has the length '" + std::string(word) + "', not a whole number", line_number);
          if (length > words.size() - used - 1)
            throw InputError(path, "malformed PLY: list '" + property.name + "' of " + ply_entry(element, entry) +
                                       " declares " + std::to_string(length) + " values, but its line holds only " +
                                       std::to_string(words.size() - used - 1) + " more", line_number);
          used += 1 + length;
        } else {
          ++used;
        }
      }
      if (used != words.size())
        throw InputError(path, "malformed PLY: " + ply_entry(element, entry) + " has " + std::to_string(words.size()) +
                                   " values where its properties take " + std::to_string(used), line_number);
    }
}

// Binary data: every value and every list within the file.
void check_ply_binary_data(const std::string& path, const PlyHeader& header, const std::string& text) {
  const bool big_endian = header.format == PlyFormat::binary_big_endian;
  std::size_t pos = header.data_offset;
  auto ends_within = [&](const PlyElement& element, unsigned long long entry) {
    return InputError(path, "malformed PLY: the file ends within " + ply_entry(element, entry) + " (it declares " +
                                element.count_text + ")");
  };
  for (const PlyElement& element : header.elements)
    for (unsigned long long entry = 0; entry < element.entries_read; ++entry)
      for (const PlyProperty& property : element.properties) {
        if (!property.list) {
          if (text.size() - pos < property.value.bytes) throw ends_within(element, entry);
          pos += property.value.bytes;
          continue;
        }
        if (text.size() - pos < property.length.bytes) throw ends_within(element, entry);
        std::uint64_t raw = 0;
        for (std::size_t b = 0; b < property.length.bytes; ++b) {
          const std::size_t shift = 8 * (big_endian ? property.length.bytes - 1 - b : b);
          raw |= std::uint64_t{static_cast<unsigned char>(text[pos + b])} << shift;
        }
        pos += property.length.bytes;
        const bool negative = property.length.is_signed && (raw >> (8 * property.length.bytes - 1)) != 0;
        if (negative || raw > (text.size() - pos) / property.value.bytes) {
          const std::string declared = negative ? std::string("a negative number of") : std::to_string(raw);
          throw InputError(path, "malformed PLY: list '" + property.name + "' of " + ply_entry(element, entry) +
                                     " declares " + declared + " values, more than the " +
                                     std::to_string(text.size() - pos) + " bytes left in the file hold");
        }
        pos += raw * property.value.bytes;
      }
}

// assimp 5.2's PLY reader trusts what a file declares: it never returns on some malformed headers (without
// "end_header", or after a first line that only starts with "ply": it waits for more input at the end of the
// file), and it allocates every declared element, and every list at its declared length, before reading them (a
// count of 10^31 asks for terabytes). It reads files named .ply and files whose text starts with "ply"; those are
// checked here first: a strict header within the first megabyte, and data that holds what it declares.
void check_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string first_line;
  std::getline(in, first_line);
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".ply" && !first_line.starts_with("ply")) return;  // not PLY: assimp decides
  in.clear();
  in.seekg(0);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const PlyHeader header = parse_ply_header(path, text);
  check_ply_element_counts(path, header, text.size() - header.data_offset);
  if (header.format == PlyFormat::ascii)
    check_ply_ascii_data(path, header, text);
  else
    check_ply_binary_data(path, header, text);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw InputError(path, "mesh scale must be finite and non-zero on every axis");
  reject_folder(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "mesh file not found");

  check_ply(path);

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
