#include "pipeline/trial_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>

#include "pipeline/parallel.hpp"
#include "pipeline/trial_start.hpp"
#include "sim/shapes.hpp"

namespace graspsim::pipeline {

TrialWorld make_trial_world(const RobotDescription& desc, const ObjectModel& object, const Eigen::Isometry3d& X_WO,
                            const TablePlacement& placement, const PhysicsSettings& physics, double mu, bool floating,
                            const std::optional<std::filesystem::path>& collider_cache) {
  WorldModelOptions wopt;
  wopt.base_mode = floating ? BaseMode::floating : BaseMode::fixed;
  wopt.floating_root_link = floating ? hand_root_link(desc) : -1;
  wopt.hand_links = subtree_links(desc.model, hand_root_link(desc));
  // The scene as placed for the planner and the grasp pose solver; the simulator checks that it rests.
  wopt.X_WO = X_WO;
  wopt.table = placement;
  wopt.physics = physics;
  wopt.object_friction = mu;
  // One decomposition of the object for every trial's world.
  wopt.object_physics = std::make_shared<const ObjectPhysics>(
      object_physics(object, wopt.default_density_kg_m3, wopt.fallback_mass_kg, physics.collider, collider_cache));
  if (physics.lock_spread_joints) wopt.locked_joints = spread_joints(hand_structure(desc), desc.model);
  const auto robot = std::make_shared<const RobotModel>(desc.model);
  return TrialWorld{std::make_shared<const WorldModel>(make_world_model(robot, object, wopt))};
}

void plan_grips(std::vector<TrialJob>& trials, const RobotDescription& desc, const TrialWorld& world,
                const Eigen::Isometry3d& X_WO, const GripPolicy& policy) {
  const WorldModel& m = *world.model;
  const Eigen::Vector3d p_OC = m.X_OC.translation();
  GripPolicy on_table = policy;
  on_table.table_friction = m.table_friction * m.object_friction;
  for (TrialJob& job : trials) {
    job.grip = predict_grip(job.candidate.contacts, job.pose, desc, X_WO, p_OC, m.object_mass, m.physics.gravity_mps2,
                            m.joint_effort, on_table);
    TrialGrasp& g = job.start.grasp;
    g.torque_lever_m = torque_lever(job.candidate.contacts, p_OC, policy);
    if (job.grip.loads.back().name == "weak_direction") g.weak_probe_O = job.grip.loads.back().w_O;
    g.grip_normal_force_n = job.grip.finger_normal_force_n;
    g.grip_control = policy.force_control ? GripControl::force : GripControl::spring;
  }
}

namespace {

// GRASPSIM_TRACE=<trial index>: a line every 100 steps on stderr (diagnostics, never in results).
void trace_if_asked(std::size_t i, const TrialGrasp& grasp, TrialSettings& trial_settings) {
  const char* trace = std::getenv("GRASPSIM_TRACE");
  if (!trace || std::to_string(i) != trace) return;
  const int palm = grasp.palm_link;
  const TrialGrasp* tg = &grasp;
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
    const Eigen::Vector3d p_PO = X.inverse() * w.object_pose().translation();
    const double turn_deg = Eigen::AngleAxisd(X_cmd.linear().transpose() * X.linear()).angle() * 180.0 / std::numbers::pi;
    std::fprintf(stderr, "t=%.2f %s palm err %.1f mm %.2f deg obj z %.3f, in the palm frame [%.1f %.1f %.1f] mm%s\n",
                 w.time(), phase.c_str(), (X.translation() - X_cmd.translation()).norm() * 1000, turn_deg,
                 w.object_pose().translation().z(),
                 p_PO.x() * 1000, p_PO.y() * 1000, p_PO.z() * 1000, pairs.c_str());
  };
}

}  // namespace

TrialRun run_one_trial(const TrialWorld& world, const TrialJob& trial, const TrialSettings& ts, std::size_t i,
                       const TrialInstrument& instrument) {
  const auto t0 = std::chrono::steady_clock::now();
  TrialRun run;
  if (trial.grip.beyond_hand_strength) {
    run.ran = false;
    return run;
  }
  TrialSettings trial_settings = ts;
  trace_if_asked(i, trial.start.grasp, trial_settings);
  if (instrument) instrument(i, trial_settings);
  run.result = run_trial(world.model, trial.start.world, trial.start.grasp, trial_settings);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::vector<TrialRun> run_trials(const TrialWorld& world, std::span<const TrialJob> trials, const TrialSettings& ts,
                                 int jobs, const TrialInstrument& instrument, const TrialFinished& on_finished) {
  std::vector<TrialRun> runs(trials.size());
  std::vector<std::string> errors(trials.size());
  for_each_index(trials.size(), worker_count(jobs, trials.size()), [&](std::size_t i) {
    try {
      runs[i] = run_one_trial(world, trials[i], ts, i, instrument);
      if (on_finished) on_finished(i, runs[i]);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  for (std::size_t i = 0; i < trials.size(); ++i)
    if (!errors[i].empty()) throw std::runtime_error("trial " + std::to_string(i) + ": " + errors[i]);
  return runs;
}

}  // namespace graspsim::pipeline
