#include "pipeline/render_plans.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "objects/error.hpp"
#include "pipeline/default_robot.hpp"
#include "pipeline/grasp_pictures.hpp"
#include "pipeline/json_io.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/scenario.hpp"
#include "sim/render/gltf_export.hpp"
#include "sim/render/renderer.hpp"

namespace graspsim::pipeline {
namespace {

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(const std::optional<double>& value, bool unbounded = false) {
  if (unbounded) return "unbounded";
  if (!value) return "-";
  std::ostringstream s;
  s.precision(3);
  s << *value;
  return s.str();
}

std::string index_html(const RenderRun& run) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>graspsim: "
       << html_escape(run.object_name) << "</title>\n<style>\n"
       << "body{font-family:sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse}"
       << "td,th{border:1px solid #ccc;padding:4px 8px;vertical-align:top}img{width:320px;display:block}\n"
       << "</style>\n</head>\n<body>\n<h1>Planned grasps of " << html_escape(run.object_name) << "</h1>\n<p>Object "
       << html_escape(run.object_source) << ", robot " << html_escape(run.robot_name) << ": " << run.grasps.size()
       << " grasps the robot reaches, best first (" << run.infeasible
       << " planned ones out of its reach left out). Planner views, no physics. Contacts in finger colours (thumb "
       << "red, F1 green, F2 blue, palm yellow) with translucent friction cones and normals; finger-prints as small "
       << "cubes with their rays; the virtual primitive as a wireframe.</p>\n";
  if (run.grasps.empty()) html << "<p><strong>No force-closure grasp the robot reaches was found.</strong></p>\n";
  else {
    html << "<table>\n<tr><th>place</th><th>type</th><th>J</th><th>epsilon</th><th>planner view</th>"
         << "<th>hand view</th><th>3-D scene</th></tr>\n";
    for (const RenderedGrasp& g : run.grasps) {
      html << "<tr><td>" << g.place << "</td><td>" << to_string(g.type) << "</td><td>"
           << number(g.quality.J, g.quality.J_unbounded) << "</td><td>" << number(g.quality.epsilon) << "</td>";
      for (const std::string& image : {g.plan_image, g.hand_image})
        html << "<td><a href=\"" << html_escape(image) << "\"><img src=\"" << html_escape(image) << "\" alt=\""
             << html_escape(image) << "\"></a></td>";
      html << "<td><a href=\"" << html_escape(g.scene) << "\">" << html_escape(g.scene) << "</a></td></tr>\n";
    }
    html << "</table>\n";
  }
  html << "<p>Rendered with " << html_escape(run.renderer) << ".</p>\n</body>\n</html>\n";
  return html.str();
}

}  // namespace

RenderRun run_render(const RenderRequest& a) {
  // Flags and the output folder first: nothing is read or written for a request that cannot succeed.
  check_image_size(a.width, a.height, "--width/--height");
  if (!std::isfinite(a.azimuth_deg) || !std::isfinite(a.elevation_deg) || std::abs(a.elevation_deg) > 90.0)
    throw InputError("", "--azimuth must be finite and --elevation within [-90, 90] degrees");
  if (a.grasps && *a.grasps < 1) throw InputError("", "--grasps must be at least 1");
  if (a.out_dir.empty()) throw InputError("", "render needs --out DIR");
  check_output_folder(a.out_dir, "--out");

  PlanRequest plan;
  plan.package_paths = a.package_paths;
  if (is_scenario_file(a.input)) {
    const Scenario sc = load_scenario(a.input);
    plan.object = sc.object_path;
    plan.robot = sc.robot_path;
    plan.seed = sc.seed;
    plan.grasps = sc.grasps;
    plan.friction = sc.friction;
    for (GraspType t : sc.types) {
      if (!plan.types.empty()) plan.types.push_back(',');
      plan.types.append(to_string(t));
    }
    plan.floating_hand = sc.floating_hand;
    plan.placement.object_xy_W = plan.placement.table_center_xy_W = sc.object_xy_W;
    if (sc.table_top_z) plan.placement.table_top_z = *sc.table_top_z;
  } else {
    plan.object = a.input;
  }
  if (!a.robot.empty()) plan.robot = a.robot;
  if (plan.robot.empty()) plan.robot = default_robot_path();
  if (a.grasps) plan.grasps = *a.grasps;
  if (a.seed) plan.seed = *a.seed;
  plan.floating_hand = plan.floating_hand || a.floating_hand;
  const PlanRun planned = run_plan(plan);
  const RobotDescription& robot = *planned.robot;

  RenderRun run;
  run.object_name = planned.object.name;
  run.object_source = planned.object.source;
  run.robot_name = robot.name;
  run.infeasible = static_cast<int>(planned.infeasible.size());
  const auto started = std::chrono::steady_clock::now();
  std::filesystem::create_directories(a.out_dir);
  const std::filesystem::path dir(a.out_dir);

  const RobotAppearance appearance =
      robot_appearance(robot.model, a.collision_shapes ? RobotGeometry::collision : RobotGeometry::visual);
  const std::shared_ptr<const TriangleMesh> surface = object_surface(planned.object);
  const Eigen::Isometry3d X_WO = place_object_on_table(planned.object, plan.placement);
  const ViewAngles view{a.azimuth_deg, a.elevation_deg};
  const RenderOptions options{a.width, a.height, 4};
  const double aspect = static_cast<double>(a.width) / a.height;
  const std::vector<int> hand = hand_links(robot);
  run.renderer = renderer_info();
  for (std::size_t i = 0; i < planned.result.grasps.size(); ++i) {
    const PlannedGrasp& grasp = planned.result.grasps[i];
    const GraspPose& pose = planned.robot_poses[i];
    RenderedGrasp out{static_cast<int>(i) + 1, grasp.candidate.type, grasp.quality, "", "", ""};
    const std::string stem = "grasp_" + std::to_string(out.place);
    out.plan_image = stem + "_plan.png";
    out.hand_image = stem + "_hand.png";
    out.scene = stem + ".glb";

    GraspScene scene = planned_grasp_scene(grasp, planned.result.virtual_primitive.primitive, planned.options.hand,
                                           X_WO, plan.placement);
    const RenderScene plan_view = compose(scene, nullptr, surface);
    write_png((dir / out.plan_image).string(), render(plan_view, frame_camera(plan_view, view, aspect), options));

    // The hand view: the robot at the grasp, the contacts and cones, without the planner's construction lines.
    const RobotPoses poses = robot_poses(robot, pose.q, pose.X_WP, pose.arm_solved);
    scene.X_WL = poses.X_WL;
    scene.drawn_links = poses.drawn_links;
    scene.prints.clear();
    scene.virtual_primitive.reset();
    ComposeOptions compose_options;
    compose_options.framed_links = hand;
    const RenderScene hand_view = compose(scene, &appearance, surface, compose_options);
    write_png((dir / out.hand_image).string(), render(hand_view, frame_camera(hand_view, view, aspect), options));
    write_glb((dir / out.scene).string(), hand_view);
    run.grasps.push_back(out);
  }
  write_text_atomically((dir / "index.html").string(), index_html(run));
  run.render_ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return run;
}

}  // namespace graspsim::pipeline
