#pragma once
// `graspsim validate` as a function: a scenario (or an object file) in, planned grasps executed in physics and
// compared with the prediction out, as typed values; write_validate_outputs turns them into DIR/results.jsonl and
// DIR/summary.json (validate_json.hpp). The path, file by file, is in tools/pipeline/README.md.
//
// Order of work (and so of the errors reported, all InputError, status 2): the scenario and the overrides, the
// object, the robot, the plan and grasp poses, the shared world model; only then the trials.
// Deterministic: everything but wall-clock times depends only on the scenario, the overrides and the files it
// names; `jobs` changes nothing but the times.
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/contact_sets.hpp"
#include "pipeline/execution.hpp"
#include "pipeline/progress.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/statistics.hpp"
#include "pipeline/trial_runner.hpp"
#include "pipeline/trial_snapshots.hpp"
#include "pipeline/validate_plan.hpp"

namespace graspsim::pipeline {

struct ValidateRequest {
  std::string input;  // a scenario file (YAML with an `object` key) or an object / mesh file
  std::string robot;  // overrides the scenario's robot; neither: default_robot_path()
  std::optional<int> grasps;
  std::optional<unsigned long long> seed;
  int jobs = 0;       // parallel worlds; <= 0: every core
  bool floating_hand = false;
  std::optional<double> rejected_fraction;
  // Non-empty: every trial is recorded and drawn into <snapshot_dir>/trials/<trial>/ after the trials
  // (pipeline/trial_snapshots.hpp): its key frames (key_frames) and its animation (animate); the results do not
  // change.
  std::string snapshot_dir;
  bool key_frames = true;
  bool animate = false;
  // Where object colliders are cached across runs (sim/collider.hpp); empty: default_collider_cache_dir().
  std::string cache;
  bool no_cache = false;  // build the collider, neither reading nor writing a cache
  // The planner's settings (plan's flags); override the scenario's.
  std::optional<int> trials;
  std::optional<double> friction, min_J;
  std::string types;     // comma-separated, as plan --types; empty: the scenario's
  std::string taxonomy;  // a taxonomy file; empty: the scenario's
  bool require_scenario = false;  // input must be a scenario file (a batch's folders hold nothing else)
};

struct ValidateRun {
  Scenario scenario;  // as run: the overrides applied, the robot path resolved
  std::string object_name, robot_name;
  std::vector<std::string> robot_warnings;  // RobotDescription::warnings, printed by the command
  bool floating_hand = false;  // asked for, or the robot has no arm
  double friction = kDefaultFriction;  // the planner's mu and the object's in physics
  int jobs = 1;
  TrialSettings test;          // the scenario's
  double pre_grasp_distance_m = 0.0;  // the grasp pose solver's pre-grasp back-off (a grasp's own may be shorter)
  ValidatePlan plan;
  std::vector<ContactSetQuality> contact_sets;  // a fixed-contact scenario's sets (its plan has no trials)
  ObjectCollider collider;      // how the object's collider was made (no pieces), for the summary
  std::vector<TrialRun> runs;  // one per plan.trials entry, same order
  std::vector<ExecutionReport> execution;  // one per plan.trials entry, same order
  GripPolicy grip;             // the scenario's
  ValidateStatistics statistics;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // the object standing on the table, in W
  std::vector<std::string> joint_names;  // the robot's moving joints by q index (records' joint values)
  std::optional<TrialWorld> world;       // built by prepare_validate when asked; shared read-only by the trials
  std::function<TrialWorld()> build_world;  // builds it later (throws InputError as make_trial_world)
  // What the grips, execution reports and snapshots need once the world exists (build_validate_world).
  std::shared_ptr<const RobotDescription> robot;
  std::shared_ptr<const ObjectModel> object;
  TablePlacement placement;
  std::string snapshot_dir;
  TrialMediaSettings media;    // what is drawn into snapshot_dir
  double trials_wall_s = 0.0;  // wall-clock time of running the trials
  std::chrono::steady_clock::time_point started;  // when the run began (summary's timing.wall_s)
  std::vector<std::vector<std::string>> snapshots;  // with snapshot_dir: per trial, its files relative to that folder
};

// Loads, plans, solves and runs. Throws InputError on bad input (before any trial runs), and for a fixed-contact
// scenario (nothing to simulate: run_batch judges those). progress (optional)
// hears of each trial as it ends.
ValidateRun run_validate(const ValidateRequest& request, Progress* progress = nullptr);

// Everything run_validate does before the trials: the scenario, object, robot, plan and grasp poses, and with
// build_world the shared world (the expensive part for meshes: leave it out when only the plan is needed).
// `runs` is left empty. Throws InputError on bad input.
ValidateRun prepare_validate(const ValidateRequest& request, bool build_world);

// Builds the run's world (build_world) and with it each trial's grip and probes (plan_grips): the trials' records
// carry the prediction only once this has run.
void build_validate_world(ValidateRun& run);

// The statistics' input: one record per trial of the run.
// A run's execution scale comes from its report, else from TrialRun::execution_scale (a record read back).
std::vector<TrialRecord> trial_records(const ValidatePlan& plan, const std::vector<TrialRun>& runs,
                                       const std::vector<ExecutionReport>& execution = {});

// The outcome of a trial: "held", "dropped", "physics_failure" (the trial says nothing about the grasp) or
// "beyond_hand_strength" (the grip it needs exceeds the hand's limits at the planned grasp: not simulated). A
// grip that falls short of its targets in physics is held or dropped as observed, flagged in the record
// (observed.grip_short_of_target) and compared: the execution comparison explains it.
const char* trial_outcome(const TrialJob& job, const TrialRun& run);

// A one-line account of the run's physics failures ("2 of 6 trials ended in a physics failure (penetration 1,
// object_speed 1): ..."), empty when there were none.
std::string physics_failure_summary(const ValidateRun& run);

// The run in a few lines for standard output: trials compared, and the agreement of prediction with outcome three
// ways (plain force closure; force-limited on the planned contacts, the marginal band apart; on the contacts
// made), overall and per grasp type.
std::string validate_summary_text(const ValidateRun& run);

// Writes DIR/results.jsonl and DIR/summary.json (creating DIR), each atomically.
void write_validate_outputs(const ValidateRun& run, const std::string& dir);

}  // namespace graspsim::pipeline
