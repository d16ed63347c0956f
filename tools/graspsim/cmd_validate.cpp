// graspsim validate SCENARIO|OBJECT: plans grasps, executes each in Bullet (sim/), and compares the planner's
// force-closure prediction with what physics shows. Writes DIR/results.jsonl (one trial per line, in trial
// order) and DIR/summary.json (keys below are a contract).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "cli_common.hpp"
#include "grasp_feasibility.hpp"
#include "objects/error.hpp"
#include "objects/object_model.hpp"
#include "planner/planning.hpp"
#include "planner/taxonomy.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"
#include "robots/kinematics.hpp"
#include "sim/scenario.hpp"
#include "sim/shapes.hpp"
#include "sim/trial.hpp"
#include "sim/world.hpp"

namespace graspsim::cli {
namespace {

using json = nlohmann::json;

struct ValidateArgs {
  std::string input;
  std::string robot;
  std::optional<int> grasps;
  std::optional<unsigned long long> seed;
  int jobs = 0;
  bool floating_hand = false;
  std::optional<double> rejected_fraction;
  std::string out;
};

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json optional_number(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(nullptr); }

// One trial to run: a planned (or rejected) grasp with its solved pose.
struct TrialJob {
  std::string source;  // "accepted" or "rejected"
  GraspCandidate candidate;
  Quality quality;
  TrialGrasp grasp;
  Eigen::Isometry3d X_WB0 = Eigen::Isometry3d::Identity();  // floating hand: initial base pose
  unsigned long long seed = 0;
};

// The link just below the last arm joint: the hand's root in floating-hand mode (the model root without an arm).
int hand_root_link(const RobotDescription& d) {
  if (d.arm_joints.empty()) return d.model.root_link;
  return d.model.joints[d.arm_joints.back()].child_link;
}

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

// pregrasp_backoff_m: the grasp pose solver's pre-grasp distance (each grasp's own may be shorter).
json trial_settings_json(const TrialSettings& t, double pregrasp_backoff_m) {
  return {{"grip_effort_fraction", t.grip_effort_fraction}, {"touch_effort_fraction", t.touch_effort_fraction},
          {"balanced_grip", t.balanced_grip}, {"squeeze_rad", t.squeeze_rad}, {"lift_m", t.lift_m}, {"hold_s", t.hold_s},
          {"gravity_test", t.gravity_test}, {"gravity_phase_s", t.gravity_phase_s}, {"shake_test", t.shake_test},
          {"shake_translation_m", t.shake_translation_m}, {"shake_translation_hz", t.shake_translation_hz},
          {"shake_rotation_deg", t.shake_rotation_deg}, {"shake_rotation_hz", t.shake_rotation_hz},
          {"shake_cycles", t.shake_cycles}, {"drop_distance_m", t.drop_distance_m},
          {"drop_rotation_deg", t.drop_rotation_deg}, {"min_hand_links", t.min_hand_links},
          {"approach_s", t.approach_s}, {"pregrasp_backoff_m", pregrasp_backoff_m},
          {"home_to_pregrasp_s", t.home_to_pregrasp_s}};
}

int run_validate(const ValidateArgs& a) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (a.out.empty()) throw InputError("", "validate needs --out DIR");
  Scenario sc;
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
  const int jobs = a.jobs > 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());

  const ObjectModel object = load_object(sc.object_path);
  const RobotDescription desc = load_robot_description(sc.robot_path);
  const bool floating = sc.floating_hand || desc.arm_joints.empty();
  const double mu = sc.friction.value_or(object.friction.value_or(0.5));

  // Where the object stands.
  TablePlacement placement;
  placement.object_xy_W = sc.object_xy_W;
  placement.table_center_xy_W = sc.object_xy_W;
  if (sc.table_top_z) placement.table_top_z = *sc.table_top_z;
  const Eigen::Isometry3d X_WO = place_object_on_table(object, placement);

  // Plan: the best force-closure grasps and the rejected samples, both in planner order. With grasps_per_type,
  // K trials for each grasp type in turn (the taxonomy's, or the scenario's list), each type planned on its own.
  const int n_rejected_wanted = static_cast<int>(std::lround(sc.grasps * sc.rejected_fraction));
  const int n_accepted_wanted = sc.grasps - n_rejected_wanted;
  PlanOptions popt;
  popt.friction = mu;
  popt.grasps = std::max(3 * n_accepted_wanted, 6);  // spares replace infeasible grasps
  popt.trials = 60;
  popt.rejected_wanted = std::min(popt.max_rejected, 3 * n_rejected_wanted);  // spares for infeasible ones
  popt.hand = hand_geometry(desc);
  std::string types_joined;
  for (const std::string& t : sc.types) types_joined += (types_joined.empty() ? "" : ",") + t;
  const std::vector<GraspType> listed = types_joined.empty() ? std::vector<GraspType>{} : parse_grasp_types(types_joined, sc.file);
  std::vector<std::vector<GraspType>> groups;
  if (sc.grasps_per_type) {
    for (GraspType t : listed.empty() ? default_taxonomy().grasp_types(object.virtual_primitive.primitive.kind) : listed)
      groups.push_back({t});
  } else {
    groups.push_back(listed);
  }

  // Solve grasp poses, in order, until enough feasible ones of each kind.
  GraspPoseOptions gopt;
  gopt.floor_z_W = placement.table_top_z;
  gopt.solve_arm = !floating;
  gopt.seed = sc.seed;
  TrialSettings ts = sc.trial;
  json infeasible = json::array();
  std::vector<TrialJob> trials;
  const Eigen::VectorXd q_home = default_arm_posture(desc);
  auto try_candidate = [&](const GraspCandidate& cand, const Quality& q, const std::string& source) -> bool {
    const std::string type(to_string(cand.type));
    const GraspPose pose = solve_planned_grasp(desc, cand, object, X_WO, gopt);
    if (!pose.feasible) {
      infeasible.push_back({{"source", source}, {"grasp_type", type}, {"force_closure", q.force_closure},
                            {"J", optional_number(q.J)}, {"reason", pose.reason}, {"contacts", contacts_json(cand.contacts)}});
      return false;
    }
    TrialJob job;
    job.source = source;
    job.candidate = cand;
    job.quality = q;
    TrialGrasp& g = job.grasp;
    g.palm_link = desc.palm.link;
    g.X_OP = X_WO.inverse() * pose.X_WP;
    g.approach_P = pose.X_WP.linear().transpose() * pose.approach_W;
    g.q = pose.q;
    g.closing_sign.assign(desc.model.joints.size(), 0);
    for (const FingerDescription& f : desc.fingers) {
      g.fingers.push_back(f.joints);
      for (std::size_t k = 0; k < f.joints.size(); ++k)
        if (f.closing_sign[k] != 0) g.closing_sign[f.joints[k]] = f.closing_sign[k];
    }
    // The solver's pre-grasp (its distance shortened where the arm needs it).
    g.pre_grasp_distance_m = pose.pre_grasp_distance_m;
    g.pre_grasp_opening_rad = gopt.pre_grasp_opening_rad;
    if (!floating) {
      g.arm_joints = desc.arm_joints;
      g.q_arm_home.resize(desc.arm_joints.size());
      g.q_arm_pregrasp.resize(desc.arm_joints.size());
      for (std::size_t i = 0; i < desc.arm_joints.size(); ++i) {
        const int qi = desc.model.joints[desc.arm_joints[i]].q_index;
        g.q_arm_home[i] = q_home.size() == desc.model.nq ? q_home[qi] : 0.0;
        g.q_arm_pregrasp[i] = pose.q_pre_grasp[qi];
      }
    } else {
      // The hand root starts at the pre-grasp: palm pose times the fixed palm-to-root transform.
      const std::vector<Eigen::Isometry3d> X = forward_kinematics(desc.model, pose.q);
      const int root = hand_root_link(desc);
      job.X_WB0 = pose.pre_grasp_X_WP * X[desc.palm.link].inverse() * X[root];
    }
    trials.push_back(std::move(job));
    return true;
  };
  int accepted_used = 0, rejected_used = 0, extra_samples = 0;
  int planner_accepted = 0, planner_rejected = 0, planner_probes = 0, planner_samples = 0;
  for (std::size_t group = 0; group < groups.size(); ++group) {
    PlanOptions group_options = popt;
    group_options.types = groups[group];
    // The first group plans from the scenario's seed (as without grasps_per_type), the others from their own.
    std::mt19937_64 plan_rng(sc.seed + 0x9e3779b97f4a7c15ULL * group);
    const PlanResult plan = plan_grasps(object, default_taxonomy(), group_options, plan_rng);
    planner_accepted += static_cast<int>(plan.grasps.size());
    planner_rejected += plan.rejected_total;
    planner_probes += plan.probes;
    planner_samples += plan.samples;
    int accepted_here = 0, rejected_here = 0;
    for (const PlannedGrasp& pg : plan.grasps) {
      if (accepted_here >= n_accepted_wanted) break;
      if (try_candidate(pg.candidate, pg.quality, "accepted")) ++accepted_here;
    }
    for (const RejectedSample& rs : plan.rejected) {
      if (rejected_here >= n_rejected_wanted) break;
      if (rs.quality.force_closure) continue;  // below-threshold FC samples are not the other side of the prediction
      if (try_candidate(rs.candidate, rs.quality, "rejected")) ++rejected_here;
    }
    // Too few non-force-closure samples: draw more from the same sampler with a threshold nothing passes, so every
    // sample is kept as rejected (probes included where every preform closes).
    if (rejected_here < n_rejected_wanted) {
      PlanOptions more = group_options;
      more.min_J = std::numeric_limits<double>::max();
      more.grasps = 1;
      more.trials = 200;
      more.compute_epsilon = false;
      std::mt19937_64 more_rng((sc.seed + 0x9e3779b97f4a7c15ULL * group) ^ 0x9e3779b97f4a7c15ULL);
      const PlanResult extra = plan_grasps(object, default_taxonomy(), more, more_rng);
      extra_samples += extra.samples;
      for (const RejectedSample& rs : extra.rejected) {
        if (rejected_here >= n_rejected_wanted) break;
        if (rs.quality.force_closure) continue;
        if (try_candidate(rs.candidate, rs.quality, "rejected")) ++rejected_here;
      }
    }
    accepted_used += accepted_here;
    rejected_used += rejected_here;
  }
  for (std::size_t i = 0; i < trials.size(); ++i) trials[i].seed = sc.seed * 1000003ULL + i;

  // The world description, shared read-only by every trial; each trial starts from its own WorldStart.
  WorldModelOptions wopt;
  wopt.base_mode = floating ? BaseMode::floating : BaseMode::fixed;
  wopt.floating_root_link = floating ? hand_root_link(desc) : -1;
  wopt.hand_links = subtree_links(desc.model, hand_root_link(desc));
  wopt.R_WO = X_WO.linear();
  wopt.object_xy_W = X_WO.translation().head<2>();
  wopt.table.top_center_W = Eigen::Vector3d(placement.table_center_xy_W.x(), placement.table_center_xy_W.y(), placement.table_top_z);
  wopt.table.half_extents = placement.table_half_extents;
  wopt.physics = sc.physics;
  wopt.object_friction = mu;
  // One decomposition of the object for every trial's world.
  wopt.object_physics = std::make_shared<const ObjectPhysics>(
      object_physics(object, wopt.default_density_kg_m3, wopt.fallback_mass_kg));
  // Spread joints welded, at each trial's grasp values (every grasp has the description's finger joints and signs).
  if (sc.physics.lock_spread_joints && !trials.empty()) wopt.locked_joints = spread_joints(trials.front().grasp, desc.model);
  const auto robot_model = std::make_shared<const RobotModel>(desc.model);
  // Built before any trial, so that a robot or object Bullet cannot take is reported (status 2) first.
  const auto shared_model = std::make_shared<const WorldModel>(make_world_model(robot_model, object, wopt));

  // Run the trials on `jobs` threads; results land by index, so the order never depends on scheduling.
  std::vector<TrialResult> results(trials.size());
  std::vector<double> wall(trials.size(), 0.0);
  std::vector<std::string> errors(trials.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < trials.size(); i = next++) {
      const auto t0 = std::chrono::steady_clock::now();
      try {
        // The trial's start: the floating hand's pose, the grasp's values for welded spread joints.
        WorldStart start;
        if (floating) start.X_WB0 = trials[i].X_WB0;
        start.q = trials[i].grasp.q;
        TrialSettings trial_settings = ts;
        // GRASPSIM_TRACE=<trial index>: a line every 100 steps on stderr (diagnostics, never in results).
        if (const char* trace = std::getenv("GRASPSIM_TRACE"); trace && std::to_string(i) == trace) {
          const int palm = trials[i].grasp.palm_link;
          const TrialGrasp* tg = &trials[i].grasp;
          trial_settings.on_step = [palm, tg](const World& w, const std::string& phase, const Eigen::Isometry3d& X_cmd) {
            if (w.steps() % 100 != 0) return;
            std::string qs;
            for (std::size_t k = 0; k < tg->arm_joints.size(); ++k)
              qs += std::to_string(w.joint_position(tg->arm_joints[k]) - tg->q_arm_pregrasp[k]).substr(0, 6) + " ";
            std::fprintf(stderr, "  dq_pre %s\n", qs.c_str());
            const Eigen::Isometry3d X = w.link_pose(palm);
            std::string pairs;
            for (const World::ContactPair& p : w.contact_pairs())
              pairs += " [" + p.a + "|" + p.b + " " + std::to_string(p.points) + " " + std::to_string(p.penetration_m * 1000) + "mm]";
            std::fprintf(stderr, "t=%.2f %s palm err %.1f mm obj z %.3f%s\n", w.time(), phase.c_str(),
                         (X.translation() - X_cmd.translation()).norm() * 1000, w.object_pose().translation().z(),
                         pairs.c_str());
          };
        }
        results[i] = run_trial(shared_model, start, trials[i].grasp, trial_settings);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
      wall[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  };
  const auto sim_start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min<int>(jobs, static_cast<int>(trials.size())); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  const double sim_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - sim_start).count();
  for (std::size_t i = 0; i < trials.size(); ++i)
    if (!errors[i].empty()) throw std::runtime_error("trial " + std::to_string(i) + ": " + errors[i]);

  // results.jsonl
  std::ostringstream lines;
  int fc_held = 0, fc_dropped = 0, nfc_held = 0, nfc_dropped = 0;
  json by_type = json::object();  // grasp type -> its confusion matrix
  double sim_total = 0.0, wall_total = 0.0;
  struct Bin { double lo, hi; int n = 0, held = 0; };
  std::vector<Bin> j_bins{{0.0, 0.5}, {0.5, 1.0}, {1.0, 2.0}, {2.0, 1e300}};
  int j_unbounded_n = 0, j_unbounded_held = 0;
  std::vector<Bin> eps_bins{{0.0, 0.01}, {0.01, 0.03}, {0.03, 0.1}, {0.1, 1e300}};
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const TrialJob& t = trials[i];
    const TrialResult& r = results[i];
    const bool fc = t.quality.force_closure;
    const bool held = r.held_after_shake;
    (fc ? (held ? fc_held : fc_dropped) : (held ? nfc_held : nfc_dropped))++;
    {
      json& tally = by_type[std::string(to_string(t.candidate.type))];
      const char* cell = fc ? (held ? "predicted_fc_held" : "predicted_fc_dropped")
                            : (held ? "predicted_non_fc_held" : "predicted_non_fc_dropped");
      if (tally.is_null())
        tally = {{"predicted_fc_held", 0}, {"predicted_fc_dropped", 0}, {"predicted_non_fc_held", 0},
                 {"predicted_non_fc_dropped", 0}};
      tally[cell] = tally[cell].get<int>() + 1;
    }
    sim_total += r.sim_time_s;
    wall_total += wall[i];
    if (fc) {
      if (t.quality.J_unbounded) {
        ++j_unbounded_n;
        j_unbounded_held += held;
      } else if (t.quality.J) {
        for (Bin& b : j_bins)
          if (*t.quality.J >= b.lo && *t.quality.J < b.hi) ++b.n, b.held += held;
      }
      if (t.quality.epsilon)
        for (Bin& b : eps_bins)
          if (*t.quality.epsilon >= b.lo && *t.quality.epsilon < b.hi) ++b.n, b.held += held;
    }
    json phases = json::array();
    for (const PhaseObservation& p : r.phases)
      phases.push_back({{"name", p.name}, {"ran", p.ran}, {"held", p.held}, {"slip_m", p.slip_m},
                        {"rotation_deg", p.rotation_deg}, {"contact_points", p.contact_points},
                        {"hand_links_touching", p.hand_links_touching}, {"contact_force_n", p.contact_force_n},
                        {"max_penetration_m", p.max_penetration_m}, {"end_time_s", p.end_time_s}});
    json line = {
        {"trial", i},
        {"scenario", sc.name},
        {"object", object.name},
        {"grasp_type", std::string(to_string(t.candidate.type))},
        {"source", t.source},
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
        {"agrees", fc == held},
        {"sim_time_s", r.sim_time_s},
        {"steps", r.steps},
        {"wall_time_s", wall[i]},
        {"seed", t.seed}};
    lines << line.dump() << "\n";
  }
  std::filesystem::create_directories(a.out);
  write_text_atomically((std::filesystem::path(a.out) / "results.jsonl").string(), lines.str());

  auto bins_json = [](const std::vector<Bin>& bins) {
    json arr = json::array();
    for (const Bin& b : bins)
      arr.push_back({{"min", b.lo}, {"max", b.hi >= 1e299 ? json(nullptr) : json(b.hi)}, {"trials", b.n},
                     {"held", b.held}, {"success_rate", b.n ? json(double(b.held) / b.n) : json(nullptr)}});
    return arr;
  };
  const int n = static_cast<int>(trials.size());
  const double total_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  json j_success = bins_json(j_bins);
  j_success.push_back({{"J_unbounded", true}, {"trials", j_unbounded_n}, {"held", j_unbounded_held},
                       {"success_rate", j_unbounded_n ? json(double(j_unbounded_held) / j_unbounded_n) : json(nullptr)}});
  json summary = {
      {"scenario", sc.name},
      {"scenario_file", sc.file},
      {"object", object.name},
      {"object_file", sc.object_path},
      {"robot", desc.name},
      {"mode", floating ? "floating_hand" : "arm"},
      {"friction", mu},
      {"seed", sc.seed},
      {"trials", n},
      {"requested", {{"grasps", sc.grasps * static_cast<int>(groups.size())},
                     {"accepted", n_accepted_wanted * static_cast<int>(groups.size())},
                     {"rejected", n_rejected_wanted * static_cast<int>(groups.size())},
                     {"grasps_per_type", sc.grasps_per_type}}},
      {"used", {{"accepted", accepted_used}, {"rejected", rejected_used}}},
      {"planner", {{"accepted", planner_accepted}, {"rejected_total", planner_rejected}, {"probes", planner_probes},
                   {"samples", planner_samples}, {"extra_samples_for_rejected", extra_samples}}},
      {"confusion",
       {{"predicted_fc_held", fc_held}, {"predicted_fc_dropped", fc_dropped}, {"predicted_non_fc_held", nfc_held},
        {"predicted_non_fc_dropped", nfc_dropped}}},
      {"agreement_rate", n ? json(double(fc_held + nfc_dropped) / n) : json(nullptr)},
      {"confusion_by_type", by_type},
      {"success_rate_by_J", j_success},
      {"success_rate_by_epsilon", bins_json(eps_bins)},
      {"infeasible", infeasible},
      {"timing",
       {{"wall_s", total_wall}, {"trials_wall_s", sim_wall}, {"trial_wall_sum_s", wall_total}, {"sim_time_s", sim_total},
        {"real_time_factor_per_trial", wall_total > 0 ? json(sim_total / wall_total) : json(nullptr)}, {"jobs", jobs}}},
      {"physics", physics_json(sc.physics)},
      {"test", trial_settings_json(ts, gopt.pre_grasp_distance_m)}};
  write_json(summary, (std::filesystem::path(a.out) / "summary.json").string());
  return 0;
}

}  // namespace

void add_validate_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand("validate", "Plan grasps and test each one in physics (Bullet)");
  cmd->add_option("SCENARIO", args->input, "scenario file (YAML with an 'object' key) or object/mesh file")->required();
  cmd->add_option("--robot", args->robot, "robot description YAML (default: graspsim's arm and hand)");
  cmd->add_option("--grasps", args->grasps, "trials K (default 6, or the scenario's)");
  cmd->add_option("--seed", args->seed, "random seed (default 1, or the scenario's)");
  cmd->add_option("--jobs", args->jobs, "parallel worlds (default: all cores)");
  cmd->add_flag("--floating-hand", args->floating_hand, "drive the hand's base directly, no arm");
  cmd->add_option("--rejected-fraction", args->rejected_fraction,
                  "share of trials from samples the planner rejected as not force closure (default 1/3)");
  cmd->add_option("--out", args->out, "output folder for results.jsonl and summary.json")->required();
  cmd->callback([args, &runner] { runner = [args] { return run_validate(*args); }; });
}

}  // namespace graspsim::cli
