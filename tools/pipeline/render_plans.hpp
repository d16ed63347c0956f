#pragma once
// `graspsim render` as a function: plans grasps for an object (or a scenario's object, robot, placement, seed,
// grasp count, types and friction) with the robot, exactly as `graspsim plan --robot` does, and writes for each
// planned grasp the robot reaches, without physics:
//   DIR/grasp_<place>_plan.png   the planner's view (paper Fig. 5): object, virtual primitive wireframe,
//                                finger-prints, rays, contacts with friction cones and normals
//   DIR/grasp_<place>_hand.png   the robot at the grasp's joint values with the object and contacts (Fig. 10),
//                                framed on the hand and the object
//   DIR/grasp_<place>.glb        the hand view's scene as glTF binary (sim/render/gltf_export.hpp)
//   DIR/index.html               a page listing them, best grasp first
// Order of work: the flags (image size, view), the output folder (writable or creatable), then the files read,
// the plan, and only then anything written; nothing in DIR but these names is touched, and each file is written
// atomically. Deterministic: the same input and seed give the same pictures (and the same grasps as `plan`).
// Frames: W the robot's root link frame, the object standing on the table. Units: m, degrees for the view.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "objects/grasp.hpp"
#include "planner/quality.hpp"

namespace graspsim::pipeline {

struct RenderRequest {
  std::string input;    // object / mesh file or scenario file
  std::string out_dir;  // DIR
  std::string robot;    // overrides the scenario's; neither: default_robot_path()
  std::vector<std::string> package_paths;
  std::optional<int> grasps;  // K (default 5, or the scenario's)
  std::optional<std::uint64_t> seed;
  bool floating_hand = false;
  int width = 800, height = 600;        // pixels, 1 to 8192
  double azimuth_deg = -60.0;           // view direction (sim/render/render_scene.hpp ViewAngles)
  double elevation_deg = 30.0;
  bool collision_shapes = false;        // draw the robot's collision shapes instead of its visuals
};

struct RenderedGrasp {
  int place = 1;  // 1 = best
  GraspType type = GraspType::pinch;
  Quality quality;
  std::string plan_image, hand_image, scene;  // file names inside DIR
};

struct RenderRun {
  std::string object_name, robot_name, object_source;
  std::vector<RenderedGrasp> grasps;
  int infeasible = 0;       // planned grasps the robot cannot make (left out)
  std::string renderer;     // OpenGL renderer and version
  double render_ms = 0.0;   // wall time of drawing and writing the pictures and scenes
};

// Checks the flags and the output folder before reading anything; then plans and writes. Throws InputError on bad
// input (status 2) with nothing written.
RenderRun run_render(const RenderRequest& request);

}  // namespace graspsim::pipeline
