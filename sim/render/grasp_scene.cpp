#include "sim/render/grasp_scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace graspsim {
namespace {

using Mesh = TriangleMesh;

// Appends src, moved by X, to dst.
void append(Mesh& dst, const Mesh& src, const Eigen::Isometry3d& X) {
  const int offset = static_cast<int>(dst.vertices.size());
  for (const Eigen::Vector3d& v : src.vertices) dst.vertices.push_back(X * v);
  for (const Eigen::Vector3i& t : src.triangles) dst.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

// A frame at `origin` whose z axis is `z` (unit).
Eigen::Isometry3d frame_along(const Eigen::Vector3d& origin, const Eigen::Vector3d& z) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  X.translation() = origin;
  return X;
}

// A thin cylinder from a to b (nothing when they coincide).
void append_tube(Mesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const double length = (b - a).norm();
  if (length < 1e-9) return;
  append(mesh, primitive_mesh(Primitive::cylinder(radius, length), 8), frame_along(0.5 * (a + b), (b - a) / length));
}

void append_sphere(Mesh& mesh, const Eigen::Vector3d& center, double radius) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = center;
  append(mesh, primitive_mesh(Primitive::sphere(radius), 16), X);
}

// A cone with its apex at `apex`, its base `height` away along -direction (so it opens against `direction`).
void append_cone(Mesh& mesh, const Eigen::Vector3d& apex, const Eigen::Vector3d& direction, double height,
                 double radius, int segments) {
  // The primitive cone's origin is at half height and its apex at +h/2 along its z.
  append(mesh, primitive_mesh(Primitive::cone(radius, height), segments), frame_along(apex - 0.5 * height * direction, direction));
}

// Points of a circle of radius r round z at height z0, in a primitive frame.
std::vector<Eigen::Vector3d> circle(double r, double z0, int segments, int plane = 2) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= segments; ++i) {
    const double a = 2.0 * std::numbers::pi * i / segments;
    Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), z0);
    if (plane == 0) p = Eigen::Vector3d(z0, r * std::cos(a), r * std::sin(a));
    if (plane == 1) p = Eigen::Vector3d(r * std::cos(a), z0, r * std::sin(a));
    points.push_back(p);
  }
  return points;
}

// The edges of a primitive (its own frame) as line segments: box edges; sphere great circles; cylinder rims and
// side lines; cone base rim and lines to the apex.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> primitive_edges(const Primitive& p) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
  auto polyline = [&](const std::vector<Eigen::Vector3d>& points) {
    for (std::size_t i = 1; i < points.size(); ++i) edges.emplace_back(points[i - 1], points[i]);
  };
  constexpr int kSegments = 32, kSideLines = 8;
  switch (p.kind) {
    case PrimitiveKind::box: {
      const Eigen::Vector3d h = p.half_extents;
      for (int axis = 0; axis < 3; ++axis)
        for (int s1 : {-1, 1})
          for (int s2 : {-1, 1}) {
            Eigen::Vector3d a = h, b = h;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            a[axis] = -h[axis];
            b[axis] = h[axis];
            a[u] = b[u] = s1 * h[u];
            a[v] = b[v] = s2 * h[v];
            edges.emplace_back(a, b);
          }
      break;
    }
    case PrimitiveKind::sphere:
      for (int plane = 0; plane < 3; ++plane) polyline(circle(p.radius, 0.0, kSegments, plane));
      break;
    case PrimitiveKind::cylinder:
      polyline(circle(p.radius, -p.height / 2, kSegments));
      polyline(circle(p.radius, p.height / 2, kSegments));
      for (int i = 0; i < kSideLines; ++i) {
        const Eigen::Vector3d q = circle(p.radius, 0.0, kSideLines)[static_cast<std::size_t>(i)];
        edges.emplace_back(Eigen::Vector3d(q.x(), q.y(), -p.height / 2), Eigen::Vector3d(q.x(), q.y(), p.height / 2));
      }
      break;
    case PrimitiveKind::cone: {
      polyline(circle(p.radius, -p.height / 2, kSegments));
      const std::vector<Eigen::Vector3d> base = circle(p.radius, -p.height / 2, kSideLines);
      for (int i = 0; i < kSideLines; ++i) edges.emplace_back(base[static_cast<std::size_t>(i)], Eigen::Vector3d(0, 0, p.height / 2));
      break;
    }
  }
  return edges;
}

double mesh_radius(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh.vertices) box.extend(v);
  return box.isEmpty() ? 0.0 : 0.5 * box.diagonal().norm();
}

Eigen::Vector4d with_alpha(const Eigen::Vector4d& rgba, double alpha) { return {rgba[0], rgba[1], rgba[2], alpha}; }

const Eigen::Vector4d kTableColour(0.62, 0.50, 0.38, 1.0);
const Eigen::Vector4d kWireColour(0.12, 0.12, 0.14, 1.0);
const Eigen::Vector4d kRayColour(0.35, 0.35, 0.38, 1.0);
const Eigen::Vector4d kNormalColour(0.15, 0.15, 0.15, 1.0);
const Eigen::Vector4d kPhysicsContactColour(0.05, 0.85, 0.95, 1.0);
const Eigen::Vector4d kTouchingLinkColour(0.90, 0.20, 0.80, 1.0);
constexpr double kConeAlpha = 0.35;

}  // namespace

Eigen::Vector4d object_colour() { return {0.55, 0.75, 0.95, 1.0}; }

Eigen::Vector4d hand_part_colour(HandPart part) {
  switch (part) {
    case HandPart::thumb: return {0.90, 0.15, 0.15, 1.0};
    case HandPart::finger1: return {0.10, 0.70, 0.20, 1.0};
    case HandPart::finger2: return {0.15, 0.30, 0.95, 1.0};
    case HandPart::palm: return {0.95, 0.80, 0.10, 1.0};
    case HandPart::none: break;
  }
  return {0.5, 0.5, 0.5, 1.0};
}

Eigen::Vector3d outcome_colour(SnapshotOutcome outcome) {
  switch (outcome) {
    case SnapshotOutcome::held: return {0.10, 0.70, 0.20};
    case SnapshotOutcome::dropped: return {0.85, 0.10, 0.10};
    case SnapshotOutcome::beyond_hand_strength: return {0.95, 0.55, 0.05};
    case SnapshotOutcome::none: break;
  }
  return {0.0, 0.0, 0.0};
}

RobotAppearance robot_appearance(const RobotModel& model, RobotGeometry geometry) {
  RobotAppearance appearance;
  for (const Link& link : model.links) appearance.link_names.push_back(link.name);
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const std::vector<Geometry>& shapes = geometry == RobotGeometry::visual ? model.links[l].visuals : model.links[l].collisions;
    for (const Geometry& g : shapes) {
      RobotAppearance::Part part;
      part.link = static_cast<int>(l);
      part.X_LG = g.X_LG;
      part.rgba = geometry == RobotGeometry::visual ? g.rgba : Eigen::Vector4d(0.55, 0.65, 0.75, 1.0);
      switch (g.type) {
        case Geometry::Type::box: part.mesh = std::make_shared<Mesh>(primitive_mesh(Primitive::box(g.box_size / 2))); break;
        case Geometry::Type::sphere: part.mesh = std::make_shared<Mesh>(primitive_mesh(Primitive::sphere(g.radius))); break;
        case Geometry::Type::cylinder:
          part.mesh = std::make_shared<Mesh>(primitive_mesh(Primitive::cylinder(g.radius, g.length)));
          break;
        case Geometry::Type::mesh: part.mesh = g.mesh; break;
      }
      if (part.mesh && !part.mesh->triangles.empty()) appearance.parts.push_back(std::move(part));
    }
  }
  return appearance;
}

std::shared_ptr<const TriangleMesh> object_surface(const ObjectModel& object) {
  if (object.mesh) return object.mesh;
  if (object.primitive) return std::make_shared<Mesh>(primitive_mesh(*object.primitive, 64));
  return nullptr;
}

RenderScene compose(const GraspScene& scene, const RobotAppearance* robot, std::shared_ptr<const TriangleMesh> object,
                    const ComposeOptions& options) {
  RenderScene out;
  if (scene.outcome != SnapshotOutcome::none) out.border = outcome_colour(scene.outcome);
  auto add = [&out](std::string name, Mesh mesh, const Eigen::Vector4d& rgba, bool frame = true) {
    if (mesh.triangles.empty()) return;
    out.items.push_back({std::move(name), std::make_shared<const Mesh>(std::move(mesh)), Eigen::Isometry3d::Identity(), rgba, frame});
  };

  if (robot && !scene.X_WL.empty()) {
    for (const RobotAppearance::Part& part : robot->parts) {
      if (part.link < 0 || static_cast<std::size_t>(part.link) >= scene.X_WL.size()) continue;
      if (!scene.drawn_links.empty() &&
          std::find(scene.drawn_links.begin(), scene.drawn_links.end(), part.link) == scene.drawn_links.end())
        continue;
      const bool touching = std::find(scene.touching_links.begin(), scene.touching_links.end(), part.link) != scene.touching_links.end();
      const bool framed = options.frame_robot && (options.framed_links.empty() ||
                          std::find(options.framed_links.begin(), options.framed_links.end(), part.link) != options.framed_links.end());
      out.items.push_back({"robot/" + robot->link_names[static_cast<std::size_t>(part.link)], part.mesh,
                           scene.X_WL[static_cast<std::size_t>(part.link)] * part.X_LG,
                           touching ? kTouchingLinkColour : part.rgba, framed});
    }
  }
  double scale = options.marker_scale_m;
  if (object && scene.X_WO) {
    out.items.push_back({"object", object, *scene.X_WO, object_colour(), true});
    if (scale <= 0.0) scale = mesh_radius(scene.virtual_primitive ? primitive_mesh(*scene.virtual_primitive, 16) : *object);
  }
  if (scale <= 0.0) scale = 0.05;
  if (scene.table) {
    const TablePlacement& t = *scene.table;
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.translation() = Eigen::Vector3d(t.table_center_xy_W.x(), t.table_center_xy_W.y(), t.table_top_z - t.table_half_extents.z());
    Mesh table;
    append(table, primitive_mesh(Primitive::box(t.table_half_extents)), X_WT);
    add("table", std::move(table), kTableColour, false);
  }

  const double wire = std::max(0.004 * scale, 0.0004), marker = std::max(0.07 * scale, 0.002);
  if (scene.virtual_primitive && scene.X_WO) {
    const Eigen::Isometry3d X_WP = *scene.X_WO * scene.virtual_primitive->pose;
    Mesh wireframe;
    for (const auto& [a, b] : primitive_edges(*scene.virtual_primitive)) append_tube(wireframe, X_WP * a, X_WP * b, wire);
    add("virtual_primitive", std::move(wireframe), kWireColour);
  }
  for (std::size_t i = 0; i < scene.prints.size(); ++i) {
    const PrintMark& print = scene.prints[i];
    Mesh dot;
    append(dot, primitive_mesh(Primitive::box(Eigen::Vector3d::Constant(0.6 * marker))), Eigen::Isometry3d(Eigen::Translation3d(print.p_W)));
    add("print/" + std::to_string(i), std::move(dot), hand_part_colour(print.part));
    if (print.ray_end_W) {
      Mesh ray;
      append_tube(ray, print.p_W, *print.ray_end_W, wire);
      add("ray/" + std::to_string(i), std::move(ray), kRayColour);
    }
  }
  auto add_contacts = [&](const std::vector<ContactMark>& contacts, const std::string& kind, bool cones) {
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const ContactMark& c = contacts[i];
      const Eigen::Vector3d n = c.n_W.normalized();
      const std::string index = std::to_string(i);
      const Eigen::Vector4d colour = cones ? hand_part_colour(c.part) : kPhysicsContactColour;
      Mesh dot;
      append_sphere(dot, c.p_W, cones ? marker : 0.8 * marker);
      add("contact/" + kind + "/" + index, std::move(dot), colour);
      // The normal: a shaft outside the object ending in a head at the contact, pointing the way the finger pushes.
      const double length = 0.5 * scale;
      Mesh arrow;
      append_tube(arrow, c.p_W - length * n, c.p_W - 0.25 * length * n, 1.5 * wire);
      append_cone(arrow, c.p_W - 0.05 * length * n, n, 0.2 * length, 3.0 * wire, 12);
      add("normal/" + kind + "/" + index, std::move(arrow), cones ? kNormalColour : kPhysicsContactColour);
      if (cones) {
        const double height = 0.45 * scale;
        Mesh cone;
        append_cone(cone, c.p_W, n, height, height * std::max(c.friction, 0.0), 32);
        add("cone/" + kind + "/" + index, std::move(cone), with_alpha(colour, kConeAlpha));
      }
    }
  };
  add_contacts(scene.planned_contacts, "planned", true);
  add_contacts(scene.physics_contacts, "physics", false);
  return out;
}

}  // namespace graspsim
