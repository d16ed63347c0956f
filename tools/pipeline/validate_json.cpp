#include "pipeline/validate_json.hpp"

#include <cmath>
#include <sstream>

namespace graspsim::pipeline {
namespace {

using json = nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json optional_number(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); }

json contacts_json(const std::vector<Contact>& contacts) {
  json a = json::array();
  for (const Contact& c : contacts)
    a.push_back({{"part", to_string(c.part)},
                 {"position", {c.position.x(), c.position.y(), c.position.z()}},
                 {"normal", {c.normal.x(), c.normal.y(), c.normal.z()}},
                 {"friction", c.friction}});
  return a;
}

json physics_json(const PhysicsSettings& p) {
  return {{"engine", "bullet 3.24 double precision, btMultiBodyDynamicsWorld"},
          {"time_step_s", p.time_step_s},
          {"solver_iterations", p.solver_iterations},
          {"gravity_mps2", p.gravity_mps2},
          {"friction_anchors", p.friction_anchors},
          {"self_collision", p.self_collision},
          {"base_tracking_gain", p.base_tracking_gain},
          {"lock_spread_joints", p.lock_spread_joints}};
}

// pregrasp_backoff_m: the grasp pose solver's pre-grasp distance (a grasp's own may be shorter).
json trial_settings_json(const TrialSettings& t, double pregrasp_backoff_m) {
  return {{"grip_effort_fraction", t.grip_effort_fraction}, {"touch_effort_fraction", t.touch_effort_fraction},
          {"balanced_grip", t.balanced_grip}, {"squeeze_rad", t.squeeze_rad}, {"lift_m", t.lift_m}, {"hold_s", t.hold_s},
          {"gravity_test", t.gravity_test}, {"gravity_phase_s", t.gravity_phase_s}, {"shake_test", t.shake_test},
          {"shake_translation_m", t.shake_translation_m}, {"shake_translation_hz", t.shake_translation_hz},
          {"shake_rotation_deg", t.shake_rotation_deg}, {"shake_rotation_hz", t.shake_rotation_hz},
          {"shake_cycles", t.shake_cycles}, {"drop_distance_m", t.drop_distance_m},
          {"drop_rotation_deg", t.drop_rotation_deg}, {"min_hand_links", t.min_hand_links},
          {"approach_s", t.approach_s}, {"pregrasp_backoff_m", pregrasp_backoff_m},
          {"home_to_pregrasp_s", t.home_to_pregrasp_s},
          {"physics_failure",
           {{"penetration_m", t.failure_penetration_m}, {"object_speed_mps", t.failure_object_speed_mps},
            {"below_table_m", t.failure_below_table_m}, {"scene_distance_m", t.failure_scene_distance_m}}}};
}

json physics_failure_json(const PhysicsFailure& f) {
  return {{"reason", f.reason}, {"phase", f.phase}, {"time_s", f.time_s}, {"value", number_or_null(f.value)},
          {"limit", f.limit}};
}

// "held", "dropped", or "physics_failure" (the trial says nothing about the grasp).
const char* outcome(const TrialResult& r) {
  return r.physics_failure ? "physics_failure" : r.held_after_shake ? "held" : "dropped";
}

json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// What a rerun of the trial needs (graspsim replay reruns it from the scenario and compares): the grasp's
// parameters, the palm pose and joint values in the object frame, the object's pose, the mode.
json rerun_json(const ValidateRun& run, const TrialJob& t) {
  json parameters = json::object();
  for (const GraspParameter& p : t.candidate.params) parameters[p.name] = p.value;
  json joints = json::object();
  const Eigen::VectorXd& q = t.start.grasp.q;
  for (std::size_t k = 0; k < run.joint_names.size() && k < static_cast<std::size_t>(q.size()); ++k)
    joints[run.joint_names[k]] = q[static_cast<Eigen::Index>(k)];
  json rerun = {{"mode", run.floating_hand ? "floating_hand" : "arm"},
                {"grasp_parameters", parameters},
                {"palm_pose_O", pose_json(t.start.grasp.X_OP)},
                {"joints", joints},
                {"object_pose_W", pose_json(run.X_WO)}};
  if (run.floating_hand) rerun["hand_start_pose_W"] = pose_json(t.start.world.X_WB0);
  return rerun;
}

json confusion_json(const Confusion& c) {
  return {{"predicted_fc_held", c.fc_held}, {"predicted_fc_dropped", c.fc_dropped},
          {"predicted_non_fc_held", c.nfc_held}, {"predicted_non_fc_dropped", c.nfc_dropped}};
}

json optional_rate(const std::optional<double>& rate) { return rate ? json(*rate) : json(nullptr); }

json bins_json(const std::vector<SuccessBin>& bins) {
  json arr = json::array();
  for (const SuccessBin& b : bins)
    arr.push_back({{"min", b.min}, {"max", std::isinf(b.max) ? json(nullptr) : json(b.max)}, {"trials", b.trials},
                   {"held", b.held}, {"success_rate", optional_rate(b.success_rate())}});
  return arr;
}

json infeasible_json(const std::vector<InfeasibleGrasp>& infeasible) {
  json a = json::array();
  for (const InfeasibleGrasp& g : infeasible)
    a.push_back({{"source", std::string(to_string(g.source))}, {"grasp_type", std::string(to_string(g.candidate.type))},
                 {"force_closure", g.quality.force_closure}, {"J", optional_number(g.quality.J)}, {"reason", g.reason},
                 {"contacts", contacts_json(g.candidate.contacts)}});
  return a;
}

}  // namespace

json trial_json(const ValidateRun& run, std::size_t i) {
  const TrialJob& t = run.plan.trials[i];
  const TrialResult& r = run.runs[i].result;
  const bool fc = t.quality.force_closure;
  const bool held = r.held_after_shake;
  json phases = json::array();
  for (const PhaseObservation& p : r.phases)
    phases.push_back({{"name", p.name}, {"ran", p.ran}, {"held", p.held}, {"slip_m", p.slip_m},
                      {"rotation_deg", p.rotation_deg}, {"contact_points", p.contact_points},
                      {"hand_links_touching", p.hand_links_touching}, {"contact_force_n", p.contact_force_n},
                      {"max_penetration_m", p.max_penetration_m}, {"end_time_s", p.end_time_s}});
  json record = {
      {"trial", i},
      {"scenario", run.scenario.name},
      {"object", run.object_name},
      {"grasp_type", std::string(to_string(t.candidate.type))},
      {"source", std::string(to_string(t.source))},
      {"predicted",
       {{"force_closure", fc}, {"J", optional_number(t.quality.J)}, {"J_unbounded", t.quality.J_unbounded},
        {"epsilon", optional_number(t.quality.epsilon)}, {"contacts", contacts_json(t.candidate.contacts)}}},
      {"observed",
       {{"held_after_lift", r.held_after_lift}, {"held_after_gravity", r.held_after_gravity},
        {"held_after_shake", r.held_after_shake}, {"slip_m", number_or_null(r.slip_m)},
        {"rotation_deg", number_or_null(r.rotation_deg)}, {"max_penetration_m", number_or_null(r.max_penetration_m)},
        {"drop_reason", r.drop_reason.empty() ? json(nullptr) : json(r.drop_reason)},
        {"drop_time_s", r.drop_time_s < 0 ? json(nullptr) : json(r.drop_time_s)},
        {"object_lift_m", r.object_lift_m}, {"phases", phases},
        {"physics_trouble", {{"nan_steps", r.health.nan_steps}, {"deep_penetration_steps", r.health.deep_penetration_steps}}}}},
      {"agrees", r.physics_failure ? json(nullptr) : json(fc == held)},  // null: physics says nothing
      {"sim_time_s", r.sim_time_s},
      {"steps", r.steps},
      {"wall_time_s", run.runs[i].wall_s},
      {"seed", t.seed},
      {"outcome", outcome(r)}};
  if (r.physics_failure) record["physics_failure"] = physics_failure_json(*r.physics_failure);
  record["scenario_file"] = run.scenario.file;
  record["rerun"] = rerun_json(run, t);
  return record;
}

TrialRun trial_run_from_json(const json& record) {
  auto number = [](const json& v) { return v.is_null() ? std::nan("") : v.get<double>(); };
  TrialRun run;
  TrialResult& r = run.result;
  const json& o = record.at("observed");
  r.held_after_lift = o.at("held_after_lift").get<bool>();
  r.held_after_gravity = o.at("held_after_gravity").get<bool>();
  r.held_after_shake = o.at("held_after_shake").get<bool>();
  r.slip_m = number(o.at("slip_m"));
  r.rotation_deg = number(o.at("rotation_deg"));
  r.max_penetration_m = number(o.at("max_penetration_m"));
  if (!o.at("drop_reason").is_null()) r.drop_reason = o.at("drop_reason").get<std::string>();
  r.drop_time_s = o.at("drop_time_s").is_null() ? -1.0 : o.at("drop_time_s").get<double>();
  r.object_lift_m = o.at("object_lift_m").get<double>();
  r.sim_time_s = record.at("sim_time_s").get<double>();
  r.steps = record.at("steps").get<long>();
  if (const auto f = record.find("physics_failure"); f != record.end())
    r.physics_failure = PhysicsFailure{f->at("reason").get<std::string>(), f->at("phase").get<std::string>(),
                                       f->at("time_s").get<double>(), number(f->at("value")),
                                       f->at("limit").get<double>()};
  if (const auto w = record.find("wall_time_s"); w != record.end()) run.wall_s = w->get<double>();
  return run;
}

std::string results_jsonl(const ValidateRun& run) {
  std::ostringstream lines;
  for (std::size_t i = 0; i < run.plan.trials.size(); ++i) lines << trial_json(run, i).dump() << "\n";
  return lines.str();
}

json summary_json(const ValidateRun& run, double wall_s) {
  const Scenario& sc = run.scenario;
  const ValidatePlan& plan = run.plan;
  const ValidateStatistics& stats = run.statistics;
  // Trial times summed in trial order.
  double sim_total = 0.0, wall_total = 0.0;
  for (const TrialRun& r : run.runs) {
    sim_total += r.result.sim_time_s;
    wall_total += r.wall_s;
  }
  json by_type = json::object();  // grasp type -> its confusion matrix
  for (const auto& [type, confusion] : stats.by_type) by_type[std::string(to_string(type))] = confusion_json(confusion);
  json failures = json::array();  // the physics failures, in trial order
  for (std::size_t i = 0; i < run.runs.size(); ++i)
    if (const auto& f = run.runs[i].result.physics_failure) {
      json entry = physics_failure_json(*f);
      entry["trial"] = i;
      failures.push_back(entry);
    }
  json j_success = bins_json(stats.by_J);
  j_success.push_back({{"J_unbounded", true}, {"trials", stats.J_unbounded.trials}, {"held", stats.J_unbounded.held},
                       {"success_rate", optional_rate(stats.J_unbounded.success_rate())}});
  return {
      {"scenario", sc.name},
      {"scenario_file", sc.file},
      {"object", run.object_name},
      {"object_file", sc.object_path},
      {"robot", run.robot_name},
      {"mode", run.floating_hand ? "floating_hand" : "arm"},
      {"friction", run.friction},
      {"seed", sc.seed},
      {"trials", stats.trials},
      {"trials_compared", stats.compared()},
      {"physics_failures", stats.physics_failures},
      {"physics_failure_trials", failures},
      {"requested", {{"grasps", sc.grasps * plan.groups},
                     {"accepted", plan.accepted_wanted * plan.groups},
                     {"rejected", plan.rejected_wanted * plan.groups},
                     {"grasps_per_type", sc.grasps_per_type}}},
      {"used", {{"accepted", plan.accepted_used}, {"rejected", plan.rejected_used}}},
      {"planner", {{"accepted", plan.planner_accepted}, {"rejected_total", plan.planner_rejected},
                   {"probes", plan.planner_probes}, {"samples", plan.planner_samples},
                   {"extra_samples_for_rejected", plan.extra_samples}}},
      {"confusion", confusion_json(stats.confusion)},
      {"agreement_rate", optional_rate(stats.agreement_rate())},
      {"confusion_by_type", by_type},
      {"success_rate_by_J", j_success},
      {"success_rate_by_epsilon", bins_json(stats.by_epsilon)},
      {"infeasible", infeasible_json(plan.infeasible)},
      {"timing",
       {{"wall_s", wall_s}, {"trials_wall_s", run.trials_wall_s}, {"trial_wall_sum_s", wall_total},
        {"sim_time_s", sim_total},
        {"real_time_factor_per_trial", wall_total > 0 ? json(sim_total / wall_total) : json(nullptr)},
        {"jobs", run.jobs}}},
      {"physics", physics_json(sc.physics)},
      {"test", trial_settings_json(run.test, run.pre_grasp_distance_m)}};
}

}  // namespace graspsim::pipeline
