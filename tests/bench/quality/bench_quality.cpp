// Speed of force closure + J (dense-simplex ray shooting) and of the Ferrari-Canny epsilon, 3 contacts x 8 edges.
// Targets: force closure + J <= 20 us median; with epsilon <= 400 us.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "planner/contact.hpp"
#include "planner/fast_hull.hpp"
#include "planner/force_limited.hpp"
#include "planner/hull.hpp"
#include "planner/quality.hpp"
#include "planner/ray_shooting.hpp"

namespace {

using namespace graspsim;

// A fixed, seeded set of three-finger pinch grasps on a 4 x 3 x 6 cm box: thumb on y = -a, two fingers on
// y = +a, positions jittered, mu in [0.3, 1]. Most are force closure, some are not.
std::vector<std::vector<Contact>> make_grasps(int count) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> jitter(-0.012, 0.012), mu(0.3, 1.0), tilt(-0.15, 0.15);
  std::vector<std::vector<Contact>> grasps;
  const double a = 0.015;
  for (int g = 0; g < count; ++g) {
    std::vector<Contact> contacts(3);
    const double friction = mu(rng);
    contacts[0].position = {jitter(rng), -a, jitter(rng)};
    contacts[0].normal = Eigen::Vector3d(tilt(rng), 1.0, tilt(rng)).normalized();
    contacts[1].position = {-0.01 + jitter(rng), a, jitter(rng)};
    contacts[1].normal = Eigen::Vector3d(tilt(rng), -1.0, tilt(rng)).normalized();
    contacts[2].position = {0.01 + jitter(rng), a, jitter(rng)};
    contacts[2].normal = Eigen::Vector3d(tilt(rng), -1.0, tilt(rng)).normalized();
    for (Contact& c : contacts) c.friction = friction;
    grasps.push_back(contacts);
  }
  return grasps;
}

const std::vector<std::vector<Contact>>& grasps() {
  static const std::vector<std::vector<Contact>> all = make_grasps(256);
  return all;
}

const WrenchSettings kSettings{8, Eigen::Vector3d::Zero(), 0.03};

void BM_ForceClosureAndJ(benchmark::State& state) {
  const auto& all = grasps();
  std::size_t i = 0, closures = 0;
  for (auto _ : state) {
    const Quality q = evaluate_quality(all[i++ % all.size()], kSettings, QualityOptions{.compute_epsilon = false});
    closures += q.force_closure;
    benchmark::DoNotOptimize(q);
  }
  state.counters["fc_fraction"] = static_cast<double>(closures) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ForceClosureAndJ)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_QualityWithEpsilon(benchmark::State& state) {
  const auto& all = grasps();
  std::size_t i = 0;
  for (auto _ : state) {
    const Quality q = evaluate_quality(all[i++ % all.size()], kSettings);
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_QualityWithEpsilon)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Force-limited quality: the resisted scale of 6 test wrenches (the weight along +-x, +-y, +-z of 0.3 kg), limits
// 10 N, 3 contacts x 8 edges: one LP per wrench. Reported per grasp (6 LPs).
void BM_ResistedScale6(benchmark::State& state) {
  const auto& all = grasps();
  std::vector<Wrench> tests;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) tests.push_back(sign * 0.3 * 9.81 * Wrench::Unit(axis));
  const std::vector<double> limits = {10, 10, 10};
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(resisted_scales(all[i++ % all.size()], limits, tests, 8, kSettings.center));
}
BENCHMARK(BM_ResistedScale6)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The pieces: wrenches, the ray LP alone, the rank, and Qhull with various options.
std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> wrench_sets() {
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> sets;
  for (const auto& g : grasps()) sets.push_back(primitive_wrenches(g, kSettings));
  return sets;
}

void BM_PrimitiveWrenches(benchmark::State& state) {
  const auto& all = grasps();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(primitive_wrenches(all[i++ % all.size()], kSettings));
}
BENCHMARK(BM_PrimitiveWrenches)->Unit(benchmark::kMicrosecond);

void BM_RayLp(benchmark::State& state) {
  const auto sets = wrench_sets();
  std::size_t i = 0;
  double pivots = 0;
  for (auto _ : state) {
    const auto& W = sets[i++ % sets.size()];
    const Wrench6 P = W.rowwise().mean();
    const auto shot = ray_exit_distance(W, P, -P);
    pivots += shot ? shot->pivots : 0;
    benchmark::DoNotOptimize(shot);
  }
  state.counters["pivots"] = pivots / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RayLp)->Unit(benchmark::kMicrosecond);

void BM_Rank(benchmark::State& state) {
  const auto sets = wrench_sets();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(wrench_rank(sets[i++ % sets.size()], 1e-9));
}
BENCHMARK(BM_Rank)->Unit(benchmark::kMicrosecond);

void BM_QhullEpsilon(benchmark::State& state, std::string options) {
  const auto sets = wrench_sets();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(hull_min_facet_distance(sets[i++ % sets.size()], Wrench6::Zero(), options));
}
void BM_FastHullEpsilon(benchmark::State& state) {
  const auto sets = wrench_sets();
  std::size_t i = 0;
  double facets = 0;
  for (auto _ : state) {
    FastHullStats stats;
    benchmark::DoNotOptimize(fast_hull_min_facet_distance(sets[i++ % sets.size()], Wrench6::Zero(), 1e-11, &stats));
    facets += stats.facets;
  }
  state.counters["facets"] = facets / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FastHullEpsilon)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(BM_QhullEpsilon, Qt, std::string("Qt"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QhullEpsilon, default, std::string(""))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QhullEpsilon, QJ, std::string("QJ"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QhullEpsilon, Qx, std::string("Qx"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QhullEpsilon, Qt_Q3_Q5_Q8, std::string("Qt Q3 Q5 Q8"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_QhullEpsilon, Q0_Qt, std::string("Q0 Qt"))->Unit(benchmark::kMicrosecond);

}  // namespace
