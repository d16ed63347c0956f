#include "pipeline/validate.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "objects/error.hpp"
#include "objects/object_model.hpp"
#include "pipeline/default_robot.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/validate_json.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"

namespace graspsim::pipeline {

namespace {

// A file a scenario names, checked before any work so that the message names the scenario and its key.
void check_named_file(const std::string& scenario, const std::string& key, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(scenario, "'" + key + "' names '" + path + "', which is a folder, not a file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(scenario, "'" + key + "' names '" + path + "', which is not a file");
}

}  // namespace

ValidateRun run_validate(const ValidateRequest& a) {
  ValidateRun run;
  run.started = std::chrono::steady_clock::now();
  Scenario& sc = run.scenario;
  if (is_scenario_file(a.input)) {
    sc = load_scenario(a.input);
    check_named_file(a.input, "object", sc.object_path);
    if (!sc.robot_path.empty()) check_named_file(a.input, "robot", sc.robot_path);
  } else {
    if (!std::filesystem::exists(a.input)) throw InputError(a.input, "no such file");
    sc.object_path = a.input;
    sc.name = std::filesystem::path(a.input).stem().string();
  }
  if (!a.robot.empty()) sc.robot_path = a.robot;
  if (sc.robot_path.empty()) sc.robot_path = default_robot_path();
  if (a.grasps) sc.grasps = *a.grasps;
  if (a.seed) sc.seed = *a.seed;
  if (a.floating_hand) sc.floating_hand = true;
  if (a.rejected_fraction) sc.rejected_fraction = *a.rejected_fraction;
  if (sc.grasps < 1) throw InputError("", "--grasps must be at least 1");
  if (!(sc.rejected_fraction >= 0.0 && sc.rejected_fraction <= 1.0))
    throw InputError("", "--rejected-fraction must be in [0, 1]");
  run.jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());

  const ObjectModel object = load_object(sc.object_path);
  warn_about_object_size(object);  // pipeline/plan.hpp
  const RobotDescription desc = load_robot_description(sc.robot_path);
  run.object_name = object.name;
  run.robot_name = desc.name;
  run.floating_hand = sc.floating_hand || desc.arm_joints.empty();
  run.friction = sc.friction.value_or(surface_friction(object));

  // Where the object stands.
  TablePlacement placement;
  placement.object_xy_W = sc.object_xy_W;
  placement.table_center_xy_W = sc.object_xy_W;
  if (sc.table_top_z) placement.table_top_z = *sc.table_top_z;
  const Eigen::Isometry3d X_WO = place_object_on_table(object, placement);

  const GraspPoseOptions gopt = validate_grasp_pose_options(placement.table_top_z, run.floating_hand, sc.seed);
  run.test = sc.trial;
  run.pre_grasp_distance_m = gopt.pre_grasp_distance_m;
  const ValidatePolicy policy{sc.grasps, sc.rejected_fraction, sc.types, sc.grasps_per_type, sc.seed, run.friction};
  run.plan = plan_validate_trials(object, desc, policy, X_WO, gopt, run.floating_hand);

  const TrialWorld world =
      make_trial_world(desc, object, X_WO, placement, sc.physics, run.friction, run.floating_hand);
  const auto sim_start = std::chrono::steady_clock::now();
  run.runs = run_trials(world, run.plan.trials, run.test, run.jobs);
  run.trials_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sim_start).count();
  const std::vector<TrialRecord> records = trial_records(run.plan, run.runs);
  run.statistics = validate_statistics(records);
  return run;
}

std::vector<TrialRecord> trial_records(const ValidatePlan& plan, const std::vector<TrialRun>& runs) {
  std::vector<TrialRecord> records;
  records.reserve(plan.trials.size());
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    const TrialJob& t = plan.trials[i];
    records.push_back({t.candidate.type, t.quality.force_closure, t.quality.J, t.quality.J_unbounded,
                       t.quality.epsilon, runs[i].result.held_after_shake,
                       runs[i].result.physics_failure.has_value()});
  }
  return records;
}

std::string physics_failure_summary(const ValidateRun& run) {
  std::map<std::string, int> by_reason;  // sorted, so the line is the same on every run
  int n = 0;
  for (const TrialRun& r : run.runs)
    if (r.result.physics_failure) ++n, ++by_reason[r.result.physics_failure->reason];
  if (n == 0) return "";
  std::string reasons;
  for (const auto& [reason, count] : by_reason)
    reasons += (reasons.empty() ? "" : ", ") + reason + " " + std::to_string(count);
  return std::to_string(n) + " of " + std::to_string(run.runs.size()) + " trials ended in a physics failure (" +
         reasons + "); they are left out of the statistics (physics_failure in results.jsonl)";
}

void write_validate_outputs(const ValidateRun& run, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the output folder: " + ec.message());
  write_text_atomically((std::filesystem::path(dir) / "results.jsonl").string(), results_jsonl(run));
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run.started).count();
  write_json(summary_json(run, wall_s), (std::filesystem::path(dir) / "summary.json").string());
}

}  // namespace graspsim::pipeline
