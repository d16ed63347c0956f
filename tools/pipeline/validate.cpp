#include "pipeline/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include "objects/error.hpp"
#include "objects/object_model.hpp"
#include "pipeline/default_robot.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/trial_snapshots.hpp"
#include "pipeline/validate_json.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"

namespace graspsim::pipeline {

ValidateRun run_validate(const ValidateRequest& a) {
  ValidateRun run;
  run.started = std::chrono::steady_clock::now();
  Scenario& sc = run.scenario;
  if (is_scenario_file(a.input)) {
    sc = load_scenario(a.input);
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

  const ObjectModel object = load_object_file(sc.object_path);
  warn_about_object_size(object);  // pipeline/plan.hpp
  const RobotDescription desc = load_robot_description(sc.robot_path);
  run.robot_warnings = desc.warnings;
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

  std::optional<std::filesystem::path> cache;
  if (!a.no_cache) cache = a.cache.empty() ? default_collider_cache_dir() : std::filesystem::path(a.cache);
  const TrialWorld world =
      make_trial_world(desc, object, X_WO, placement, sc.physics, run.friction, run.floating_hand, cache);
  run.collider = world.model->object_collider;
  plan_grips(run.plan.trials, desc, world, X_WO, sc.grip);
  std::vector<TrialRecorder> recorders(a.snapshot_dir.empty() ? 0 : run.plan.trials.size());
  const TrialInstrument record = [&recorders](std::size_t i, TrialSettings& s) { attach_recorder(recorders[i], s); };
  const auto sim_start = std::chrono::steady_clock::now();
  run.runs = run_trials(world, run.plan.trials, run.test, run.jobs, recorders.empty() ? TrialInstrument{} : record);
  run.trials_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sim_start).count();
  run.grip = sc.grip;
  for (std::size_t i = 0; i < run.runs.size(); ++i)
    run.execution.push_back(execution_report(run.plan.trials[i], run.runs[i].result, desc, *world.model));
  if (!recorders.empty()) run.snapshots = draw_trial_snapshots(a.snapshot_dir, run.plan.trials, run.runs, recorders, desc, object, placement);
  const std::vector<TrialRecord> records = trial_records(run.plan, run.runs, run.execution);
  run.statistics = validate_statistics(records);
  return run;
}

namespace {

// The smallest predicted scale over the loads whose names start with `prefix`; +inf when there are none.
double phase_scale(const GripPrediction& grip, const std::string& prefix) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < grip.loads.size(); ++k)
    if (grip.loads[k].name.rfind(prefix, 0) == 0) s = std::min(s, grip.resisted_scale[k]);
  return s;
}

}  // namespace

const char* trial_outcome(const TrialJob& job, const TrialRun& run) {
  if (!run.ran && job.grip.beyond_hand_strength) return "beyond_hand_strength";
  if (run.result.physics_failure) return "physics_failure";
  return run.result.held_after_shake ? "held" : "dropped";
}

std::vector<TrialRecord> trial_records(const ValidatePlan& plan, const std::vector<TrialRun>& runs,
                                       const std::vector<ExecutionReport>& execution) {
  std::vector<TrialRecord> records;
  records.reserve(plan.trials.size());
  for (std::size_t i = 0; i < plan.trials.size(); ++i) {
    const TrialJob& t = plan.trials[i];
    const TrialResult& r = runs[i].result;
    TrialRecord rec;
    rec.type = t.candidate.type;
    rec.force_closure = t.quality.force_closure;
    rec.J = t.quality.J;
    rec.J_unbounded = t.quality.J_unbounded;
    rec.epsilon = t.quality.epsilon;
    rec.held = r.held_after_shake;
    rec.physics_failure = r.physics_failure.has_value();
    rec.beyond_hand_strength = std::string(trial_outcome(t, runs[i])) == "beyond_hand_strength";
    rec.predicted_scale = t.grip.min_resisted_scale;
    if (i < execution.size() && execution[i].measured) rec.execution_scale = execution[i].min_resisted_scale;
    // A test phase is compared when the grasp held until it began and it ran.
    bool held_before = r.held_after_lift;
    const std::pair<const char*, bool> after[] = {
        {"gravity", r.held_after_gravity}, {"torque", r.held_after_torque}, {"weak_direction", r.held_after_weak_probe}};
    for (const auto& [name, held] : after) {
      const auto p = std::find_if(r.phases.begin(), r.phases.end(), [&](const PhaseObservation& o) { return o.name == name; });
      const double s = phase_scale(t.grip, name);
      if (held_before && p != r.phases.end() && p->ran && std::isfinite(s)) rec.phases.push_back({name, s, held});
      held_before = held;
    }
    records.push_back(rec);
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

namespace {

std::string fraction(const Agreement& a) {
  std::ostringstream o;
  o << a.agreed << "/" << a.compared;
  if (a.compared) o << " (" << std::lround(100.0 * a.agreed / a.compared) << "%)";
  return o.str();
}

std::string agreement_line(const AgreementSet& a) {
  return "force closure " + fraction(a.force_closure) + ", force-limited " + fraction(a.force_limited) +
         " [outside the marginal band " + fraction(a.force_limited_outside_marginal) + ", within " +
         fraction(a.force_limited_marginal) + "], on the contacts made " + fraction(a.execution);
}

}  // namespace

std::string validate_summary_text(const ValidateRun& run) {
  const ValidateStatistics& s = run.statistics;
  std::ostringstream o;
  o << run.scenario.name << " (" << run.object_name << ", " << run.robot_name << ", "
    << (run.floating_hand ? "floating hand" : "arm") << "): " << s.trials << " trials, " << s.compared()
    << " compared, " << s.beyond_hand_strength << " beyond the hand's strength, " << s.physics_failures
    << " physics failures\n";
  o << "  agreement: " << agreement_line(s.agreement) << "\n";
  for (const auto& [type, a] : s.agreement_by_type) o << "  " << to_string(type) << ": " << agreement_line(a) << "\n";
  return o.str();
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
