#include "pipeline/execution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "planner/force_limited.hpp"

namespace graspsim::pipeline {

namespace {

// Distance from p to the convex hull of `points` (not empty): Frank-Wolfe steps with an exact line search, until
// no point of the set can bring the estimate nearer p by more than about 1e-12 m.
double distance_to_hull(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d x = points.front();
  for (const Eigen::Vector3d& q : points)
    if ((q - p).squaredNorm() < (x - p).squaredNorm()) x = q;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::Vector3d g = x - p;
    const Eigen::Vector3d* s = &points.front();
    for (const Eigen::Vector3d& q : points)
      if (g.dot(q) < g.dot(*s)) s = &q;
    const Eigen::Vector3d step = *s - x;
    const double gap = -g.dot(step);
    if (gap <= 1e-12 * std::max(g.norm(), 1e-12)) break;
    x += std::clamp(gap / step.squaredNorm(), 0.0, 1.0) * step;
  }
  return (x - p).norm();
}

}  // namespace

ExecutionReport execution_report(const TrialJob& job, const TrialResult& result, const RobotDescription& robot,
                                 const WorldModel& world, int cone_edges) {
  ExecutionReport out;
  if (result.phases.empty() || result.phases.front().name != "close" || !result.phases.front().ran) return out;
  out.measured = true;
  const std::vector<Contact>& planned = job.candidate.contacts;
  // The link each planned contact was meant for.
  std::vector<int> planned_link(planned.size(), -1);
  std::vector<int> planned_finger(planned.size(), -1);
  for (std::size_t i = 0; i < planned.size(); ++i) {
    const HandPart part = i < job.pose.residuals.size() ? job.pose.residuals[i].part : planned[i].part;
    if (part == HandPart::palm) {
      planned_link[i] = robot.palm.link;
      continue;
    }
    const int f = robot.finger_of(part);
    if (f < 0) continue;
    planned_finger[i] = f;
    planned_link[i] = robot.fingers[static_cast<std::size_t>(f)].tip_link;
  }
  // Links on fixed joints are merged into one simulated body (the palm into the wrist's, on an arm), and a made
  // contact names its body's link: planned and made links are compared as bodies.
  const auto body_of = [&world](int link) {
    const bool known = link >= 0 && link < static_cast<int>(world.body_of_link.size());
    return known ? world.body_of_link[static_cast<std::size_t>(link)] : -1;
  };
  std::vector<int> planned_body(planned.size(), -1);
  for (std::size_t i = 0; i < planned.size(); ++i) planned_body[i] = body_of(planned_link[i]);
  // A made contact where the hand put it on the shape: a ball that rolled between the fingers while they closed
  // still has them where they were planned, though its own frame turned under them.
  const Eigen::Isometry3d X_PO_planned = job.start.grasp.X_OP.inverse();
  const Eigen::Matrix3d R_unseen = unseen_rotation(world, X_PO_planned.linear().transpose() * result.X_PO_grip.linear());
  const Eigen::Vector3d& center_O = world.object_center_O;
  out.object_offset_m = (result.X_PO_grip * center_O - X_PO_planned * center_O).norm();
  std::vector<Eigen::Vector3d> p_shown_O;
  p_shown_O.reserve(result.contacts_made.size());
  for (const MadeContact& c : result.contacts_made) p_shown_O.push_back(center_O + R_unseen * (c.p_O - center_O));
  for (std::size_t i = 0; i < planned.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Vector3d> patch;  // a palm's contacts: corners of the patch it touched
    for (std::size_t k = 0; k < result.contacts_made.size(); ++k) {
      const MadeContact& c = result.contacts_made[k];
      if (planned_finger[i] >= 0) {
        if (c.finger == planned_finger[i]) nearest = std::min(nearest, (p_shown_O[k] - planned[i].position).norm());
      } else if (planned_body[i] >= 0 && body_of(c.link) == planned_body[i]) {
        patch.push_back(p_shown_O[k]);
      }
    }
    if (!patch.empty()) nearest = distance_to_hull(planned[i].position, patch);
    out.planned_distance_m.push_back(nearest);
    out.max_planned_distance_m = std::max(out.max_planned_distance_m, nearest);
  }
  out.contacts_within_tolerance = out.max_planned_distance_m <= kReachedDistance_m;

  std::set<std::string> unplanned;
  double unplanned_force = 0.0;
  std::vector<Contact> made;
  std::vector<double> limits;
  const double mu = world.object_friction * world.finger_friction;
  for (const MadeContact& c : result.contacts_made) {
    out.contact_links.push_back(world.robot->links[static_cast<std::size_t>(c.link)].name);
    out.total_normal_force_n += c.normal_force_n;
    if (std::find(planned_body.begin(), planned_body.end(), body_of(c.link)) == planned_body.end()) {
      unplanned.insert(world.robot->links[static_cast<std::size_t>(c.link)].name);
      unplanned_force += c.normal_force_n;
    }
  }
  // The scale: on the grip the tests load (lifted), or the one on the table when the lift already lost it.
  for (const MadeContact& c : result.contacts_lifted.empty() ? result.contacts_made : result.contacts_lifted) {
    if (!(c.normal_force_n > 0.0)) continue;
    Contact k;
    k.position = c.p_O;
    k.normal = c.normal_O;
    k.friction = mu;
    made.push_back(k);
    limits.push_back(c.normal_force_n);
  }
  out.unplanned_links.assign(unplanned.begin(), unplanned.end());
  out.unplanned_force_share = out.total_normal_force_n > 0.0 ? unplanned_force / out.total_normal_force_n : 0.0;
  // A finger asked for a negligible share of the grip (a balanced squeeze can leave one at 1e-9 N) has no target
  // to deliver: its ratio would only measure rounding.
  const std::vector<double>& targets = job.grip.finger_normal_force_n;
  const double largest = targets.empty() ? 0.0 : *std::max_element(targets.begin(), targets.end());
  for (std::size_t f = 0; f < targets.size() && f < result.grip_finger_normal_force_n.size(); ++f)
    if (targets[f] > kNegligibleTargetShare * largest && targets[f] > 0.0)
      out.grip_delivered_ratio.push_back(result.grip_finger_normal_force_n[f] / targets[f]);
  if (!out.grip_delivered_ratio.empty()) {
    out.min_grip_delivered_ratio = *std::min_element(out.grip_delivered_ratio.begin(), out.grip_delivered_ratio.end());
    out.grip_within_tolerance = std::all_of(out.grip_delivered_ratio.begin(), out.grip_delivered_ratio.end(),
                                            [](double ratio) { return std::abs(ratio - 1.0) <= kGripForceTolerance; });
  }
  std::vector<Wrench> loads;
  for (const TestLoad& l : job.grip.loads) loads.push_back(l.w_O);
  if (made.empty()) {
    out.resisted_scale.assign(loads.size(), 0.0);
  } else {
    out.resisted_scale = resisted_scales(made, limits, loads, cone_edges, world.X_OC.translation());
  }
  out.min_resisted_scale = loads.empty() ? 0.0 : min_resisted_scale(out.resisted_scale);
  return out;
}

ExecutionFigures execution_figures(std::span<const ExecutionReport> execution, std::span<const TrialJob> trials) {
  ExecutionFigures f;
  for (std::size_t i = 0; i < execution.size(); ++i) {
    const ExecutionReport& e = execution[i];
    if (!e.measured) continue;
    ++f.trials;
    f.contacts_within_tolerance += e.contacts_within_tolerance;
    f.unplanned_force_shares.push_back(e.unplanned_force_share);
    const bool over = e.unplanned_force_share >= kUnplannedForceShareLimit;
    const bool inside = i < trials.size() && trials[i].pose.unplanned_clearance_m < 0.0;
    f.unplanned_over_limit += over;
    f.unplanned_inside_at_plan += inside;
    f.unplanned_over_limit_inside_at_plan += over && inside;
    if (!e.grip_delivered_ratio.empty()) {
      ++f.grips_with_targets;
      f.grips_within_tolerance += e.grip_within_tolerance;
      f.min_grip_delivered_ratios.push_back(e.min_grip_delivered_ratio);
    }
  }
  return f;
}

}  // namespace graspsim::pipeline
