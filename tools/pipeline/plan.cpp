#include "pipeline/plan.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <iterator>
#include <iostream>
#include <random>
#include <sstream>

#include "objects/error.hpp"
#include "pipeline/robot_grasp.hpp"
#include "planner/taxonomy.hpp"
#include "robots/urdf_object.hpp"

namespace graspsim::pipeline {

RobotFilter filter_for_robot(const RobotDescription& robot, const ObjectModel& object,
                             std::span<const PlannedGrasp> grasps, int wanted, const Eigen::Isometry3d& X_WO,
                             const GraspPoseOptions& options) {
  RobotFilter out;
  for (const PlannedGrasp& g : grasps) {
    if (static_cast<int>(out.feasible.size()) >= wanted) break;
    GraspPose pose = solve_planned_grasp(robot, g.candidate, object, X_WO, options);
    if (pose.feasible) {
      out.feasible.push_back(g);
      out.poses.push_back(std::move(pose));
    } else {
      out.infeasible.push_back({g.candidate.type, pose.reason, g.quality.J});
    }
  }
  return out;
}

ObjectModel load_object_file(const std::string& path) {
  return is_urdf_path(path) ? load_urdf_object(path) : load_object(path);
}

void warn_about_object_size(const ObjectModel& object) {
  Eigen::AlignedBox3d box;
  if (object.mesh) {
    for (const Eigen::Vector3d& v : object.mesh->vertices) box.extend(v);
  } else if (object.primitive) {
    for (const Eigen::Vector3d& v : primitive_mesh(*object.primitive, 16).vertices) box.extend(v);
  }
  if (box.isEmpty()) return;
  const double across = box.sizes().maxCoeff();
  if (across >= 0.005 && across <= 5.0) return;
  std::ostringstream message;
  message.precision(3);
  message << "graspsim: warning: " << object.source << ": the object is " << across << " m across; ";
  if (across > 5.0)
    message << "is it in millimetres? set 'scale: 0.001' in an object file";
  else
    message << "graspsim reads metres: is its unit right? set 'scale' in an object file";
  std::cerr << message.str() << "\n";
}

PlanRun run_plan(const PlanRequest& a) {
  PlanRun run;
  PlanOptions& options = run.options;
  options.trials = a.trials;
  options.grasps = a.grasps;
  options.friction = a.friction;
  options.cone_edges = a.cone_edges;
  options.min_J = a.min_J;
  if (a.rejected < 0) throw InputError("", "--rejected must be >= 0, got " + std::to_string(a.rejected));
  options.rejected_wanted = a.rejected;
  options.max_rejected = std::max(options.max_rejected, a.rejected);
  const auto rays = ray_target_from_string(a.rays);
  if (!rays) throw InputError("", "--rays must be 'origin' or 'axis', got '" + a.rays + "'");
  options.rays = *rays;
  if (!a.types.empty()) options.types = parse_grasp_types(a.types, "");
  validate(options);  // flags first: bad flags are reported before any file is read

  const Taxonomy taxonomy = a.taxonomy.empty() ? default_taxonomy() : load_taxonomy(a.taxonomy);
  run.object = load_object_file(a.object);
  warn_about_object_size(run.object);

  if (!a.robot.empty()) {
    run.robot = load_robot_description(a.robot, a.package_paths);
    require_hand(*run.robot);
    options.grasps = 3 * a.grasps;  // spares: some planned grasps are out of the robot's reach
    options.hand = hand_geometry(*run.robot);
  }

  std::mt19937_64 rng(a.seed);
  run.result = plan_grasps(run.object, taxonomy, options, rng);

  // With a robot: keep the first K grasps its grasp pose solver finds feasible, list the others with the reason.
  if (run.robot) {
    const TablePlacement& placement = a.placement;
    const Eigen::Isometry3d X_WO = place_object_on_table(run.object, placement);
    GraspPoseOptions pose_options;
    pose_options.floor_z_W = placement.table_top_z;
    pose_options.solve_arm = !a.floating_hand;
    pose_options.seed = a.seed;
    RobotFilter filter = filter_for_robot(*run.robot, run.object, run.result.grasps, a.grasps, X_WO, pose_options);
    std::vector<std::pair<GraspType, std::string>> tried;
    auto note = [&](const RobotFilter& f) {
      for (const PlannedGrasp& g : f.feasible) tried.emplace_back(g.candidate.type, "");
      for (const RobotInfeasibleGrasp& g : f.infeasible) tried.emplace_back(g.type, g.reason);
    };
    note(filter);
    std::vector<GraspType> planned_alone;
    for (GraspType t : fall_through_types(run.result)) {
      const int missing = a.grasps - static_cast<int>(filter.feasible.size());
      if (missing <= 0) break;
      const PlanResult one = plan_one_type(run.object, options, run.result, t, a.seed);
      planned_alone.push_back(t);
      RobotFilter more = filter_for_robot(*run.robot, run.object, one.grasps, missing, X_WO, pose_options);
      note(more);
      std::move(more.feasible.begin(), more.feasible.end(), std::back_inserter(filter.feasible));
      std::move(more.poses.begin(), more.poses.end(), std::back_inserter(filter.poses));
      std::move(more.infeasible.begin(), more.infeasible.end(), std::back_inserter(filter.infeasible));
    }
    // Nothing the robot makes within the fingertips' reach below the top edge: plan past it (links nearer the palm
    // may then rest on the edge) rather than give nothing.
    if (filter.feasible.empty() && !options.hand.edge_reach.empty()) {
      PlanOptions past_edge = options;
      past_edge.hand = without_edge_reach(options.hand);
      std::mt19937_64 past_rng(a.seed);
      const PlanResult past = plan_grasps(run.object, taxonomy, past_edge, past_rng);
      RobotFilter more = filter_for_robot(*run.robot, run.object, past.grasps, a.grasps, X_WO, pose_options);
      note(more);
      run.planned_past_edge_reach = !more.feasible.empty();
      std::move(more.feasible.begin(), more.feasible.end(), std::back_inserter(filter.feasible));
      std::move(more.poses.begin(), more.poses.end(), std::back_inserter(filter.poses));
      std::move(more.infeasible.begin(), more.infeasible.end(), std::back_inserter(filter.infeasible));
    }
    run.robot_types = robot_type_reports(run.result, planned_alone, tried);
    run.result.grasps = std::move(filter.feasible);
    run.robot_poses = std::move(filter.poses);
    run.infeasible = std::move(filter.infeasible);
  }
  return run;
}

}  // namespace graspsim::pipeline
