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
//   placement: {object_xy: [0.45, 0.0], table_top_z: 0.70}   # the short form of scene:
//   scene: {table: {height: 0.70, size: [0.6, 0.8], center: [0.5, 0.0]}, object: {xy: [0.5, 0.0], yaw_deg: 0},
//           robot_base: {position: [0, 0, 0]}}
//   trials: 60                    # planner samples per grasp type (plan --trials)
//   min_j: 0.1                    # planner J threshold (plan --min-j)
//   taxonomy: my_taxonomy.yaml    # default: the built-in one (plan --taxonomy)
//   expect: {found: [pinch], min_j: 0.5, held: {pinch: true}, agreement: 0.6}   # regression checks
//   contact_sets:                 # fixed contacts instead of planned grasps (paper Table 1): each set's force
//     - name: balanced            # closure and J by the planner's functions, no planning
//       contacts: [{position: [0.035, 0, 0], normal: [-1, 0, 0]}, ...]   # object frame, normals into the object
//   simulate_contact_sets: true   # also run each set of three contacts (thumb, F1, F2) as a pinch trial in
//                                 # physics (default false: no trials); its records carry `contact_set`
//   expect: {force_closure: {balanced: true}, j_order: [marginal, balanced]}   # checks of the contact sets:
//                                 # j_order: force closure each, J strictly increasing along the list
//   physics: {time_step: 0.002, solver_iterations: 20, gravity: 9.81, friction_anchors: true,
//             lock_spread_joints: true, warm_started_gjk: true, flat_contact_patches: true, base_tracking_gain: 0.5,
//             collider: {max_hull_vertices: 64, max_hulls: 8, decomposition_triangles: 400, concavity: 100}}
//   test:                         # trial parameters (sim/trial.hpp TrialSettings), all optional
//     touch_effort_fraction: 0.2  # closing until contact; touch_hold_fraction: 0.1 (pressing once touched)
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

// What a regression run must show (`expect:`); each is checked once every trial of the scenario has a record.
struct Expectations {
  std::vector<GraspType> found;  // each type has at least one trial predicted force closure
  std::optional<double> min_J;   // the best predicted J of the trials (unbounded passes) is at least this
  std::vector<std::pair<GraspType, bool>> held;  // true: every compared force-closure trial of the type held;
                                                 // false: none did (either needs one such trial)
  std::optional<double> agreement;  // the agreement rate is at least this
  // Of the contact sets (by name): force closure or not; J increasing along j_order (each force closure).
  std::vector<std::pair<std::string, bool>> force_closure;
  std::vector<std::string> J_order;
  bool empty() const {
    return found.empty() && !min_J && held.empty() && !agreement && force_closure.empty() && J_order.empty();
  }
};

// A fixed set of contacts to judge (a scenario's `contact_sets`), in the object frame.
struct ContactSet {
  std::string name;
  std::vector<Contact> contacts;  // friction: the scenario's, else the object's
};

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
  // The planner's settings, named as plan's flags: `trials` samples per type, `min_j`, `taxonomy` (a file).
  int planner_trials = 60;
  double min_J = 0.1;
  std::string taxonomy_path;  // resolved; empty: the built-in taxonomy
  // The scene, in the scene frame S (z up, the floor at z = 0); the robot's base stands at robot_base_S
  // (translation only: the world frame W of the simulation is the robot's root link frame).
  Eigen::Vector2d object_xy_W = Eigen::Vector2d(0.50, 0.0);  // = TablePlacement{} (objects/scene.hpp); in S
  double object_yaw_rad = 0.0;        // the object turned about the vertical
  std::optional<double> table_top_z;  // in S; default: TablePlacement's
  std::optional<Eigen::Vector2d> table_size;       // x, y of the table top [m]; default TablePlacement's
  std::optional<Eigen::Vector2d> table_center_xy;  // default: under the object
  Eigen::Vector3d robot_base_S = Eigen::Vector3d::Zero();
  PhysicsSettings physics;
  TrialSettings trial;
  GripPolicy grip;  // test.grip and test.torque_lever
  Expectations expect;
  std::vector<ContactSet> contact_sets;  // non-empty: a fixed-contact scenario (no planning)
  bool simulate_contact_sets = false;    // the contact sets as pinch trials (else no trials)
};

// Whether a YAML file is a scenario (a top-level map with an `object` key) rather than an object file.
bool is_scenario_file(const std::string& path);

// Loads a scenario. Throws InputError(file, what, line) on a bad key or value; an unknown, empty or repeated
// grasp type in `types` is reported as by parse_grasp_types (the file, no line).
Scenario load_scenario(const std::string& path);

}  // namespace graspsim::pipeline
