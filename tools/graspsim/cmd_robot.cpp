// graspsim robot ROBOT.yaml [--ik-trials N] [--seed S] [--ik-tolerance M] [--ik-restarts N] [--package-path P]...
//                [--out FILE]
// Loads a robot description and its URDF, prints its structure, the planner hand measured on it and an arm IK
// self-test (pipeline/ik_self_test.hpp) as JSON.
#include <cmath>
#include <cstdint>
#include <iostream>
#include <optional>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "objects/error.hpp"
#include "pipeline/ik_self_test.hpp"
#include "pipeline/robot_grasp.hpp"
#include "robots/hand_description.hpp"
#include "robots/ik.hpp"

namespace graspsim::cli {
namespace {

const char* type_name(JointType type) {
  switch (type) {
    case JointType::revolute: return "revolute";
    case JointType::continuous: return "continuous";
    case JointType::prismatic: return "prismatic";
    case JointType::fixed: return "fixed";
  }
  return "?";
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// [[overhang_m, depth_m], ...]: how deep the fingertips reach below an edge on faces that far beyond the straight
// fingers.
nlohmann::json edge_reach_table(const HandGeometry& hand) {
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < hand.edge_reach.size(); ++i)
    rows.push_back({hand.edge_reach_overhang[i], hand.edge_reach[i]});
  return rows;
}

nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

struct RobotArgs {
  std::string file;
  int ik_trials = 200;
  std::uint64_t seed = 1;
  std::optional<double> ik_tolerance;  // --ik-tolerance, else the description's, else ArmIkOptions'
  std::optional<int> ik_restarts;      // --ik-restarts, likewise
  std::vector<std::string> package_paths;
  std::string out;
};

int run_robot(const RobotArgs& args) {
  if (args.ik_trials < 0) throw InputError("", "--ik-trials must not be negative");
  if (args.ik_tolerance && !(*args.ik_tolerance > 0.0)) throw InputError("", "--ik-tolerance must be positive (metres)");
  if (args.ik_restarts && *args.ik_restarts < 0) throw InputError("", "--ik-restarts must not be negative");
  pipeline::check_output_file(args.out, "--out");
  const RobotDescription d = load_robot_description(args.file, args.package_paths);
  for (const std::string& w : d.warnings) std::cerr << "graspsim: warning: " << w << "\n";
  const RobotModel& m = d.model;
  nlohmann::json out;
  out["robot"] = d.name;
  out["file"] = d.file;
  out["urdf"] = m.urdf_path;
  out["nq"] = m.nq;
  out["warnings"] = d.warnings;

  nlohmann::json links = nlohmann::json::array();
  for (const Link& link : m.links) {
    nlohmann::json l;
    l["name"] = link.name;
    l["parent_joint"] = link.parent_joint >= 0 ? nlohmann::json(m.joints[link.parent_joint].name) : nlohmann::json(nullptr);
    l["mass"] = link.inertial ? link.inertial->mass : 0.0;
    l["collisions"] = link.collisions.size();
    l["visuals"] = link.visuals.size();
    links.push_back(l);
  }
  out["links"] = links;

  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : m.joints) {
    nlohmann::json j;
    j["name"] = joint.name;
    j["type"] = type_name(joint.type);
    j["parent"] = m.links[joint.parent_link].name;
    j["child"] = m.links[joint.child_link].name;
    j["q_index"] = joint.q_index >= 0 ? nlohmann::json(joint.q_index) : nlohmann::json(nullptr);
    j["axis"] = vec(joint.axis);
    if (joint.type == JointType::fixed) {
      j["limits"] = nullptr;
    } else {
      j["limits"] = {{"lower", number_or_null(joint.lower)}, {"upper", number_or_null(joint.upper)},
                     {"effort", joint.effort}, {"velocity", joint.velocity}};
    }
    j["mimic"] = joint.mimic ? nlohmann::json{{"joint", m.joints[joint.mimic->joint].name},
                                              {"multiplier", joint.mimic->multiplier},
                                              {"offset", joint.mimic->offset},
                                              {"from", joint.mimic->from_description ? "description" : "urdf"}}
                             : nlohmann::json(nullptr);
    joints.push_back(j);
  }
  out["joints"] = joints;

  nlohmann::json arm_joints = nlohmann::json::array();
  for (int j : d.arm_joints) arm_joints.push_back(m.joints[j].name);
  out["arm"] = {{"base_link", m.links[d.arm_base_link].name},
                {"tool_link", m.links[d.arm_tool_link].name},
                {"joints", arm_joints},
                {"dof", d.arm_joints.size()}};
  out["palm"] = {{"link", m.links[d.palm.link].name},
                 {"normal", vec(d.palm.normal)},
                 {"approach_offset", d.palm.approach_offset},
                 {"patch", {{"center", vec(d.palm.patch_center)}, {"half_size", vec(d.palm.patch_half_size)}}}};

  const HandGeometry hand = pipeline::hand_geometry(d);
  out["planner_hand"] = nullptr;  // an arm alone
  if (d.has_hand())
    out["planner_hand"] = {{"finger_length_m", hand.finger_length}, {"max_aperture_m", hand.max_aperture},
                           {"finger_spacing_m", hand.finger_spacing}, {"palm_width_m", hand.palm_width},
                           {"fingertip_width_m", hand.fingertip_width},
                           {"straight_half_width_m", number_or_null(hand.straight_half_width)},
                           {"edge_reach", edge_reach_table(hand)}};

  nlohmann::json fingers = nlohmann::json::array();
  int hand_dof = 0, hand_joint_count = 0;
  for (const FingerDescription& f : d.fingers) {
    nlohmann::json names = nlohmann::json::array(), mimics = nlohmann::json::array();
    int dof = 0;
    for (int j : f.joints) {
      names.push_back(m.joints[j].name);
      if (m.joints[j].mimic)
        mimics.push_back(m.joints[j].name);
      else
        ++dof;
    }
    hand_dof += dof;
    hand_joint_count += static_cast<int>(f.joints.size());
    fingers.push_back({{"name", f.name},
                       {"role", f.role == FingerRole::thumb ? "thumb" : "finger"},
                       {"joints", names},
                       {"closing", f.closing_sign},
                       {"mimic_joints", mimics},
                       {"dof", dof},
                       {"pad_link", m.links[f.tip_link].name},
                       {"pad", {{"offset", vec(f.pad_offset)}, {"normal", vec(f.pad_normal)}}}});
  }
  out["fingers"] = fingers;
  // DOF: independent coordinates (mimic followers not counted); *_joints: moving joints, followers included.
  out["dof"] = {{"arm", d.arm_joints.size()},
                {"hand", hand_dof},
                {"total", static_cast<int>(d.arm_joints.size()) + hand_dof},
                {"hand_joints", hand_joint_count}};
  nlohmann::json preshapes = nlohmann::json::object();
  for (const auto& [type, angles] : d.preshapes) {
    nlohmann::json a = nlohmann::json::object();
    for (const auto& [joint, angle] : angles) a[m.joints[joint].name] = angle;
    preshapes[std::string(to_string(type))] = a;
  }
  out["preshapes"] = preshapes;

  // IK self-test (pipeline/ik_self_test.hpp).
  ArmIkOptions used = arm_ik_options(d);
  if (args.ik_tolerance) used.position_tolerance_m = *args.ik_tolerance;
  if (args.ik_restarts) used.max_restarts = *args.ik_restarts;
  const pipeline::IkSelfTest ik = pipeline::run_ik_self_test(d, args.ik_trials, args.seed, used);
  out["ik_self_test"] = {
      {"trials", ik.trials},
      {"skipped", ik.skipped ? nlohmann::json("the description has no arm") : nlohmann::json(nullptr)},
      {"seed", ik.seed},
      {"converged", ik.converged},
      {"success_rate", ik.success_rate},
      {"required_success_rate", pipeline::kIkRequiredSuccessRate},
      {"tolerance", {{"position_m", used.position_tolerance_m}, {"orientation_rad", used.orientation_tolerance_rad}}},
      {"max_restarts", used.max_restarts},
      {"tight", {{"position_tolerance_m", pipeline::kIkTightToleranceM}, {"converged", ik.converged_tight},
                 {"success_rate", ik.success_rate_tight}}},
      {"position_error_m", {{"median", ik.position_error_m.median}, {"mean", ik.position_error_m.mean},
                            {"max", ik.position_error_m.max}}},
      {"orientation_error_rad", {{"median", ik.orientation_error_rad.median}, {"mean", ik.orientation_error_rad.mean},
                                 {"max", ik.orientation_error_rad.max}}},
      {"solve_time_us", {{"median", ik.solve_time_median_us}, {"mean", ik.solve_time_mean_us}, {"p99", ik.solve_time_p99_us}}},
      {"mean_restarts", ik.mean_restarts}};
  write_json(out, args.out);
  // A self-test below the required success rate is a run whose checks fail.
  if (ik.passed()) return 0;
  std::cerr << "graspsim: IK self-test below target: success rate " << ik.success_rate << " over " << ik.trials
            << " poses, required " << pipeline::kIkRequiredSuccessRate << "\n";
  return 1;
}

}  // namespace

void add_robot_command(CLI::App& app, CommandRunner& runner) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* cmd = app.add_subcommand(
      "robot", "Load a robot description (YAML + URDF) and print its structure and an arm IK self-test as JSON");
  cmd->add_option("ROBOT", args->file, "robot description YAML")->required();
  cmd->add_option("--ik-trials", args->ik_trials, "random reachable poses in the IK self-test (default 200)");
  cmd->add_option("--seed", args->seed, "seed of the IK self-test (default 1)");
  cmd->add_option("--ik-tolerance", args->ik_tolerance,
                  "arm IK position tolerance in metres (default: the description's ik.position_tolerance, else 0.001)");
  cmd->add_option("--ik-restarts", args->ik_restarts, "arm IK random restarts after the first attempt (default: the description's ik.max_restarts, else 40)");
  cmd->add_option("--package-path", args->package_paths,
                  "package:// root (a folder holding packages, a package folder, or NAME=DIR); repeatable; "
                  "searched before GRASPSIM_PACKAGE_PATH");
  cmd->add_option("--out", args->out, "write the JSON here instead of standard output");
  cmd->callback([&runner, args] { runner = [args] { return run_robot(*args); }; });
}

}  // namespace graspsim::cli
