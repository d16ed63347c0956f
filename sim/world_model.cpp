#include "sim/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>

#include "objects/error.hpp"
#include "robots/kinematics.hpp"
#include "sim/shapes.hpp"

namespace graspsim {
namespace {

// A mesh that is a sphere or a cylinder to within kSymmetryTolerance of its radius shows no rotation about its
// centre (about its axis): every vertex lies on the fitted sphere; every vertex off the cylinder's axis lies on
// its side (a cap's centre vertex may lie on the axis). Anything else (a lumpy scan, a mug's handle, a cup's
// inner wall) counts every rotation.
constexpr double kSymmetryTolerance = 0.02;

WorldModel::Symmetry mesh_symmetry(const TriangleMesh& mesh, const Primitive& fit) {
  if (mesh.vertices.empty() || !(fit.radius > 0.0)) return WorldModel::Symmetry::none;
  const double tolerance = kSymmetryTolerance * fit.radius;
  const Eigen::Vector3d o = fit.origin(), a = fit.axis();
  if (fit.kind == PrimitiveKind::sphere) {
    for (const Eigen::Vector3d& v : mesh.vertices)
      if (std::abs((v - o).norm() - fit.radius) > tolerance) return WorldModel::Symmetry::none;
    return WorldModel::Symmetry::full;
  }
  if (fit.kind == PrimitiveKind::cylinder) {
    for (const Eigen::Vector3d& v : mesh.vertices) {
      const Eigen::Vector3d d = v - o;
      const double r = (d - d.dot(a) * a).norm();
      if (r > tolerance && std::abs(r - fit.radius) > tolerance) return WorldModel::Symmetry::none;
    }
    return WorldModel::Symmetry::axial;
  }
  return WorldModel::Symmetry::none;
}

constexpr double kMinLinkMass = 1e-3;     // kg, for links the URDF gives no inertial
constexpr double kMinLinkInertia = 1e-7;  // kg m^2

SimShape shape_from_geometry(const Geometry& g, const std::string& file, const std::string& link_name) {
  SimShape s;
  s.X_FS = g.X_LG;
  switch (g.type) {
    case Geometry::Type::box:
      s.kind = SimShape::Kind::box;
      s.half_extents = g.box_size / 2;
      break;
    case Geometry::Type::sphere:
      s.kind = SimShape::Kind::sphere;
      s.radius = g.radius;
      break;
    case Geometry::Type::cylinder:
      s.kind = SimShape::Kind::cylinder;
      s.radius = g.radius;
      s.height = g.length;
      break;
    case Geometry::Type::mesh: {
      if (!g.mesh) throw InputError(file, "link '" + link_name + "' collision mesh '" + g.mesh_path + "' is not loaded");
      s.kind = SimShape::Kind::convex;
      s.points = convex_hull_vertices(g.mesh->vertices);
      if (s.points.size() < 4)
        throw InputError(file, "link '" + link_name + "' collision mesh '" + g.mesh_path + "' is flat or empty");
      break;
    }
  }
  return s;
}

}  // namespace

ObjectPhysics object_physics(const ObjectModel& object, double default_density_kg_m3, double fallback_mass_kg,
                             const ColliderSettings& collider, const std::optional<std::filesystem::path>& cache_dir) {
  ObjectPhysics out;
  double density = object.density_kg_m3.value_or(default_density_kg_m3);
  if (object.primitive) {
    const Primitive& p = *object.primitive;
    const PrimitiveInertia local = primitive_inertia(p);
    out.volume = local.volume_m3;
    out.mass = object.mass_kg.value_or(density * local.volume_m3);
    out.inertia = out.mass * local.unit_moments_m2;
    out.X_OC = Eigen::Isometry3d::Identity();
    out.X_OC.linear() = p.pose.linear();
    out.X_OC.translation() = p.pose * local.com_P;
    SimShape s;
    s.X_FS = out.X_OC.inverse() * p.pose;
    switch (p.kind) {
      case PrimitiveKind::box: s.kind = SimShape::Kind::box; s.half_extents = p.half_extents; break;
      case PrimitiveKind::sphere: s.kind = SimShape::Kind::sphere; s.radius = p.radius; break;
      case PrimitiveKind::cylinder: s.kind = SimShape::Kind::cylinder; s.radius = p.radius; s.height = p.height; break;
      case PrimitiveKind::cone: s.kind = SimShape::Kind::cone; s.radius = p.radius; s.height = p.height; break;
    }
    out.shapes.push_back(s);
    out.convex_pieces = 1;
    return out;
  }
  if (!object.mesh) throw InputError(object.source, "object has neither a primitive nor a mesh");
  const TriangleMesh& mesh = *object.mesh;
  // Unit density: the mass is decided below and the inertia scaled to it.
  SolidInertia mp = solid_inertia(mesh, 1.0);
  const TriangleMesh hull = convex_hull_mesh(mesh.vertices);
  const SolidInertia hull_mp = solid_inertia(hull, 1.0);
  if (hull_mp.volume_m3 <= 0.0) throw InputError(object.source, "object mesh is flat or empty");
  if (!(mp.volume_m3 > 0.0)) mp = hull_mp;  // open mesh: use its hull for mass properties
  out.volume = mp.volume_m3;
  out.mass = object.mass_kg.value_or(object.density_kg_m3 || object.mass_kg ? density * mp.volume_m3
                                                                            : default_density_kg_m3 * mp.volume_m3);
  if (!(out.mass > 0.0)) out.mass = fallback_mass_kg;
  Eigen::Matrix3d R;
  Eigen::Vector3d diag;
  principal_axes(mp.inertia * (out.mass / mp.volume_m3), R, diag);
  out.inertia = diag.cwiseMax(1e-9);
  out.X_OC = Eigen::Isometry3d::Identity();
  out.X_OC.linear() = R;
  out.X_OC.translation() = mp.com;
  const Eigen::Isometry3d X_CO = out.X_OC.inverse();
  out.collider = object_collider(object, collider, cache_dir);
  for (const auto& piece : out.collider.pieces) {
    SimShape s;
    s.kind = SimShape::Kind::convex;
    s.X_FS = Eigen::Isometry3d::Identity();
    for (const Eigen::Vector3d& p : piece) s.points.push_back(X_CO * p);
    out.shapes.push_back(std::move(s));
  }
  out.collider.pieces.clear();
  out.convex_pieces = static_cast<int>(out.shapes.size());
  return out;
}

WorldModel make_world_model(std::shared_ptr<const RobotModel> robot_ptr, const ObjectModel& object,
                            const WorldModelOptions& options) {
  if (!robot_ptr) throw std::invalid_argument("make_world_model: no robot");
  const RobotModel& robot = *robot_ptr;
  WorldModel w;
  w.robot = robot_ptr;
  w.base_mode = options.base_mode;
  w.physics = options.physics;
  w.table = options.table;
  w.table_friction = options.table_friction;
  w.table_rolling_friction_m = options.table_rolling_friction_m;
  w.object_friction = options.object_friction;
  w.finger_friction = options.finger_friction;
  w.spinning_friction = options.spinning_friction;
  w.rolling_friction = options.rolling_friction;

  const int root = options.base_mode == BaseMode::floating && options.floating_root_link >= 0 ? options.floating_root_link
                                                                                            : robot.root_link;
  if (options.base_mode == BaseMode::fixed) {
    w.X_WR = options.X_WR;
    if (root != robot.root_link) throw std::invalid_argument("make_world_model: a fixed base starts at the root");
  }
  w.links = subtree_links(robot, root);
  const std::set<int> hand(options.hand_links.begin(), options.hand_links.end());
  // Links on fixed joints are merged into their parent's body (fewer multibody links: the solver's cost grows
  // with them); so are links on locked joints, placed at each start's values (body_layout).
  w.body_of_link.assign(robot.links.size(), -1);
  // Locked joints and their mimic followers.
  for (int j : options.locked_joints)
    if (j < 0 || j >= static_cast<int>(robot.joints.size()) || robot.joints[j].type == JointType::fixed)
      throw std::invalid_argument("make_world_model: cannot lock joint " + std::to_string(j));
  w.locked_joints = options.locked_joints;
  std::sort(w.locked_joints.begin(), w.locked_joints.end());
  w.locked_joints.erase(std::unique(w.locked_joints.begin(), w.locked_joints.end()), w.locked_joints.end());
  w.joint_locked.assign(robot.joints.size(), false);
  for (int j : w.locked_joints) w.joint_locked[j] = true;
  for (std::size_t j = 0; j < robot.joints.size(); ++j)
    if (const auto& mimic = robot.joints[j].mimic; mimic && w.joint_locked[mimic->joint]) w.joint_locked[j] = true;
  for (int link_index : w.links) {
    const Link& link = robot.links[link_index];
    const int pj = link_index == root ? -1 : link.parent_joint;
    if (pj >= 0 && (robot.joints[pj].type == JointType::fixed || w.joint_locked[pj])) {
      w.body_of_link[link_index] = w.body_of_link[robot.joints[pj].parent_link];
      continue;
    }
    SimBody b;
    b.link = link_index;
    b.joint = pj;
    b.parent_body = pj < 0 ? -1 : w.body_of_link[robot.joints[pj].parent_link];
    w.body_of_link[link_index] = static_cast<int>(w.bodies.size());
    w.bodies.push_back(std::move(b));
  }
  // Collision shapes of every link in its own frame (convex hulls of meshes computed once).
  w.link_shapes.assign(robot.links.size(), {});
  for (int link_index : w.links) {
    const Link& link = robot.links[link_index];
    if (hand.empty() || hand.count(link_index)) w.bodies[w.body_of_link[link_index]].hand = true;
    for (const Geometry& g : link.collisions) w.link_shapes[link_index].push_back(shape_from_geometry(g, robot.urdf_path, link.name));
  }
  w.joint_effort.assign(robot.joints.size(), 0.0);
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    double e = robot.joints[j].effort;
    if (j < options.effort_overrides.size() && !std::isnan(options.effort_overrides[j])) e = options.effort_overrides[j];
    if (!(e > 0.0)) e = options.default_effort;
    w.joint_effort[j] = e * options.effort_scale;
  }

  ObjectPhysics op = options.object_physics ? *options.object_physics
                                            : object_physics(object, options.default_density_kg_m3, options.fallback_mass_kg,
                                                             options.physics.collider);
  w.object_name = object.name;
  w.object_shapes = std::move(op.shapes);
  w.X_OC = op.X_OC;
  w.object_mass = op.mass;
  w.object_inertia = op.inertia;
  w.object_convex_pieces = op.convex_pieces;
  w.object_collider = op.collider;
  if (object.primitive) {
    const PrimitiveKind kind = object.primitive->kind;
    w.object_symmetry = kind == PrimitiveKind::sphere ? WorldModel::Symmetry::full
                        : kind == PrimitiveKind::box  ? WorldModel::Symmetry::none
                                                      : WorldModel::Symmetry::axial;
    w.object_axis_O = object.primitive->axis();
    w.object_center_O = object.primitive->origin();
  } else if (object.mesh) {
    w.object_symmetry = mesh_symmetry(*object.mesh, object.virtual_primitive.primitive);
    w.object_axis_O = object.virtual_primitive.primitive.axis();
    w.object_center_O = object.virtual_primitive.primitive.origin();
  }
  if (w.object_symmetry == WorldModel::Symmetry::none) w.object_center_O = w.X_OC.translation();
  w.X_WO0 = options.X_WO;
  w.object_rest_gap_m = object_lowest_z(w, w.X_WO0) - options.table.table_top_z;
  // A bounded collider lies inside the mesh's hull, by up to its deviation: it may start that much above the table.
  const double tolerance = options.rest_tolerance_m + op.collider.max_deviation_m;
  if (!(std::abs(w.object_rest_gap_m) <= tolerance))
    throw std::invalid_argument("make_world_model: object '" + object.name + "' at its pose has its lowest collision point " +
                                std::to_string(w.object_rest_gap_m * 1000) + " mm from the table top (tolerance " +
                                std::to_string(tolerance * 1000) + " mm)");
  return w;
}

double object_lowest_z(const WorldModel& w, const Eigen::Isometry3d& X_WO) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const SimShape& s : w.object_shapes) lowest = std::min(lowest, min_along(s, X_WO * w.X_OC, Eigen::Vector3d::UnitZ()));
  return lowest;
}

Eigen::Matrix3d unseen_rotation(const WorldModel& w, const Eigen::Matrix3d& R_delta) {
  switch (w.object_symmetry) {
    case WorldModel::Symmetry::full:
      return R_delta;
    case WorldModel::Symmetry::axial: {
      // Swing-twist: the twist keeps the quaternion's vector part along the axis (the axis is the same in both
      // frames of R_delta); a half turn about an axis across it has no twist.
      const Eigen::Quaterniond q(R_delta);
      const Eigen::Vector3d a = w.object_axis_O.normalized();
      Eigen::Vector4d c(q.w(), 0.0, 0.0, 0.0);
      c.tail<3>() = q.vec().dot(a) * a;
      if (!(c.norm() > 1e-12)) return Eigen::Matrix3d::Identity();
      c.normalize();
      return Eigen::Quaterniond(c[0], c[1], c[2], c[3]).toRotationMatrix();
    }
    case WorldModel::Symmetry::none:
      break;
  }
  return Eigen::Matrix3d::Identity();
}

BodyLayout body_layout(const WorldModel& w, const WorldStart& start) {
  const RobotModel& robot = *w.robot;
  if (!w.locked_joints.empty() && start.q.size() != robot.nq)
    throw std::invalid_argument("World: the start gives " + std::to_string(start.q.size()) + " joint values for " +
                                std::to_string(robot.nq) + " (locked joints need theirs)");
  BodyLayout out;
  // Locked joints' values: the start's, and their mimic followers'.
  std::vector<double> locked(robot.joints.size(), 0.0);
  for (int j : w.locked_joints) locked[j] = start.q[robot.joints[j].q_index];
  for (std::size_t j = 0; j < robot.joints.size(); ++j)
    if (const auto& mimic = robot.joints[j].mimic; mimic && w.joint_locked[mimic->joint])
      locked[j] = mimic->multiplier * locked[mimic->joint] + mimic->offset;
  const int root = w.bodies.front().link;
  out.X_BL.assign(robot.links.size(), Eigen::Isometry3d::Identity());
  for (int link_index : w.links) {
    const Link& link = robot.links[link_index];
    const int pj = link_index == root ? -1 : link.parent_joint;
    if (pj >= 0 && (robot.joints[pj].type == JointType::fixed || w.joint_locked[pj])) {
      const Joint& joint = robot.joints[pj];
      const int parent_link = joint.parent_link;
      out.X_BL[link_index] = out.X_BL[parent_link] * joint.X_PJ *
                             (joint.type == JointType::fixed ? Eigen::Isometry3d::Identity() : joint_motion(joint, locked[pj]));
    }
  }
  // Mass properties and shapes of each body from all its links.
  out.bodies.resize(w.bodies.size());
  std::vector<double> mass(w.bodies.size(), 0.0);
  std::vector<Eigen::Vector3d> first(w.bodies.size(), Eigen::Vector3d::Zero());
  for (int link_index : w.links) {
    const Link& link = robot.links[link_index];
    const int bi = w.body_of_link[link_index];
    SimBodyPhysics& b = out.bodies[bi];
    for (SimShape sh : w.link_shapes[link_index]) {
      sh.X_FS = out.X_BL[link_index] * sh.X_FS;
      b.shapes.push_back(std::move(sh));
    }
    if (link.inertial && link.inertial->mass > 0.0) {
      mass[bi] += link.inertial->mass;
      first[bi] += link.inertial->mass * (out.X_BL[link_index] * link.inertial->X_LI.translation());
    }
  }
  for (SimBodyPhysics& b : out.bodies) b.shapes = simplify_shapes(std::move(b.shapes));  // mass comes from the inertials
  std::vector<Eigen::Matrix3d> inertia(w.bodies.size(), Eigen::Matrix3d::Zero());
  for (int link_index : w.links) {
    const Link& link = robot.links[link_index];
    const int bi = w.body_of_link[link_index];
    if (!(link.inertial && link.inertial->mass > 0.0)) continue;
    const Eigen::Vector3d com = first[bi] / mass[bi];
    const Eigen::Matrix3d R = out.X_BL[link_index].linear() * link.inertial->X_LI.linear();
    const Eigen::Vector3d d = out.X_BL[link_index] * link.inertial->X_LI.translation() - com;
    inertia[bi] += R * link.inertial->inertia * R.transpose() +
                   link.inertial->mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  for (std::size_t bi = 0; bi < w.bodies.size(); ++bi) {
    SimBodyPhysics& b = out.bodies[bi];
    if (mass[bi] > 0.0) {
      Eigen::Matrix3d R;
      Eigen::Vector3d d;
      principal_axes(inertia[bi], R, d);
      b.mass = mass[bi];
      b.principal_inertia = d.cwiseMax(kMinLinkInertia);
      b.X_LC = Eigen::Isometry3d::Identity();
      b.X_LC.linear() = R;
      b.X_LC.translation() = first[bi] / mass[bi];
    } else {
      b.mass = kMinLinkMass;
      b.principal_inertia = Eigen::Vector3d::Constant(kMinLinkInertia);
    }
  }
  return out;
}

}  // namespace graspsim
