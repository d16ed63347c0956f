// Speed of the objects library: ray casting on a 50,000-triangle mesh (target: <= 2 us median per ray),
// analytic primitive rays, building the ray caster, and fitting virtual primitives.
//   bench_objects --benchmark_filter=Ray
// Counters median_ns / p99_ns time every ray on its own (steady_clock, ~20 ns overhead included).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "objects/fit.hpp"
#include "objects/mesh.hpp"
#include "objects/ray_caster.hpp"

namespace graspsim {
namespace {

using Eigen::Vector3d;

// A non-convex 50,000-triangle blob: a UV sphere of radius 5 cm with radial bumps of +-20%.
std::shared_ptr<const TriangleMesh> bumpy_mesh() {
  static const auto mesh = [] {
    TriangleMesh m = primitive_mesh(Primitive::sphere(0.05), 224);  // 224 * 112 rings -> 49,728 triangles
    for (Vector3d& v : m.vertices) {
      const double theta = std::acos(std::clamp(v.z() / v.norm(), -1.0, 1.0)), phi = std::atan2(v.y(), v.x());
      v *= 1.0 + 0.2 * std::sin(5 * theta) * std::cos(7 * phi);
    }
    return std::make_shared<const TriangleMesh>(std::move(m));
  }();
  return mesh;
}

// Rays as the planner shoots them: from 30 cm away toward points near the object's origin.
std::vector<Ray> planner_like_rays(int count, double target_spread) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    const Vector3d origin = Vector3d(n(rng), n(rng), n(rng)).normalized() * 0.3;
    const Vector3d target = target_spread * Vector3d(u(rng), u(rng), u(rng));
    rays.push_back(Ray{origin, (target - origin).normalized()});
  }
  return rays;
}

template <class Cast>
void time_each_ray(benchmark::State& state, const std::vector<Ray>& rays, const Cast& cast) {
  std::vector<double> ns;
  ns.reserve(1 << 20);
  size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto hit = cast(rays[i]);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(hit);
    hits += hit.has_value();
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
    i = (i + 1) % rays.size();
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    state.counters["median_ns"] = ns[ns.size() / 2];
    state.counters["p99_ns"] = ns[ns.size() * 99 / 100];
  }
  state.counters["hit_rate"] = static_cast<double>(hits) / std::max<size_t>(1, state.iterations());
}

void BM_MeshRay50k(benchmark::State& state) {
  static const MeshRayCaster caster(bumpy_mesh());
  const std::vector<Ray> rays = planner_like_rays(4096, 0.02);
  state.counters["triangles"] = static_cast<double>(caster.mesh().triangles.size());
  time_each_ray(state, rays, [&](const Ray& r) { return caster.intersect(r); });
}
BENCHMARK(BM_MeshRay50k);

void BM_MeshRayYcb16k(benchmark::State& state) {
  const std::filesystem::path obj =
      std::filesystem::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb/025_mug/google_16k/textured.obj";
  if (!std::filesystem::exists(obj)) {
    state.SkipWithError("third-party test data not found");
    return;
  }
  static const MeshRayCaster caster(std::make_shared<const TriangleMesh>(load_mesh(obj.string())));
  // Rays toward the mug's middle (its mesh origin is off the body).
  Vector3d lo = caster.mesh().vertices[0], hi = lo;
  for (const Vector3d& v : caster.mesh().vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  std::vector<Ray> rays = planner_like_rays(4096, 0.02);
  for (Ray& r : rays) r.origin += (lo + hi) / 2;
  time_each_ray(state, rays, [&](const Ray& r) { return caster.intersect(r); });
}
BENCHMARK(BM_MeshRayYcb16k);

void BM_PrimitiveRay(benchmark::State& state) {
  const Primitive primitives[] = {Primitive::box(Vector3d(0.03, 0.05, 0.08)), Primitive::sphere(0.05),
                                  Primitive::cylinder(0.04, 0.12), Primitive::cone(0.05, 0.12)};
  const Primitive& p = primitives[state.range(0)];
  state.SetLabel(std::string(to_string(p.kind)));
  const std::vector<Ray> rays = planner_like_rays(4096, 0.02);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(intersect(p, rays[i]));
    i = (i + 1) % rays.size();
  }
}
BENCHMARK(BM_PrimitiveRay)->DenseRange(0, 3);

void BM_BuildRayCaster50k(benchmark::State& state) {
  const auto mesh = bumpy_mesh();
  for (auto _ : state) {
    MeshRayCaster caster(mesh);
    benchmark::DoNotOptimize(&caster);
  }
}
BENCHMARK(BM_BuildRayCaster50k)->Unit(benchmark::kMillisecond);

void BM_FitBest(benchmark::State& state) {
  // 0: the 50k-triangle blob; 1: a cylinder mesh with 50k triangles (many coplanar hull faces).
  const auto mesh = state.range(0) == 0 ? bumpy_mesh()
                                        : std::make_shared<const TriangleMesh>(
                                              primitive_mesh(Primitive::cylinder(0.04, 0.1), 12500));
  state.SetLabel(state.range(0) == 0 ? "bumpy blob" : "cylinder");
  for (auto _ : state) benchmark::DoNotOptimize(fit_best_primitive(*mesh));
  state.counters["triangles"] = static_cast<double>(mesh->triangles.size());
}
BENCHMARK(BM_FitBest)->DenseRange(0, 1)->Unit(benchmark::kMillisecond);

void BM_LoadAndFitYcb(benchmark::State& state) {
  const std::filesystem::path obj =
      std::filesystem::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb/006_mustard_bottle/google_16k/textured.obj";
  if (!std::filesystem::exists(obj)) {
    state.SkipWithError("third-party test data not found");
    return;
  }
  for (auto _ : state) {
    const TriangleMesh mesh = load_mesh(obj.string());
    benchmark::DoNotOptimize(fit_best_primitive(mesh));
  }
}
BENCHMARK(BM_LoadAndFitYcb)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspsim
