#include "sim/collider.hpp"

#include <meshoptimizer.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <thread>
#include <utility>

#include "objects/error.hpp"
#include "objects/solid_inertia.hpp"
#include "sim/shapes.hpp"

namespace graspsim {
namespace {

using Piece = std::vector<Eigen::Vector3d>;
constexpr double kNearlyConvex = 0.97;  // a closed mesh with this share of its hull's volume is taken as convex
constexpr int kCacheFormat = 2;         // bump when the algorithm or the file format changes

// Outward face planes (unit normal n, offset d: n . p <= d inside) of the hull of `points`.
struct Plane {
  Eigen::Vector3d n;
  double d;
};
std::vector<Plane> hull_planes(const Piece& points) {
  const TriangleMesh hull = convex_hull_mesh(points);
  std::vector<Plane> planes;
  planes.reserve(hull.triangles.size());
  for (const Eigen::Vector3i& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[t[0]];
    const Eigen::Vector3d n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a);
    const double len = n.norm();
    if (len > 0.0) planes.push_back({n / len, n.dot(a) / len});
  }
  return planes;
}

// Distance of p outside the convex set bounded by `planes` (<= 0 inside; the largest plane distance, a lower
// bound of the true distance that is exact over the faces).
double outside(const std::vector<Plane>& planes, const Eigen::Vector3d& p) {
  double m = -std::numeric_limits<double>::infinity();
  for (const Plane& q : planes) m = std::max(m, q.n.dot(p) - q.d);
  return m;
}

double hull_volume(const Piece& points) { return solid_inertia(convex_hull_mesh(points), 1.0).volume_m3; }

bool nearly_convex(const TriangleMesh& mesh) {
  const double volume = solid_inertia(mesh, 1.0).volume_m3;
  return !(volume > 0.0) || volume >= kNearlyConvex * hull_volume(mesh.vertices);  // open: its hull stands in
}

// The mesh decimated to about `triangles` triangles (meshoptimizer's quadric edge collapse, which keeps a subset
// of the vertices), its vertices renumbered in order of first use.
TriangleMesh decimated(const TriangleMesh& mesh, int triangles) {
  if (static_cast<int>(mesh.triangles.size()) <= triangles) return mesh;
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) positions.push_back(static_cast<float>(v[k]));
  std::vector<unsigned int> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const Eigen::Vector3i& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<unsigned int>(t[k]));
  std::vector<unsigned int> kept(indices.size());
  const std::size_t n = meshopt_simplify(kept.data(), indices.data(), indices.size(), positions.data(),
                                         mesh.vertices.size(), 3 * sizeof(float), static_cast<std::size_t>(triangles) * 3,
                                         1.0f /* no error bound: the count decides */, 0, nullptr);
  TriangleMesh out;
  out.source = mesh.source;
  std::vector<int> renumber(mesh.vertices.size(), -1);
  for (std::size_t i = 0; i + 2 < n; i += 3) {
    Eigen::Vector3i t;
    for (int k = 0; k < 3; ++k) {
      int& r = renumber[kept[i + k]];
      if (r < 0) r = static_cast<int>(out.vertices.size()), out.vertices.push_back(mesh.vertices[kept[i + k]]);
      t[k] = r;
    }
    out.triangles.push_back(t);
  }
  return out;
}

// Merges the two pieces whose joint hull adds the least volume until at most max_hulls remain.
std::vector<Piece> merged_to(std::vector<Piece> pieces, int max_hulls, int max_vertices) {
  if (static_cast<int>(pieces.size()) <= max_hulls) return pieces;
  std::vector<double> volume(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) volume[i] = hull_volume(pieces[i]);
  std::vector<bool> gone(pieces.size(), false);
  auto joint = [&](std::size_t a, std::size_t b) {
    Piece u = pieces[a];
    u.insert(u.end(), pieces[b].begin(), pieces[b].end());
    return u;
  };
  std::map<std::pair<std::size_t, std::size_t>, double> cost;  // ordered: ties go to the lowest indices
  for (std::size_t a = 0; a < pieces.size(); ++a)
    for (std::size_t b = a + 1; b < pieces.size(); ++b) cost[{a, b}] = hull_volume(joint(a, b)) - volume[a] - volume[b];
  for (int left = static_cast<int>(pieces.size()); left > max_hulls; --left) {
    auto best = cost.begin();
    for (auto it = cost.begin(); it != cost.end(); ++it)
      if (it->second < best->second) best = it;
    const auto [a, b] = best->first;
    pieces[a] = bounded_hull(joint(a, b), max_vertices);
    volume[a] = hull_volume(pieces[a]);
    gone[b] = true;
    for (auto it = cost.begin(); it != cost.end();) {
      const auto [i, j] = it->first;
      if (i == b || j == b) it = cost.erase(it);
      else if (i == a || j == a) it->second = hull_volume(joint(i, j)) - volume[i] - volume[j], ++it;
      else ++it;
    }
  }
  std::vector<Piece> out;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!gone[i]) out.push_back(std::move(pieces[i]));
  return out;
}

// The largest distance between the collider and the surface: a surface vertex outside every piece, or a piece
// vertex outside the surface's convex hull.
double deviation(const std::vector<Piece>& pieces, const TriangleMesh& surface) {
  std::vector<std::vector<Plane>> planes;
  planes.reserve(pieces.size());
  for (const Piece& p : pieces) planes.push_back(hull_planes(p));
  double worst = 0.0;
  for (const Eigen::Vector3d& v : surface.vertices) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& pl : planes) {
      nearest = std::min(nearest, outside(pl, v));
      if (nearest <= worst) break;  // cannot raise the maximum
    }
    worst = std::max(worst, nearest);
  }
  const std::vector<Plane> surface_hull = hull_planes(surface.vertices);
  for (const Piece& p : pieces)
    for (const Eigen::Vector3d& v : p) worst = std::max(worst, outside(surface_hull, v));
  return worst;
}

// ---- the on-disk cache -------------------------------------------------------------------------------------

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 0x100000001b3ULL;
  return h;
}

std::string format_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trip exact
  return buf;
}

std::string serialise(const ObjectCollider& c) {
  std::ostringstream out;
  out << "graspsim-collider " << kCacheFormat << "\nkind " << to_string(c.kind) << "\nmax_deviation_m "
      << format_double(c.max_deviation_m) << "\npieces " << c.pieces.size() << "\n";
  for (const Piece& p : c.pieces) {
    out << "piece " << p.size() << "\n";
    for (const Eigen::Vector3d& v : p)
      out << format_double(v.x()) << " " << format_double(v.y()) << " " << format_double(v.z()) << "\n";
  }
  out << "end\n";
  return out.str();
}

std::optional<ObjectCollider> parse(const std::string& text, ColliderKind kind) {
  std::istringstream in(text);
  std::string word, kind_name;
  int format = 0;
  std::size_t n = 0;
  ObjectCollider c;
  c.kind = kind;
  if (!(in >> word >> format) || word != "graspsim-collider" || format != kCacheFormat) return std::nullopt;
  if (!(in >> word >> kind_name) || word != "kind" || kind_name != to_string(kind)) return std::nullopt;
  std::string number;
  if (!(in >> word >> number) || word != "max_deviation_m") return std::nullopt;
  c.max_deviation_m = std::strtod(number.c_str(), nullptr);
  if (!(in >> word >> n) || word != "pieces" || n == 0 || n > 100000) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t m = 0;
    if (!(in >> word >> m) || word != "piece" || m < 4 || m > 1000000) return std::nullopt;
    Piece p(m);
    for (Eigen::Vector3d& v : p)
      for (int k = 0; k < 3; ++k) {
        if (!(in >> number)) return std::nullopt;
        char* end = nullptr;
        v[k] = std::strtod(number.c_str(), &end);
        if (*end != '\0' || !std::isfinite(v[k])) return std::nullopt;
      }
    c.vertices += static_cast<int>(m);
    c.pieces.push_back(std::move(p));
  }
  if (!(in >> word) || word != "end") return std::nullopt;
  c.hulls = static_cast<int>(c.pieces.size());
  return c;
}

void store(const std::filesystem::path& file, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) return;
  const std::filesystem::path tmp =
      file.string() + ".tmp." + std::to_string(::getpid()) + "." +
      std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.good()) {
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, file, ec);  // atomic: a reader sees the old entry or the whole new one
  if (ec) std::filesystem::remove(tmp, ec);
}

// ---- building --------------------------------------------------------------------------------------------

ColliderKind kind_for(const ObjectModel& object, const TriangleMesh& collision) {
  switch (object.collision) {
    case CollisionShape::convex_hull: return ColliderKind::convex_hull;
    case CollisionShape::decomposition: return ColliderKind::decomposition;
    case CollisionShape::convex_pieces: return ColliderKind::convex_pieces;
    case CollisionShape::automatic: break;
  }
  // A separate collision mesh in several parts is a decomposition shipped as one file (YCB's textured_vhacd.stl;
  // touching pieces may weld into one part that is not itself convex).
  if (object.collision_mesh && connected_parts(collision).size() > 1) return ColliderKind::convex_pieces;
  return nearly_convex(collision) ? ColliderKind::convex_hull : ColliderKind::decomposition;
}

std::vector<Piece> build_pieces(const TriangleMesh& collision, ColliderKind kind, const ColliderSettings& s) {
  std::vector<Piece> pieces;
  switch (kind) {
    case ColliderKind::primitive:
      break;
    case ColliderKind::convex_hull:
      pieces.push_back(bounded_hull(collision.vertices, s.max_hull_vertices));
      break;
    case ColliderKind::convex_pieces:
      for (const TriangleMesh& part : connected_parts(collision))
        if (Piece p = bounded_hull(part.vertices, s.max_hull_vertices); !p.empty()) pieces.push_back(std::move(p));
      break;  // as many as shipped: merging the author's pieces would undo their decomposition
    case ColliderKind::decomposition: {
      for (Piece& p : convex_decomposition(decimated(collision, s.decomposition_triangles), s.concavity,
                                           s.max_hull_vertices))
        if (Piece b = bounded_hull(p, s.max_hull_vertices); !b.empty()) pieces.push_back(std::move(b));
      pieces = merged_to(std::move(pieces), s.max_hulls, s.max_hull_vertices);
      break;
    }
  }
  std::erase_if(pieces, [](const Piece& p) { return p.empty(); });
  if (pieces.empty() && kind != ColliderKind::primitive) {
    Piece hull = bounded_hull(collision.vertices, s.max_hull_vertices);  // a decomposition that found nothing
    if (!hull.empty()) pieces.push_back(std::move(hull));
  }
  return pieces;
}

}  // namespace

const char* to_string(ColliderKind kind) {
  switch (kind) {
    case ColliderKind::primitive: return "primitive";
    case ColliderKind::convex_hull: return "convex_hull";
    case ColliderKind::decomposition: return "decomposition";
    case ColliderKind::convex_pieces: return "convex_pieces";
  }
  return "?";
}

std::optional<std::filesystem::path> default_collider_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "graspsim" / "colliders";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "graspsim" / "colliders";
  return std::nullopt;
}

std::string collider_cache_key(const TriangleMesh& mesh, ColliderKind kind, const ColliderSettings& s) {
  // Two 64-bit FNV-1a hashes with different offsets: 128 bits, enough that distinct meshes never share a key.
  std::uint64_t h[2] = {0xcbf29ce484222325ULL, 0x84222325cbf29ce4ULL};
  for (std::uint64_t& x : h) {
    const int header[] = {kCacheFormat, static_cast<int>(kind), s.max_hull_vertices, s.max_hulls,
                          s.decomposition_triangles};
    x = fnv1a(x, header, sizeof header);
    x = fnv1a(x, &s.concavity, sizeof s.concavity);
    const std::size_t counts[] = {mesh.vertices.size(), mesh.triangles.size()};
    x = fnv1a(x, counts, sizeof counts);
    for (const Eigen::Vector3d& v : mesh.vertices) x = fnv1a(x, v.data(), 3 * sizeof(double));
    for (const Eigen::Vector3i& t : mesh.triangles) x = fnv1a(x, t.data(), 3 * sizeof(int));
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h[0]),
                static_cast<unsigned long long>(h[1]));
  return buf;
}

ObjectCollider object_collider(const ObjectModel& object, const ColliderSettings& settings,
                               const std::optional<std::filesystem::path>& cache_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  ObjectCollider out;
  if (object.primitive) return out;
  if (!object.mesh) throw InputError(object.source, "object has neither a primitive nor a mesh");
  if (settings.max_hull_vertices < 4 || settings.max_hulls < 1 || settings.decomposition_triangles < 4)
    throw std::invalid_argument("collider settings: max_hull_vertices >= 4, max_hulls >= 1, "
                                "decomposition_triangles >= 4");
  const TriangleMesh& collision = object.collision_mesh ? *object.collision_mesh : *object.mesh;
  const ColliderKind kind = kind_for(object, collision);
  std::optional<std::filesystem::path> file;
  if (cache_dir) {
    file = *cache_dir / (collider_cache_key(collision, kind, settings) + ".txt");
    std::ifstream in(*file, std::ios::binary);
    if (in) {
      std::ostringstream text;
      text << in.rdbuf();
      if (std::optional<ObjectCollider> c = parse(text.str(), kind)) {
        c->cached = true;
        c->build_s = seconds();
        return *c;
      }
    }
  }
  out.kind = kind;
  out.pieces = build_pieces(collision, kind, settings);
  if (out.pieces.empty()) throw InputError(object.source, "the collision mesh is flat or empty");
  out.hulls = static_cast<int>(out.pieces.size());
  for (const Piece& p : out.pieces) out.vertices += static_cast<int>(p.size());
  out.max_deviation_m = deviation(out.pieces, *object.mesh);
  if (file) store(*file, serialise(out));
  out.build_s = seconds();
  return out;
}

std::vector<Eigen::Vector3d> bounded_hull(const std::vector<Eigen::Vector3d>& points, int max_vertices) {
  if (points.size() < 4) return {};
  const int n = static_cast<int>(points.size());
  std::vector<int> chosen;
  auto choose = [&](int i) {
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end()) chosen.push_back(i);
  };
  for (int k = 0; k < 3; ++k) {
    int lo = 0, hi = 0;
    for (int i = 1; i < n; ++i) {
      if (points[i][k] < points[lo][k]) lo = i;
      if (points[i][k] > points[hi][k]) hi = i;
    }
    choose(lo);
    choose(hi);
  }
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i)
    if (std::find(chosen.begin(), chosen.end(), i) == chosen.end()) candidates.push_back(i);
  auto selection = [&] {
    Piece p;
    for (int i : chosen) p.push_back(points[i]);
    return p;
  };
  // Tolerance for "outside": relative to the set's size, above Bullet's hull quantisation (2^-30 of the
  // extent), so that coplanar points do not count.
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : points) box.extend(p);
  const double eps = 1e-7 * box.diagonal().norm();
  if (!(box.diagonal().norm() > 0.0)) return {};
  while (static_cast<int>(chosen.size()) < max_vertices) {
    const std::vector<Plane> planes = chosen.size() >= 4 ? hull_planes(selection()) : std::vector<Plane>{};
    int best = -1;
    double best_d = eps;
    if (planes.empty()) {
      // Not yet a solid: the point farthest from those chosen.
      for (int i : candidates) {
        double d = std::numeric_limits<double>::infinity();
        for (int c : chosen) d = std::min(d, (points[i] - points[c]).norm());
        if (d > best_d) best_d = d, best = i;
      }
    } else {
      std::vector<int> still_outside;  // the hull only grows: a point inside stays inside
      for (int i : candidates) {
        const double d = outside(planes, points[i]);
        if (d <= eps) continue;
        still_outside.push_back(i);
        if (d > best_d) best_d = d, best = i;
      }
      candidates.swap(still_outside);
    }
    if (best < 0) break;
    choose(best);
    std::erase(candidates, best);
  }
  const double size = box.diagonal().norm();
  if (chosen.size() < 4 || !(hull_volume(selection()) > 1e-9 * size * size * size)) return {};  // flat
  return selection();
}

std::vector<TriangleMesh> connected_parts(const TriangleMesh& mesh) {
  // Union-find over triangles joined by a shared edge.
  const int n = static_cast<int>(mesh.triangles.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  std::map<std::pair<int, int>, int> edge_owner;
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      const auto [it, fresh] = edge_owner.emplace(std::minmax(a, b), t);
      if (!fresh) parent[root(t)] = root(it->second);
    }
  std::map<int, int> part_of_root;  // in order of each part's first triangle
  std::vector<TriangleMesh> parts;
  std::vector<std::map<int, int>> renumber;
  for (int t = 0; t < n; ++t) {
    const int r = root(t);
    auto [it, fresh] = part_of_root.emplace(r, static_cast<int>(parts.size()));
    if (fresh) parts.emplace_back(), renumber.emplace_back(), parts.back().source = mesh.source;
    TriangleMesh& part = parts[it->second];
    Eigen::Vector3i tri;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      auto [vi, added] = renumber[it->second].emplace(v, static_cast<int>(part.vertices.size()));
      if (added) part.vertices.push_back(mesh.vertices[v]);
      tri[k] = vi->second;
    }
    part.triangles.push_back(tri);
  }
  return parts;
}

}  // namespace graspsim
