// Arm IK on random reachable poses (FK of random arm joints within limits), each solved from another random
// configuration. Counters: success (fraction converged to 1 mm / 0.5 deg), median_us and p99_us (per solve,
// over every solve of the run), restarts (mean). Google Benchmark's own time is the mean per solve.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "robots/hand_description.hpp"
#include "robots/ik.hpp"
#include "robots/kinematics.hpp"

namespace {

using namespace graspsim;

struct Problem {
  Eigen::Isometry3d X_target;
  Eigen::VectorXd q_seed;
};

std::vector<Problem> make_problems(const RobotDescription& d, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Problem> problems;
  for (int i = 0; i < count; ++i) {
    const Eigen::VectorXd q_goal = random_configuration(d.model, rng, d.arm_q_indices());
    problems.push_back({forward_kinematics(d.model, q_goal)[d.arm_tool_link],
                        random_configuration(d.model, rng, d.arm_q_indices())});
  }
  return problems;
}

void run_ik(benchmark::State& state, const RobotDescription& d) {
  const std::vector<Problem> problems = make_problems(d, 2000, 12345);
  std::mt19937_64 rng(777);
  std::vector<double> times_us;
  std::size_t i = 0, converged = 0, restarts = 0;
  for (auto _ : state) {
    const Problem& p = problems[i++ % problems.size()];
    const auto start = std::chrono::steady_clock::now();
    const IkResult r = solve_arm_ik(d, p.X_target, p.q_seed, ArmIkOptions{}, rng);
    times_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    benchmark::DoNotOptimize(r.q.data());
    converged += r.converged;
    restarts += r.restarts;
  }
  std::sort(times_us.begin(), times_us.end());
  const double n = static_cast<double>(times_us.size());
  state.counters["success"] = converged / n;
  state.counters["median_us"] = times_us[times_us.size() / 2];
  state.counters["p99_us"] = times_us[static_cast<std::size_t>(0.99 * (n - 1))];
  state.counters["restarts"] = restarts / n;
  state.counters["solves"] = n;
}

std::string wam_yaml() {
  // The shipped description assumes ../shared/testdata next to the project; point it at GRASPSIM_TESTDATA_DIR.
  const std::string dir = std::string(GRASPSIM_TESTDATA_DIR) + "/robots/barrett_wam_bh282";
  if (!std::filesystem::exists(dir + "/wam_bh282.urdf")) return "";
  std::ifstream in(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/wam_bh282.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string rel = "../../../../shared/testdata/robots/barrett_wam_bh282";
  for (std::size_t pos; (pos = text.find(rel)) != std::string::npos;) text.replace(pos, rel.size(), dir);
  const auto path = std::filesystem::temp_directory_path() / "graspsim_bench_wam_bh282.yaml";
  std::ofstream(path) << text;
  return path.string();
}

void BM_ArmIk_Wam(benchmark::State& state) {
  static const std::string yaml = wam_yaml();
  if (yaml.empty()) {
    state.SkipWithError("testdata absent (GRASPSIM_TESTDATA_DIR): no WAM");
    return;
  }
  UrdfLoadOptions o;
  o.load_collision_meshes = o.load_visual_meshes = false;
  static const RobotDescription d = load_robot_description(yaml, {}, o);
  run_ik(state, d);
}

void BM_ArmIk_TestRobot(benchmark::State& state) {
  static const RobotDescription d =
      load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/tests/data/robots/test_arm_hand.yaml");
  run_ik(state, d);
}

void BM_ForwardKinematics_Wam(benchmark::State& state) {
  static const std::string yaml = wam_yaml();
  if (yaml.empty()) {
    state.SkipWithError("testdata absent");
    return;
  }
  UrdfLoadOptions o;
  o.load_collision_meshes = o.load_visual_meshes = false;
  static const RobotDescription d = load_robot_description(yaml, {}, o);
  std::mt19937_64 rng(1);
  const Eigen::VectorXd q = random_configuration(d.model, rng);
  for (auto _ : state) benchmark::DoNotOptimize(forward_kinematics(d.model, q).data());
}

}  // namespace

BENCHMARK(BM_ArmIk_Wam)->Unit(benchmark::kMicrosecond)->Iterations(5000);
BENCHMARK(BM_ArmIk_TestRobot)->Unit(benchmark::kMicrosecond)->Iterations(5000);
BENCHMARK(BM_ForwardKinematics_Wam)->Unit(benchmark::kMicrosecond);
