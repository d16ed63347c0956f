#pragma once
// The validate plan policy: which planned grasps become physics trials.
//
// K = policy.grasps trials per group. A group is one grasp type when grasps_per_type is set (the scenario's
// types, else the taxonomy's for the object's primitive, in order), otherwise all types together. In each group
// about rejected_fraction x K trials are samples the planner rejected as not force closure, the rest its best
// force-closure grasps, both in planner order. Every candidate goes through the robot's grasp pose solver; an
// infeasible one is listed with its reason and the next candidate replaces it. The planner is asked for spares
// (3 x the trials wanted, at least 6 accepted); without grasps_per_type, when the group's types leave accepted
// trials missing, the types that gave none are planned alone in taxonomy order (pipeline/type_fallthrough.hpp). When a group's own rejected samples are too few, the same sampler
// is drawn once more with a threshold nothing passes, so that every sample counts as rejected (probes included).
//
// Seeds: group g plans from seed + 0x9e3779b97f4a7c15 g (group 0 from the seed itself), its extra draw from that
// xor 0x9e3779b97f4a7c15; trial i runs with seed x 1000003 + i. Deterministic: the same object, robot, policy
// and X_WO give the same trials in the same order.
// Frames: X_WO is the object's pose in the world W (the robot's root link frame); contacts are in O. Units: m.
#include <Eigen/Geometry>
#include <memory>
#include <string_view>
#include <vector>

#include "objects/grasp.hpp"
#include "objects/object_model.hpp"
#include "pipeline/contact_sets.hpp"
#include "pipeline/grip_plan.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/trial_start.hpp"
#include "pipeline/type_fallthrough.hpp"
#include "planner/planning.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"

namespace graspsim::pipeline {

// Which side of the prediction a trial comes from.
enum class CandidateSource { accepted, rejected };
std::string_view to_string(CandidateSource source);  // "accepted", "rejected"

struct ValidatePolicy {
  int grasps = 6;                         // K, per group (>= 1)
  double rejected_fraction = 1.0 / 3.0;   // in [0, 1]
  std::vector<GraspType> types;           // empty: the taxonomy's
  bool grasps_per_type = false;
  unsigned long long seed = 1;
  double friction = 0.5;                  // the planner's mu
  int trials = 60;                        // the planner's samples per grasp type (plan --trials)
  double min_J = 0.1;                     // the planner's J threshold (plan --min-j)
  std::shared_ptr<const Taxonomy> taxonomy;  // null: the built-in one (plan --taxonomy)
};

// One trial to run: a planned (or rejected) grasp with its solved pose, adapted for the simulator.
struct TrialJob {
  CandidateSource source = CandidateSource::accepted;
  GraspCandidate candidate;
  Quality quality;
  TrialStart start;
  unsigned long long seed = 0;
  GraspPose pose;       // the solved pose the start was made from
  GripPrediction grip;  // the commanded grip and its prediction (plan_grips, once the world is built)
  std::string contact_set;  // the scenario's contact set it was made from (plan_contact_set_trials); else empty
};

// A candidate the grasp pose solver found infeasible.
struct InfeasibleGrasp {
  CandidateSource source = CandidateSource::accepted;
  GraspCandidate candidate;
  Quality quality;
  std::string reason;
};

struct ValidatePlan {
  std::vector<TrialJob> trials;         // in trial order: group by group, accepted then rejected
  std::vector<InfeasibleGrasp> infeasible;  // in the order they were tried
  // Per group, per type: what the robot made of its force-closure grasps and why the next type was tried (without
  // grasps_per_type, types that give no feasible grasp fall through to the next, pipeline/type_fallthrough.hpp).
  std::vector<RobotTypeReport> robot_types;
  int groups = 0;
  int accepted_wanted = 0, rejected_wanted = 0;  // per group
  int accepted_used = 0, rejected_used = 0;      // over all groups
  // Planner totals over the groups (extra_samples: of the extra draws for rejected samples).
  int planner_accepted = 0, planner_rejected = 0, planner_probes = 0, planner_samples = 0, extra_samples = 0;
  // No grasp within the fingertips' reach below the top edge (HandGeometry::edge_reach) was feasible, and some
  // planned without that limit were.
  bool planned_past_edge_reach = false;
};

// The grasp pose options of a validate run: the table top as the floor, the arm solved unless floating.
GraspPoseOptions validate_grasp_pose_options(double table_top_z, bool floating_hand, unsigned long long seed);

// Plans and solves the trials of a validate run for the object at X_WO (see above).
ValidatePlan plan_validate_trials(const ObjectModel& object, const RobotDescription& robot,
                                  const ValidatePolicy& policy, const Eigen::Isometry3d& X_WO,
                                  const GraspPoseOptions& pose_options, bool floating_hand);

// A scenario's fixed contact sets as pinch trials, in order: each set's three contacts taken as thumb, F1 and F2
// (object frame), with its quality (`qualities`: evaluate_contact_sets of the same sets) and the pose the solver
// finds; an infeasible set is listed with its reason. Trial i runs with seed x 1000003 + i. Deterministic.
ValidatePlan plan_contact_set_trials(const ObjectModel& object, const RobotDescription& desc,
                                     const std::vector<ContactSet>& sets,
                                     const std::vector<ContactSetQuality>& qualities, double friction,
                                     const Eigen::Isometry3d& X_WO, const GraspPoseOptions& gopt, bool floating,
                                     unsigned long long seed);

}  // namespace graspsim::pipeline
