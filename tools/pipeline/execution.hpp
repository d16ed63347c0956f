#pragma once
// Execution fidelity: how the grasp physics made compares with the grasp that was planned (sim/trial.hpp
// MadeContact). From the contacts at the end of the grip, on the table: each planned contact's distance from the
// nearest contact its finger made, or for a palm contact from the patch the palm touched (the convex hull of its
// contact points: a face pressed flat on the object touches it all over, and Bullet reports its corners) (on a
// sphere, a cylinder or a cone, the turn of the object its shape does not show taken out:
// sim/world_model.hpp unseen_rotation), the links that touched without being planned and their
// share of the normal force. From the contacts at the end of the hold (the grip the tests load; the grip's when the lift lost the
// object): the force-limited scale of the test loads with their measured normal forces (friction: the
// simulator's product of object and finger friction), and how much of its target normal force each finger
// delivered. Pure; object frame O, metres, newtons.
#include <span>
#include <string>
#include <vector>

#include "pipeline/validate_plan.hpp"
#include "robots/hand_description.hpp"
#include "sim/trial.hpp"
#include "sim/world_model.hpp"

namespace graspsim::pipeline {

// A planned contact is reached when its finger made a contact (the palm: its patch) within this distance of it.
inline constexpr double kReachedDistance_m = 0.005;
// In a grasp made as planned, links that plan no contact carry less than this share of the normal force.
inline constexpr double kUnplannedForceShareLimit = 0.2;
// A finger's target below this share of the grip's largest finger target is none (its delivered ratio is not
// reported).
inline constexpr double kNegligibleTargetShare = 0.01;

struct ExecutionReport {
  bool measured = false;                       // false: the trial made no contact record (not run, or failed)
  std::vector<double> planned_distance_m;      // per planned contact; +inf when its finger (palm) touched nothing
  double max_planned_distance_m = 0.0;
  bool contacts_within_tolerance = false;      // every planned contact reached within kReachedDistance_m
  // How far the object's centre (WorldModel::object_center_O) lay, in the palm frame at the end of the grip, from
  // where the plan put it: the object pushed while the fingers closed.
  double object_offset_m = 0.0;
  std::vector<std::string> contact_links;      // per TrialResult::contacts_made entry: its link's name
  std::vector<std::string> unplanned_links;    // links that touched without being planned, sorted
  double unplanned_force_share = 0.0;          // their share of the total normal force (0 without force)
  double total_normal_force_n = 0.0;
  std::vector<double> resisted_scale;          // per TrialJob::grip.loads entry
  double min_resisted_scale = 0.0;
  // Per finger with a target (TrialJob::grip.finger_normal_force_n above kNegligibleTargetShare of the largest):
  // its measured normal force at the end of the hold (TrialResult::grip_finger_normal_force_n) over its target;
  // the weakest, and whether every finger is within kGripForceTolerance of its target. Empty, 0 and false when no
  // finger had a target.
  std::vector<double> grip_delivered_ratio;
  double min_grip_delivered_ratio = 0.0;
  bool grip_within_tolerance = false;
};

ExecutionReport execution_report(const TrialJob& job, const TrialResult& result, const RobotDescription& robot,
                                 const WorldModel& world, int cone_edges = 8);

// Execution fidelity over a run's trials that gripped (ExecutionReport::measured).
struct ExecutionFigures {
  int trials = 0;
  int contacts_within_tolerance = 0;
  int grips_with_targets = 0, grips_within_tolerance = 0;
  // Links that plan no contact: trials where they carry kUnplannedForceShareLimit of the normal force or more;
  // trials whose solved pose already put one inside the object (the pose solver's flag,
  // GraspPose::unplanned_clearance_m < 0); trials that are both.
  int unplanned_over_limit = 0, unplanned_inside_at_plan = 0, unplanned_over_limit_inside_at_plan = 0;
  std::vector<double> unplanned_force_shares;     // per trial that gripped, in trial order
  std::vector<double> min_grip_delivered_ratios;  // per trial with targets
};

// `execution` and `trials` index alike (trial order).
ExecutionFigures execution_figures(std::span<const ExecutionReport> execution, std::span<const TrialJob> trials);

}  // namespace graspsim::pipeline
