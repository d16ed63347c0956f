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

#include "pipeline/progress.hpp"
#include "pipeline/scenario.hpp"
#include "pipeline/statistics.hpp"
#include "pipeline/trial_runner.hpp"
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
  bool floating_hand = false;  // asked for, or the robot has no arm
  double friction = kDefaultFriction;  // the planner's mu and the object's in physics
  int jobs = 1;
  TrialSettings test;          // the scenario's
  double pre_grasp_distance_m = 0.0;  // the grasp pose solver's pre-grasp back-off (a grasp's own may be shorter)
  ValidatePlan plan;
  std::vector<TrialRun> runs;  // one per plan.trials entry, same order
  ValidateStatistics statistics;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // the object standing on the table, in W
  std::vector<std::string> joint_names;  // the robot's moving joints by q index (records' joint values)
  std::optional<TrialWorld> world;       // built by prepare_validate when asked; shared read-only by the trials
  std::function<TrialWorld()> build_world;  // builds it later (throws InputError as make_trial_world)
  double trials_wall_s = 0.0;  // wall-clock time of running the trials
  std::chrono::steady_clock::time_point started;  // when the run began (summary's timing.wall_s)
};

// Loads, plans, solves and runs. Throws InputError on bad input (before any trial runs). progress (optional)
// hears of each trial as it ends.
ValidateRun run_validate(const ValidateRequest& request, Progress* progress = nullptr);

// Everything run_validate does before the trials: the scenario, object, robot, plan and grasp poses, and with
// build_world the shared world (the expensive part for meshes: leave it out when only the plan is needed).
// `runs` is left empty. Throws InputError on bad input.
ValidateRun prepare_validate(const ValidateRequest& request, bool build_world);

// The statistics' input: one record per trial of the run.
std::vector<TrialRecord> trial_records(const ValidatePlan& plan, const std::vector<TrialRun>& runs);

// A one-line account of the run's physics failures ("2 of 6 trials ended in a physics failure (penetration 1,
// object_speed 1): ..."), empty when there were none.
std::string physics_failure_summary(const ValidateRun& run);

// Writes DIR/results.jsonl and DIR/summary.json (creating DIR), each atomically.
void write_validate_outputs(const ValidateRun& run, const std::string& dir);

}  // namespace graspsim::pipeline
