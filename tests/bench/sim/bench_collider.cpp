// Cost of an object's collider (sim/collider.hpp) for every YCB scan in GRASPSIM_TESTDATA_DIR (16,384 triangles
// each), built with the default settings and no cache, then read back from a cache. Counters:
//   build_cpu_s  CPU seconds of one build;  hulls, vertices  of the collider;  deviation_mm  from the surface
//   cached_s     wall seconds to read it from the cache
// One benchmark per object and collider kind asked for (auto, and the YCB pieces shipped as textured_vhacd.stl).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <string>

#include "objects/object_model.hpp"
#include "sim/collider.hpp"

namespace graspsim {
namespace {

namespace fs = std::filesystem;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void build_collider(benchmark::State& state, const fs::path& folder, bool shipped_pieces) {
  ObjectModel object;
  object.name = folder.filename().string();
  object.mesh = std::make_shared<const TriangleMesh>(load_mesh((folder / "google_16k/textured.obj").string()));
  if (shipped_pieces) {
    object.collision_mesh =
        std::make_shared<const TriangleMesh>(load_mesh((folder / "google_16k/textured_vhacd.stl").string()));
    object.collision = CollisionShape::convex_pieces;
  }
  const fs::path cache = fs::temp_directory_path() / ("graspsim_bench_collider_" + std::to_string(::getpid()));
  double cpu = 0.0, cached = 0.0;
  ObjectCollider c;
  for (auto _ : state) {
    fs::remove_all(cache);
    const double c0 = cpu_seconds();
    c = object_collider(object, {}, cache);
    cpu += cpu_seconds() - c0;
    cached += object_collider(object, {}, cache).build_s;
  }
  fs::remove_all(cache);
  const double n = static_cast<double>(state.iterations());
  state.counters["build_cpu_s"] = cpu / n;
  state.counters["cached_s"] = cached / n;
  state.counters["hulls"] = static_cast<double>(c.pieces.size());
  state.counters["vertices"] = c.vertices;
  state.counters["deviation_mm"] = c.max_deviation_m * 1000;
  state.SetLabel(to_string(c.kind));
}

// Registers one benchmark per YCB object found (none when the test data is absent).
const bool registered = [] {
  const fs::path ycb = fs::path(GRASPSIM_TESTDATA_DIR) / "objects/ycb";
  std::error_code ec;
  if (!fs::is_directory(ycb, ec)) return false;
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(ycb, ec))
    if (fs::exists(entry.path() / "google_16k/textured.obj")) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  for (const fs::path& f : folders) {
    benchmark::RegisterBenchmark(("BM_Collider/" + f.filename().string()).c_str(),
                                 [f](benchmark::State& s) { build_collider(s, f, false); })
        ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
    if (fs::exists(f / "google_16k/textured_vhacd.stl"))
      benchmark::RegisterBenchmark(("BM_ColliderShippedPieces/" + f.filename().string()).c_str(),
                                   [f](benchmark::State& s) { build_collider(s, f, true); })
          ->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
  }
  return true;
}();

}  // namespace
}  // namespace graspsim
