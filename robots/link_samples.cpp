#include "robots/link_samples.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robots/hand_chain.hpp"
#include "robots/kinematics.hpp"

namespace graspsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

void sample_geometry(const Geometry& g, int link, double spacing, std::vector<LinkSample>& out) {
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

}  // namespace

std::vector<LinkSample> sample_links(const RobotModel& model, const std::vector<int>& links, double spacing) {
  std::vector<LinkSample> out;
  for (int l : links)
    for (const Geometry& g : model.links[l].collisions) sample_geometry(g, l, spacing, out);
  return out;
}

std::vector<SampleGroup> group_samples(const std::vector<LinkSample>& samples) {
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

double deepest_sample(const std::vector<LinkSample>& samples, const std::vector<Eigen::Isometry3d>& X,
                      const PosedObjectDistance& object, const RobotModel& model, std::string* link_out) {
  double best = 0.0;
  int best_link = -1;
  for (const LinkSample& s : samples) {
    const double d = object.depth(X[s.link] * s.p_L);
    if (d > best) {
      best = d;
      best_link = s.link;
    }
  }
  if (link_out) *link_out = best_link >= 0 ? model.links[best_link].name : "";
  return best;
}

double lowest_sample_z(const std::vector<LinkSample>& samples, const std::vector<Eigen::Isometry3d>& X,
                       int* link_out) {
  double z = kInf;
  for (const LinkSample& s : samples) {
    const double zs = (X[s.link] * s.p_L).z();
    if (zs < z) {
      z = zs;
      *link_out = s.link;
    }
  }
  return z;
}

double self_collision_depth(const RobotModel& model, const std::vector<int>& hand_links,
                            const std::vector<LinkSample>& samples, const std::vector<SampleGroup>& groups,
                            const std::vector<Eigen::Isometry3d>& X, std::string* pair_out) {
  double worst = 0.0;
  for (const SampleGroup& a : groups) {
    const Eigen::Vector3d ca = X[a.link] * a.center_L;
    for (int b : hand_links) {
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

double robot_penetration(const RobotDescription& desc, const Eigen::VectorXd& q, const Eigen::Isometry3d& X_WP,
                         const ObjectModel& object, const Eigen::Isometry3d& X_WO, double sample_spacing_m,
                         std::string* link_out) {
  const pose_detail::HandChain hand = pose_detail::make_hand_chain(desc);
  const std::vector<LinkSample> samples = sample_links(desc.model, hand.links, sample_spacing_m);
  const PosedObjectDistance geo(object, X_WO);
  return deepest_sample(samples, pose_detail::hand_poses(hand, expand_mimic(desc.model, q), X_WP), geo, desc.model,
                        link_out);
}

double hand_self_collision(const RobotDescription& desc, const Eigen::VectorXd& q, double sample_spacing_m,
                           std::string* links_out) {
  const pose_detail::HandChain hand = pose_detail::make_hand_chain(desc);
  const std::vector<LinkSample> samples = sample_links(desc.model, hand.links, sample_spacing_m);
  const auto X = pose_detail::hand_poses(hand, expand_mimic(desc.model, q), Eigen::Isometry3d::Identity());
  std::string links;
  const double d = self_collision_depth(desc.model, hand.links, samples, group_samples(samples), X, &links);
  if (links_out) *links_out = d > 0 ? links : "";
  return d;
}

}  // namespace graspsim
