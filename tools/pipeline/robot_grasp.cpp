#include "pipeline/robot_grasp.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "robots/kinematics.hpp"
#include "robots/link_samples.hpp"

namespace graspsim::pipeline {

GraspPose solve_planned_grasp(const RobotDescription& robot, const GraspCandidate& candidate, const ObjectModel& object,
                              const Eigen::Isometry3d& X_WO, const GraspPoseOptions& options) {
  GraspPose pose;
  GraspPoseOptions with_robot_ik = options;
  with_robot_ik.arm_ik = arm_ik_options(robot, options.arm_ik);  // the description's `ik` settings
  try {
    pose = solve_grasp_pose(robot, candidate.type, candidate.contacts, object, X_WO, with_robot_ik);
  } catch (const std::invalid_argument& e) {  // the robot has no preshape or part for this grasp
    pose.feasible = false;
    pose.reason = e.what();
    return pose;
  }
  const bool arm_wanted = options.solve_arm && !robot.arm_joints.empty();
  if (pose.feasible && arm_wanted && !pose.arm_solved) {
    pose.feasible = false;
    pose.reason = "arm IK did not converge";
  }
  return pose;
}

namespace {

// HandGeometry::straight_half_width and the edge_reach table, from the fingers' collision surfaces (palm frame,
// heights along the palm normal):
// - straight_half_width: the nearest the fingers' surfaces come to the palm's axis, straight (joints at q0);
// - edge_reach at an overhang e: over each finger's closing grid, the poses whose pad faces the axis within
//   kLevelPadDeg of level on a face at least e beyond straight_half_width; of those, the deepest the pad lies
//   beyond every surface point of the finger's other links over the object (on the axis' side of that face, or
//   within kClearance of it) and below the palm patch; the least over the fingers.
void measure_edge_reach(const RobotDescription& robot, const Eigen::VectorXd& q0, HandGeometry& hand) {
  constexpr double kSampleSpacing = 0.003;  // [m]
  constexpr double kLevelPadDeg = 3.0;      // about what the pose solver tilts a pad by
  constexpr double kOverhangStep = 0.002;   // [m] between the table's overhangs
  constexpr int kOverhangs = 30;            // 2 to 60 mm
  constexpr double kClearance = 0.002;      // [m] the links stay this far out of the face's plane (the squeeze)
  const RobotModel& model = robot.model;
  const Eigen::Vector3d up = robot.palm.normal.normalized();
  const Eigen::Vector3d centre = robot.palm.patch_center;
  const double sin_level = std::sin(kLevelPadDeg * std::numbers::pi / 180.0);
  auto level = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return v - v.dot(up) * up; };
  const Eigen::VectorXd q_straight = expand_mimic(model, q0);
  const std::vector<Eigen::Isometry3d> X0 = forward_kinematics(model, q_straight);
  const Eigen::Isometry3d X_PW0 = X0[robot.palm.link].inverse();
  std::vector<std::vector<LinkSample>> samples;
  double straight = std::numeric_limits<double>::infinity();
  for (const FingerDescription& f : robot.fingers) {
    std::vector<int> links;
    for (int j : f.joints) {
      const int link = model.joints[j].child_link;
      if (std::find(links.begin(), links.end(), link) == links.end()) links.push_back(link);
    }
    samples.push_back(sample_links(model, links, kSampleSpacing));
    for (const LinkSample& s : samples.back())
      straight = std::min(straight, level(X_PW0 * X0[s.link] * s.p_L - centre).norm());
  }
  if (!std::isfinite(straight)) return;
  std::vector<double> reach(kOverhangs, std::numeric_limits<double>::infinity());
  for (std::size_t fi = 0; fi < robot.fingers.size(); ++fi) {
    const FingerDescription& f = robot.fingers[fi];
    std::vector<int> closing;
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const Joint& j = model.joints[f.joints[k]];
      if (f.closing_sign[k] != 0 && !j.mimic && j.lower < j.upper) closing.push_back(f.joints[k]);
    }
    const int steps = closing.size() <= 2 ? 41 : 13;  // a finer grid where it stays small
    std::vector<double> deepest(kOverhangs, -std::numeric_limits<double>::infinity());
    std::vector<int> index(closing.size(), 0);
    while (true) {
      Eigen::VectorXd q = q0;
      for (std::size_t i = 0; i < closing.size(); ++i) {
        const Joint& j = model.joints[closing[i]];
        q[j.q_index] = j.lower + (j.upper - j.lower) * index[i] / (steps - 1);
      }
      const std::vector<Eigen::Isometry3d> X = forward_kinematics(model, expand_mimic(model, q));
      const Eigen::Isometry3d X_PW = X[robot.palm.link].inverse();
      const Eigen::Isometry3d X_PT = X_PW * X[f.tip_link];
      const Eigen::Vector3d pad = X_PT * f.pad_offset, normal = (X_PT.linear() * f.pad_normal).normalized();
      const Eigen::Vector3d inward = level(normal).normalized();
      const double overhang = -(pad - centre).dot(inward) - straight;
      if (std::abs(normal.dot(up)) <= sin_level && level(centre - pad).dot(inward) > 0.0 && overhang > 0.0) {
        // The edge passes above the finger's other links where they are over the object, and below the palm.
        double edge = 0.0;
        for (const LinkSample& s : samples[fi]) {
          const Eigen::Vector3d p = X_PW * X[s.link] * s.p_L;
          if (s.link != f.tip_link && (p - pad).dot(inward) > -kClearance) edge = std::max(edge, (p - centre).dot(up));
        }
        const double depth = (pad - centre).dot(up) - edge;
        for (int k = 0; k < kOverhangs && (k + 1) * kOverhangStep <= overhang; ++k)
          deepest[k] = std::max(deepest[k], depth);
      }
      std::size_t i = 0;
      while (i < index.size() && ++index[i] == steps) index[i++] = 0;
      if (i == index.size()) break;
    }
    for (int k = 0; k < kOverhangs; ++k) reach[k] = std::min(reach[k], std::max(0.0, deepest[k]));
  }
  hand.straight_half_width = straight;
  hand.edge_reach_overhang.clear();
  hand.edge_reach.clear();
  for (int k = 0; k < kOverhangs; ++k) {
    hand.edge_reach_overhang.push_back((k + 1) * kOverhangStep);
    hand.edge_reach.push_back(std::min(reach[k], hand.finger_length));
    if (reach[k] <= 0.0) break;  // no pad that far out
  }
}

}  // namespace

HandGeometry hand_geometry(const RobotDescription& robot) {
  constexpr int kSteps = 21;  // grid values per closing joint
  const RobotModel& model = robot.model;
  const Eigen::VectorXd q0 = robot.apply_preshape(GraspType::pinch, Eigen::VectorXd::Zero(model.nq));
  const std::vector<Eigen::Isometry3d> X0 = forward_kinematics(model, q0);
  const Eigen::Isometry3d X_PW = X0[robot.palm.link].inverse();
  const Eigen::Vector3d up = robot.palm.normal.normalized();
  const double patch_height = robot.palm.patch_center.dot(up);
  struct Pad {
    Eigen::Vector3d point, normal;  // palm frame; normal out of the pad
  };
  auto pad_at = [&](const FingerDescription& f, const Eigen::VectorXd& q) {
    const std::vector<Eigen::Isometry3d> X = forward_kinematics(model, q);
    const Eigen::Isometry3d X_PT = X_PW * X[f.tip_link];
    return Pad{X_PT * f.pad_offset, (X_PT.linear() * f.pad_normal).normalized()};
  };
  // Calls visit(q) for every point of a kSteps-per-joint grid over the joints' ranges, the rest of q at q0 and
  // mimic followers derived.
  auto for_each_grid_point = [&](const std::vector<int>& joints, const auto& visit) {
    std::vector<int> index(joints.size(), 0);
    while (true) {
      Eigen::VectorXd q = q0;
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const Joint& j = model.joints[joints[i]];
        const double lo = j.lower < j.upper ? j.lower : -std::numbers::pi, hi = j.lower < j.upper ? j.upper : std::numbers::pi;
        q[j.q_index] = lo + (hi - lo) * index[i] / (kSteps - 1);
      }
      visit(expand_mimic(model, q));
      std::size_t i = 0;
      while (i < index.size() && ++index[i] == kSteps) index[i++] = 0;
      if (i == index.size()) break;
    }
  };
  // A finger's independent joints that close (closing true) or do not (spread joints).
  auto finger_joints = [&](const FingerDescription& f, bool closing) {
    std::vector<int> out;
    for (std::size_t k = 0; k < f.joints.size(); ++k)
      if ((f.closing_sign[k] != 0) == closing && !model.joints[f.joints[k]].mimic) out.push_back(f.joints[k]);
    return out;
  };
  // Every pad pose of a finger over the grid of its closing joints (spread joints at the preshape).
  auto sweep = [&](const FingerDescription& f) {
    std::vector<Pad> pads;
    for_each_grid_point(finger_joints(f, true), [&](const Eigen::VectorXd& q) { pads.push_back(pad_at(f, q)); });
    return pads;
  };
  HandGeometry hand;
  const FingerDescription* thumb = nullptr;
  std::vector<const FingerDescription*> others;
  for (const FingerDescription& f : robot.fingers) {
    if (f.role == FingerRole::thumb) thumb = &f;
    else others.push_back(&f);
  }
  if (!thumb || others.empty()) return hand;
  const std::vector<Pad> thumb_pads = sweep(*thumb);
  double reach = std::numeric_limits<double>::infinity(), aperture = 0.0, base = 0.0;
  auto sideways_depth = [&](const std::vector<Pad>& pads) {
    double deepest = 0.0;
    for (const Pad& p : pads) {
      Eigen::Vector3d inward = robot.palm.patch_center - p.point;
      inward -= inward.dot(up) * up;
      if (std::abs(p.normal.dot(up)) < 0.5 && p.normal.dot(inward) > 0.0)
        deepest = std::max(deepest, p.point.dot(up) - patch_height);
    }
    return deepest;
  };
  reach = std::min(reach, sideways_depth(thumb_pads));
  for (const FingerDescription* f : others) {
    const std::vector<Pad> pads = sweep(*f);
    reach = std::min(reach, sideways_depth(pads));
    for (const Pad& t : thumb_pads)
      for (const Pad& p : pads)
        if (t.normal.dot(p.normal) < -0.8 && (p.point - t.point).dot(t.normal) > 0.0 && (t.point - p.point).dot(p.normal) > 0.0)
          aperture = std::max(aperture, (p.point - t.point).norm());
  }
  for (const FingerDescription& f : robot.fingers) {
    const Eigen::Vector3d b = X_PW * X0[model.joints[f.joints.front()].child_link].translation() - robot.palm.patch_center;
    base = std::max(base, (b - b.dot(up) * up).norm());
  }
  if (reach > 0.0 && std::isfinite(reach)) hand.finger_length = reach;
  if (aperture > 0.0) hand.max_aperture = aperture;
  if (base > 0.0) hand.palm_width = 2.0 * base;
  if (others.size() >= 2) {
    const Eigen::VectorXd straight = expand_mimic(model, q0);
    hand.finger_spacing = (pad_at(*others[0], straight).point - pad_at(*others[1], straight).point).norm();
    // The closest the two fingers' pads come, straight, over their spread joints' range (a BarrettHand's spread
    // only parts them: 5 cm), but no closer than the default fingertip width (fingers have a thickness).
    std::vector<int> spreads = finger_joints(*others[0], false);
    for (int j : finger_joints(*others[1], false)) spreads.push_back(j);
    double closest = hand.finger_spacing;
    for_each_grid_point(spreads, [&](const Eigen::VectorXd& q) {
      closest = std::min(closest, (pad_at(*others[0], q).point - pad_at(*others[1], q).point).norm());
    });
    hand.fingertip_width = std::max(hand.fingertip_width, std::min(closest, hand.finger_spacing));
  }
  measure_edge_reach(robot, q0, hand);
  hand.cannot_make = unmakeable_grasp_types(robot);
  return hand;
}

std::vector<std::pair<GraspType, std::string>> unmakeable_grasp_types(const RobotDescription& robot) {
  constexpr int kSteps = 13;                    // grid values per spread joint
  constexpr double kToleranceDeg = 30.0;        // how far from the pattern's angles a hand may set its fingers
  const RobotModel& model = robot.model;
  const int t = robot.finger_of(HandPart::thumb), f1 = robot.finger_of(HandPart::finger1),
            f2 = robot.finger_of(HandPart::finger2);
  if (t < 0 || f1 < 0 || f2 < 0) return {};
  const Eigen::Vector3d up = robot.palm.normal.normalized();
  // Independent joints: spread (closing sign 0) swept, closing ones a quarter into their closing range.
  Eigen::VectorXd q0 = robot.apply_preshape(GraspType::pinch, Eigen::VectorXd::Zero(model.nq));
  std::vector<int> spreads;
  for (const FingerDescription& f : robot.fingers)
    for (std::size_t k = 0; k < f.joints.size(); ++k) {
      const Joint& j = model.joints[f.joints[k]];
      if (j.mimic || !(j.lower < j.upper)) continue;
      if (f.closing_sign[k] == 0) {
        if (std::find(spreads.begin(), spreads.end(), f.joints[k]) == spreads.end()) spreads.push_back(f.joints[k]);
      } else {
        q0[j.q_index] = f.closing_sign[k] > 0 ? j.lower + 0.25 * (j.upper - j.lower) : j.upper - 0.25 * (j.upper - j.lower);
      }
    }
  // The angle [deg] between two fingers' closing directions (their pads' outward normals in the palm plane).
  auto angles = [&](const Eigen::VectorXd& q) {
    const std::vector<Eigen::Isometry3d> X = forward_kinematics(model, q);
    const Eigen::Matrix3d R_PW = X[robot.palm.link].linear().transpose();
    std::array<Eigen::Vector3d, 3> d;
    const std::array<int, 3> fingers{t, f1, f2};
    for (int i = 0; i < 3; ++i) {
      const FingerDescription& f = robot.fingers[fingers[i]];
      d[i] = R_PW * X[f.tip_link].linear() * f.pad_normal;
      d[i] -= d[i].dot(up) * up;
    }
    auto angle = [&](int a, int b) {
      return std::atan2(d[a].cross(d[b]).norm(), d[a].dot(d[b])) * 180.0 / std::numbers::pi;
    };
    return std::array<double, 3>{angle(0, 1), angle(0, 2), angle(1, 2)};  // T-F1, T-F2, F1-F2
  };
  struct Pattern {
    GraspType type;
    std::array<double, 3> deg;  // T-F1, T-F2, F1-F2; negative: free
    const char* what;
  };
  const Pattern patterns[] = {
      {GraspType::pinch, {180, 180, -1}, "F1 and F2 opposite the thumb"},
      {GraspType::spherical, {120, 120, 120}, "the thumb, F1 and F2 120 degrees apart"},
      {GraspType::thumb_supported_pinch, {90, 90, 180}, "F1 and F2 facing each other, the thumb at 90 degrees"},
      {GraspType::palm_supported_pinch, {180, 180, -1}, "F1 and F2 opposite the thumb"},
  };
  std::array<double, 4> best;
  best.fill(std::numeric_limits<double>::infinity());
  std::vector<int> index(spreads.size(), 0);
  while (true) {
    Eigen::VectorXd q = q0;
    for (std::size_t i = 0; i < spreads.size(); ++i) {
      const Joint& j = model.joints[spreads[i]];
      q[j.q_index] = j.lower + (j.upper - j.lower) * index[i] / (kSteps - 1);
    }
    const std::array<double, 3> a = angles(expand_mimic(model, q));
    for (std::size_t p = 0; p < 4; ++p) {
      double error = 0.0;
      for (int k = 0; k < 3; ++k)
        if (patterns[p].deg[k] >= 0) error = std::max(error, std::abs(a[k] - patterns[p].deg[k]));
      best[p] = std::min(best[p], error);
    }
    std::size_t i = 0;
    while (i < index.size() && ++index[i] == kSteps) index[i++] = 0;
    if (i == index.size()) break;
  }
  std::string joints;
  for (int j : spreads) joints += (joints.empty() ? "" : ", ") + model.joints[j].name;
  std::vector<std::pair<GraspType, std::string>> out;
  for (std::size_t p = 0; p < 4; ++p) {
    if (best[p] <= kToleranceDeg) continue;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.0f", best[p]);
    out.emplace_back(patterns[p].type,
                     std::string("the pattern needs ") + patterns[p].what + ", and " +
                         (spreads.empty() ? std::string("the fingers, without spread joints,")
                                          : "its spread joints (" + joints + ") over their range") +
                         " set the fingers' closing directions " + buffer + " degrees from it at best (at most " +
                         std::to_string(static_cast<int>(kToleranceDeg)) + " allowed)");
  }
  return out;
}

}  // namespace graspsim::pipeline
