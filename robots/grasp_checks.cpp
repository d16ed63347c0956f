#include "robots/grasp_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "robots/ik.hpp"

namespace graspsim::pose_detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
}  // namespace

std::string format_mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f mm", metres * 1000.0);
  return buffer;
}

std::string check_hand(const CheckContext& context, const PoseProblem& p, const PoseState& stage1, GraspPose& g) {
  const HandChain& hand = *context.hand;
  const RobotDescription& desc = *hand.desc;
  const RobotModel& model = desc.model;
  const GraspPoseOptions& options = *context.options;
  const std::span<const WorldContact> contacts = context.contacts;
  const auto mm = format_mm;
  const auto X = hand_poses(hand, g.q, g.X_WP);
  // residuals in input order
  g.residuals.resize(contacts.size());
  std::string reason;
  for (const FingerTarget& t : p.fingers) {
    Eigen::Vector3d pad, n;
    finger_pad_in_world(desc, t.finger, X, pad, n);
    ContactResidual& cr = g.residuals[t.contact];
    cr.part = desc.part_of_finger(t.finger);  // the finger that reaches it, after any swap of F1 and F2
    cr.distance_m = (pad - t.p_W).norm();
    cr.normal_error_rad = std::acos(std::clamp(n.dot(t.n_W), -1.0, 1.0));
    cr.p_W_pad = pad;
    g.max_residual_m = std::max(g.max_residual_m, cr.distance_m);
  }
  const Eigen::Isometry3d& X_WPalm = X[hand.palm];
  const Eigen::Vector3d n_palm = X_WPalm.linear() * context.n_P;
  for (int i : p.palm_contacts) {
    ContactResidual& cr = g.residuals[i];
    const Eigen::Vector3d c = X_WPalm * desc.palm.patch_center;
    const Eigen::Vector3d d = contacts[i].p_W - c;
    cr.part = HandPart::palm;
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
    PoseProblem reach = p;
    reach.weights.normal_weight_m *= 0.1;
    reach.weights.posture_weight_m *= 0.1;
    const PoseState reached = levenberg_marquardt(reach, stage1, std::max(10, options.max_iterations / 5));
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
    const double depth = worst ? 0.0 : deepest_sample(*context.fine, X1, *context.object, model, &link);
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
  g.penetration_m = deepest_sample(*context.fine, X, *context.object, model, &g.deepest_link);
  if (reason.empty() && g.penetration_m > options.max_penetration_m)
    reason = "penetration: " + g.deepest_link + " " + mm(g.penetration_m) + " inside the object (max " +
             mm(options.max_penetration_m) + ")";
  if (reason.empty() && std::isfinite(options.floor_z_W)) {
    int link = -1;
    const double z = lowest_sample_z(*context.coarse, X, &link);
    if (z < options.floor_z_W - options.max_penetration_m)
      reason = "table: " + model.links[link].name + " " + mm(options.floor_z_W - z) + " below the table top";
  }
  // Informative: how near the links that plan no contact come to the object.
  for (const LinkSample& sample : *context.fine) {
    if (!p.kept_clear(sample.link)) continue;
    const Eigen::Vector3d p_W = X[sample.link] * sample.p_L;
    if ((p_W - context.object->center_W()).norm() > context.object->radius() + 0.01) continue;
    const double d = context.object->signed_distance(p_W);
    if (d < g.unplanned_clearance_m) {
      g.unplanned_clearance_m = d;
      g.closest_unplanned_link = model.links[sample.link].name;
    }
  }
  // 4. the hand against itself (fingers crossing, a finger folded into the palm)
  g.self_collision_m =
      self_collision_depth(model, hand.links, *context.fine, *context.fine_groups, X, &g.self_collision_links);
  if (reason.empty() && g.self_collision_m > options.max_penetration_m)
    reason = "self-collision: " + g.self_collision_links + " by " + mm(g.self_collision_m) + " (max " +
             mm(options.max_penetration_m) + ")";
  return reason;
}

}  // namespace graspsim::pose_detail
