// graspsim render OBJECT|SCENARIO --out DIR [--robot R] [--grasps K] [--seed S] [--floating-hand]
//                 [--width W] [--height H] [--azimuth DEG] [--elevation DEG] [--collision-shapes]
// Pictures (PNG) and glTF scenes of each planned grasp, and DIR/index.html listing them (pipeline/render_plans.hpp).
// Prints a JSON summary. Exit status: 0 pictures written, 1 no grasp the robot reaches, 2 bad input.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "pipeline/render_plans.hpp"

namespace graspsim::cli {
namespace {

int render_and_print(const pipeline::RenderRequest& request) {
  const pipeline::RenderRun run = pipeline::run_render(request);
  nlohmann::json grasps = nlohmann::json::array();
  for (const pipeline::RenderedGrasp& g : run.grasps)
    grasps.push_back({{"place", g.place},
                      {"type", std::string(to_string(g.type))},
                      {"J", g.quality.J ? nlohmann::json(*g.quality.J) : nlohmann::json(nullptr)},
                      {"J_unbounded", g.quality.J_unbounded},
                      {"plan_image", g.plan_image},
                      {"hand_image", g.hand_image},
                      {"scene", g.scene}});
  write_json({{"object", run.object_name},
              {"robot", run.robot_name},
              {"out", request.out_dir},
              {"index", "index.html"},
              {"grasps", grasps},
              {"infeasible", run.infeasible},
              {"size", {request.width, request.height}},
              {"renderer", run.renderer},
              {"timing", {{"render_ms", run.render_ms}}}},
             "");
  if (!run.grasps.empty()) return 0;
  std::cerr << "graspsim: no force-closure grasp the robot reaches (" << run.infeasible
            << " planned, all out of reach): nothing to render\n";
  return 1;
}

}  // namespace

void add_render_command(CLI::App& app, CommandRunner& runner) {
  auto r = std::make_shared<pipeline::RenderRequest>();
  CLI::App* cmd = app.add_subcommand("render", "Pictures and 3-D scenes of each planned grasp, and an index page");
  cmd->add_option("OBJECT", r->input, "object file, mesh file or scenario file")->required();
  cmd->add_option("--out", r->out_dir, "output folder for the PNGs, .glb scenes and index.html")->required();
  cmd->add_option("--robot", r->robot, "robot description YAML (default: the scenario's, else graspsim's arm and hand)");
  cmd->add_option("--package-path", r->package_paths, "extra package:// roots for the robot's URDF meshes");
  cmd->add_option("--grasps", r->grasps, "grasps K (default 5, or the scenario's)");
  cmd->add_option("--seed", r->seed, "random seed (default 1, or the scenario's)");
  cmd->add_flag("--floating-hand", r->floating_hand, "solve the hand alone, without the arm IK (only the hand is drawn)");
  cmd->add_option("--width", r->width, "picture width in pixels (default 800, at most 8192)");
  cmd->add_option("--height", r->height, "picture height in pixels (default 600, at most 8192)");
  cmd->add_option("--azimuth", r->azimuth_deg, "view azimuth about z from +x, degrees (default -60)");
  cmd->add_option("--elevation", r->elevation_deg, "view elevation above the horizontal, degrees (default 30)");
  cmd->add_flag("--collision-shapes", r->collision_shapes, "draw the robot's collision shapes instead of its visuals");
  cmd->callback([r, &runner] { runner = [r] { return render_and_print(*r); }; });
}

}  // namespace graspsim::cli
