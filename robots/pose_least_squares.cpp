#include "robots/pose_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pose_detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCoplanarPalmCos = 0.9962;  // cos 5 degrees
}  // namespace

int PoseProblem::size(const std::vector<int>* active) const {
  const int n_samples = samples ? static_cast<int>(active ? active->size() : samples->size()) : 0;
  const int palm_rows = palm_contacts.empty() ? 0 : 6 + static_cast<int>(palm_contacts.size());
  return static_cast<int>(fingers.size()) * 6 + palm_rows +
         static_cast<int>(hand->free_q.size()) + n_samples;
}

std::vector<int> PoseProblem::active_samples(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q) const {
  std::vector<int> active;
  if (!samples) return active;
  const auto X = hand_poses(*hand, q, X_WP);
  for (const SampleGroup& grp : *groups) {
    const double margin = 0.003 + (clears(grp.link) ? weights.unplanned_clearance_m : -dead_zone());
    const Eigen::Vector3d c = X[grp.link] * grp.center_L;
    const bool near_object = (c - object->center_W()).norm() <= grp.radius + object->radius() + margin;
    const bool near_floor = c.z() - grp.radius <= floor_z + 0.003;
    if (!near_object && !near_floor) continue;
    for (std::size_t i = grp.begin; i < grp.end; ++i) {
      const Eigen::Vector3d p = X[grp.link] * (*samples)[i].p_L;
      const bool in_sphere = (p - object->center_W()).squaredNorm() <= std::pow(object->radius() + margin, 2);
      if ((in_sphere && object->signed_distance(p) < margin) || p.z() - floor_z < margin)
        active.push_back(static_cast<int>(i));
    }
  }
  return active;
}

double PoseProblem::sample_penalty(const Eigen::Vector3d& p, int link) const {
  const double below_floor = floor_z - p.z() - dead_zone();
  double excess = 0.0;
  if (clears(link)) {
    const bool near = (p - object->center_W()).squaredNorm() <=
                      std::pow(object->radius() + weights.unplanned_clearance_m, 2);
    const double distance = near ? object->signed_distance(p) : kInf;  // +inf outside a mesh
    excess = std::isfinite(distance) ? weights.unplanned_clearance_m - distance : 0.0;
  } else {
    excess = object->depth(p) - dead_zone();
  }
  return weights.penetration_weight * std::max({0.0, excess, below_floor});
}

Eigen::VectorXd PoseProblem::residual(const Eigen::Isometry3d& X_WP, const Eigen::VectorXd& q,
                                      const std::vector<int>* active) const {
  const RobotDescription& desc = *hand->desc;
  const auto X = hand_poses(*hand, q, X_WP);
  Eigen::VectorXd r(size(active));
  int k = 0;
  for (const FingerTarget& t : fingers) {
    Eigen::Vector3d p, n;
    finger_pad_in_world(desc, t.finger, X, p, n);
    r.segment<3>(k) = p - t.p_W;
    r.segment<3>(k + 3) = weights.normal_weight_m * (n - t.n_W);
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
    r.segment<3>(k + 3) = weights.normal_weight_m * (n_palm - normal.normalized());
    k += 6;
    // Palm contacts that share the mean normal (a face, a cylinder's generator line) lie in one plane, which a
    // flat palm touches all along: each one's gap above the patch plane is driven to the nearest one's. Tilted
    // within the normal weight alone (1-4 degrees), a rigid palm touched a cylinder at one end of the patch,
    // 20-25 mm from the plan.
    const Eigen::Vector3d mean_normal = normal.normalized();
    for (int i : palm_contacts) {
      const bool coplanar = contacts[i].n_W.normalized().dot(mean_normal) > kCoplanarPalmCos;
      r[k++] = coplanar ? weights.flat_palm_weight * (n_palm.dot(contacts[i].p_W - c_palm) - gap) : 0.0;
    }
  }
  for (std::size_t i = 0; i < hand->free_q.size(); ++i, ++k)
    r[k] = weights.posture_weight_m * (q[hand->free_q[i]] - q_ref[hand->free_q[i]]);
  if (samples && active) {
    for (int i : *active) r[k++] = sample_penalty(X[(*samples)[i].link] * (*samples)[i].p_L, (*samples)[i].link);
  } else if (samples) {
    for (const SampleGroup& grp : *groups) {
      const Eigen::Vector3d c = X[grp.link] * grp.center_L;
      const double reach = clears(grp.link) ? weights.unplanned_clearance_m : 0.0;
      const bool near_object = (c - object->center_W()).norm() <= grp.radius + object->radius() + reach;
      const bool near_floor = c.z() - grp.radius <= floor_z;
      for (std::size_t i = grp.begin; i < grp.end; ++i, ++k) {
        r[k] = 0.0;
        if (!near_object && !near_floor) continue;
        r[k] = sample_penalty(X[grp.link] * (*samples)[i].p_L, grp.link);
      }
    }
  }
  return r;
}

PoseProblem make_pose_problem(const HandChain& hand, std::span<const WorldContact> contacts, int* thumb_contact) {
  const RobotDescription& desc = *hand.desc;
  PoseProblem problem;
  problem.hand = &hand;
  problem.contacts = contacts;
  *thumb_contact = -1;
  for (int i = 0; i < static_cast<int>(contacts.size()); ++i) {
    const WorldContact& c = contacts[i];
    if (c.part == HandPart::palm) {
      problem.palm_contacts.push_back(i);
      continue;
    }
    const int f = desc.finger_of(c.part);
    if (f < 0)
      throw std::invalid_argument("solve_grasp_pose: contact " + std::to_string(i) + " names part '" +
                                  std::string(to_string(c.part)) + "', which is neither a finger of '" + desc.name +
                                  "' nor 'palm'");
    for (const FingerTarget& t : problem.fingers)
      if (t.finger == f)
        throw std::invalid_argument("solve_grasp_pose: two contacts for finger '" + desc.fingers[f].name + "'");
    if (f == desc.thumb()) *thumb_contact = i;
    problem.fingers.push_back({f, i, c.p_W, c.n_W.normalized()});
  }
  if (problem.fingers.empty()) throw std::invalid_argument("solve_grasp_pose: no finger contact");
  return problem;
}

Eigen::Isometry3d perturb(const Eigen::Isometry3d& X, const Eigen::Matrix<double, 6, 1>& d) {
  Eigen::Isometry3d dX = Eigen::Isometry3d::Identity();
  dX.translation() = d.head<3>();
  const double angle = d.tail<3>().norm();
  if (angle > 0) dX.linear() = Eigen::AngleAxisd(angle, d.tail<3>() / angle).toRotationMatrix();
  return X * dX;
}

PoseState levenberg_marquardt(const PoseProblem& problem, PoseState s, int iterations) {
  const HandChain& hand = *problem.hand;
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
      PoseState t;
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

}  // namespace graspsim::pose_detail
