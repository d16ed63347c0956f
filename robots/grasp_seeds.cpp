#include "robots/grasp_seeds.hpp"

#include <algorithm>
#include <cmath>

#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace graspsim::pose_detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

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

Eigen::Vector3d finger_centroid(const PoseProblem& problem) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const FingerTarget& t : problem.fingers) centroid += t.p_W;
  centroid /= static_cast<double>(problem.fingers.size());
  return centroid;
}

}  // namespace

PalmLayout palm_layout(const HandChain& hand, const Eigen::VectorXd& q_preshape) {
  const RobotDescription& desc = *hand.desc;
  const RobotModel& model = desc.model;
  const auto X0 = hand_poses(hand, q_preshape, Eigen::Isometry3d::Identity());  // palm frame = W here
  PalmLayout layout;
  layout.n_P = desc.palm.normal.normalized();
  for (const FingerDescription& finger : desc.fingers) {
    const Joint& j = model.joints[finger.joints.front()];
    layout.base_P.push_back(Eigen::Vector3d((X0[j.parent_link] * j.X_PJ).translation()));
  }
  layout.thumb = desc.thumb();
  Eigen::Vector3d others = Eigen::Vector3d::Zero();
  for (int f = 0; f < static_cast<int>(desc.fingers.size()); ++f)
    if (f != layout.thumb) {
      others += layout.base_P[f];
      layout.non_thumb.push_back(f);
    }
  others /= std::max<std::size_t>(1, layout.non_thumb.size());
  Eigen::Vector3d u_P = layout.base_P[layout.thumb] - others;
  u_P -= u_P.dot(layout.n_P) * layout.n_P;
  layout.u_P = u_P.norm() > 1e-9 ? u_P.normalized() : any_perpendicular(layout.n_P);
  layout.y_P = layout.n_P.cross(layout.u_P);
  return layout;
}

std::vector<PalmOrientation> palm_orientations(const PoseProblem& problem, int thumb_contact, GraspType grasp_type,
                                               double floor_z_W) {
  const RobotDescription& desc = *problem.hand->desc;
  const RobotModel& model = desc.model;
  const std::span<const WorldContact> contacts = problem.contacts;
  const int thumb = desc.thumb();
  const Eigen::Vector3d centroid = finger_centroid(problem);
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
  std::vector<PalmOrientation> orientations;
  auto add = [&](Eigen::Vector3d a) {
    if (a.norm() < 1e-9) return;
    a.normalize();
    // Over a table the palm cannot come from below (the object stands on it).
    if (std::isfinite(floor_z_W) && a.z() > 0.2) return;
    for (const PalmOrientation& o : orientations)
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
    if (m.norm() > 1e-9 && grasp_type == GraspType::spherical) {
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
      const auto Xa = forward_kinematics(model, Eigen::VectorXd::Zero(model.nq));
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
  return orientations;
}

std::vector<PoseState> seed_states(const PoseProblem& problem, std::span<const PalmOrientation> orientations,
                                   const PalmLayout& layout, const Eigen::VectorXd& q_preshape, int max_seeds) {
  const HandChain& hand = *problem.hand;
  const RobotDescription& desc = *hand.desc;
  const Eigen::Vector3d centroid = finger_centroid(problem);
  std::vector<PoseState> seeds;
  const int finger_starts = problem.palm_contacts.empty() ? 2 : 3;  // palm grasps: also fingers wrapped
  for (const PalmOrientation& o : orientations) {
    for (int start = 0; start < finger_starts; ++start) {
      if (static_cast<int>(seeds.size()) >= std::max(1, max_seeds)) break;
      PoseState s;
      s.q = q_preshape;
      for (std::size_t i = 0; i < hand.free_q.size(); ++i)
        if (hand.closing[i] != 0) s.q = set_free(hand, s.q, static_cast<int>(i), hand.closing[i] * (start == 2 ? 1.0 : 0.4 * start));
      s.q = expand_mimic(desc.model, s.q);
      const Eigen::Matrix3d R_WP = palm_rotation(layout.n_P, layout.u_P, o.a_W, o.x_W);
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
  return seeds;
}

std::vector<PoseProblem> assign_fingers(const PoseProblem& problem, std::span<const PoseState> seeds,
                                        const PalmLayout& layout) {
  const std::vector<int>& non_thumb = layout.non_thumb;
  std::vector<PoseProblem> problems;
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    PoseProblem p = problem;
    if (non_thumb.size() == 2) {
      int i0 = -1, i1 = -1;
      for (int k = 0; k < static_cast<int>(p.fingers.size()); ++k) {
        if (p.fingers[k].finger == non_thumb[0]) i0 = k;
        if (p.fingers[k].finger == non_thumb[1]) i1 = k;
      }
      if (i0 >= 0 && i1 >= 0) {
        const Eigen::Vector3d y_W = seeds[s].X_WP.linear() * layout.y_P;
        const double want = (layout.base_P[non_thumb[0]] - layout.base_P[non_thumb[1]]).dot(layout.y_P);
        const double have = (p.fingers[i0].p_W - p.fingers[i1].p_W).dot(y_W);
        if (want * have < 0) std::swap(p.fingers[i0].finger, p.fingers[i1].finger);
      }
    }
    p.q_ref = seeds[s].q;
    problems.push_back(p);
  }
  return problems;
}

}  // namespace graspsim::pose_detail
