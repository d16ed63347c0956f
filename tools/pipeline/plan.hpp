#pragma once
// `graspsim plan` as a function: the planning loop on an object, and with a robot, the planned grasps kept only
// when the robot's grasp pose solver finds them feasible (the first K, in rank order; the others listed with the
// reason). The command line prints the result.
//
// With a robot the object stands on the table of PlanRequest::placement (default TablePlacement{}), the planner is
// asked for 3 K grasps (spares for those out of reach) and uses the hand geometry measured on the robot; when
// fewer than K are feasible, the types that gave none fall through to the next (pipeline/type_fallthrough.hpp).
// Frames: contacts in the object frame O; grasp poses in the world W (the robot's root link frame). Units: m, rad.
// Deterministic: one generator seeded with `seed` plans; the grasp pose solver's arm IK uses the same seed.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "objects/object_model.hpp"
#include "pipeline/type_fallthrough.hpp"
#include "planner/planning.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"

namespace graspsim::pipeline {

struct PlanRequest {
  std::string object;           // object file (YAML) or mesh file
  std::string types;            // comma-separated grasp types; empty: the taxonomy's
  std::uint64_t seed = 1;
  int trials = 50;              // N per grasp type
  int grasps = 5;               // K
  std::optional<double> friction;
  int cone_edges = 8;
  std::string taxonomy;         // taxonomy file; empty: the default (paper Table 2)
  std::string rays = "origin";  // "origin" or "axis"
  double min_J = 0.1;
  int rejected = 0;             // not-force-closure samples to report
  std::string robot;            // robot description; empty: no robot filter
  std::vector<std::string> package_paths;
  bool floating_hand = false;   // with a robot: the hand alone (no arm IK)
  TablePlacement placement;     // with a robot: where the object stands (a scenario's placement)
};

// A planned grasp the robot cannot make.
struct RobotInfeasibleGrasp {
  GraspType type = GraspType::pinch;
  std::string reason;
  std::optional<double> J;
};

// The grasps of `plan` that the robot reaches, first `wanted` of them in order, each with its pose.
struct RobotFilter {
  std::vector<PlannedGrasp> feasible;
  std::vector<GraspPose> poses;                  // one per feasible grasp
  std::vector<RobotInfeasibleGrasp> infeasible;  // those tried and left out, in order
};

// Solves every planned grasp in order (object at X_WO, floor at floor_z_W) until `wanted` are feasible.
RobotFilter filter_for_robot(const RobotDescription& robot, const ObjectModel& object,
                             std::span<const PlannedGrasp> grasps, int wanted, const Eigen::Isometry3d& X_WO,
                             const GraspPoseOptions& options);

struct PlanRun {
  PlanOptions options;                    // as used (with a robot: 3 K grasps and the robot's hand)
  ObjectModel object;
  PlanResult result;                      // with a robot: result.grasps are the feasible ones only
  std::optional<RobotDescription> robot;
  std::vector<GraspPose> robot_poses;     // with a robot: one per result.grasps entry
  std::vector<RobotInfeasibleGrasp> infeasible;
  std::vector<RobotTypeReport> robot_types;  // with a robot: per type, what the robot made of it (fall-through)
  // With a robot: no grasp within the fingertips' reach below the top edge was feasible, and some planned past it
  // were (HandGeometry::edge_reach).
  bool planned_past_edge_reach = false;
};

// Objects larger than 5 m or smaller than 5 mm across (their bounding box's longest side) are likely in the wrong
// unit (a mesh in millimetres read as metres); the run goes on, after a warning on standard error naming the file.
void warn_about_object_size(const ObjectModel& object);

// Loads any object file the commands take: an object URDF (robots/urdf_object.hpp), else an object YAML or a mesh
// file (objects/object_model.hpp).
ObjectModel load_object_file(const std::string& path);

// Checks the flags (before reading any file), loads, plans and filters. Throws InputError on bad input.
PlanRun run_plan(const PlanRequest& request);

}  // namespace graspsim::pipeline
