// A 640 x 480 snapshot of graspsim's arm and hand holding a 200,000-triangle object, PNG encoding included
// (target: <= 50 ms median on one core). The thread's OpenGL context is made before timing, as every snapshot
// after a thread's first reuses it.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <thread>
#include <unistd.h>

#include "robots/hand_description.hpp"
#include "robots/kinematics.hpp"
#include "sim/render/grasp_scene.hpp"
#include "sim/render/renderer.hpp"

namespace graspsim {
namespace {

struct Snapshot {
  RenderScene scene;
  Camera camera;
  std::size_t triangles = 0;
};

const Snapshot& snapshot() {
  static const Snapshot s = [] {
    const RobotDescription robot =
        load_robot_description(std::string(GRASPSIM_SOURCE_DIR) + "/robots/graspsim_arm_hand/graspsim_arm_hand.yaml");
    static const RobotAppearance appearance = robot_appearance(robot.model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.model.nq);
    const std::vector<int> arm = robot.arm_q_indices();
    const double posture[] = {0, 0.6, 0, 1.6, 0, 0.9, 0};
    for (std::size_t i = 0; i < arm.size() && i < 7; ++i) q[arm[i]] = posture[i];
    GraspScene grasp;
    grasp.X_WL = forward_kinematics(robot.model, q);
    const Eigen::Vector3d palm = grasp.X_WL[static_cast<std::size_t>(robot.palm.link)].translation();
    grasp.X_WO = Eigen::Isometry3d(Eigen::Translation3d(palm - Eigen::Vector3d(0, 0, 0.12)));
    grasp.table = TablePlacement{};
    // About 200,000 triangles: a finely tessellated sphere standing in for a scanned object.
    auto object = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::sphere(0.04), 448));
    for (int i = 0; i < 3; ++i) {
      const double a = 2.0944 * i;
      const Eigen::Vector3d n(-std::cos(a), -std::sin(a), 0.0);
      grasp.planned_contacts.push_back({*grasp.X_WO * Eigen::Vector3d(-0.04 * n), n, 0.5, kHandFingers[i]});
    }
    // Framed as `graspsim render` frames a hand view: the palm, everything below it, and the object.
    ComposeOptions options;
    options.framed_links = {robot.palm.link};
    for (std::size_t i = 0; i < options.framed_links.size(); ++i)
      for (int joint : robot.model.links[static_cast<std::size_t>(options.framed_links[i])].child_joints)
        options.framed_links.push_back(robot.model.joints[static_cast<std::size_t>(joint)].child_link);
    Snapshot out;
    out.scene = compose(grasp, &appearance, object, options);
    for (const RenderItem& item : out.scene.items) out.triangles += item.mesh->triangles.size();
    out.camera = frame_camera(out.scene, ViewAngles{}, 640.0 / 480.0);
    return out;
  }();
  return s;
}

void BM_Snapshot640x480WithPng(benchmark::State& state) {
  const Snapshot& s = snapshot();
  const std::string path = (std::filesystem::temp_directory_path() / ("bench_render_" + std::to_string(::getpid()) + ".png")).string();
  render(s.scene, s.camera, {640, 480, 4});  // the context and the uploads, once
  for (auto _ : state) write_png(path, render(s.scene, s.camera, {640, 480, 4}));
  state.counters["triangles"] = static_cast<double>(s.triangles);
  if (const char* keep = std::getenv("GRASPSIM_BENCH_RENDER_PNG")) std::filesystem::copy_file(path, keep, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Snapshot640x480WithPng)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

// Drawing alone, by MSAA samples (1: none).
void BM_Snapshot640x480RenderOnly(benchmark::State& state) {
  const Snapshot& s = snapshot();
  const int samples = static_cast<int>(state.range(0));
  render(s.scene, s.camera, {640, 480, samples});
  for (auto _ : state) benchmark::DoNotOptimize(render(s.scene, s.camera, {640, 480, samples}));
}
BENCHMARK(BM_Snapshot640x480RenderOnly)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

// The robot and a small object only (primitive tessellation), to see what the 200,000 triangles cost.
void BM_Snapshot640x480SmallObject(benchmark::State& state) {
  const Snapshot& s = snapshot();
  RenderScene scene = s.scene;
  for (RenderItem& item : scene.items)
    if (item.name == "object") item.mesh = std::make_shared<const TriangleMesh>(primitive_mesh(Primitive::sphere(0.04), 48));
  render(scene, s.camera, {640, 480, 4});
  for (auto _ : state) benchmark::DoNotOptimize(render(scene, s.camera, {640, 480, 4}));
}
// Clearing, resolving and reading back an empty 640 x 480 picture: the cost of any snapshot.
void BM_Empty640x480(benchmark::State& state) {
  const Snapshot& s = snapshot();
  render(RenderScene{}, s.camera, {640, 480, 4});
  for (auto _ : state) benchmark::DoNotOptimize(render(RenderScene{}, s.camera, {640, 480, 4}));
}
BENCHMARK(BM_Empty640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

BENCHMARK(BM_Snapshot640x480SmallObject)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

void BM_Png640x480(benchmark::State& state) {
  const Snapshot& s = snapshot();
  const Image image = render(s.scene, s.camera, {640, 480, 4});
  const std::string path = (std::filesystem::temp_directory_path() / ("bench_png_" + std::to_string(::getpid()) + ".png")).string();
  for (auto _ : state) write_png(path, image);
  std::filesystem::remove(path);
}
BENCHMARK(BM_Png640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);

void BM_FirstSnapshotOnANewThread(benchmark::State& state) {
  const Snapshot& s = snapshot();
  for (auto _ : state) {
    std::thread([&] { benchmark::DoNotOptimize(render(s.scene, s.camera, {640, 480, 4})); }).join();
  }
}
BENCHMARK(BM_FirstSnapshotOnANewThread)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
}  // namespace graspsim
