// graspsim plan OBJECT [--types a,b] [--seed N] [--trials N] [--grasps K] [--friction MU] [--cone-edges M]
//                      [--taxonomy FILE] [--rays origin|axis] [--min-j J] [--rejected R] [--out FILE]
//                      [--robot ROBOT.yaml [--package-path P]... [--floating-hand]]
// Plans grasps for an object file (YAML) or a mesh file (pipeline/plan.hpp) and prints them as JSON (keys below
// are a contract).
// Exit status: 0 at least one force-closure grasp found, 1 none found, 2 bad input.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_common.hpp"
#include "pipeline/plan.hpp"

namespace graspsim::cli {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json primitive_json(const PrimitiveFit& fit) {
  const Primitive& p = fit.primitive;
  json dims;
  switch (p.kind) {
    case PrimitiveKind::box: dims = {{"half_extents", vec(p.half_extents)}}; break;
    case PrimitiveKind::sphere: dims = {{"radius", p.radius}}; break;
    case PrimitiveKind::cylinder:
    case PrimitiveKind::cone: dims = {{"radius", p.radius}, {"height", p.height}}; break;
  }
  json rotation = json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back(vec(p.pose.linear().row(r).transpose()));
  return {{"kind", std::string(to_string(p.kind))},
          {"dims", dims},
          {"pose", {{"xyz", vec(p.pose.translation())}, {"rotation", rotation}}},
          {"axis", vec(p.axis())},
          {"fit_score", fit.score}};
}

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json quality_json(const Quality& q) {
  return {{"force_closure", q.force_closure},
          {"rank", q.rank},
          {"wrench_count", q.wrench_count},
          {"PO", q.PO},
          {"PQ", optional_number(q.PQ)},
          {"J", optional_number(q.J)},
          {"J_unbounded", q.J_unbounded},
          {"epsilon", optional_number(q.epsilon)}};
}

json candidate_json(const GraspCandidate& c) {
  json params = json::object();
  for (const GraspParameter& p : c.params) params[p.name] = p.value;
  json contacts = json::array();
  for (const Contact& k : c.contacts) {
    json contact = {{"finger", to_string(k.part)},
                    {"position", vec(k.position)},
                    {"normal", vec(k.normal)},
                    {"friction", k.friction},
                    {"model", std::string(to_string(k.model))}};
    if (k.model == ContactModel::soft) contact["torsional_friction"] = k.torsional_friction;
    contacts.push_back(contact);
  }
  return {{"type", std::string(to_string(c.type))},
          {"parameters", params},
          {"contacts", contacts},
          {"center", vec(c.settings.center)},
          {"torque_scale", c.settings.torque_scale},
          {"cone_edges", c.settings.cone_edges},
          {"trials", c.trials}};
}

// Summary of a solved grasp pose (feasibility, reason, residuals, margins, palm pose, joints).
json grasp_pose_json(const RobotDescription& robot, const GraspPose& pose) {
  auto residuals = json::array();
  for (const ContactResidual& r : pose.residuals)
    residuals.push_back({{"part", robot.part_name(r.part)}, {"distance_m", r.distance_m}, {"normal_error_rad", r.normal_error_rad}});
  json joints = json::object();
  if (pose.q.size() == robot.model.nq)
    for (const Joint& j : robot.model.joints)
      if (j.q_index >= 0) joints[j.name] = pose.q[j.q_index];
  const Eigen::Quaterniond rotation(pose.X_WP.linear());
  return {{"feasible", pose.feasible},
          {"reason", pose.reason.empty() ? json(nullptr) : json(pose.reason)},
          {"max_residual_m", pose.max_residual_m},
          {"min_joint_margin", pose.min_margin},
          {"penetration_m", pose.penetration_m},
          {"arm_solved", pose.arm_solved},
          {"palm_pose", {{"xyz", vec(pose.X_WP.translation())},
                         {"quaternion_wxyz", json::array({rotation.w(), rotation.x(), rotation.y(), rotation.z()})}}},
          {"approach", vec(pose.approach_W)},
          {"residuals", residuals},
          {"joints", joints}};
}

struct PlanArgs {
  pipeline::PlanRequest request;
  std::string out;
};

int run_plan(const PlanArgs& args) {
  const pipeline::PlanRequest& a = args.request;
  pipeline::check_output_file(args.out, "--out");
  const pipeline::PlanRun run = pipeline::run_plan(a);
  const PlanOptions& options = run.options;
  const ObjectModel& object = run.object;
  const PlanResult& result = run.result;
  const std::optional<RobotDescription>& robot = run.robot;
  json infeasible = json::array();
  for (const pipeline::RobotInfeasibleGrasp& g : run.infeasible)
    infeasible.push_back({{"type", std::string(to_string(g.type))}, {"reason", g.reason}, {"J", optional_number(g.J)}});

  json grasps = json::array();
  // "rank" stays the wrench-matrix rank, as in `graspsim quality`; "place" is the position, best first (1-based).
  int place = 1;
  for (const PlannedGrasp& g : result.grasps) {
    json entry = candidate_json(g.candidate);
    entry.update(quality_json(g.quality));
    if (robot) entry["robot"] = grasp_pose_json(*robot, run.robot_poses[static_cast<std::size_t>(place - 1)]);
    entry["place"] = place++;
    grasps.push_back(entry);
  }
  json types = json::array();
  for (const TypeReport& r : result.reports) {
    json reasons = json::array();
    for (const auto& [why, count] : r.invalid_reasons) reasons.push_back({{"reason", why}, {"count", count}});
    types.push_back({{"type", std::string(to_string(r.type))},
                     {"skipped", r.skipped.empty() ? json(nullptr) : json(r.skipped)},
                     {"trials", r.trials},
                     {"invalid", r.invalid},
                     {"rejected", r.rejected},
                     {"accepted", r.accepted},
                     {"invalid_reasons", reasons}});
  }
  json type_names = json::array();
  for (GraspType t : result.types) type_names.push_back(std::string(to_string(t)));
  json rejected = json::array();
  for (const RejectedSample& s : result.rejected) {
    if (static_cast<int>(rejected.size()) >= a.rejected) break;
    if (s.reason != RejectReason::not_force_closure) continue;
    json entry = candidate_json(s.candidate);
    entry.update(quality_json(s.quality));
    rejected.push_back(entry);
  }

  const json output = {
      {"object",
       {{"name", object.name},
        {"source", object.source},
        {"surface", object.mesh ? "mesh" : "primitive"},
        {"triangles", object.mesh ? json(object.mesh->triangles.size()) : json(nullptr)}}},
      {"virtual_primitive", primitive_json(result.virtual_primitive)},
      {"settings",
       {{"seed", a.seed},
        {"trials", options.trials},
        {"grasps", options.grasps},
        {"friction", result.friction},
        {"cone_edges", options.cone_edges},
        {"min_J", options.min_J},
        {"rays", std::string(to_string(options.rays))},
        {"taxonomy", a.taxonomy.empty() ? std::string("<default>") : a.taxonomy},
        {"types", type_names},
        {"center", vec(result.settings.center)},
        {"torque_scale", result.settings.torque_scale}}},
      {"found", result.found()},
      {"grasps", grasps},
      {"types", types},
      {"samples",
       {{"total", result.samples},
        {"invalid", result.invalid_samples},
        {"rejected", result.rejected_total},
        {"rejected_not_force_closure", result.rejected_not_force_closure}, {"probes", result.probes}}},
      {"rejected", rejected},
      {"robot", robot ? json({{"description", a.robot}, {"name", robot->name}, {"floating_hand", a.floating_hand},
                              {"infeasible", infeasible}, {"types", pipeline::robot_types_json(run.robot_types)},
                              {"planned_past_edge_reach", run.planned_past_edge_reach}})
                      : json(nullptr)},
      {"timing",
       {{"total_ms", 1e3 * result.timing.total_s},
        {"first_grasp_ms", result.timing.first_grasp_s ? json(1e3 * *result.timing.first_grasp_s) : json(nullptr)}}}};
  write_json(output, args.out);
  if (result.found()) return 0;
  // Status 1 says why on standard error too: the JSON may be in a file nobody reads.
  std::string names;
  for (GraspType t : result.types) names.append(names.empty() ? "" : ", ").append(to_string(t));
  std::string why = "graspsim: no force-closure grasp found (";
  why.append(std::to_string(result.samples)).append(" samples over types ").append(names.empty() ? "none" : names);
  if (robot && !run.infeasible.empty())
    why = "graspsim: no force-closure grasp the robot reaches (" + std::to_string(run.infeasible.size()) +
          " planned, all infeasible; first: " + run.infeasible.front().reason;
  std::cerr << why << ")\n";
  return 1;
}

}  // namespace

void add_plan_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<PlanArgs>();
  pipeline::PlanRequest& r = args->request;
  CLI::App* cmd = app.add_subcommand("plan", "Plan grasps for an object file or mesh with the grasp taxonomy");
  cmd->add_option("OBJECT", r.object, "object file (YAML) or mesh file (OBJ, STL, PLY, DAE, ...)")->required();
  cmd->add_option("--types", r.types,
                  "comma-separated grasp types to try, in order (default: the taxonomy's list for the primitive): "
                  "pinch, spherical, thumb_supported_pinch, palm_supported_pinch");
  cmd->add_option("--seed", r.seed, "random seed (default 1)");
  cmd->add_option("--trials", r.trials, "samples per grasp type, N (default 50)");
  cmd->add_option("--grasps", r.grasps, "force-closure grasps to collect, K (default 5)");
  cmd->add_option("--friction", r.friction, "friction coefficient mu (default: the object's, else 0.5)");
  cmd->add_option("--cone-edges", r.cone_edges, "edges of each friction cone (default 8)");
  cmd->add_option("--taxonomy", r.taxonomy, "taxonomy YAML file (default: paper Table 2)");
  cmd->add_option("--rays", r.rays, "ray target: origin (default) or axis");
  cmd->add_option("--min-j", r.min_J, "J threshold below which a grasp is re-sampled (default 0.1)");
  cmd->add_option("--rejected", r.rejected,
                  "also collect and print this many samples that are not force closure (default 0)");
  cmd->add_option("--out", args->out, "write the JSON here instead of standard output");
  cmd->add_option("--robot", r.robot,
                  "robot description (YAML): keep only grasps its grasp pose solver finds feasible, with the pose");
  cmd->add_option("--package-path", r.package_paths, "extra package:// roots for the robot's URDF meshes");
  cmd->add_flag("--floating-hand", r.floating_hand, "with --robot: solve the hand alone, without the arm IK");
  cmd->callback([&runner, args] { runner = [args] { return run_plan(*args); }; });
}

}  // namespace graspsim::cli
