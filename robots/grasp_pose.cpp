#include "robots/grasp_pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

std::string mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

// ------------------------------------------------------------------------------------------ object geometry

// Signed distance in the primitive's own frame (exact for box, sphere, cylinder and cone).
double primitive_signed_distance(const Primitive& prim, const Eigen::Vector3d& p) {
  switch (prim.kind) {
    case PrimitiveKind::sphere:
      return p.norm() - prim.radius;
    case PrimitiveKind::box: {
      const Eigen::Vector3d q = p.cwiseAbs() - prim.half_extents;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case PrimitiveKind::cylinder: {
      const Eigen::Vector2d d(std::sqrt(p.x() * p.x() + p.y() * p.y()) - prim.radius, std::abs(p.z()) - 0.5 * prim.height);
      return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }
    case PrimitiveKind::cone: {
      // In the (rho, z) half plane the cone is the triangle (0, -h/2), (R, -h/2), (0, h/2); its surface is the
      // base segment and the slanted segment (the axis edge is interior).
      const double h = prim.height, R = prim.radius;
      const Eigen::Vector2d x(std::sqrt(p.x() * p.x() + p.y() * p.y()), p.z());
      const Eigen::Vector2d a(0, -0.5 * h), b(R, -0.5 * h), c(0, 0.5 * h);
      auto segment = [&](const Eigen::Vector2d& s0, const Eigen::Vector2d& s1) {
        const Eigen::Vector2d e = s1 - s0;
        const double t = std::clamp((x - s0).dot(e) / e.squaredNorm(), 0.0, 1.0);
        return (x - (s0 + t * e)).norm();
      };
      const double d = std::min(segment(a, b), segment(b, c));
      // inside: above the base and below the slant
      const Eigen::Vector2d slant = c - b;
      const double side = slant.x() * (x.y() - b.y()) - slant.y() * (x.x() - b.x());  // > 0: toward the axis
      const bool inside = x.y() >= -0.5 * h && side >= 0.0;
      return inside ? -d : d;
    }
  }
  return kInf;
}

struct ObjectGeometry {
  const ObjectModel* object = nullptr;
  Eigen::Isometry3d X_OW = Eigen::Isometry3d::Identity();
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();  // bounding sphere
  double radius = 0.0;

  ObjectGeometry(const ObjectModel& o, const Eigen::Isometry3d& X_WO) : object(&o), X_OW(X_WO.inverse()) {
    Eigen::Vector3d center_O = Eigen::Vector3d::Zero();
    if (o.primitive) {
      const Primitive& p = *o.primitive;
      center_O = p.origin();
      switch (p.kind) {
        case PrimitiveKind::box: radius = p.half_extents.norm(); break;
        case PrimitiveKind::sphere: radius = p.radius; break;
        case PrimitiveKind::cylinder:
        case PrimitiveKind::cone: radius = std::hypot(p.radius, 0.5 * p.height); break;
      }
    } else if (o.mesh && !o.mesh->vertices.empty()) {
      Eigen::Vector3d lo = o.mesh->vertices.front(), hi = lo;
      for (const auto& v : o.mesh->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      center_O = 0.5 * (lo + hi);
      for (const auto& v : o.mesh->vertices) radius = std::max(radius, (v - center_O).norm());
    }
    center_W = X_WO * center_O;
  }

  // Depth of a world point inside the object (0 outside).
  double depth(const Eigen::Vector3d& p_W) const {
    if ((p_W - center_W).squaredNorm() > radius * radius) return 0.0;
    return std::max(0.0, -signed_distance(p_W));
  }

  double signed_distance(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p_O = X_OW * p_W;
    if (object->primitive) {
      const Primitive& prim = *object->primitive;
      return primitive_signed_distance(prim, prim.pose.inverse() * p_O);
    }
    if (!object->mesh) return kInf;
    // A ray leaving an inside point first meets the surface from behind (outward normal along the ray).
    static const Eigen::Vector3d kSkew = Eigen::Vector3d(0.2113, 0.5774, 0.7887).normalized();
    Ray ray{p_O, kSkew, kInf};
    const auto hit = cast_ray(*object, ray);
    if (!hit || hit->normal.dot(kSkew) <= 0.0) return kInf;
    double depth = hit->distance;
    for (int axis = 0; axis < 3; ++axis)
      for (double sign : {1.0, -1.0}) {
        ray.direction = Eigen::Vector3d::Unit(axis) * sign;
        const auto h = cast_ray(*object, ray);
        if (h && h->normal.dot(ray.direction) > 0.0) depth = std::min(depth, h->distance);
      }
    return -depth;
  }
};

// ------------------------------------------------------------------------------------- link surface samples

struct Sample {
  int link = -1;
  Eigen::Vector3d p_L;
};

void sample_geometry(const Geometry& g, int link, double spacing, std::vector<Sample>& out) {
  auto add = [&](const Eigen::Vector3d& p_G) { out.push_back({link, g.X_LG * p_G}); };
  auto count = [&](double length) { return std::max(2, static_cast<int>(std::ceil(length / spacing)) + 1); };
  switch (g.type) {
    case Geometry::Type::box: {
      const Eigen::Vector3d h = 0.5 * g.box_size;
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = count(g.box_size[u]), nv = count(g.box_size[v]);
        for (double sign : {-1.0, 1.0})
          for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j) {
              Eigen::Vector3d p;
              p[axis] = sign * h[axis];
              p[u] = -h[u] + 2 * h[u] * i / (nu - 1);
              p[v] = -h[v] + 2 * h[v] * j / (nv - 1);
              add(p);
            }
      }
      break;
    }
    case Geometry::Type::sphere: {
      const int n = std::max(12, static_cast<int>(std::ceil(4 * kPi * g.radius * g.radius / (spacing * spacing))));
      const double golden = kPi * (3.0 - std::sqrt(5.0));
      for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - z * z);
        add(g.radius * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z));
      }
      break;
    }
    case Geometry::Type::cylinder: {
      const int nt = std::max(8, static_cast<int>(std::ceil(2 * kPi * g.radius / spacing)));
      const int nz = count(g.length);
      for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nt; ++i) {
          const double t = 2 * kPi * i / nt;
          add(Eigen::Vector3d(g.radius * std::cos(t), g.radius * std::sin(t), -0.5 * g.length + g.length * k / (nz - 1)));
        }
      const int nr = count(g.radius);
      for (double sign : {-1.0, 1.0})
        for (int k = 0; k < nr - 1; ++k) {  // rings inside the caps (the rim is on the side already)
          const double r = g.radius * k / (nr - 1);
          const int n = k == 0 ? 1 : std::max(6, static_cast<int>(std::ceil(2 * kPi * r / spacing)));
          for (int i = 0; i < n; ++i) {
            const double t = 2 * kPi * i / n;
            add(Eigen::Vector3d(r * std::cos(t), r * std::sin(t), sign * 0.5 * g.length));
          }
        }
      break;
    }
    case Geometry::Type::mesh: {
      if (!g.mesh) break;
      const auto& vertices = g.mesh->vertices;
      const std::size_t stride = std::max<std::size_t>(1, vertices.size() / 2000);
      for (std::size_t i = 0; i < vertices.size(); i += stride) add(vertices[i]);
      break;
    }
  }
}

std::vector<Sample> sample_links(const RobotModel& model, const std::vector<int>& links, double spacing) {
  std::vector<Sample> out;
  for (int l : links)
    for (const Geometry& g : model.links[l].collisions) sample_geometry(g, l, spacing, out);
  return out;
}

// Samples grouped by link, with a bounding sphere per group (link frame), to skip links far from the object.
struct SampleGroup {
  int link = -1;
  std::size_t begin = 0, end = 0;
  Eigen::Vector3d center_L = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

std::vector<SampleGroup> group_samples(const std::vector<Sample>& samples) {
  std::vector<SampleGroup> groups;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (groups.empty() || groups.back().link != samples[i].link) groups.push_back({samples[i].link, i, i});
    groups.back().end = i + 1;
  }
  for (SampleGroup& g : groups) {
    Eigen::Vector3d lo = samples[g.begin].p_L, hi = lo;
    for (std::size_t i = g.begin; i < g.end; ++i) {
      lo = lo.cwiseMin(samples[i].p_L);
      hi = hi.cwiseMax(samples[i].p_L);
    }
    g.center_L = 0.5 * (lo + hi);
    for (std::size_t i = g.begin; i < g.end; ++i) g.radius = std::max(g.radius, (samples[i].p_L - g.center_L).norm());
  }
  return groups;
}

// ---------------------------------------------------------------------------------------------- hand setup

bool is_ancestor_link(const RobotModel& model, int ancestor, int link) {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = model.links[l].parent_joint;
    if (j < 0) return false;
    l = model.joints[j].parent_link;
  }
  return false;
}

struct Hand {
  const RobotDescription* desc = nullptr;
  int palm = -1;
  std::vector<int> links;       // the palm and every link below it
  std::vector<int> free_q;      // hand q entries the solver moves (leaders), finger order
  std::vector<int> free_joint;  // joint index of each free_q entry
  std::vector<int> closing;     // closing sign of each free_q entry (0: spread)
  Eigen::VectorXd lower, upper;
};

Hand make_hand(const RobotDescription& desc) {
  Hand hand;
  hand.desc = &desc;
  const RobotModel& model = desc.model;
  hand.palm = desc.palm.link;
  for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
    if (is_ancestor_link(model, hand.palm, l)) hand.links.push_back(l);
  hand.lower = lower_limits(model);
  hand.upper = upper_limits(model);
  for (int f = 0; f < static_cast<int>(desc.fingers.size()); ++f)
    for (int qi : finger_free_q_indices(desc, f, false)) {
      if (std::find(hand.free_q.begin(), hand.free_q.end(), qi) != hand.free_q.end()) continue;
      int joint = -1;
      for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
        if (model.joints[j].q_index == qi) joint = j;
      int sign = 0;
      const FingerDescription& finger = desc.fingers[f];
      for (std::size_t k = 0; k < finger.joints.size(); ++k)
        if (finger.joints[k] == joint) sign = finger.closing_sign[k];
      hand.free_q.push_back(qi);
      hand.free_joint.push_back(joint);
      hand.closing.push_back(sign);
    }
  return hand;
}

// Link poses in W with the palm at X_WP (the arm's own joint values do not matter: hand links are placed relative
// to the palm).
std::vector<Eigen::Isometry3d> hand_poses(const Hand& hand, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP) {
  std::vector<Eigen::Isometry3d> X = forward_kinematics(hand.desc->model, q);
  const Eigen::Isometry3d X_WPfk_inv = X[hand.palm].inverse();
  const Eigen::Isometry3d correction = X_WP * X_WPfk_inv;
  for (int l : hand.links) X[l] = correction * X[l];
  return X;
}

// ------------------------------------------------------------------------------------------ least squares

struct FingerTarget {
  int finger = -1;
  int contact = -1;  // index into the input contacts
  Eigen::Vector3d p_W, n_W;
};

struct Problem {
  const Hand* hand = nullptr;
  std::vector<FingerTarget> fingers;
  std::vector<int> palm_contacts;               // indices into the contacts
  std::span<const GraspPoseContact> contacts;
  const ObjectGeometry* object = nullptr;
  const std::vector<Sample>* samples = nullptr;  // stage 2 only
  const std::vector<SampleGroup>* groups = nullptr;
  double floor_z = -kInf;
  Eigen::VectorXd q_ref;                        // posture reference (the seed)
  GraspPoseOptions options;

  int size(const std::vector<int>* active = nullptr) const {
    const int n_samples = samples ? static_cast<int>(active ? active->size() : samples->size()) : 0;
    return static_cast<int>(fingers.size()) * 6 + (palm_contacts.empty() ? 0 : 6) +
           static_cast<int>(hand->free_q.size()) + n_samples;
  }

  double dead_zone() const { return 0.25 * options.max_penetration_m; }  // contacts touching are not pushed off

  // Samples near the object's surface or the floor (within 3 mm of being penalised): the rows the Jacobian needs.
  std::vector<int> active_samples(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q) const {
    std::vector<int> active;
    if (!samples) return active;
    const auto X = hand_poses(*hand, q, X_WP);
    const double margin = 0.003 - dead_zone();
    for (const SampleGroup& grp : *groups) {
      const Eigen::Vector3d c = X[grp.link] * grp.center_L;
      const bool near_object = (c - object->center_W).norm() <= grp.radius + object->radius + 0.003;
      const bool near_floor = c.z() - grp.radius <= floor_z + 0.003;
      if (!near_object && !near_floor) continue;
      for (std::size_t i = grp.begin; i < grp.end; ++i) {
        const Eigen::Vector3d p = X[grp.link] * (*samples)[i].p_L;
        const bool in_sphere = (p - object->center_W).squaredNorm() <= std::pow(object->radius + 0.003, 2);
        if ((in_sphere && object->signed_distance(p) < margin) || p.z() - floor_z < margin)
          active.push_back(static_cast<int>(i));
      }
    }
    return active;
  }

  double sample_penalty(const Eigen::Vector3d& p) const {
    double depth = object->depth(p);
    depth = std::max(depth, floor_z - p.z());
    return options.penetration_weight * std::max(0.0, depth - dead_zone());
  }

  Eigen::VectorXd residual(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q,
                           const std::vector<int>* active = nullptr) const {
    const RobotDescription& desc = *hand->desc;
    const auto X = hand_poses(*hand, q, X_WP);
    Eigen::VectorXd r(size(active));
    int k = 0;
    for (const FingerTarget& t : fingers) {
      Eigen::Vector3d p, n;
      finger_pad_in_world(desc, t.finger, X, p, n);
      r.segment<3>(k) = p - t.p_W;
      r.segment<3>(k + 3) = options.normal_weight_m * (n - t.n_W);
      k += 6;
    }
    const Eigen::Isometry3d& X_WPalm = X[hand->palm];
    const Eigen::Vector3d n_palm = X_WPalm.linear() * desc.palm.normal;
    const Eigen::Vector3d c_palm = X_WPalm * desc.palm.patch_center;
    if (!palm_contacts.empty()) {
      // The palm touches the object where the palm contacts rise highest above the patch plane (a curved object
      // touches at one of them, a flat face at all): that gap is driven to zero; the contacts' centroid must lie
      // over the patch and the palm normal face their mean normal.
      double gap = kInf;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      for (int i : palm_contacts) {
        gap = std::min(gap, n_palm.dot(contacts[i].p_W - c_palm));
        centroid += contacts[i].p_W;
        normal += contacts[i].n_W;
      }
      centroid /= static_cast<double>(palm_contacts.size());
      const Eigen::Vector3d d = centroid - c_palm;
      const Eigen::Vector3d lateral = d - n_palm.dot(d) * n_palm;
      Eigen::Vector3d ex = X_WPalm.linear() * (Eigen::Vector3d::UnitX() - desc.palm.normal.x() * desc.palm.normal);
      if (ex.norm() < 1e-6) ex = X_WPalm.linear() * (Eigen::Vector3d::UnitY() - desc.palm.normal.y() * desc.palm.normal);
      ex.normalize();
      const Eigen::Vector3d ey = n_palm.cross(ex);
      r[k] = gap;
      r[k + 1] = std::max(0.0, std::abs(lateral.dot(ex)) - desc.palm.patch_half_size.x());
      r[k + 2] = std::max(0.0, std::abs(lateral.dot(ey)) - desc.palm.patch_half_size.y());
      r.segment<3>(k + 3) = options.normal_weight_m * (n_palm - normal.normalized());
      k += 6;
    }
    for (std::size_t i = 0; i < hand->free_q.size(); ++i, ++k)
      r[k] = options.posture_weight_m * (q[hand->free_q[i]] - q_ref[hand->free_q[i]]);
    if (samples && active) {
      for (int i : *active) r[k++] = sample_penalty(X[(*samples)[i].link] * (*samples)[i].p_L);
    } else if (samples) {
      for (const SampleGroup& grp : *groups) {
        const Eigen::Vector3d c = X[grp.link] * grp.center_L;
        const bool near_object = (c - object->center_W).norm() <= grp.radius + object->radius;
        const bool near_floor = c.z() - grp.radius <= floor_z;
        for (std::size_t i = grp.begin; i < grp.end; ++i, ++k) {
          r[k] = 0.0;
          if (!near_object && !near_floor) continue;
          r[k] = sample_penalty(X[grp.link] * (*samples)[i].p_L);
        }
      }
    }
    return r;
  }
};

struct State {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q;
  double cost = kInf;
};

Eigen::Isometry3d perturb(const Eigen::Isometry3d& X, const Eigen::Matrix<double, 6, 1>& d) {
  Eigen::Isometry3d dX = Eigen::Isometry3d::Identity();
  dX.translation() = d.head<3>();
  const double angle = d.tail<3>().norm();
  if (angle > 0) dX.linear() = Eigen::AngleAxisd(angle, d.tail<3>() / angle).toRotationMatrix();
  return X * dX;
}

Eigen::VectorXd set_free(const Hand& hand, Eigen::VectorXd q, int i, double value) {
  q[hand.free_q[i]] = std::clamp(value, hand.lower[hand.free_q[i]], hand.upper[hand.free_q[i]]);
  return q;
}

State levenberg_marquardt(const Problem& problem, State s, int iterations) {
  const Hand& hand = *problem.hand;
  const RobotModel& model = hand.desc->model;
  const int nh = static_cast<int>(hand.free_q.size());
  const int n = 6 + nh;
  s.q = expand_mimic(model, s.q);
  s.cost = problem.residual(s.X_WP, s.q).squaredNorm();
  double lambda = 1e-3;
  double previous = s.cost;
  int stalls = 0;
  constexpr double h = 1e-6;
  for (int it = 0; it < iterations; ++it) {
    // Jacobian rows: the contact terms and only the link samples near the surface (the others are zero and stay
    // zero for a small perturbation); the cost of a trial step counts every sample.
    const std::vector<int> active = problem.active_samples(s.X_WP, s.q);
    const std::vector<int>* rows = problem.samples ? &active : nullptr;
    const Eigen::VectorXd r = problem.residual(s.X_WP, s.q, rows);
    Eigen::MatrixXd J(r.size(), n);
    for (int c = 0; c < 6; ++c) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      d[c] = h;
      J.col(c) = (problem.residual(perturb(s.X_WP, d), s.q, rows) - r) / h;
    }
    for (int i = 0; i < nh; ++i) {
      const int qi = hand.free_q[i];
      const double step = s.q[qi] + h <= hand.upper[qi] ? h : -h;
      Eigen::VectorXd q2 = s.q;
      q2[qi] += step;
      J.col(6 + i) = (problem.residual(s.X_WP, expand_mimic(model, q2), rows) - r) / step;
    }
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 8 && !improved; ++attempt) {
      Eigen::MatrixXd M = A;
      M.diagonal() += lambda * (A.diagonal().array() + 1e-9).matrix();
      const Eigen::VectorXd delta = -M.ldlt().solve(g);
      // limit the step: 2 cm, 0.3 rad
      double scale = 1.0;
      scale = std::min(scale, 0.02 / std::max(1e-12, delta.head<3>().norm()));
      scale = std::min(scale, 0.3 / std::max(1e-12, delta.tail(n - 3).cwiseAbs().maxCoeff()));
      const Eigen::VectorXd step = delta * scale;
      State t;
      t.X_WP = perturb(s.X_WP, step.head<6>());
      t.q = s.q;
      for (int i = 0; i < nh; ++i) t.q = set_free(hand, t.q, i, s.q[hand.free_q[i]] + step[6 + i]);
      t.q = expand_mimic(model, t.q);
      t.cost = problem.residual(t.X_WP, t.q).squaredNorm();
      if (t.cost < s.cost) {
        const double decrease = s.cost - t.cost;
        s = t;
        lambda = std::max(1e-9, lambda / 3);
        improved = true;
        if (decrease < 1e-14 * std::max(1.0, s.cost)) return s;
      } else {
        lambda *= 4;
      }
    }
    if (!improved || s.cost < 1e-14) break;
    // converged: the cost hardly moves any more
    if (improved && previous - s.cost < 1e-6 * previous) {
      if (++stalls >= 3) break;
    } else {
      stalls = 0;
    }
    previous = s.cost;
  }
  return s;
}

// ---------------------------------------------------------------------------------------------- seeding

Eigen::Vector3d any_perpendicular(const Eigen::Vector3d& v) {
  Eigen::Vector3d e = Eigen::Vector3d::UnitX();
  if (std::abs(v.x()) > 0.9) e = Eigen::Vector3d::UnitY();
  return (e - e.dot(v) * v).normalized();
}

// Palm rotation taking the palm normal to a_W and the palm's finger-to-thumb direction u_P to x_W (made
// perpendicular to a_W).
Eigen::Matrix3d palm_rotation(const Eigen::Vector3d& n_P, const Eigen::Vector3d& u_P, const Eigen::Vector3d& a_W,
                              Eigen::Vector3d x_W) {
  x_W -= x_W.dot(a_W) * a_W;
  if (x_W.norm() < 1e-6) x_W = any_perpendicular(a_W);
  x_W.normalize();
  Eigen::Matrix3d B_P, B_W;
  B_P << u_P, n_P.cross(u_P), n_P;
  B_W << x_W, a_W.cross(x_W), a_W;
  return B_W * B_P.transpose();
}

struct Orientation {
  Eigen::Vector3d a_W;  // palm normal in W
  Eigen::Vector3d x_W;  // finger-to-thumb direction in W
};

}  // namespace

// ------------------------------------------------------------------------------------------- public API

Eigen::Isometry3d place_object_on_table(const ObjectModel& object, const TablePlacement& placement,
                                        const Eigen::Matrix3d& R_WO) {
  double lowest = 0.0;
  if (object.primitive) {
    const Primitive& p = *object.primitive;
    const TriangleMesh mesh = primitive_mesh(p, 64);
    lowest = kInf;
    for (const auto& v : mesh.vertices) lowest = std::min(lowest, (R_WO * v).z());
    if (p.kind == PrimitiveKind::sphere) lowest = (R_WO * p.origin()).z() - p.radius;
  } else if (object.mesh) {
    lowest = kInf;
    for (const auto& v : object.mesh->vertices) lowest = std::min(lowest, (R_WO * v).z());
  }
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() = R_WO;
  X_WO.translation() << placement.object_xy_W.x(), placement.object_xy_W.y(), placement.table_top_z - lowest;
  return X_WO;
}

Eigen::VectorXd default_arm_posture(const RobotDescription& desc) {
  if (desc.arm_joints.empty()) return Eigen::VectorXd();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(desc.model.nq);
  const std::vector<int> arm = desc.arm_q_indices();
  if (desc.name == "graspsim_arm_hand" && arm.size() == 7) {
    const double posture[7] = {0.0, 0.6, 0.0, 1.6, 0.0, 0.9, 0.0};
    for (int i = 0; i < 7; ++i) q[arm[i]] = posture[i];
  } else {
    const Eigen::VectorXd lo = lower_limits(desc.model), hi = upper_limits(desc.model);
    for (int qi : arm) q[qi] = std::isfinite(lo[qi]) && std::isfinite(hi[qi]) ? 0.5 * (lo[qi] + hi[qi]) : 0.0;
  }
  return q;
}

double object_signed_distance(const ObjectModel& object, const Eigen::Isometry3d& X_WO, const Eigen::Vector3d& p_W) {
  return ObjectGeometry(object, X_WO).signed_distance(p_W);
}

namespace {

double deepest(const std::vector<Sample>& samples, const std::vector<Eigen::Isometry3d>& X, const ObjectGeometry& geo,
               const RobotModel& model, std::string* link_out) {
  double best = 0.0;
  int best_link = -1;
  for (const Sample& s : samples) {
    const double d = geo.depth(X[s.link] * s.p_L);
    if (d > best) {
      best = d;
      best_link = s.link;
    }
  }
  if (link_out) *link_out = best_link >= 0 ? model.links[best_link].name : "";
  return best;
}

double lowest_z(const std::vector<Sample>& samples, const std::vector<Eigen::Isometry3d>& X, int* link_out) {
  double z = kInf;
  for (const Sample& s : samples) {
    const double zs = (X[s.link] * s.p_L).z();
    if (zs < z) {
      z = zs;
      *link_out = s.link;
    }
  }
  return z;
}

}  // namespace

namespace {

// Signed distance of a point (geometry frame) to a box, sphere or cylinder collision shape; +inf for meshes.
double geometry_signed_distance(const Geometry& g, const Eigen::Vector3d& p) {
  switch (g.type) {
    case Geometry::Type::box: return primitive_signed_distance(Primitive::box(0.5 * g.box_size), p);
    case Geometry::Type::sphere: return p.norm() - g.radius;
    case Geometry::Type::cylinder: return primitive_signed_distance(Primitive::cylinder(g.radius, g.length), p);
    case Geometry::Type::mesh: break;
  }
  return kInf;
}

// Deepest sample of one hand link inside the collision shapes of another, over all pairs of hand links that are
// not parent and child (those touch by design). Both directions of every pair are checked.
double self_collision(const Hand& hand, const RobotModel& model, const std::vector<Sample>& samples,
                      const std::vector<SampleGroup>& groups, const std::vector<Eigen::Isometry3d>& X,
                      std::string* pair_out) {
  double worst = 0.0;
  for (const SampleGroup& a : groups) {
    const Eigen::Vector3d ca = X[a.link] * a.center_L;
    for (int b : hand.links) {
      if (b == a.link || model.links[b].collisions.empty()) continue;
      const int pa = model.links[a.link].parent_joint, pb = model.links[b].parent_joint;
      if ((pa >= 0 && model.joints[pa].parent_link == b) || (pb >= 0 && model.joints[pb].parent_link == a.link)) continue;
      const Eigen::Isometry3d X_BW = X[b].inverse();
      for (const Geometry& g : model.links[b].collisions) {
        if (g.type == Geometry::Type::mesh) continue;
        const Eigen::Isometry3d X_GW = g.X_LG.inverse() * X_BW;
        const double reach = g.type == Geometry::Type::box ? 0.5 * g.box_size.norm()
                             : g.type == Geometry::Type::sphere ? g.radius
                                                                : std::hypot(g.radius, 0.5 * g.length);
        if ((X_GW * ca).norm() > reach + a.radius) continue;
        for (std::size_t i = a.begin; i < a.end; ++i) {
          const double d = -geometry_signed_distance(g, X_GW * (X[a.link] * samples[i].p_L));
          if (d > worst) {
            worst = d;
            if (pair_out) *pair_out = model.links[a.link].name + " inside " + model.links[b].name;
          }
        }
      }
    }
  }
  return worst;
}

}  // namespace

double robot_penetration(const RobotDescription& desc, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                         const ObjectModel& object, const Eigen::Isometry3d& X_WO, double sample_spacing_m,
                         std::string* link_out) {
  const Hand hand = make_hand(desc);
  const std::vector<Sample> samples = sample_links(desc.model, hand.links, sample_spacing_m);
  const ObjectGeometry geo(object, X_WO);
  return deepest(samples, hand_poses(hand, expand_mimic(desc.model, q), X_WP), geo, desc.model, link_out);
}

double hand_self_collision(const RobotDescription& desc, const Eigen::VectorXd& q, double sample_spacing_m,
                           std::string* links_out) {
  const Hand hand = make_hand(desc);
  const std::vector<Sample> samples = sample_links(desc.model, hand.links, sample_spacing_m);
  const auto X = hand_poses(hand, expand_mimic(desc.model, q), Eigen::Isometry3d::Identity());
  std::string links;
  const double d = self_collision(hand, desc.model, samples, group_samples(samples), X, &links);
  if (links_out) *links_out = d > 0 ? links : "";
  return d;
}

GraspPose solve_grasp_pose(const RobotDescription& desc, const std::string& grasp_type,
                           std::span<const GraspPoseContact> contacts, const ObjectModel& object,
                           const Eigen::Isometry3d& X_WO, const GraspPoseOptions& options) {
  const RobotModel& model = desc.model;
  const Hand hand = make_hand(desc);
  const Eigen::VectorXd q_zero = Eigen::VectorXd::Zero(model.nq);
  const Eigen::VectorXd q_preshape = desc.apply_preshape(grasp_type, q_zero);  // throws for unknown types

  // ---- contacts to targets
  Problem problem;
  problem.hand = &hand;
  problem.contacts = contacts;
  problem.options = options;
  problem.floor_z = options.floor_z_W;
  int thumb_contact = -1;
  for (int i = 0; i < static_cast<int>(contacts.size()); ++i) {
    const GraspPoseContact& c = contacts[i];
    if (c.part == "palm") {
      problem.palm_contacts.push_back(i);
      continue;
    }
    int f = desc.finger_index(c.part);
    if (f < 0 && c.part == "thumb") f = desc.thumb();
    if (f < 0) throw std::invalid_argument("solve_grasp_pose: contact " + std::to_string(i) + " names part '" + c.part +
                                           "', which is neither a finger of '" + desc.name + "' nor 'palm'");
    for (const FingerTarget& t : problem.fingers)
      if (t.finger == f)
        throw std::invalid_argument("solve_grasp_pose: two contacts for finger '" + desc.fingers[f].name + "'");
    if (f == desc.thumb()) thumb_contact = i;
    problem.fingers.push_back({f, i, c.p_W, c.n_W.normalized()});
  }
  if (problem.fingers.empty()) throw std::invalid_argument("solve_grasp_pose: no finger contact");

  GraspPose result;
  result.grasp_type = grasp_type;
  const ObjectGeometry geo(object, X_WO);
  problem.object = &geo;

  // ---- palm-frame layout of the hand at the preshape: finger bases, pads
  const auto X0 = hand_poses(hand, q_preshape, Eigen::Isometry3d::Identity());  // palm frame = W here
  const Eigen::Vector3d n_P = desc.palm.normal.normalized();
  auto base_P = [&](int f) {
    const Joint& j = model.joints[desc.fingers[f].joints.front()];
    return Eigen::Vector3d((X0[j.parent_link] * j.X_PJ).translation());
  };
  const int thumb = desc.thumb();
  Eigen::Vector3d others = Eigen::Vector3d::Zero();
  std::vector<int> non_thumb;
  for (int f = 0; f < static_cast<int>(desc.fingers.size()); ++f)
    if (f != thumb) {
      others += base_P(f);
      non_thumb.push_back(f);
    }
  others /= std::max<std::size_t>(1, non_thumb.size());
  Eigen::Vector3d u_P = base_P(thumb) - others;
  u_P -= u_P.dot(n_P) * n_P;
  u_P = u_P.norm() > 1e-9 ? u_P.normalized() : any_perpendicular(n_P);
  const Eigen::Vector3d y_P = n_P.cross(u_P);

  // ---- approach candidates
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const FingerTarget& t : problem.fingers) centroid += t.p_W;
  centroid /= static_cast<double>(problem.fingers.size());
  Eigen::Vector3d x0 = Eigen::Vector3d::Zero();  // finger-to-thumb direction wanted in W
  if (thumb_contact >= 0) {
    x0 = -contacts[thumb_contact].n_W.normalized();
    Eigen::Vector3d finger_mean = Eigen::Vector3d::Zero();
    int count = 0;
    for (const FingerTarget& t : problem.fingers)
      if (t.finger != thumb) finger_mean += t.p_W, ++count;
    if (count > 0 && x0.norm() < 1e-9) x0 = (contacts[thumb_contact].p_W - finger_mean / count).normalized();
  }
  if (x0.norm() < 1e-9) x0 = any_perpendicular(Eigen::Vector3d::UnitZ());
  std::vector<Orientation> orientations;
  auto add = [&](Eigen::Vector3d a) {
    if (a.norm() < 1e-9) return;
    a.normalize();
    // Over a table the palm cannot come from below (the object stands on it).
    if (std::isfinite(options.floor_z_W) && a.z() > 0.2) return;
    for (const Orientation& o : orientations)
      if (o.a_W.dot(a) > std::cos(10.0 * kPi / 180.0)) return;
    orientations.push_back({a, x0});
  };
  std::vector<Eigen::Vector3d> preferred;
  if (!problem.palm_contacts.empty()) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int i : problem.palm_contacts) n += contacts[i].n_W.normalized();
    preferred.push_back(n);
  }
  if (problem.fingers.size() >= 3) {
    const Eigen::Vector3d m = (problem.fingers[1].p_W - problem.fingers[0].p_W)
                                  .cross(problem.fingers[2].p_W - problem.fingers[0].p_W);
    if (m.norm() > 1e-9 && grasp_type == "spherical") {
      preferred.push_back(m);
      preferred.push_back(-m);
    }
  }
  std::sort(preferred.begin(), preferred.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.normalized().z() < b.normalized().z(); });
  for (const auto& a : preferred) add(a);
  {
    // around the finger-thumb axis, top-down first
    Eigen::Vector3d b1 = -Eigen::Vector3d::UnitZ() + x0.z() * x0;
    if (b1.norm() < 1e-6) b1 = any_perpendicular(x0);
    b1.normalize();
    const Eigen::Vector3d b2 = x0.cross(b1);
    std::vector<Eigen::Vector3d> ring;
    for (int k = 0; k < 8; ++k) {
      const double t = 2 * kPi * k / 8;
      ring.push_back(std::cos(t) * b1 + std::sin(t) * b2);
    }
    // Preference: from above, then from the robot's side (the arm reaches over, not around the object).
    Eigen::Vector3d toward = Eigen::Vector3d::Zero();
    if (!desc.arm_joints.empty()) {
      const Joint& first = model.joints[desc.arm_joints.front()];
      const auto Xa = forward_kinematics(model, q_zero);
      toward = centroid - (Xa[first.parent_link] * first.X_PJ).translation();
      toward.z() = 0;
      if (toward.norm() > 1e-9) toward.normalize();
    }
    auto score = [&](const Eigen::Vector3d& a) { return -a.z() + 0.7 * a.dot(toward); };
    std::stable_sort(ring.begin(), ring.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return score(a) > score(b) + 1e-9;
    });
    for (const auto& a : ring) add(a);
  }

  if (orientations.empty()) orientations.push_back({-Eigen::Vector3d::UnitZ(), x0});

  // ---- seeds: orientations x finger starts
  std::vector<State> seeds;
  const int finger_starts = problem.palm_contacts.empty() ? 2 : 3;  // palm grasps: also fingers wrapped
  for (const Orientation& o : orientations) {
    for (int start = 0; start < finger_starts; ++start) {
      if (static_cast<int>(seeds.size()) >= std::max(1, options.max_seeds)) break;
      State s;
      s.q = q_preshape;
      for (std::size_t i = 0; i < hand.free_q.size(); ++i)
        if (hand.closing[i] != 0) s.q = set_free(hand, s.q, static_cast<int>(i), hand.closing[i] * (start == 2 ? 1.0 : 0.4 * start));
      s.q = expand_mimic(model, s.q);
      const Eigen::Matrix3d R_WP = palm_rotation(n_P, u_P, o.a_W, o.x_W);
      // palm placed so that the pads' mean maps onto the contacts' centroid
      const auto Xs = hand_poses(hand, s.q, Eigen::Isometry3d::Identity());
      Eigen::Vector3d pad_mean = Eigen::Vector3d::Zero();
      for (const FingerTarget& t : problem.fingers) {
        Eigen::Vector3d p, n;
        finger_pad_in_world(desc, t.finger, Xs, p, n);
        pad_mean += p;
      }
      pad_mean /= static_cast<double>(problem.fingers.size());
      s.X_WP.linear() = R_WP;
      s.X_WP.translation() = centroid - R_WP * pad_mean;
      seeds.push_back(s);
    }
  }

  // Finger assignment per seed: non-thumb fingers swapped when the contacts lie on the mirrored side (symmetric
  // fingers such as F1 and F2 of a BarrettHand-like hand).
  std::vector<Problem> problems;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    Problem p = problem;
    if (non_thumb.size() == 2) {
      int i0 = -1, i1 = -1;
      for (int k = 0; k < static_cast<int>(p.fingers.size()); ++k) {
        if (p.fingers[k].finger == non_thumb[0]) i0 = k;
        if (p.fingers[k].finger == non_thumb[1]) i1 = k;
      }
      if (i0 >= 0 && i1 >= 0) {
        const Eigen::Vector3d y_W = seeds[s].X_WP.linear() * y_P;
        const double want = (base_P(non_thumb[0]) - base_P(non_thumb[1])).dot(y_P);
        const double have = (p.fingers[i0].p_W - p.fingers[i1].p_W).dot(y_W);
        if (want * have < 0) {
          std::swap(p.fingers[i0].finger, p.fingers[i1].finger);
        }
      }
    }
    p.q_ref = seeds[s].q;
    problems.push_back(p);
  }

  // ---- stage 1: contacts only
  std::vector<State> solved(seeds.size());
  for (std::size_t s = 0; s < seeds.size(); ++s) solved[s] = levenberg_marquardt(problems[s], seeds[s], options.max_iterations);
  std::vector<std::size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return solved[a].cost < solved[b].cost; });
  result.seeds_tried = static_cast<int>(seeds.size());

  // ---- stage 2: with the penetration (and floor) penalty, for the best few
  const std::vector<Sample> coarse = sample_links(model, hand.links, options.sample_spacing_m);
  const std::vector<SampleGroup> coarse_groups = group_samples(coarse);
  const std::vector<Sample> fine = sample_links(model, hand.links, 0.5 * options.sample_spacing_m);
  const std::vector<SampleGroup> fine_groups = group_samples(fine);
  auto refine = [&](std::size_t seed) {
    Problem p = problems[seed];
    p.samples = &coarse;
    p.groups = &coarse_groups;
    State st = levenberg_marquardt(p, solved[seed], std::max(10, options.max_iterations / 3));
    // polish: the pads onto their contacts, normals and posture only as tie-breakers
    p.options.normal_weight_m *= 0.1;
    p.options.posture_weight_m *= 0.1;
    st = levenberg_marquardt(p, st, std::max(10, options.max_iterations / 5));
    return st;
  };

  // ---- checks, arm IK; the first candidate passing everything wins, otherwise the best one is reported
  std::mt19937_64 rng(options.seed);
  const bool with_arm = options.solve_arm && !desc.arm_joints.empty();
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_arm_seed = options.q_arm_seed.size() == model.nq ? options.q_arm_seed : default_arm_posture(desc);
  if (with_arm) {
    const auto Xz = forward_kinematics(model, q_arm_seed);
    X_LT = Xz[desc.arm_tool_link].inverse() * Xz[hand.palm];
  }
  bool have_result = false;
  // A seed whose pads stay far from their contacts without any penetration penalty cannot pass: not refined
  // (unless no seed is better, so that the result still says why).
  auto pad_error = [&](std::size_t seed) {
    const Eigen::VectorXd r = problems[seed].residual(solved[seed].X_WP, solved[seed].q);
    double worst = 0.0;
    for (std::size_t i = 0; i < problems[seed].fingers.size(); ++i) worst = std::max(worst, r.segment<3>(6 * i).norm());
    return worst;
  };
  // Ranked by the stage-2 cost at the stage-1 solution (penetration and floor included).
  std::vector<double> stage2_cost(seeds.size());
  for (std::size_t seed = 0; seed < seeds.size(); ++seed) {
    Problem p = problems[seed];
    p.samples = &coarse;
    p.groups = &coarse_groups;
    stage2_cost[seed] = p.residual(solved[seed].X_WP, solved[seed].q).squaredNorm();
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return stage2_cost[a] < stage2_cost[b]; });
  std::vector<std::size_t> promising;
  for (std::size_t seed : order)
    if (pad_error(seed) <= 2.0 * options.max_residual_m) promising.push_back(seed);
  if (promising.empty()) promising.push_back(order.front());
  if (static_cast<int>(promising.size()) > std::max(1, options.max_refined)) promising.resize(std::max(1, options.max_refined));
  for (std::size_t seed_index : promising) {
    struct {
      std::size_t seed;
      State state;
      double cost;
    } cand{seed_index, refine(seed_index), 0.0};
    cand.cost = cand.state.cost;
    GraspPose g;
    g.grasp_type = grasp_type;
    g.seeds_tried = result.seeds_tried;
    g.cost = cand.cost;
    g.X_WP = cand.state.X_WP;
    g.q = cand.state.q;
    const Problem& p = problems[cand.seed];
    const auto X = hand_poses(hand, g.q, g.X_WP);
    // residuals in input order
    g.residuals.resize(contacts.size());
    std::string reason;
    for (const FingerTarget& t : p.fingers) {
      Eigen::Vector3d pad, n;
      finger_pad_in_world(desc, t.finger, X, pad, n);
      ContactResidual& cr = g.residuals[t.contact];
      cr.part = desc.fingers[t.finger].name;
      cr.distance_m = (pad - t.p_W).norm();
      cr.normal_error_rad = std::acos(std::clamp(n.dot(t.n_W), -1.0, 1.0));
      cr.p_W_pad = pad;
      g.max_residual_m = std::max(g.max_residual_m, cr.distance_m);
    }
    const Eigen::Isometry3d& X_WPalm = X[hand.palm];
    const Eigen::Vector3d n_palm = X_WPalm.linear() * n_P;
    for (int i : p.palm_contacts) {
      ContactResidual& cr = g.residuals[i];
      const Eigen::Vector3d c = X_WPalm * desc.palm.patch_center;
      const Eigen::Vector3d d = contacts[i].p_W - c;
      cr.part = "palm";
      cr.distance_m = n_palm.dot(d);  // signed: > 0 a gap between the patch and this palm contact
      cr.normal_error_rad = std::acos(std::clamp(n_palm.dot(contacts[i].n_W.normalized()), -1.0, 1.0));
      cr.p_W_pad = contacts[i].p_W - n_palm.dot(d) * n_palm;
    }
    // margins
    g.min_margin = kInf;
    for (std::size_t i = 0; i < hand.free_q.size(); ++i) {
      const int qi = hand.free_q[i];
      const double m = std::min(g.q[qi] - hand.lower[qi], hand.upper[qi] - g.q[qi]);
      g.margins.push_back({model.joints[hand.free_joint[i]].name, g.q[qi], m});
      g.min_margin = std::min(g.min_margin, m);
    }
    // 1. reachability of the finger contacts. A pad off its contact is explained by the polish without the
    // penetration penalty (the pads onto their contacts, the object ignored): a pad that does not reach its
    // contact even so is the limit (its joint at a limit, if one is); when every pad reaches, keeping the hand out
    // of the object moved this one off, and the reason is that penetration (e.g. a one-DOF finger whose pad meets
    // its contact only tilted, the link beyond the pad sinking in).
    for (const FingerTarget& t : p.fingers) {
      const ContactResidual& cr = g.residuals[t.contact];
      if (cr.distance_m <= options.max_residual_m) continue;
      Problem reach = problems[cand.seed];
      reach.options.normal_weight_m *= 0.1;
      reach.options.posture_weight_m *= 0.1;
      const State reached = levenberg_marquardt(reach, solved[cand.seed], std::max(10, options.max_iterations / 5));
      const auto X1 = hand_poses(hand, reached.q, reached.X_WP);
      const FingerTarget* worst = nullptr;  // the pad the polish left farthest off its contact, if beyond the limit
      double worst_m = options.max_residual_m, tilt = 0.0;
      for (const FingerTarget& f : p.fingers) {
        Eigen::Vector3d pad, n;
        finger_pad_in_world(desc, f.finger, X1, pad, n);
        tilt = std::max(tilt, std::acos(std::clamp(n.dot(f.n_W), -1.0, 1.0)));
        if ((pad - f.p_W).norm() > worst_m) worst = &f, worst_m = (pad - f.p_W).norm();
      }
      std::string link;
      const double depth = worst ? 0.0 : deepest(fine, X1, geo, model, &link);
      const FingerTarget& named = worst ? *worst : t;
      const Eigen::VectorXd& q_named = worst ? reached.q : g.q;
      std::string at_limit;
      const FingerDescription& finger = desc.fingers[named.finger];
      for (std::size_t i = 0; i < hand.free_q.size() && at_limit.empty(); ++i) {
        // the free joint is the finger's own, or one a finger joint mimics (a spread shared with another finger)
        const int free = hand.free_joint[i];
        if (std::none_of(finger.joints.begin(), finger.joints.end(), [&](int j) {
              return j == free || (model.joints[j].mimic && model.joints[j].mimic->joint == free);
            }))
          continue;
        const int qi = hand.free_q[i];
        if (q_named[qi] - hand.lower[qi] < 1e-6) at_limit = model.joints[free].name + " at its lower limit";
        if (hand.upper[qi] - q_named[qi] < 1e-6) at_limit = model.joints[free].name + " at its upper limit";
      }
      const std::string off = finger.name + " pad " + mm(worst ? worst_m : cr.distance_m) + " from its contact";
      reason = (at_limit.empty() ? "unreachable contact: the " : "joint limit: " + at_limit + " leaves the ") + off +
               " (max " + mm(options.max_residual_m) + ")";
      if (!worst && depth > options.max_penetration_m) {
        char degrees[16];
        std::snprintf(degrees, sizeof degrees, "%.0f", tilt * 180.0 / kPi);
        reason = "penetration: with every pad on its contact " + link + " is " + mm(depth) +
                 " inside the object (max " + mm(options.max_penetration_m) + "; pads up to " + degrees +
                 " deg off their contact normals); kept out, the " + off;
      }
      break;
    }
    // 2. palm contacts
    if (reason.empty() && !p.palm_contacts.empty()) {
      double gap = kInf;
      for (int i : p.palm_contacts) gap = std::min(gap, g.residuals[i].distance_m);
      if (std::abs(gap) > options.palm_gap_tolerance_m)
        reason = "palm contact: the palm patch is " + mm(gap) + " from the nearest palm contact (max " +
                 mm(options.palm_gap_tolerance_m) + ")";
    }
    // 3. penetration and the floor
    g.penetration_m = deepest(fine, X, geo, model, &g.deepest_link);
    if (reason.empty() && g.penetration_m > options.max_penetration_m)
      reason = "penetration: " + g.deepest_link + " " + mm(g.penetration_m) + " inside the object (max " +
               mm(options.max_penetration_m) + ")";
    if (reason.empty() && std::isfinite(options.floor_z_W)) {
      int link = -1;
      const double z = lowest_z(coarse, X, &link);
      if (z < options.floor_z_W - options.max_penetration_m)
        reason = "table: " + model.links[link].name + " " + mm(options.floor_z_W - z) + " below the table top";
    }
    // 4. the hand against itself (fingers crossing, a finger folded into the palm)
    g.self_collision_m = self_collision(hand, model, fine, fine_groups, X, &g.self_collision_links);
    if (reason.empty() && g.self_collision_m > options.max_penetration_m)
      reason = "self-collision: " + g.self_collision_links + " by " + mm(g.self_collision_m) + " (max " +
               mm(options.max_penetration_m) + ")";
    // pre-grasp: back off along the approach, open the fingers
    g.approach_W = n_palm;
    g.pre_grasp_X_WP = Eigen::Translation3d(-options.pre_grasp_distance_m * g.approach_W) * g.X_WP;
    g.pre_grasp_distance_m = options.pre_grasp_distance_m;
    g.q_pre_grasp = g.q;
    for (std::size_t i = 0; i < hand.free_q.size(); ++i)
      if (hand.closing[i] != 0)
        g.q_pre_grasp = set_free(hand, g.q_pre_grasp, static_cast<int>(i),
                                 g.q[hand.free_q[i]] - hand.closing[i] * options.pre_grasp_opening_rad);
    g.q_pre_grasp = expand_mimic(model, g.q_pre_grasp);
    for (int k = 0; k <= 4; ++k) {
      const Eigen::Isometry3d X_line =
          Eigen::Translation3d(-options.pre_grasp_distance_m * (k / 4.0) * g.approach_W) * g.X_WP;
      g.approach_penetration_m =
          std::max(g.approach_penetration_m, deepest(coarse, hand_poses(hand, g.q_pre_grasp, X_line), geo, model, nullptr));
    }
    // 5. arm
    if (reason.empty() && with_arm) {
      ArmIkOptions ik = options.arm_ik;
      ik.X_LT = X_LT;
      if (ik.q_posture.size() != model.nq) ik.q_posture = q_arm_seed;
      Eigen::VectorXd seed = q_arm_seed;
      for (int qi : hand.free_q) seed[qi] = g.q[qi];
      seed = expand_mimic(model, seed);
      const IkResult arm = solve_arm_ik(desc, g.X_WP, seed, ik, rng);
      g.arm_position_error_m = arm.position_error_m;
      g.arm_orientation_error_rad = arm.orientation_error_rad;
      if (!arm.converged) {
        reason = "arm IK failed: palm pose out of reach (position error " + mm(arm.position_error_m) +
                 ", orientation error " + std::to_string(arm.orientation_error_rad * 180.0 / kPi).substr(0, 5) +
                 " deg)";
      } else {
        for (int qi : desc.arm_q_indices()) g.q[qi] = arm.q[qi];
        g.q = expand_mimic(model, g.q);
        Eigen::VectorXd pre_seed = g.q_pre_grasp;
        for (int qi : desc.arm_q_indices()) pre_seed[qi] = arm.q[qi];
        // The pre-grasp backed off the full distance, or, where the arm cannot get there, 60% or 30% of it.
        IkResult pre;
        for (double fraction : {1.0, 0.6, 0.3}) {
          const Eigen::Isometry3d X_pre =
              Eigen::Translation3d(-fraction * options.pre_grasp_distance_m * g.approach_W) * g.X_WP;
          pre = solve_arm_ik(desc, X_pre, expand_mimic(model, pre_seed), ik, rng);
          if (pre.converged) {
            g.pre_grasp_X_WP = X_pre;
            g.pre_grasp_distance_m = fraction * options.pre_grasp_distance_m;
            break;
          }
        }
        if (!pre.converged) {
          reason = "arm IK failed for the pre-grasp pose, even backed off only " +
                   mm(0.3 * options.pre_grasp_distance_m) + " (position error " + mm(pre.position_error_m) + ")";
        } else {
          for (int qi : desc.arm_q_indices()) g.q_pre_grasp[qi] = pre.q[qi];
          g.q_pre_grasp = expand_mimic(model, g.q_pre_grasp);
          g.arm_solved = true;
          // arm links against the object
          const std::vector<Eigen::Isometry3d> X_arm = forward_kinematics(model, g.q);
          std::vector<int> arm_links;
          for (int l = 0; l < static_cast<int>(model.links.size()); ++l)
            if (std::find(hand.links.begin(), hand.links.end(), l) == hand.links.end()) arm_links.push_back(l);
          std::string link;
          const double d = deepest(sample_links(model, arm_links, 2 * options.sample_spacing_m), X_arm, geo, model, &link);
          if (d > g.penetration_m) {
            g.penetration_m = d;
            g.deepest_link = link;
          }
          if (d > options.max_penetration_m)
            reason = "penetration: " + link + " " + mm(d) + " inside the object (max " + mm(options.max_penetration_m) + ")";
        }
      }
      for (int qi : desc.arm_q_indices()) {
        int joint = -1;
        for (int j = 0; j < static_cast<int>(model.joints.size()); ++j)
          if (model.joints[j].q_index == qi) joint = j;
        const double m = std::min(g.q[qi] - hand.lower[qi], hand.upper[qi] - g.q[qi]);
        g.margins.push_back({model.joints[joint].name, g.q[qi], m});
        g.min_margin = std::min(g.min_margin, m);
      }
    }
    g.feasible = reason.empty();
    g.reason = reason;
    if (!have_result || g.feasible) {
      result = g;
      have_result = true;
    }
    if (g.feasible) break;
  }
  return result;
}

}  // namespace graspsim
