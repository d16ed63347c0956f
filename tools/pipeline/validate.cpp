#include "pipeline/validate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <map>
#include <set>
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
#include "planner/taxonomy.hpp"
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

ValidateRun run_validate(const ValidateRequest& a, Progress* progress) {
  ValidateRun run = prepare_validate(a, true);
  if (!run.contact_sets.empty() && !run.scenario.simulate_contact_sets)
    throw InputError(run.scenario.file, "gives fixed contact sets, which have no trial to simulate (without "
                                        "simulate_contact_sets: true): `graspsim run` judges them and their expectations");
  TrialFinished on_finished;
  if (progress) {
    progress->start(run.plan.trials.size());
    on_finished = [&run, progress](std::size_t i, const TrialRun& r) {
      const double s = run.plan.trials[i].grip.min_resisted_scale;
      progress->trial_done(r.result.physics_failure || !r.ran ? std::nullopt
                                                               : std::optional<bool>((s >= 1.0) == r.result.held_after_shake));
    };
  }
  std::vector<TrialRecorder> recorders(run.snapshot_dir.empty() ? 0 : run.plan.trials.size());
  const TrialInstrument record = [&recorders](std::size_t i, TrialSettings& s) { attach_recorder(recorders[i], s); };
  const auto sim_start = std::chrono::steady_clock::now();
  run.runs = run_trials(*run.world, run.plan.trials, run.test, run.jobs, recorders.empty() ? TrialInstrument{} : record,
                        on_finished);
  if (progress) progress->finish();
  run.trials_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sim_start).count();
  for (std::size_t i = 0; i < run.runs.size(); ++i)
    run.execution.push_back(execution_report(run.plan.trials[i], run.runs[i].result, *run.robot, *run.world->model));
  if (!recorders.empty())
    run.snapshots = draw_trial_snapshots(run.snapshot_dir, run.plan.trials, run.runs, recorders,
                                         trial_drawing_context(*run.robot, *run.object, run.placement, run.X_WO),
                                         run.media, run.jobs);
  const std::vector<TrialRecord> records = trial_records(run.plan, run.runs, run.execution);
  run.statistics = validate_statistics(records);
  return run;
}

void build_validate_world(ValidateRun& run) {
  run.world = run.build_world();
  run.collider = run.world->model->object_collider;
  plan_grips(run.plan.trials, *run.robot, *run.world, run.X_WO, run.grip);
}

ValidateRun prepare_validate(const ValidateRequest& a, bool build_world) {
  ValidateRun run;
  run.started = std::chrono::steady_clock::now();
  Scenario& sc = run.scenario;
  if (a.require_scenario || is_scenario_file(a.input)) {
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
  if (a.trials) sc.planner_trials = *a.trials;
  if (a.friction) sc.friction = *a.friction;
  if (a.min_J) sc.min_J = *a.min_J;
  if (!a.types.empty()) sc.types = parse_grasp_types(a.types);
  if (!a.taxonomy.empty()) sc.taxonomy_path = a.taxonomy;
  if (sc.planner_trials < 1) throw InputError("", "--trials must be at least 1");
  if (sc.friction && !(*sc.friction >= 0.0)) throw InputError("", "--friction must be at least 0");
  if (!(sc.min_J >= 0.0)) throw InputError("", "--min-j must be at least 0");
  if (sc.grasps < 1) throw InputError("", "--grasps must be at least 1");
  if (!(sc.rejected_fraction >= 0.0 && sc.rejected_fraction <= 1.0))
    throw InputError("", "--rejected-fraction must be in [0, 1]");
  run.jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());

  const ObjectModel object = load_object_file(sc.object_path);
  warn_about_object_size(object);  // pipeline/plan.hpp
  const RobotDescription desc = load_robot_description(sc.robot_path);
  require_hand(desc);
  run.robot_warnings = desc.warnings;
  run.object_name = object.name;
  run.robot_name = desc.name;
  run.floating_hand = sc.floating_hand || desc.arm_joints.empty();
  run.friction = sc.friction.value_or(surface_friction(object));

  std::shared_ptr<const Taxonomy> taxonomy;
  if (!sc.taxonomy_path.empty()) taxonomy = std::make_shared<const Taxonomy>(load_taxonomy(sc.taxonomy_path));

  // Where the object stands: the scene frame S moved into the robot's frame W (the base at robot_base_S).
  TablePlacement placement;
  const Eigen::Vector3d& base_S = sc.robot_base_S;
  placement.object_xy_W = sc.object_xy_W - base_S.head<2>();
  placement.table_center_xy_W = sc.table_center_xy.value_or(sc.object_xy_W) - base_S.head<2>();
  placement.table_top_z = sc.table_top_z.value_or(placement.table_top_z) - base_S.z();
  if (sc.table_size) placement.table_half_extents.head<2>() = *sc.table_size / 2.0;
  const Eigen::Matrix3d R_WO = Eigen::AngleAxisd(sc.object_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Isometry3d X_WO = place_object_on_table(object, placement, R_WO);

  const GraspPoseOptions gopt = validate_grasp_pose_options(placement.table_top_z, run.floating_hand, sc.seed);
  run.test = sc.trial;
  run.pre_grasp_distance_m = gopt.pre_grasp_distance_m;
  const ValidatePolicy policy{sc.grasps,  sc.rejected_fraction, sc.types, sc.grasps_per_type, sc.seed,
                              run.friction, sc.planner_trials,    sc.min_J, taxonomy};
  // A fixed-contact scenario judges its given contacts instead of planning (and so runs no trial).
  if (sc.contact_sets.empty()) {
    run.plan = plan_validate_trials(object, desc, policy, X_WO, gopt, run.floating_hand);
  } else {
    run.contact_sets = evaluate_contact_sets(object, sc.contact_sets, run.friction);
    if (sc.simulate_contact_sets)
      run.plan = plan_contact_set_trials(object, desc, sc.contact_sets, run.contact_sets, run.friction, X_WO, gopt,
                                         run.floating_hand, sc.seed);
  }
  run.X_WO = X_WO;
  run.joint_names.assign(static_cast<std::size_t>(desc.model.nq), "");
  for (const Joint& joint : desc.model.joints)
    if (joint.q_index >= 0) run.joint_names[static_cast<std::size_t>(joint.q_index)] = joint.name;
  run.robot = std::make_shared<const RobotDescription>(desc);
  run.object = std::make_shared<const ObjectModel>(object);
  run.placement = placement;
  run.snapshot_dir = a.snapshot_dir;
  run.media.key_frames = a.key_frames;
  run.media.animation = a.animate;
  run.grip = sc.grip;
  std::optional<std::filesystem::path> cache;
  if (!a.no_cache) cache = a.cache.empty() ? default_collider_cache_dir() : std::filesystem::path(a.cache);
  run.build_world = [desc, object, X_WO, placement, physics = sc.physics, friction = run.friction,
                     floating = run.floating_hand, cache] {
    return make_trial_world(desc, object, X_WO, placement, physics, friction, floating, cache);
  };
  if (build_world && (sc.contact_sets.empty() || sc.simulate_contact_sets)) build_validate_world(run);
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
    else if (runs[i].execution_scale) rec.execution_scale = runs[i].execution_scale;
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
  const ExecutionFigures x = execution_figures(run.execution, run.plan.trials);
  if (x.trials > 0) {
    o << "  execution: contacts within " << std::lround(kReachedDistance_m * 1000) << " mm of plan in "
      << x.contacts_within_tolerance << "/" << x.trials << "; links that plan no contact carry "
      << std::lround(kUnplannedForceShareLimit * 100) << "% or more of the normal force in " << x.unplanned_over_limit
      << " (" << x.unplanned_over_limit_inside_at_plan << " of them already inside the object at the planned pose, of "
      << x.unplanned_inside_at_plan << " such poses); every finger within " << std::lround(kGripForceTolerance * 100)
      << "% of its target in " << x.grips_within_tolerance << "/" << x.grips_with_targets << "\n";
  }
  // Every type that was planned for physics: its agreement, or that none of its trials reached physics.
  std::set<GraspType> types;
  for (const auto& [type, a] : s.agreement_by_type) types.insert(type);
  for (const auto& [type, n] : s.beyond_hand_strength_by_type) types.insert(type);
  for (const GraspType type : types) {
    const auto a = s.agreement_by_type.find(type);
    const auto beyond = s.beyond_hand_strength_by_type.find(type);
    o << "  " << to_string(type) << ": "
      << (a != s.agreement_by_type.end() ? agreement_line(a->second) : "no trial reached physics");
    if (beyond != s.beyond_hand_strength_by_type.end()) o << "; " << beyond->second << " beyond the hand's strength";
    o << "\n";
  }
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
