#include "pipeline/validate_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "pipeline/contact_sets.hpp"
#include "pipeline/robot_grasp.hpp"
#include "pipeline/type_fallthrough.hpp"
#include "planner/taxonomy.hpp"

namespace graspsim::pipeline {

namespace {

// Trial i of a plan runs with seed x 1000003 + i.
void assign_trial_seeds(ValidatePlan& plan, unsigned long long seed) {
  for (std::size_t i = 0; i < plan.trials.size(); ++i) plan.trials[i].seed = seed * 1000003ULL + i;
}

}  // namespace

std::string_view to_string(CandidateSource source) {
  return source == CandidateSource::accepted ? "accepted" : "rejected";
}

GraspPoseOptions validate_grasp_pose_options(double table_top_z, bool floating_hand, unsigned long long seed) {
  GraspPoseOptions options;
  options.floor_z_W = table_top_z;
  options.solve_arm = !floating_hand;
  options.seed = seed;
  return options;
}

ValidatePlan plan_validate_trials(const ObjectModel& object, const RobotDescription& desc, const ValidatePolicy& policy,
                                  const Eigen::Isometry3d& X_WO, const GraspPoseOptions& gopt, bool floating) {
  ValidatePlan out;
  // The best force-closure grasps and the rejected samples, both in planner order.
  const int n_rejected_wanted = static_cast<int>(std::lround(policy.grasps * policy.rejected_fraction));
  const int n_accepted_wanted = policy.grasps - n_rejected_wanted;
  out.accepted_wanted = n_accepted_wanted;
  out.rejected_wanted = n_rejected_wanted;
  PlanOptions popt;
  popt.friction = policy.friction;
  popt.grasps = std::max(3 * n_accepted_wanted, 6);  // spares replace infeasible grasps
  popt.trials = policy.trials;
  popt.min_J = policy.min_J;
  const Taxonomy& taxonomy = policy.taxonomy ? *policy.taxonomy : default_taxonomy();
  popt.rejected_wanted = std::min(popt.max_rejected, 3 * n_rejected_wanted);  // spares for infeasible ones
  popt.hand = hand_geometry(desc);
  std::vector<std::vector<GraspType>> groups;
  if (policy.grasps_per_type) {
    for (GraspType t : policy.types.empty() ? taxonomy.grasp_types(object.virtual_primitive.primitive.kind)
                                            : policy.types)
      groups.push_back({t});
  } else {
    groups.push_back(policy.types);
  }
  out.groups = static_cast<int>(groups.size());

  // Solve grasp poses, in order, until enough feasible ones of each kind.
  const Eigen::VectorXd q_home = default_arm_posture(desc);
  std::vector<std::pair<GraspType, std::string>> tried;  // accepted candidates, for the per-type report
  auto try_candidate = [&](const GraspCandidate& cand, const Quality& q, CandidateSource source) -> bool {
    const GraspPose pose = solve_planned_grasp(desc, cand, object, X_WO, gopt);
    if (source == CandidateSource::accepted) tried.emplace_back(cand.type, pose.feasible ? "" : pose.reason);
    if (!pose.feasible) {
      out.infeasible.push_back({source, cand, q, pose.reason});
      return false;
    }
    TrialJob job;
    job.source = source;
    job.candidate = cand;
    job.quality = q;
    job.start = make_trial_start(desc, pose, X_WO, floating, q_home, gopt.pre_grasp_opening_rad);
    job.pose = pose;
    out.trials.push_back(std::move(job));
    return true;
  };
  for (std::size_t group = 0; group < groups.size(); ++group) {
    PlanOptions group_options = popt;
    group_options.types = groups[group];
    // The first group plans from the scenario's seed (as without grasps_per_type), the others from their own.
    std::mt19937_64 plan_rng(policy.seed + 0x9e3779b97f4a7c15ULL * group);
    const PlanResult plan = plan_grasps(object, taxonomy, group_options, plan_rng);
    out.planner_accepted += static_cast<int>(plan.grasps.size());
    out.planner_rejected += plan.rejected_total;
    out.planner_probes += plan.probes;
    out.planner_samples += plan.samples;
    int accepted_here = 0, rejected_here = 0;
    for (const PlannedGrasp& pg : plan.grasps) {
      if (accepted_here >= n_accepted_wanted) break;
      if (try_candidate(pg.candidate, pg.quality, CandidateSource::accepted)) ++accepted_here;
    }
    // Types fall through: those that gave the robot nothing are followed by the next ones, planned alone.
    std::vector<GraspType> planned_alone;
    if (!policy.grasps_per_type) {
      for (GraspType t : fall_through_types(plan)) {
        if (accepted_here >= n_accepted_wanted) break;
        planned_alone.push_back(t);
        for (const PlannedGrasp& pg : plan_one_type(object, group_options, plan, t, policy.seed).grasps) {
          if (accepted_here >= n_accepted_wanted) break;
          if (try_candidate(pg.candidate, pg.quality, CandidateSource::accepted)) ++accepted_here;
        }
      }
    }
    // Nothing the robot makes within the fingertips' reach below the top edge: plan past it (links nearer the palm
    // may then rest on the edge) rather than test nothing.
    if (accepted_here == 0 && n_accepted_wanted > 0 && !group_options.hand.edge_reach.empty()) {
      PlanOptions past_edge = group_options;
      past_edge.hand = without_edge_reach(group_options.hand);
      std::mt19937_64 past_rng(policy.seed + 0x9e3779b97f4a7c15ULL * group);
      const PlanResult past = plan_grasps(object, taxonomy, past_edge, past_rng);
      out.planner_samples += past.samples;
      for (const PlannedGrasp& pg : past.grasps) {
        if (accepted_here >= n_accepted_wanted) break;
        if (try_candidate(pg.candidate, pg.quality, CandidateSource::accepted)) ++accepted_here;
      }
      out.planned_past_edge_reach = out.planned_past_edge_reach || accepted_here > 0;
    }
    const std::vector<RobotTypeReport> reports = robot_type_reports(plan, planned_alone, tried);
    out.robot_types.insert(out.robot_types.end(), reports.begin(), reports.end());
    tried.clear();
    for (const RejectedSample& rs : plan.rejected) {
      if (rejected_here >= n_rejected_wanted) break;
      if (rs.quality.force_closure) continue;  // below-threshold FC samples are not the other side of the prediction
      if (try_candidate(rs.candidate, rs.quality, CandidateSource::rejected)) ++rejected_here;
    }
    // Too few non-force-closure samples: draw more from the same sampler with a threshold nothing passes, so every
    // sample is kept as rejected (probes included where every preform closes).
    if (rejected_here < n_rejected_wanted) {
      PlanOptions more = group_options;
      more.min_J = std::numeric_limits<double>::max();
      more.grasps = 1;
      more.trials = 200;
      more.compute_epsilon = false;
      std::mt19937_64 more_rng((policy.seed + 0x9e3779b97f4a7c15ULL * group) ^ 0x9e3779b97f4a7c15ULL);
      const PlanResult extra = plan_grasps(object, taxonomy, more, more_rng);
      out.extra_samples += extra.samples;
      for (const RejectedSample& rs : extra.rejected) {
        if (rejected_here >= n_rejected_wanted) break;
        if (rs.quality.force_closure) continue;
        if (try_candidate(rs.candidate, rs.quality, CandidateSource::rejected)) ++rejected_here;
      }
    }
    out.accepted_used += accepted_here;
    out.rejected_used += rejected_here;
  }
  assign_trial_seeds(out, policy.seed);
  return out;
}

ValidatePlan plan_contact_set_trials(const ObjectModel& object, const RobotDescription& desc,
                                     const std::vector<ContactSet>& sets,
                                     const std::vector<ContactSetQuality>& qualities, double friction,
                                     const Eigen::Isometry3d& X_WO, const GraspPoseOptions& gopt, bool floating,
                                     unsigned long long seed) {
  if (qualities.size() != sets.size()) throw std::invalid_argument("plan_contact_set_trials: a quality per set");
  ValidatePlan out;
  out.groups = 1;
  const Eigen::VectorXd q_home = default_arm_posture(desc);
  const HandPart parts[] = {HandPart::thumb, HandPart::finger1, HandPart::finger2};
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (sets[k].contacts.size() != 3) throw std::invalid_argument("plan_contact_set_trials: a set of three contacts");
    GraspCandidate cand;
    cand.type = GraspType::pinch;
    cand.contacts = sets[k].contacts;
    for (std::size_t c = 0; c < 3; ++c) {
      cand.contacts[c].part = parts[c];
      cand.contacts[c].friction = friction;
    }
    cand.settings = planning_wrench_settings(object.virtual_primitive.primitive, 8);
    cand.trials = 1;
    const Quality& q = qualities[k].quality;
    const GraspPose pose = solve_planned_grasp(desc, cand, object, X_WO, gopt);
    ++out.accepted_wanted;
    if (!pose.feasible) {
      out.infeasible.push_back({CandidateSource::accepted, cand, q, "contact set '" + sets[k].name + "': " + pose.reason});
      continue;
    }
    TrialJob job;
    job.candidate = cand;
    job.quality = q;
    job.start = make_trial_start(desc, pose, X_WO, floating, q_home, gopt.pre_grasp_opening_rad);
    job.pose = pose;
    job.contact_set = sets[k].name;
    out.trials.push_back(std::move(job));
    ++out.accepted_used;
  }
  assign_trial_seeds(out, seed);
  return out;
}

}  // namespace graspsim::pipeline
