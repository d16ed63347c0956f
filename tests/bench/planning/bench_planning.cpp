// Speed of the planning loop (paper 3.2): time to the first accepted (force-closure, J >= 0.1) grasp.
// Each repetition is one plan with K = 1 and a new seed (seed = repetition index), so the reported median is
// the median over random starts. Targets: <= 1 ms for primitives, <= 5 ms for a 50,000-triangle mesh (after
// loading and fitting, which the fixture does once).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "objects/mesh.hpp"
#include "objects/object_model.hpp"
#include "planner/planning.hpp"

namespace graspsim {
namespace {

const ObjectModel& primitive_object(int kind) {
  static const ObjectModel objects[] = {
      make_primitive_object(Primitive::box({0.035, 0.08, 0.1}), "box"),
      make_primitive_object(Primitive::sphere(0.04), "sphere"),
      make_primitive_object(Primitive::cylinder(0.034, 0.102), "cylinder"),
      make_primitive_object(Primitive::cone(0.05, 0.14), "cone"),
  };
  return objects[kind];
}

// 50,624-triangle sphere and 50,000-triangle cylinder meshes.
const ObjectModel& mesh_object(int which) {
  static const ObjectModel objects[] = {
      make_mesh_object(std::make_shared<TriangleMesh>(primitive_mesh(Primitive::sphere(0.04), 226)), "sphere50k"),
      make_mesh_object(std::make_shared<TriangleMesh>(primitive_mesh(Primitive::cylinder(0.034, 0.102), 12500)),
                       "cylinder50k"),
  };
  return objects[which];
}

void run(benchmark::State& state, const ObjectModel& object, bool epsilon) {
  PlanOptions options;
  options.grasps = 1;
  options.compute_epsilon = epsilon;
  std::uint64_t seed = 0;
  int found = 0, runs = 0;
  for (auto _ : state) {
    std::mt19937_64 rng(seed++);
    const PlanResult result = plan_grasps(object, default_taxonomy(), options, rng);
    benchmark::DoNotOptimize(result.grasps.data());
    found += result.found();
    ++runs;
  }
  state.counters["found_rate"] = runs ? static_cast<double>(found) / runs : 0.0;
  state.SetLabel(object.name + " (" + std::string(to_string(object.virtual_primitive.primitive.kind)) + ", " +
                 std::to_string(object.mesh ? object.mesh->triangles.size() : 0) + " triangles)");
}

void BM_FirstGrasp_Primitive(benchmark::State& state) {
  run(state, primitive_object(static_cast<int>(state.range(0))), state.range(1) != 0);
}
void BM_FirstGrasp_Mesh50k(benchmark::State& state) {
  run(state, mesh_object(static_cast<int>(state.range(0))), state.range(1) != 0);
}

// Args: {object, epsilon (0/1)}. One plan per iteration, 1 iteration per repetition: median = median plan time.
BENCHMARK(BM_FirstGrasp_Primitive)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}})
    ->Iterations(1)
    ->Repetitions(301)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FirstGrasp_Mesh50k)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(1)
    ->Repetitions(301)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace graspsim
