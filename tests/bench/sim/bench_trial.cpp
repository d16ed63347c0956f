// Speed of whole grasp trials: real-time factor (simulated s / wall s) of one trial on one core, with
// the arm and hand-only, and the speed-up of running trials on 2 threads over 1. Counters:
//   rtf      simulated seconds per wall second;  rtf_cpu  per CPU second of this process (load-independent)
//   speedup  wall time of 4 trials on 1 thread / on 2 threads (BM_TrialsOnTwoThreads)
// A pinch on a can (graspsim's own robot), the grasp solved once by the robot's grasp pose solver; the can is a
// primitive, or the YCB tomato soup can scan (16,384 triangles, its default collider: a bounded decomposition).
#include <benchmark/benchmark.h>

#include <chrono>
#include <fstream>
#include <ctime>
#include <thread>

#include "objects/object_model.hpp"
#include "pipeline/grip_plan.hpp"
#include "robots/grasp_pose.hpp"
#include "robots/hand_description.hpp"
#include "robots/kinematics.hpp"
#include "sim/shapes.hpp"
#include "sim/trial.hpp"

namespace graspsim {
namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Setup {
  RobotDescription desc;
  ObjectModel object;
  std::shared_ptr<const WorldModel> model;
  WorldStart start;
  TrialGrasp grasp;
  TrialSettings settings;
};

const char* kScannedCan = GRASPSIM_TESTDATA_DIR "/objects/ycb/005_tomato_soup_can/google_16k/textured.obj";

// `warm_started_gjk` off: every convex pair test is Bullet's own GJK (the physics setting's reference).
// `targets`: the grip `validate` runs, springs preloaded to the planned contacts' targets (pipeline/grip_plan.hpp),
// instead of the balanced spring grip without targets.
Setup make_setup(bool floating, bool scanned = false, bool warm_started_gjk = true, bool targets = false) {
  Setup s;
  s.desc = load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
  if (scanned) {
    s.object = make_mesh_object(std::make_shared<const TriangleMesh>(load_mesh(kScannedCan)), "soup_can",
                                PrimitiveKind::cylinder);
  } else {
    s.object = make_primitive_object(Primitive::cylinder(0.034, 0.102), "can");
  }
  s.object.mass_kg = 0.35;
  TablePlacement placement;
  const Eigen::Isometry3d X_WO = place_object_on_table(s.object, placement);
  // The can's axis through c, radius r (the scan's: its fitted cylinder, whose axis is the mesh's z).
  const Primitive& can = s.object.virtual_primitive.primitive;
  const double r = can.radius;
  const Eigen::Vector3d c = can.pose.translation();
  // Object frame; the can stands upright (X_WO has no rotation), so these normals are the world ones too.
  std::vector<Contact> contacts(3);
  contacts[0].part = HandPart::thumb, contacts[0].position = c + Eigen::Vector3d(-r, 0, -0.02), contacts[0].normal = Eigen::Vector3d::UnitX();
  contacts[1].part = HandPart::finger1, contacts[1].position = c + Eigen::Vector3d(r * 0.94, 0.012, -0.02), contacts[1].normal = -Eigen::Vector3d::UnitX();
  contacts[2].part = HandPart::finger2, contacts[2].position = c + Eigen::Vector3d(r * 0.94, -0.012, -0.02), contacts[2].normal = -Eigen::Vector3d::UnitX();
  GraspPoseOptions gopt;
  gopt.floor_z_W = placement.table_top_z;
  gopt.solve_arm = !floating;
  const GraspPose pose = solve_grasp_pose(s.desc, GraspType::pinch, contacts, s.object, X_WO, gopt);
  if (!pose.feasible) throw std::runtime_error("benchmark grasp infeasible: " + pose.reason);
  TrialGrasp& g = s.grasp;
  g.palm_link = s.desc.palm.link;
  g.X_OP = X_WO.inverse() * pose.X_WP;
  g.approach_P = pose.X_WP.linear().transpose() * pose.approach_W;
  g.q = pose.q;
  g.closing_sign.assign(s.desc.model.joints.size(), 0);
  for (const FingerDescription& f : s.desc.fingers) {
    g.fingers.push_back(f.joints);
    for (std::size_t k = 0; k < f.joints.size(); ++k)
      if (f.closing_sign[k] != 0) g.closing_sign[f.joints[k]] = f.closing_sign[k];
  }
  g.pre_grasp_distance_m = gopt.pre_grasp_distance_m;
  g.pre_grasp_opening_rad = gopt.pre_grasp_opening_rad;
  const int hand_root = s.desc.model.joints[s.desc.arm_joints.back()].child_link;
  WorldModelOptions wopt;
  wopt.base_mode = floating ? BaseMode::floating : BaseMode::fixed;
  wopt.floating_root_link = floating ? hand_root : -1;
  wopt.hand_links = subtree_links(s.desc.model, hand_root);
  wopt.X_WO = X_WO;
  wopt.table = placement;
  wopt.physics.warm_started_gjk = warm_started_gjk;
  if (wopt.physics.lock_spread_joints) wopt.locked_joints = spread_joints(g, s.desc.model);  // as validate
  auto model = std::make_shared<WorldModel>(make_world_model(std::make_shared<RobotModel>(s.desc.model), s.object, wopt));
  s.start.q = pose.q;
  if (floating) {
    const std::vector<Eigen::Isometry3d> X = forward_kinematics(s.desc.model, pose.q);
    s.start.X_WB0 = pose.pre_grasp_X_WP * X[s.desc.palm.link].inverse() * X[hand_root];
  } else {
    const Eigen::VectorXd home = default_arm_posture(s.desc);
    for (int j : s.desc.arm_joints) {
      g.arm_joints.push_back(j);
    }
    g.q_arm_home.resize(g.arm_joints.size());
    g.q_arm_pregrasp.resize(g.arm_joints.size());
    for (std::size_t i = 0; i < g.arm_joints.size(); ++i) {
      const int qi = s.desc.model.joints[g.arm_joints[i]].q_index;
      g.q_arm_home[i] = home[qi];
      g.q_arm_pregrasp[i] = pose.q_pre_grasp[qi];
    }
  }
  if (targets) {
    const pipeline::GripPolicy policy;
    const pipeline::GripPrediction grip =
        pipeline::predict_grip(contacts, pose, s.desc, X_WO, model->X_OC.translation(), model->object_mass,
                               model->physics.gravity_mps2, model->joint_effort, policy);
    g.grip_normal_force_n = grip.finger_normal_force_n;
    g.grip_control = GripControl::spring;
    g.torque_lever_m = pipeline::torque_lever(contacts, model->X_OC.translation(), policy);
  }
  s.model = model;
  return s;
}

void run_setup(benchmark::State& state, const Setup& s) {
  double sim = 0.0, wall = 0.0, cpu = 0.0;
  bool held = true;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const TrialResult r = run_trial(s.model, s.start, s.grasp, s.settings);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += cpu_seconds() - c0;
    sim += r.sim_time_s;
    held = held && r.held_after_shake;
  }
  state.counters["sim_s"] = sim / static_cast<double>(state.iterations());
  state.counters["rtf"] = sim / wall;
  state.counters["rtf_cpu"] = sim / cpu;
  state.counters["held"] = held ? 1 : 0;
}

void run_trials(benchmark::State& state, bool floating) {
  static const Setup setups[2] = {make_setup(false), make_setup(true)};
  run_setup(state, setups[floating ? 1 : 0]);
}

void BM_TrialWithArm(benchmark::State& state) { run_trials(state, false); }
// The same with the arm on the scanned can: what a bounded collider costs (a 709-vertex hull ran at RTF ~3).
void BM_TrialWithArmOnScannedCan(benchmark::State& state) {
  if (!std::ifstream(kScannedCan)) {
    state.SkipWithError("no YCB soup can in GRASPSIM_TESTDATA_DIR");
    return;
  }
  static const Setup s = make_setup(false, true);
  run_setup(state, s);
}
BENCHMARK(BM_TrialWithArmOnScannedCan)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
void BM_TrialHandOnly(benchmark::State& state) { run_trials(state, true); }
BENCHMARK(BM_TrialWithArm)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_TrialHandOnly)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
// The hand-only trial with Bullet's own GJK for every pair: what the warm start saves.
void BM_TrialHandOnlyWithBulletsGjk(benchmark::State& state) {
  static const Setup s = make_setup(true, false, false);
  run_setup(state, s);
}
BENCHMARK(BM_TrialHandOnlyWithBulletsGjk)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
// The same trials gripped as `validate` grips them: to the planned contacts' targets.
void BM_TrialWithArmGrippingToTargets(benchmark::State& state) {
  static const Setup s = make_setup(false, false, true, true);
  run_setup(state, s);
}
BENCHMARK(BM_TrialWithArmGrippingToTargets)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();
void BM_TrialHandOnlyGrippingToTargets(benchmark::State& state) {
  static const Setup s = make_setup(true, false, true, true);
  run_setup(state, s);
}
BENCHMARK(BM_TrialHandOnlyGrippingToTargets)->Unit(benchmark::kSecond)->Iterations(2)->UseRealTime();

// Four hand-only trials on 1 thread, then on 2 (separate worlds sharing the read-only model).
void BM_TrialsOnTwoThreads(benchmark::State& state) {
  static const Setup s = make_setup(true);
  auto batch = [&](int threads) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int i = t; i < 4; i += threads) run_trial(s.model, s.start, s.grasp, s.settings);
      });
    for (auto& th : pool) th.join();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    one += batch(1);
    two += batch(2);
  }
  state.counters["wall_1_thread_s"] = one / static_cast<double>(state.iterations());
  state.counters["wall_2_threads_s"] = two / static_cast<double>(state.iterations());
  state.counters["speedup"] = one / two;
}
BENCHMARK(BM_TrialsOnTwoThreads)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace graspsim
