#pragma once
// Scenario files (YAML): what `graspsim validate` runs, and so the first value of the pipeline. It names planner
// concepts (grasp types, how many grasps of each) next to the robot and the physics, which is why it lives here
// and not in sim/. Paths are relative to the scenario file. Units: m, s, rad unless a key says deg or hz.
// Loading is deterministic and reads nothing but the file.
//
//   name: box_pinch               # optional, default: the file stem
//   object: ../../objects/examples/box.yaml   # object file or mesh file (required)
//   robot: ../../robots/graspsim_arm_hand/graspsim_arm_hand.yaml   # optional: default our robot
//   mode: arm                     # arm | floating_hand
//   grasps: 6                     # K trials
//   seed: 1
//   rejected_fraction: 0.33       # share of the K trials taken from the planner's rejected (non-FC) samples
//   friction: 0.5                 # the planner's mu, also the object's friction in physics (default: object's)
//   types: [pinch, spherical]     # optional grasp types (default: the taxonomy's); names as in objects/grasp.hpp
//   grasps_per_type: false        # true: K trials for each of those types (the paper compares types)
//   placement: {object_xy: [0.45, 0.0], table_top_z: 0.70}
//   physics: {time_step: 0.002, solver_iterations: 20, gravity: 9.81, friction_anchors: true,
//             lock_spread_joints: true, base_tracking_gain: 0.5,
//             collider: {max_hull_vertices: 64, max_hulls: 8, decomposition_triangles: 400, concavity: 100}}
//   test:                         # trial parameters (sim/trial.hpp TrialSettings), all optional
//     touch_effort_fraction: 0.2  # closing until contact
//     grip_effort_fraction: 0.5   # gripping (the most loaded joint); balanced_grip: true; squeeze: 0.1 (rad)
//     lift: 0.15                  # m
//     hold: 2.0                   # s
//     gravity_phase: 1.0          # s per direction; gravity_test: true
//     grip: {force_control: true, safety_factor: 2.0, friction_factor: 0.8, max_normal_force: 60}  # N
//     torque_test: true           # torque probes; torque_lever: 0.25 (of the contacts' mean distance from the COM)
//     probe_phase: 0.6            # s per probe (torque and weak-direction probes)
//     shake: {peak_accel: 5.0, translation_hz: 2.0, peak_angular_accel: 10.0, rotation_hz: 1.0, cycles: 1}
//     breakaway_test: false       # ramped breakaway probes along the six palm axes after the shake
//     drop: {distance: 0.01, rotation_deg: 10, min_hand_links: 2}   # per phase, from the phase's start
//     physics_failure: {penetration: 0.01, object_speed: 4.0, below_table: 0.05, scene_distance: 1.0}  # m, m/s
// Unknown keys are errors (a typo must not silently change an experiment).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "pipeline/grip_plan.hpp"
#include "sim/physics_settings.hpp"
#include "sim/trial.hpp"

namespace graspsim::pipeline {

struct Scenario {
  std::string name;
  std::string file;         // the scenario file ("" when made from an object on the command line)
  std::string object_path;  // resolved
  std::string robot_path;   // resolved; empty: the default robot
  bool floating_hand = false;
  int grasps = 6;
  unsigned long long seed = 1;
  double rejected_fraction = 1.0 / 3.0;
  std::optional<double> friction;
  std::vector<GraspType> types;  // in the file's order; empty: the taxonomy's for the object's primitive
  bool grasps_per_type = false;  // K trials for each type (planned one type at a time) instead of K in all
  Eigen::Vector2d object_xy_W = Eigen::Vector2d(0.50, 0.0);  // = TablePlacement{} (robots/grasp_pose.hpp)
  std::optional<double> table_top_z;  // default: the grasp pose solver's placement
  PhysicsSettings physics;
  TrialSettings trial;
  GripPolicy grip;  // test.grip and test.torque_lever
};

// Whether a YAML file is a scenario (a top-level map with an `object` key) rather than an object file.
bool is_scenario_file(const std::string& path);

// Loads a scenario. Throws InputError(file, what, line) on a bad key or value; an unknown, empty or repeated
// grasp type in `types` is reported as by parse_grasp_types (the file, no line).
Scenario load_scenario(const std::string& path);

}  // namespace graspsim::pipeline
