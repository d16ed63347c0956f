#include "pipeline/validate_json.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspsim::pipeline {
namespace {

using json = nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number_or_null(x));
  return a;
}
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
          {"lock_spread_joints", p.lock_spread_joints},
          {"warm_started_gjk", p.warm_started_gjk},
          {"flat_contact_patches", p.flat_contact_patches}};
}

// pregrasp_backoff_m: the grasp pose solver's pre-grasp distance (a grasp's own may be shorter).
json trial_settings_json(const TrialSettings& t, double pregrasp_backoff_m) {
  return {{"grip_effort_fraction", t.grip_effort_fraction}, {"touch_effort_fraction", t.touch_effort_fraction},
          {"touch_hold_fraction", t.touch_hold_fraction}, {"touch_approach", t.touch_approach},
          {"balanced_grip", t.balanced_grip}, {"squeeze_rad", t.squeeze_rad}, {"lift_m", t.lift_m}, {"hold_s", t.hold_s},
          {"gravity_test", t.gravity_test}, {"gravity_phase_s", t.gravity_phase_s}, {"shake_test", t.shake_test},
          {"shake_translation_hz", t.shake_translation_hz}, {"shake_rotation_hz", t.shake_rotation_hz},
          {"shake_cycles", t.shake_cycles}, {"drop_distance_m", t.drop_distance_m},
          {"drop_rotation_deg", t.drop_rotation_deg}, {"min_hand_links", t.min_hand_links},
          {"approach_s", t.approach_s}, {"pregrasp_backoff_m", pregrasp_backoff_m},
          {"torque_test", t.torque_test}, {"probe_phase_s", t.probe_phase_s}, {"probe_ramp_s", t.probe_ramp_s},
          {"grip_ramp_s", t.grip_ramp_s}, {"shake_peak_accel_mps2", t.shake_peak_accel_mps2},
          {"shake_peak_angular_accel_radps2", t.shake_peak_angular_accel_radps2},
          {"breakaway_test", t.breakaway_test},
          {"home_to_pregrasp_s", t.home_to_pregrasp_s},
          {"physics_failure",
           {{"penetration_m", t.failure_penetration_m}, {"object_speed_mps", t.failure_object_speed_mps},
            {"below_table_m", t.failure_below_table_m}, {"scene_distance_m", t.failure_scene_distance_m}}}};
}

json collider_json(const ObjectCollider& c, const ColliderSettings& s) {
  return {{"kind", to_string(c.kind)}, {"hulls", c.hulls},
          {"vertices", c.vertices}, {"max_deviation_m", c.max_deviation_m}, {"build_s", c.build_s},
          {"cached", c.cached},
          {"settings", {{"max_hull_vertices", s.max_hull_vertices}, {"max_hulls", s.max_hulls},
                        {"decomposition_triangles", s.decomposition_triangles}, {"concavity", s.concavity}}}};
}

json physics_failure_json(const PhysicsFailure& f) {
  return {{"reason", f.reason}, {"phase", f.phase}, {"time_s", f.time_s}, {"value", number_or_null(f.value)},
          {"limit", f.limit}};
}

json grip_policy_json(const GripPolicy& g) {
  return {{"force_control", g.force_control}, {"safety_factor", g.safety_factor},
          {"friction_factor", g.friction_factor}, {"torque_lever_fraction", g.torque_lever_fraction},
          {"max_normal_force_n", g.max_normal_force_n}};
}

json agreement_json(const Agreement& a) {
  return {{"compared", a.compared}, {"agreed", a.agreed}, {"rate", a.rate() ? json(*a.rate()) : json(nullptr)}};
}

json agreement_set_json(const AgreementSet& a) {
  return {{"force_closure", agreement_json(a.force_closure)},
          {"force_limited", agreement_json(a.force_limited)},
          {"force_limited_outside_marginal", agreement_json(a.force_limited_outside_marginal)},
          {"force_limited_marginal", agreement_json(a.force_limited_marginal)},
          {"execution", agreement_json(a.execution)}};
}

json made_contacts_json(const ExecutionReport& e, const TrialResult& r) {
  json a = json::array();
  for (std::size_t i = 0; i < r.contacts_made.size(); ++i) {
    const MadeContact& c = r.contacts_made[i];
    a.push_back({{"link", i < e.contact_links.size() ? e.contact_links[i] : std::string()}, {"finger", c.finger},
                 {"position", vec3(c.p_O)}, {"normal", vec3(c.normal_O)}, {"normal_force_n", c.normal_force_n},
                 {"friction_force_n", vec3(c.friction_force_O)}});
  }
  return a;
}

json execution_json(const ExecutionReport& e, const TrialResult& r) {
  if (!e.measured) return nullptr;
  return {{"contacts", made_contacts_json(e, r)},
          {"planned_distance_m", numbers(e.planned_distance_m)},
          {"max_planned_distance_m", number_or_null(e.max_planned_distance_m)},
          {"contacts_within_tolerance", e.contacts_within_tolerance},
          {"object_offset_m", e.object_offset_m},
          {"unplanned_links", e.unplanned_links},
          {"unplanned_force_share", e.unplanned_force_share},
          {"total_normal_force_n", e.total_normal_force_n},
          {"resisted_scale", numbers(e.resisted_scale)},
          {"min_resisted_scale", number_or_null(e.min_resisted_scale)},
          {"grip_delivered_ratio", numbers(e.grip_delivered_ratio)},
          {"min_grip_delivered_ratio",
           e.grip_delivered_ratio.empty() ? json(nullptr) : number_or_null(e.min_grip_delivered_ratio)},
          {"grip_within_tolerance", e.grip_within_tolerance}};
}

// The predicted scale of the gravity load along a breakaway probe's direction (loads are one weight, so the
// scale is the predicted breakaway load in weights).
double breakaway_prediction(const TrialJob& t, const BreakawayProbe& b) {
  int axis = 0;
  b.direction_P.cwiseAbs().maxCoeff(&axis);
  const std::string name = std::string("gravity_") + (b.direction_P[axis] > 0 ? "+" : "-") + "xyz"[axis] + "_palm";
  for (std::size_t k = 0; k < t.grip.loads.size(); ++k)
    if (t.grip.loads[k].name == name) return t.grip.resisted_scale[k];
  return std::nan("");
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

json load_scales_json(const std::vector<TestLoad>& loads, const std::vector<double>& scales) {
  json o = json::object();
  for (std::size_t k = 0; k < loads.size() && k < scales.size(); ++k) o[loads[k].name] = number_or_null(scales[k]);
  return o;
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
  const std::string outcome = trial_outcome(t, run.runs[i]);
  const bool compared = outcome == "held" || outcome == "dropped";
  // A batch writes each record as its trial finishes, before the run's reports exist: made here then.
  std::optional<ExecutionReport> made_now;
  if (i >= run.execution.size() && run.world && run.robot)
    made_now = execution_report(t, r, *run.robot, *run.world->model);
  const ExecutionReport* exec = i < run.execution.size() ? &run.execution[i] : made_now ? &*made_now : nullptr;
  json phases = json::array();
  for (const PhaseObservation& p : r.phases)
    phases.push_back({{"name", p.name}, {"ran", p.ran}, {"held", p.held}, {"slip_m", p.slip_m},
                      {"rotation_deg", p.rotation_deg}, {"phase_slip_m", p.phase_slip_m},
                      {"phase_rotation_deg", p.phase_rotation_deg}, {"contact_points", p.contact_points},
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
        {"epsilon", optional_number(t.quality.epsilon)}, {"contacts", contacts_json(t.candidate.contacts)},
        {"resamples", t.candidate.trials - 1},  // perturbations since the last fresh sample (paper Fig. 10)
        {"min_resisted_scale", number_or_null(t.grip.min_resisted_scale)},
        {"resisted_scale", load_scales_json(t.grip.loads, t.grip.resisted_scale)},
        {"grip_normal_force_n", numbers(t.grip.contact_normal_force_n)},
        {"squeeze_cancels", t.grip.squeeze_cancels},
        {"strength_ratio", t.grip.strength_ratio},
        {"scaled_to_strength", t.grip.scaled_to_strength},
        {"strength_reason", t.grip.strength_reason.empty() ? json(nullptr) : json(t.grip.strength_reason)},
        {"torque_lever_m", t.start.grasp.torque_lever_m},
        {"unplanned_clearance_m", number_or_null(t.pose.unplanned_clearance_m)},
        {"closest_unplanned_link",
         t.pose.closest_unplanned_link.empty() ? json(nullptr) : json(t.pose.closest_unplanned_link)}}},
      {"observed",
       {{"held_after_lift", r.held_after_lift}, {"held_after_gravity", r.held_after_gravity},
        {"held_after_shake", r.held_after_shake}, {"slip_m", number_or_null(r.slip_m)},
        {"rotation_deg", number_or_null(r.rotation_deg)}, {"max_penetration_m", number_or_null(r.max_penetration_m)},
        {"drop_reason", r.drop_reason.empty() ? json(nullptr) : json(r.drop_reason)},
        {"drop_time_s", r.drop_time_s < 0 ? json(nullptr) : json(r.drop_time_s)},
        {"object_lift_m", r.object_lift_m}, {"phases", phases},
        {"held_after_torque", r.held_after_torque}, {"held_after_weak_probe", r.held_after_weak_probe},
        {"ended_phase", r.ended_phase.empty() ? json(nullptr) : json(r.ended_phase)},
        {"grip_strength_ratio", r.grip_strength_ratio},
        {"grip_finger_normal_force_n", numbers(r.grip_finger_normal_force_n)},
        {"grip_short_of_target", r.grip_short_of_strength},
        {"shake_peak_accel_mps2", r.shake_peak_accel_mps2},
        {"shake_peak_angular_accel_radps2", r.shake_peak_angular_accel_radps2},
        {"execution", exec ? execution_json(*exec, r) : json(nullptr)},
        {"physics_trouble", {{"nan_steps", r.health.nan_steps}, {"deep_penetration_steps", r.health.deep_penetration_steps}}}}},
      // null: physics says nothing (a physics failure, or not simulated)
      {"agrees", compared ? json((t.grip.min_resisted_scale >= 1.0) == held) : json(nullptr)},
      {"agrees_force_closure", compared ? json(fc == held) : json(nullptr)},
      {"agrees_execution", compared && exec && exec->measured ? json((exec->min_resisted_scale >= 1.0) == held)
                                                             : json(nullptr)},
      {"sim_time_s", r.sim_time_s},
      {"steps", r.steps},
      {"wall_time_s", run.runs[i].wall_s},
      {"seed", t.seed},
      {"outcome", outcome}};
  if (r.physics_failure) record["physics_failure"] = physics_failure_json(*r.physics_failure);
  if (outcome == "beyond_hand_strength") record["beyond_hand_strength"] = {{"reason", t.grip.strength_reason}};
  if (!r.breakaway.empty()) {
    json probes = json::array();
    for (const BreakawayProbe& b : r.breakaway)
      probes.push_back({{"direction_palm", vec3(b.direction_P)}, {"breakaway_weights", b.breakaway_weights},
                        {"gave_way", b.gave_way}, {"predicted_scale", number_or_null(breakaway_prediction(t, b))}});
    record["observed"]["breakaway"] = probes;
  }
  record["scenario_file"] = run.scenario.file;
  record["rerun"] = rerun_json(run, t);
  if (!t.contact_set.empty()) record["contact_set"] = t.contact_set;
  return record;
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
  json beyond_by_type = json::object();
  for (const auto& [type, n] : stats.beyond_hand_strength_by_type) beyond_by_type[to_string(type)] = n;
  json failures = json::array();  // the physics failures, in trial order
  for (std::size_t i = 0; i < run.runs.size(); ++i)
    if (const auto& f = run.runs[i].result.physics_failure) {
      json entry = physics_failure_json(*f);
      entry["trial"] = i;
      failures.push_back(entry);
    }
  json agreement_by_type = json::object();
  for (const auto& [type, a] : stats.agreement_by_type) agreement_by_type[std::string(to_string(type))] = agreement_set_json(a);
  json by_phase = json::object();
  for (const auto& [phase, a] : stats.force_limited_by_phase) by_phase[phase] = agreement_json(a);
  // Execution fidelity over the trials that gripped, and the breakaway loads against their predictions.
  const ExecutionFigures x = execution_figures(run.execution, plan.trials);
  std::vector<double> breakaway_ratios;
  for (std::size_t i = 0; i < run.execution.size(); ++i) {
    if (!run.execution[i].measured) continue;
    for (const BreakawayProbe& b : run.runs[i].result.breakaway) {
      const double predicted = breakaway_prediction(plan.trials[i], b);
      if (b.gave_way && predicted > 0.0 && std::isfinite(predicted)) breakaway_ratios.push_back(b.breakaway_weights / predicted);
    }
  }
  json execution = {
      {"trials", x.trials},
      {"contacts_within_tolerance", x.contacts_within_tolerance},
      {"contacts_within_tolerance_rate",
       x.trials ? json(double(x.contacts_within_tolerance) / x.trials) : json(nullptr)},
      {"tolerance_m", kReachedDistance_m},
      {"median_unplanned_force_share", number_or_null(median(x.unplanned_force_shares))},
      {"unplanned_force_share_limit", kUnplannedForceShareLimit},
      {"unplanned_over_limit", x.unplanned_over_limit},
      {"unplanned_inside_at_plan", x.unplanned_inside_at_plan},
      {"unplanned_over_limit_inside_at_plan", x.unplanned_over_limit_inside_at_plan},
      {"grips_with_targets", x.grips_with_targets},
      {"grips_within_tolerance", x.grips_within_tolerance},
      {"grip_tolerance", kGripForceTolerance},
      {"median_min_grip_delivered_ratio", number_or_null(median(x.min_grip_delivered_ratios))},
      {"breakaway_probes", breakaway_ratios.size()},
      {"median_breakaway_to_predicted", number_or_null(median(breakaway_ratios))}};
  json j_success = bins_json(stats.by_J);
  j_success.push_back({{"J_unbounded", true}, {"trials", stats.J_unbounded.trials}, {"held", stats.J_unbounded.held},
                       {"success_rate", optional_rate(stats.J_unbounded.success_rate())}});
  json summary = {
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
                   {"extra_samples_for_rejected", plan.extra_samples},
                   {"planned_past_edge_reach", plan.planned_past_edge_reach}}},
      {"confusion", confusion_json(stats.confusion)},
      {"beyond_hand_strength", stats.beyond_hand_strength},
      {"beyond_hand_strength_by_type", beyond_by_type},
      // agreement_rate: the force-limited prediction on the planned contacts (as each record's `agrees`).
      {"agreement_rate", optional_rate(stats.agreement.force_limited.rate())},
      {"agreement_rate_force_closure", optional_rate(stats.agreement_rate())},
      {"agreement", agreement_set_json(stats.agreement)},
      {"agreement_by_type", agreement_by_type},
      {"force_limited_agreement_by_phase", by_phase},
      {"execution", execution},
      {"confusion_by_type", by_type},
      {"success_rate_by_J", j_success},
      {"success_rate_by_epsilon", bins_json(stats.by_epsilon)},
      {"success_rate_by_force_limited_scale", bins_json(stats.by_scale)},
      {"infeasible", infeasible_json(plan.infeasible)},
      {"grasp_types", robot_types_json(plan.robot_types)},
      {"timing",
       {{"wall_s", wall_s}, {"trials_wall_s", run.trials_wall_s}, {"trial_wall_sum_s", wall_total},
        {"sim_time_s", sim_total},
        {"real_time_factor_per_trial", wall_total > 0 ? json(sim_total / wall_total) : json(nullptr)},
        {"jobs", run.jobs}}},
      {"physics", physics_json(sc.physics)},
      {"collider", collider_json(run.collider, sc.physics.collider)},
      {"test", trial_settings_json(run.test, run.pre_grasp_distance_m)},
      {"grip", grip_policy_json(run.grip)}};
  if (!run.contact_sets.empty()) summary["contact_sets"] = contact_sets_json(run.contact_sets);
  return summary;
}

}  // namespace graspsim::pipeline
